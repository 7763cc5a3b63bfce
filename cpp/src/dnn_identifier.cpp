#include "neurocore/dnn_identifier.hpp"

#include <cmath>
#include <string>

#include "check.hpp"
#include "joint_math.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore {

template <int N>
IdentifierConfigT<N>::IdentifierConfigT(Eigen::Index n)
    : n_(detail::constructed_joints("IdentifierConfig", N, n)) {
  A = Vec::Constant(n, -2.0).asDiagonal();
  sigma_a = Vec::Constant(n, 2.0);
  sigma_b = Vec::Constant(n, 2.0);
  sigma_c = Vec::Constant(n, 0.5);
  Lambda = Vec::Ones(n);
  K_bar = Vec::Constant(n, 10.0).asDiagonal();
  K = Mat::Identity(n, n);
  W_bar = 0.5 * Mat::Identity(n, n);
  Lambda_f = 2.0 * Mat::Identity(n, n);
  D_sigma = 0.5 * Mat::Identity(n, n);
  Q0 = Mat::Identity(n, n);
  xhat0 = Vec::Zero(n);
  W0 = Mat::Ones(n, n);
}

template <int N>
void IdentifierConfigT<N>::validate() const {
  const Eigen::Index n = joints();
  check::joint_count("IdentifierConfig", n);
  // sizes first: every check below compares fields of one size
  check::matrix_size("IdentifierConfig.A", A.rows(), A.cols(), n);
  check::vector_size("IdentifierConfig.sigma_a", sigma_a.size(), n);
  check::vector_size("IdentifierConfig.sigma_b", sigma_b.size(), n);
  check::vector_size("IdentifierConfig.sigma_c", sigma_c.size(), n);
  check::vector_size("IdentifierConfig.Lambda", Lambda.size(), n);
  check::matrix_size("IdentifierConfig.K_bar", K_bar.rows(), K_bar.cols(), n);
  check::matrix_size("IdentifierConfig.K", K.rows(), K.cols(), n);
  check::matrix_size("IdentifierConfig.W_bar", W_bar.rows(), W_bar.cols(), n);
  check::matrix_size("IdentifierConfig.Lambda_f", Lambda_f.rows(), Lambda_f.cols(), n);
  check::matrix_size("IdentifierConfig.D_sigma", D_sigma.rows(), D_sigma.cols(), n);
  check::matrix_size("IdentifierConfig.Q0", Q0.rows(), Q0.cols(), n);
  check::vector_size("IdentifierConfig.xhat0", xhat0.size(), n);
  check::matrix_size("IdentifierConfig.W0", W0.rows(), W0.cols(), n);

  check::enum_value("IdentifierConfig.structure", structure, {"parallel", "series_parallel"});
  check::enum_value("IdentifierConfig.gain_source", gain_source, {"direct", "solved"});
  check::hurwitz("IdentifierConfig.A", A);
  check::positive("IdentifierConfig.sigma_a", sigma_a);
  check::positive("IdentifierConfig.sigma_b", sigma_b);
  check::finite("IdentifierConfig.sigma_c", sigma_c);
  check::positive("IdentifierConfig.Lambda", Lambda);
  // every gain field is checked, used by gain_source or not: a stored NaN is a bug either way
  check::finite("IdentifierConfig.K_bar", K_bar);
  // a gain with an eigenvalue in the left half plane would make learning anti-stable
  if (check::eigenvalues(K_bar).real().minCoeff() < 0)
    check::fail("IdentifierConfig.K_bar", "non-negative (eigenvalues with real part >= 0)",
                check::format(K_bar));
  check::positive_definite("IdentifierConfig.K", K);
  check::positive_semidefinite("IdentifierConfig.W_bar", W_bar);
  check::positive_definite("IdentifierConfig.Lambda_f", Lambda_f);
  check::positive_semidefinite("IdentifierConfig.D_sigma", D_sigma);
  check::positive_definite("IdentifierConfig.Q0", Q0);
  check::nonnegative("IdentifierConfig.eta_bar", eta_bar);
  // A Hurwitz but absurdly scaled A (-1e300 I) passes the checks above, yet its Lyapunov
  // solution's inverse overflows: the solved gain and the controller's k Pc⁻¹ would be 0 or
  // inf, and the Euler step of x̂' = A x̂ would diverge at any usable control period.
  Eigen::MatrixXd P_lyap;
  try {
    P_lyap = solve_lyapunov(A, Q0 + D_sigma);
  } catch (const ConfigError& e) {  // too ill-conditioned to solve at all: A's fault too
    check::fail("IdentifierConfig.A",
                "a scale whose Lyapunov equation A^T P + P A = -(Q0 + D_sigma) is solvable",
                check::format(A) + " (" + e.what() + ")");
  }
  if (!(P_lyap.allFinite() && detail::inverse(P_lyap).allFinite()))
    check::fail("IdentifierConfig.A",
                "a scale whose Lyapunov solution P (A^T P + P A = -(Q0 + D_sigma)) and P^-1 "
                "are finite",
                check::format(A));
  check::finite("IdentifierConfig.xhat0", xhat0);
  check::finite("IdentifierConfig.W0", W0);
  check::nonnegative("IdentifierConfig.leakage", leakage);
  check::positive_or_inf("IdentifierConfig.w_max", w_max);
  check::positive_or_inf("IdentifierConfig.xhat_bound", xhat_bound);
  check::positive_or_inf("IdentifierConfig.w_bound", w_bound);
  if (W0.norm() > w_max)
    check::fail("IdentifierConfig.W0", "within w_max = " + check::format(w_max) + " (Frobenius)",
                check::format(W0));
  if (W0.norm() > w_bound)
    check::fail("IdentifierConfig.W0", "within w_bound = " + check::format(w_bound),
                check::format(W0));
  if (xhat0.cwiseAbs().maxCoeff() > xhat_bound)
    check::fail("IdentifierConfig.xhat0", "within xhat_bound = " + check::format(xhat_bound),
                check::format(xhat0));
}

template <int N>
DnnIdentifierT<N>::DnnIdentifierT(const Config& config) : config_(config) {
  config_.validate();
  const Eigen::Index n = joints();
  if (config_.gain_source == GainSource::direct) {
    K_bar_ = config_.K_bar;
    P_ = Mat::Zero(n, n);
  } else {
    const Eigen::MatrixXd Q = config_.Q0 + config_.D_sigma;  // Q of A3
    if (config_.structure == IdentifierStructure::parallel) {
      const Eigen::MatrixXd R = config_.W_bar + detail::inverse(config_.Lambda_f);  // R of A3
      P_ = solve_riccati(config_.A, R, Q);
    } else {
      P_ = solve_lyapunov(config_.A, Q);  // Remark 2
    }
    K_bar_ = detail::product(config_.K, P_);
  }
  threshold_ =
      std::sqrt(config_.eta_bar / detail::min_symmetric_eigenvalue(config_.Q0));  // Erratum 3
  // every per-tick buffer gets its size here, once
  xhat_.resize(n);
  sigma_xhat_.resize(n);
  qbar_.resize(n);
  W_.resize(n, n);
  delta_.resize(n);
  sigma_qbar_.resize(n);
  xhat_next_.resize(n);
  W_next_.resize(n, n);
  scratch_.resize(n);
  reset();
}

template <int N>
void DnnIdentifierT<N>::reset() noexcept {
  xhat_ = config_.xhat0;
  sigma_into(xhat_, sigma_xhat_);
  W_ = config_.W0;
  qbar_.setZero();
  sigma_into(qbar_, sigma_qbar_);
  delta_.setZero();
  s_ = false;
}

template <int N>
void DnnIdentifierT<N>::sigma_into(const Vec& z, Vec& out) const noexcept {
  if (!(sized(z) && sized(out))) return;
  const Eigen::Index n = joints();
  for (Eigen::Index i = 0; i < n; ++i)
    out[i] = config_.sigma_a[i] / (1.0 + std::exp(-config_.sigma_b[i] * z[i])) - config_.sigma_c[i];
}

template <int N>
void DnnIdentifierT<N>::neural_term_into(Vec& out) const noexcept {
  if (!sized(out)) return;
  detail::mat_vec(
      W_, config_.structure == IdentifierStructure::parallel ? sigma_xhat_ : sigma_qbar_, out);
}

template <int N>
void DnnIdentifierT<N>::neural_term_xhat_into(Vec& out) const noexcept {
  if (!sized(out)) return;
  detail::mat_vec(W_, sigma_xhat_, out);
}

template <int N>
Status DnnIdentifierT<N>::step(const Vec& q, const Vec& qd, const Vec& u, double dt,
                               bool learn) noexcept {
  const Status measured = measure(q, qd);
  return has(measured, Status::measurement_fault) ? measured : update(u, dt, learn);
}

template <int N>
Status DnnIdentifierT<N>::measure(const Vec& q, const Vec& qd) noexcept {
  if (!(sized(q) && sized(qd))) {
    qbar_.setConstant(std::numeric_limits<double>::quiet_NaN());
    sigma_qbar_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return Status::measurement_fault;
  }
  qbar_ = qd + config_.Lambda.cwiseProduct(q);
  // the series-parallel regressor σ(q̄), shared by neural_term_into() and update()
  if (config_.structure == IdentifierStructure::series_parallel) sigma_into(qbar_, sigma_qbar_);
  return qbar_.allFinite() ? Status::ok : Status::measurement_fault;
}

template <int N>
Status DnnIdentifierT<N>::update(const Vec& u, double dt, bool learn) noexcept {
  if (!(sized(u) && qbar_.allFinite() && u.allFinite() && std::isfinite(dt) && dt > 0))
    return Status::measurement_fault;
  const Vec& sig = config_.structure == IdentifierStructure::parallel ? sigma_xhat_ : sigma_qbar_;
  delta_ = xhat_ - qbar_;
  const bool s = learn && std::sqrt(detail::squared_norm(delta_)) > threshold_;
  // the candidate state: on the stack for fixed N, the members sized at construction for
  // Dynamic (where the locals stay empty and allocate nothing)
  Vec local_xhat, local_scratch;
  Mat local_W;
  Vec& xhat_next = N == Dynamic ? xhat_next_ : local_xhat;
  Mat& W_next = N == Dynamic ? W_next_ : local_W;
  Vec& scratch = N == Dynamic ? scratch_ : local_scratch;

  // x̂ + dt (A x̂ + W σ + u)
  detail::euler_state(xhat_next, xhat_, dt, config_.A, W_, sig, u, scratch);
  W_next = W_;
  if (s) detail::subtract_outer(W_next, dt, K_bar_, delta_, sig, scratch);  // Erratum 2: Δ σᵀ
  if (learn && config_.leakage > 0)                                         // - dt σ_w K̄ W
    detail::subtract_product(W_next, dt * config_.leakage, K_bar_, W_, scratch);
  if (std::isfinite(config_.w_max)) {
    const double norm = std::sqrt(detail::squared_frobenius(W_next));
    if (norm > config_.w_max) W_next *= config_.w_max / norm;
  }

  s_ = s;
  if (!(xhat_next.allFinite() && W_next.allFinite()) ||
      xhat_next.cwiseAbs().maxCoeff() > config_.xhat_bound ||
      std::sqrt(detail::squared_frobenius(W_next)) > config_.w_bound)
    return Status::identifier_fault;
  if constexpr (N == Dynamic) {  // same sizes: swapping exchanges the buffers, no copy
    xhat_.swap(xhat_next_);
    W_.swap(W_next_);
  } else {
    xhat_ = xhat_next;
    W_ = W_next;
  }
  sigma_into(xhat_, sigma_xhat_);
  return Status::ok;
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_IDENTIFIER_TEMPLATES)

}  // namespace neurocore
