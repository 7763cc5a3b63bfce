#include "neurocore/riccati.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "check.hpp"

namespace neurocore {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

// Aᵀ X + X A = -Q by Bartels-Stewart, O(n³) time and O(n²) memory. The complex Schur form
// A = U T Uᴴ (T upper triangular) is used rather than the real one: Eigen has no ordered Schur
// form anyway, and a triangular T needs no 2x2 diagonal blocks, so with Y = Uᴴ X U the equation
// Tᴴ Y + Y T = -Uᴴ Q U is solved one column at a time: (Tᴴ + T(j,j) I) y_j =
// -c_j - Σ_{k<j} y_k T(k,j), a lower triangular system whose diagonal conj(λ_i) + λ_j has real
// part Re λ_i + Re λ_j, nonzero whenever no two eigenvalues of A are mirror images across the
// imaginary axis (always for A Hurwitz). The cost is the Schur form plus n triangular solves.
MatrixXd lyapunov_schur(const MatrixXd& A, const MatrixXd& Q) {
  const Index n = A.rows();
  const Eigen::ComplexSchur<MatrixXd> schur(A);
  // a Schur form that failed to converge leaves garbage here, which the residual checks of
  // both callers reject
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd C = U.adjoint() * Q.cast<std::complex<double>>() * U;
  MatrixXcd Y(n, n);
  MatrixXcd L = T.adjoint();  // lower triangular; its diagonal is set per column below
  Eigen::VectorXcd rhs(n);
  for (Index j = 0; j < n; ++j) {
    rhs = -C.col(j);
    if (j > 0) rhs.noalias() -= Y.leftCols(j) * T.col(j).head(j);
    L.diagonal() = T.diagonal().conjugate().array() + T(j, j);
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  const MatrixXd X = (U * Y * U.adjoint()).real();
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
    const MatrixXd candidate = P + lyapunov_schur(A + R * P, F);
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
  MatrixXd P = lyapunov_schur(A, Q);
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
