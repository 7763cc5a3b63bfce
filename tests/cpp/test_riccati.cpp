// The configuration-time matrix equations of docs/theory.md section 3: the Riccati equation
// Aᵀ P + P A + P R P + Q = 0 (note + P R P), the Lyapunov equation and the frequency condition.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "neurocore/config_error.hpp"
#include "neurocore/riccati.hpp"

namespace {

using Eigen::MatrixXd;
using namespace neurocore;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MatrixXd random_matrix(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> normal;
  MatrixXd m(n, n);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

double max_real_eigenvalue(const MatrixXd& m) {
  return Eigen::EigenSolver<MatrixXd>(m, false).eigenvalues().real().maxCoeff();
}

double min_eigenvalue(const MatrixXd& symmetric) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(symmetric, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

// A Hurwitz with every eigenvalue's real part at most -margin; non-normal in general.
MatrixXd random_hurwitz(std::mt19937_64& rng, int n, double margin) {
  const MatrixXd X = random_matrix(rng, n) / std::sqrt(double(n));
  return X - (max_real_eigenvalue(X) + margin) * MatrixXd::Identity(n, n);
}

MatrixXd random_spd(std::mt19937_64& rng, int n) {
  const MatrixXd G = random_matrix(rng, n);
  return G * G.transpose() / n + 0.1 * MatrixXd::Identity(n, n);
}

struct Case {
  MatrixXd A, R, Q;
};

// A stable case with a stabilizing solution: R and Q are halved until the Hamiltonian
// [[A, R], [-Q, -Aᵀ]] keeps its eigenvalues at least margin/2 away from the imaginary axis (as
// R, Q -> 0 they tend to those of A and -Aᵀ, at distance >= margin, so the loop ends).
Case random_case(std::mt19937_64& rng, int n) {
  const double margin = 0.5;
  Case c{random_hurwitz(rng, n, margin), random_spd(rng, n), random_spd(rng, n)};
  for (;;) {
    MatrixXd H(2 * n, 2 * n);
    H << c.A, c.R, -c.Q, -c.A.transpose();
    const double closest =
        Eigen::EigenSolver<MatrixXd>(H, false).eigenvalues().real().cwiseAbs().minCoeff();
    if (closest > margin / 2) return c;
    c.R *= 0.5;
    c.Q *= 0.5;
  }
}

// Independent relative residual of the Riccati equation.
double residual(const Case& c, const MatrixXd& P) {
  const MatrixXd F = c.A.transpose() * P + P * c.A + P * c.R * P + c.Q;
  return F.norm() / (2 * c.A.norm() * P.norm() + (P * c.R * P).norm() + c.Q.norm());
}

// Lyapunov solve by vectorization, written out here so the fixed point below does not reuse
// the library: (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = -vec Q.
MatrixXd lyapunov_reference(const MatrixXd& A, const MatrixXd& Q) {
  const int n = int(A.rows());
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        L(i * n + j, i * n + k) += A(k, j);  // (Aᵀ X)_{ji}: column i of X
        L(i * n + j, k * n + j) += A(k, i);  // (X A)_{ji}
      }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd x = L.partialPivLu().solve(rhs);
  return Eigen::Map<const MatrixXd>(x.data(), n, n);
}

// The minimal solution by the monotone fixed point P_{k+1} = lyap(A, Q + P_k R P_k), P_0 = 0:
// increasing, bounded by every solution, so it converges to the smallest (the stabilizing) one.
MatrixXd riccati_fixed_point(const Case& c) {
  MatrixXd P = MatrixXd::Zero(c.A.rows(), c.A.cols());
  for (int it = 0; it < 5000; ++it) {
    const MatrixXd next = lyapunov_reference(c.A, c.Q + P * c.R * P);
    const double change = (next - P).norm();
    P = next;
    if (change < 1e-15 * P.norm()) break;
  }
  return P;
}

// Expects fn to throw ConfigError with every one of the words in its message.
void expect_error(const std::function<void()>& fn, std::initializer_list<const char*> words) {
  try {
    fn();
    ADD_FAILURE() << "no ConfigError; expected one mentioning " << *words.begin();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << what;
  }
}

// --- Riccati ---------------------------------------------------------------------------------

TEST(Riccati, RandomStableCasesUpToEight) {
  std::mt19937_64 rng(11);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 5; ++trial) {
      const Case c = random_case(rng, n);
      const MatrixXd P = solve_riccati(c.A, c.R, c.Q);
      ASSERT_EQ(P.rows(), n);
      ASSERT_EQ(P.cols(), n);
      EXPECT_LT(residual(c, P), 1e-10) << "n = " << n;
      EXPECT_LT(riccati_residual(c.A, c.R, c.Q, P), 1e-10);
      EXPECT_LE((P - P.transpose()).norm(), 1e-14 * P.norm());
      EXPECT_GT(min_eigenvalue(P), 0.0);
      EXPECT_LT(max_real_eigenvalue(c.A + c.R * P), 0.0) << "A + R P must be Hurwitz";
      // the same solution as an independent method; the fixed point converges linearly, the
      // gap is its (and the solver's) rounding, amplified by the conditioning (~1e2 here)
      EXPECT_LT((P - riccati_fixed_point(c)).norm(), 1e-10 * P.norm()) << "n = " << n;
    }
  }
}

// The Newton refinement solves its Lyapunov equations by Bartels-Stewart, so larger n runs
// too; residual, symmetry, definiteness and the stabilizing property are each checked here.
TEST(Riccati, LargerRandomCases) {
  std::mt19937_64 rng(15);
  for (int n : {12, 25, 50, 100}) {
    const Case c = random_case(rng, n);
    const MatrixXd P = solve_riccati(c.A, c.R, c.Q);
    EXPECT_LT(residual(c, P), 1e-14) << "n = " << n;
    EXPECT_LE((P - P.transpose()).norm(), 1e-15 * P.norm());
    EXPECT_GT(min_eigenvalue(P), 0.0);
    EXPECT_LT(max_real_eigenvalue(c.A + c.R * P), 0.0) << "A + R P must be Hurwitz";
    // time-scaled by t the solution stays P, while det H scales by t^2n: 1e±600 at n = 100,
    // beyond double range, so the sign iteration's determinant scaling must not form det H
    for (double t : {1e-3, 1e3}) {
      const MatrixXd Pt = solve_riccati(t * c.A, t * c.R, t * c.Q);
      EXPECT_LT((Pt - P).norm(), 1e-12 * P.norm()) << "n = " << n << ", t = " << t;
    }
  }
}

TEST(Riccati, ScalarClosedForm) {
  for (double a : {-0.3, -1.0, -2.0, -7.0}) {
    for (double r : {0.05, 1.0, 4.0}) {
      for (double fraction : {0.0, 0.1, 0.5, 0.9, 0.99}) {  // r q = fraction a², inside a² > rq
        const double q = fraction * a * a / r;
        if (q == 0 && fraction == 0) continue;  // Q = 0 gives P = 0, not positive definite
        const double p = (-a - std::sqrt(a * a - r * q)) / r;
        const MatrixXd P = solve_riccati(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, r),
                                         MatrixXd::Constant(1, 1, q));
        // closed form loses digits to cancellation: -a - sqrt(a² - rq) has error ~ eps |a|
        EXPECT_NEAR(P(0, 0), p, 1e-12 * std::abs(a) / r) << a << " " << r << " " << q;
      }
    }
  }
  // R = 0 is the Lyapunov equation: p = -q / (2a)
  const MatrixXd P = solve_riccati(MatrixXd::Constant(1, 1, -2.0), MatrixXd::Zero(1, 1),
                                   MatrixXd::Constant(1, 1, 1.5));
  EXPECT_NEAR(P(0, 0), 0.375, 1e-15);
  // Q = 0 with R > 0: the only stabilizing solution is P = 0, which is not positive definite
  expect_error(
      [] {
        solve_riccati(MatrixXd::Constant(1, 1, -1.0), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1));
      },
      {"positive definite"});
}

TEST(Riccati, NoStabilizingSolution) {
  // a² < r q: the scalar quadratic has no real root
  expect_error(
      [] {
        solve_riccati(MatrixXd::Constant(1, 1, -1.0), MatrixXd::Constant(1, 1, 2.0),
                      MatrixXd::Constant(1, 1, 0.6));
      },
      {"no stabilizing solution"});
  // a² = r q: the double root p = -a / r makes A + R P = 0, not Hurwitz
  expect_error(
      [] {
        solve_riccati(MatrixXd::Constant(1, 1, -2.0), MatrixXd::Constant(1, 1, 1.0),
                      MatrixXd::Constant(1, 1, 4.0));
      },
      {"no stabilizing solution"});
  // matrix case: the identifier's default A with R, Q too large
  expect_error(
      [] {
        solve_riccati(-2.0 * MatrixXd::Identity(2, 2), 3.0 * MatrixXd::Identity(2, 2),
                      2.0 * MatrixXd::Identity(2, 2));
      },
      {"no stabilizing solution"});
}

MatrixXd scalar(double v) {
  return MatrixXd::Constant(1, 1, v);
}

// The smaller root of 2 a p + r p² + q = 0 without the cancellation in (-a - sqrt(a² - rq)) / r.
double scalar_root(double a, double r, double q) {
  return q / (-a + std::sqrt(a * a - r * q));
}

// (t A, t s R, t Q / s) has the solution P / s for every time scale t > 0 and unit scale s > 0
// (the equation is multiplied by t, and P R P = (P / s)(s R)(P / s) s), with the same closed loop
// A + R P up to the factor t. Whether a solution exists cannot depend on t or s, so neither may the
// imaginary-axis test. The former threshold, 1e-9 max(1, ‖H‖), refused the slow problems (small
// t) and those with R, Q in very different units (which inflate ‖H‖, not the spectrum).
TEST(Riccati, ImaginaryAxisTestIsRelativeToTheProblemsScale) {
  // the issue's case: r = 0 is the Lyapunov equation, p = -q / (2a) = 5e9
  EXPECT_NEAR(solve_riccati(scalar(-1e-10), scalar(0.0), scalar(1.0))(0, 0), 5e9, 1e-15 * 5e9);
  // the same slow time scale with r > 0, and R, Q in units 1e23 apart (‖H‖ = 1e11, gap 0.95)
  for (auto [a, r, q] : {std::tuple{-1e-10, 1e-30, 1.0},
                         {-1e-10, 5e-21, 1.0},
                         {-1.0, 1e-12, 1e11},
                         {-1e-6, 1e-12, 0.5},
                         {-3e7, 1e9, 0.5}}) {
    const double p = scalar_root(a, r, q);
    EXPECT_NEAR(solve_riccati(scalar(a), scalar(r), scalar(q))(0, 0), p, 1e-13 * p)
        << a << " " << r << " " << q;
  }
  // a gap just above the threshold (1e-6 of the scale) is solved, as accurately as its
  // condition ~1 / gap allows
  const double q = 1 - 4e-12;  // a = -1, r = 1: eigenvalues ±sqrt(a² - r q) = ±2e-6
  EXPECT_NEAR(solve_riccati(scalar(-1.0), scalar(1.0), scalar(q))(0, 0), scalar_root(-1, 1, q),
              1e-9);
  std::mt19937_64 rng(16);
  for (int n = 1; n <= 6; ++n) {
    const Case c = random_case(rng, n);
    const MatrixXd P = solve_riccati(c.A, c.R, c.Q);
    for (double t : {1e-10, 1.0, 1e10}) {
      for (double s : {1e-8, 1.0, 1e8}) {
        const MatrixXd Ps = solve_riccati(t * c.A, t * s * c.R, t / s * c.Q);
        EXPECT_LT((Ps - P / s).norm(), 1e-12 * P.norm() / s) << n << " " << t << " " << s;
      }
    }
  }
}

// ... and problems without a stabilizing solution are refused at every scale, by the test on the
// Hamiltonian's eigenvalues (its message names the imaginary axis).
TEST(Riccati, ImaginaryAxisRefusalAtEveryScale) {
  const MatrixXd I = MatrixXd::Identity(2, 2);
  const std::vector<Case> cases = {
      {scalar(-1.0), scalar(2.0), scalar(0.6)},  // a² < r q
      {scalar(-2.0), scalar(1.0), scalar(4.0)},  // a² = r q
      {scalar(-2.0), scalar(0.05), scalar(80.0)},
      {-2.0 * I, 3.0 * I, 2.0 * I},
      {(MatrixXd(2, 2) << -1, 0, 0, -3).finished(), (MatrixXd(2, 2) << 0.1, 0, 0, 2).finished(),
       (MatrixXd(2, 2) << 1, 0, 0, 5).finished()},  // the second mode only
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    for (double t : {1e-10, 1.0, 1e10}) {
      for (double s : {1e-8, 1.0, 1e8}) {
        SCOPED_TRACE(::testing::Message() << "case " << i << ", t " << t << ", s " << s);
        expect_error([&] { solve_riccati(t * c.A, t * s * c.R, t / s * c.Q); },
                     {"no stabilizing solution", "imaginary axis"});
      }
    }
  }
  // rotated diagonal problems with one mode exactly at a² = r q: rounding splits the Hamiltonian's
  // double eigenvalue 0 by up to ~1e-8 of the problem's scale, which the threshold must cover
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> uniform(0.2, 2.0);
  for (int n : {2, 3, 5, 8, 12}) {
    for (int trial = 0; trial < 10; ++trial) {
      const MatrixXd U = Eigen::HouseholderQR<MatrixXd>(random_matrix(rng, n)).householderQ();
      Eigen::VectorXd a(n), r(n), q(n);
      for (int i = 0; i < n; ++i) {
        a(i) = -uniform(rng);
        r(i) = uniform(rng);
        q(i) = (i == 0 ? 1.0 : 0.5) * a(i) * a(i) / r(i);  // mode 0 at the boundary
      }
      const MatrixXd A = U * a.asDiagonal() * U.transpose();
      MatrixXd R = U * r.asDiagonal() * U.transpose(), Q = U * q.asDiagonal() * U.transpose();
      R = (0.5 * (R + R.transpose())).eval();
      Q = (0.5 * (Q + Q.transpose())).eval();
      SCOPED_TRACE(::testing::Message() << "n " << n << ", trial " << trial);
      expect_error([&] { solve_riccati(A, R, Q); }, {"no stabilizing solution", "imaginary axis"});
    }
  }
}

TEST(Riccati, RejectsBadInputsSayingWhy) {
  const MatrixXd A = -2.0 * MatrixXd::Identity(2, 2), I = MatrixXd::Identity(2, 2);
  MatrixXd unstable = A;
  unstable(1, 1) = 0.1;
  MatrixXd asymmetric = I;
  asymmetric(0, 1) = 0.3;
  const MatrixXd indefinite = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -0.5).finished();
  MatrixXd with_nan = I;
  with_nan(1, 0) = kNaN;
  MatrixXd with_inf = A;
  with_inf(0, 0) = -std::numeric_limits<double>::infinity();

  expect_error([&] { solve_riccati(unstable, I, I); }, {"solve_riccati: A", "Hurwitz"});
  expect_error([&] { solve_riccati(A, asymmetric, I); }, {"solve_riccati: R", "symmetric"});
  expect_error([&] { solve_riccati(A, I, asymmetric); }, {"solve_riccati: Q", "symmetric"});
  expect_error([&] { solve_riccati(A, indefinite, I); },
               {"solve_riccati: R", "positive semidefinite"});
  expect_error([&] { solve_riccati(A, I, indefinite); },
               {"solve_riccati: Q", "positive semidefinite"});
  expect_error([&] { solve_riccati(with_inf, I, I); }, {"solve_riccati: A", "finite"});
  expect_error([&] { solve_riccati(A, with_nan, I); }, {"solve_riccati: R", "finite"});
  expect_error([&] { solve_riccati(A, I, with_nan); }, {"solve_riccati: Q", "finite"});
  expect_error([&] { solve_riccati(MatrixXd::Ones(2, 3), I, I); },
               {"solve_riccati: A", "square", "2x3"});
  expect_error([&] { solve_riccati(A, MatrixXd::Identity(3, 3), I); },
               {"solve_riccati: R", "2x2", "3x3"});
  expect_error([&] { solve_riccati(A, I, MatrixXd::Identity(1, 1)); },
               {"solve_riccati: Q", "2x2", "1x1"});
  expect_error([&] { solve_riccati(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0)); },
               {"solve_riccati: A", "non-empty"});
}

// --- Lyapunov --------------------------------------------------------------------------------

TEST(Lyapunov, RandomCasesResidualAndPositiveDefinite) {
  std::mt19937_64 rng(12);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 5; ++trial) {
      const MatrixXd A = random_hurwitz(rng, n, 0.2), Q = random_spd(rng, n);
      const MatrixXd P = solve_lyapunov(A, Q);
      const MatrixXd F = A.transpose() * P + P * A + Q;
      EXPECT_LT(F.norm() / (2 * A.norm() * P.norm() + Q.norm()), 1e-10) << "n = " << n;
      EXPECT_LE((P - P.transpose()).norm(), 1e-14 * P.norm());
      EXPECT_GT(min_eigenvalue(P), 0.0);  // A Hurwitz, Q > 0 => P = ∫ e^{Aᵀt} Q e^{At} dt > 0
    }
  }
  // the controller's default: Aᵀ Pc + Pc A = -I with A = -2 I gives Pc = I / 4
  const MatrixXd Pc = solve_lyapunov(-2.0 * MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2));
  EXPECT_LT((Pc - 0.25 * MatrixXd::Identity(2, 2)).norm(), 1e-15);
}

// Bartels-Stewart (complex Schur form, O(n³)) on sizes the Kronecker form could not reach: the
// residual bound is a small multiple of n ε, as for a backward stable method, and the n = 12
// cases agree with the vectorized reference.
TEST(Lyapunov, LargerCasesResidualAtRoundingLevel) {
  std::mt19937_64 rng(14);
  for (int n : {12, 25, 50, 100}) {
    for (int trial = 0; trial < 2; ++trial) {
      const MatrixXd A = random_hurwitz(rng, n, 0.2);
      MatrixXd Q = random_spd(rng, n);
      if (trial == 1) Q -= 0.5 * MatrixXd::Identity(n, n);  // indefinite: P need not be > 0
      const MatrixXd P = solve_lyapunov(A, Q);
      const MatrixXd F = A.transpose() * P + P * A + Q;
      EXPECT_LT(F.norm() / (2 * A.norm() * P.norm() + Q.norm()), 1e-14) << "n = " << n;
      EXPECT_LE((P - P.transpose()).norm(), 1e-15 * P.norm());
      if (trial == 0) EXPECT_GT(min_eigenvalue(P), 0.0) << "n = " << n;
      if (n == 12) {
        const MatrixXd ref = lyapunov_reference(A, Q);
        EXPECT_LT((P - ref).norm(), 1e-12 * ref.norm());
      }
    }
  }
  // a single Jordan block (A defective, no eigenvector basis): the Schur form does not care
  const int n = 50;
  MatrixXd A = -2.0 * MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 0.3;
  const MatrixXd Q = MatrixXd::Identity(n, n);
  const MatrixXd P = solve_lyapunov(A, Q);
  const MatrixXd F = A.transpose() * P + P * A + Q;
  EXPECT_LT(F.norm() / (2 * A.norm() * P.norm() + Q.norm()), 1e-14);
  EXPECT_GT(min_eigenvalue(P), 0.0);
}

TEST(Lyapunov, RejectsBadInputs) {
  const MatrixXd I = MatrixXd::Identity(2, 2);
  MatrixXd unstable = -I;
  unstable(0, 0) = 0.0;
  MatrixXd asymmetric = I;
  asymmetric(1, 0) = 1.0;
  expect_error([&] { solve_lyapunov(unstable, I); }, {"solve_lyapunov: A", "Hurwitz"});
  expect_error([&] { solve_lyapunov(-I, asymmetric); }, {"solve_lyapunov: Q", "symmetric"});
  expect_error([&] { solve_lyapunov(-I, MatrixXd::Identity(3, 3)); }, {"solve_lyapunov: Q"});
  // a marginally stable rotation is not Hurwitz either
  const MatrixXd rotation = (MatrixXd(2, 2) << 0.0, 1.0, -1.0, 0.0).finished();
  expect_error([&] { solve_lyapunov(rotation, I); }, {"Hurwitz"});
}

// --- frequency condition ---------------------------------------------------------------------

TEST(FrequencyCondition, ScalarIffASquaredAtLeastRQ) {
  for (double a : {-0.5, -2.0, -5.0}) {
    for (double r : {0.1, 1.0, 3.0}) {
      for (double fraction : {0.5, 0.95, 1.05, 2.0}) {  // r q = fraction a²
        const double q = fraction * a * a / r;
        const MatrixXd A = MatrixXd::Constant(1, 1, a), R = MatrixXd::Constant(1, 1, r),
                       Q = MatrixXd::Constant(1, 1, q);
        const FrequencyCondition fc = frequency_condition(A, R, Q);
        // for scalars the condition reads a² / r - q >= 0 (the skew term vanishes)
        EXPECT_EQ(fc.satisfied, fraction <= 1.0) << a << " " << r << " " << q;
        EXPECT_NEAR(fc.min_eigenvalue, a * a / r - q, 1e-12 * a * a / r);
        if (fc.satisfied) {
          EXPECT_NO_THROW(solve_riccati(A, R, Q));
        } else {
          EXPECT_THROW(solve_riccati(A, R, Q), ConfigError);
        }
      }
    }
  }
  // the boundary a² = r q is satisfied (with equality)
  EXPECT_TRUE(frequency_condition(MatrixXd::Constant(1, 1, -2.0), MatrixXd::Ones(1, 1),
                                  MatrixXd::Constant(1, 1, 4.0))
                  .satisfied);
}

TEST(FrequencyCondition, SufficientForTheRiccatiSolution) {
  std::mt19937_64 rng(13);
  int satisfied = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 4;
    const MatrixXd A = random_hurwitz(rng, n, 0.5);
    const MatrixXd R = random_spd(rng, n), Q = 0.2 * random_spd(rng, n);
    if (!frequency_condition(A, R, Q).satisfied) continue;
    ++satisfied;
    const Case c{A, R, Q};
    MatrixXd P;
    ASSERT_NO_THROW(P = solve_riccati(A, R, Q)) << "frequency condition holds, n = " << n;
    EXPECT_LT(residual(c, P), 1e-10);
  }
  EXPECT_GE(satisfied, 20);  // the check above is not vacuous
  // the identifier's defaults: A = -2 I, R = W̄ + Λf⁻¹ = I, Q = Q0 + Dσ = 1.5 I: 4 - 1.5 >= 0
  const FrequencyCondition fc = frequency_condition(
      -2.0 * MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), 1.5 * MatrixXd::Identity(2, 2));
  EXPECT_TRUE(fc.satisfied);
  EXPECT_NEAR(fc.min_eigenvalue, 2.5, 1e-14);
  // R must be invertible
  expect_error(
      [] {
        frequency_condition(-MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 2),
                            MatrixXd::Identity(2, 2));
      },
      {"frequency_condition: R", "positive definite"});
}

}  // namespace
