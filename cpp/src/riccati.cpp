#include "neurocore/riccati.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "check.hpp"

namespace neurocore {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Aᵀ X + X A = -Q by the Kronecker form (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = -vec Q: exact up to rounding,
// and n stays small (n² unknowns) for every use in neurocore.
MatrixXd lyapunov_kronecker(const MatrixXd& A, const MatrixXd& Q) {
  const Index n = A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  for (Index i = 0; i < n; ++i) {
    L.block(i * n, i * n, n, n) += A.transpose();  // I ⊗ Aᵀ
    for (Index j = 0; j < n; ++j) L.block(i * n, j * n, n, n) += A(j, i) * I;  // Aᵀ ⊗ I
  }
  Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  Eigen::VectorXd x = L.fullPivLu().solve(rhs);
  MatrixXd X = Eigen::Map<MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

double lyapunov_residual(const MatrixXd& A, const MatrixXd& Q, const MatrixXd& P) {
  const MatrixXd AtP = A.transpose() * P;
  const double scale = 2 * AtP.norm() + Q.norm();
  return (AtP + AtP.transpose() + Q).norm() / (scale > 0 ? scale : 1.0);
}

void check_square_inputs(const char* fn, const MatrixXd& A, const MatrixXd& R,
                         const MatrixXd* Q) {
  const std::string f(fn);
  check::square(f + ": A", A, 0);
  check::finite(f + ": A", A);
  check::square(f + ": R", R, A.rows());
  if (Q) check::square(f + ": Q", *Q, A.rows());
}

}  // namespace

double riccati_residual(const MatrixXd& A, const MatrixXd& R, const MatrixXd& Q,
                        const MatrixXd& P) {
  const MatrixXd AtP = A.transpose() * P;
  const MatrixXd PRP = P * R * P;
  const double scale = 2 * AtP.norm() + PRP.norm() + Q.norm();
  return (AtP + AtP.transpose() + PRP + Q).norm() / (scale > 0 ? scale : 1.0);
}

MatrixXd solve_riccati(const MatrixXd& A, const MatrixXd& R, const MatrixXd& Q) {
  check_square_inputs("solve_riccati", A, R, &Q);
  check::hurwitz("solve_riccati: A", A);
  check::positive_semidefinite("solve_riccati: R", R);
  check::positive_semidefinite("solve_riccati: Q", Q);
  const Index n = A.rows();

  // Hamiltonian H = [[A, R], [-Q, -Aᵀ]]: its stable invariant subspace span [I; P] gives P.
  MatrixXd H(2 * n, 2 * n);
  H << A, R, -Q, -A.transpose();
  {
    Eigen::EigenSolver<MatrixXd> es(H, false);
    const double closest = es.eigenvalues().real().cwiseAbs().minCoeff();
    if (closest <= 1e-9 * std::max(1.0, H.norm()))
      throw ConfigError(
          "solve_riccati: no stabilizing solution: the Hamiltonian [[A, R], [-Q, -A^T]] has "
          "eigenvalues on the imaginary axis (smallest |real part| " + check::format(closest) +
          "); for scalars this is a^2 < r q. Make A more stable or R, Q smaller");
  }

  // Matrix sign function by the Newton iteration with determinant scaling; robust to repeated
  // eigenvalues, unlike an eigenvector basis.
  MatrixXd Z = H;
  for (int it = 0; it < 100; ++it) {
    Eigen::PartialPivLU<MatrixXd> lu(Z);
    const MatrixXd Zinv = lu.inverse();
    const double c = std::pow(std::abs(lu.determinant()), -1.0 / (2.0 * n));
    const MatrixXd next = 0.5 * (c * Z + Zinv / c);
    const double change = (next - Z).norm();
    Z = next;
    if (!Z.allFinite()) break;
    if (change <= 1e-13 * Z.norm()) break;
  }
  // (sign H + I) annihilates [I; P]: [Z12; Z22 + I] P = -[Z11 + I; Z21].
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
  rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
  MatrixXd P = lhs.colPivHouseholderQr().solve(rhs);
  P = (0.5 * (P + P.transpose())).eval();  // eval: P.transpose() aliases P

  // Newton (Kleinman) refinement: (A + R P)ᵀ E + E (A + R P) = -F(P).
  double residual = riccati_residual(A, R, Q, P);
  for (int it = 0; it < 4 && P.allFinite() && residual > 1e-15; ++it) {
    const MatrixXd F = A.transpose() * P + P * A + P * R * P + Q;
    const MatrixXd candidate = P + lyapunov_kronecker(A + R * P, F);
    const double r = riccati_residual(A, R, Q, candidate);
    if (!(r < residual)) break;
    P = candidate;
    residual = r;
  }

  if (!P.allFinite() || !(residual < 1e-10))
    throw ConfigError("solve_riccati: the solution did not converge (relative residual " +
                      check::format(residual) + ")");
  Eigen::EigenSolver<MatrixXd> closed(A + R * P, false);
  if (!(closed.eigenvalues().real().maxCoeff() < 0))
    throw ConfigError("solve_riccati: no stabilizing solution (A + R P is not Hurwitz)");
  // a zero eigenvalue comes out as +-1e-16: judge definiteness relative to P's scale
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(P, Eigen::EigenvaluesOnly);
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff()))
    throw ConfigError(
        "solve_riccati: the stabilizing solution is not positive definite (smallest "
        "eigenvalue " + check::format(eig.eigenvalues().minCoeff()) + "); make Q positive definite");
  return P;
}

MatrixXd solve_lyapunov(const MatrixXd& A, const MatrixXd& Q) {
  check::square("solve_lyapunov: A", A, 0);
  check::square("solve_lyapunov: Q", Q, A.rows());
  check::hurwitz("solve_lyapunov: A", A);
  check::symmetric("solve_lyapunov: Q", Q);
  MatrixXd P = lyapunov_kronecker(A, Q);
  const double residual = lyapunov_residual(A, Q, P);
  if (!P.allFinite() || !(residual < 1e-10))
    throw ConfigError("solve_lyapunov: ill-conditioned problem (relative residual " +
                      check::format(residual) + ")");
  return P;
}

FrequencyCondition frequency_condition(const MatrixXd& A, const MatrixXd& R, const MatrixXd& Q) {
  check_square_inputs("frequency_condition", A, R, &Q);
  check::positive_definite("frequency_condition: R", R);
  check::symmetric("frequency_condition: Q", Q);
  const MatrixXd Rinv = R.inverse();
  const MatrixXd S = A.transpose() * Rinv - Rinv * A;
  const MatrixXd L = A.transpose() * Rinv * A - Q - 0.25 * S * R * S.transpose();
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (L + L.transpose()), Eigen::EigenvaluesOnly);
  FrequencyCondition out;
  out.min_eigenvalue = es.eigenvalues().minCoeff();
  out.satisfied = out.min_eigenvalue >= -1e-12 * std::max(1.0, L.norm());
  return out;
}

}  // namespace neurocore
