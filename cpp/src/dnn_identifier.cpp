#include "neurocore/dnn_identifier.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "check.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore {

void IdentifierConfig::validate() const {
  check::hurwitz("IdentifierConfig.A", A);
  check::positive("IdentifierConfig.sigma_a", sigma_a);
  check::positive("IdentifierConfig.sigma_b", sigma_b);
  check::finite("IdentifierConfig.sigma_c", sigma_c);
  check::positive("IdentifierConfig.Lambda", Lambda);
  // every gain field is checked, used by gain_source or not: a stored NaN is a bug either way
  check::finite("IdentifierConfig.K_bar", K_bar);
  // a gain with an eigenvalue in the left half plane would make learning anti-stable
  Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(K_bar), false);
  if (es.eigenvalues().real().minCoeff() < 0)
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
  const Matrix2 P_lyap = solve_lyapunov(A, Q0 + D_sigma);
  if (!(P_lyap.allFinite() && P_lyap.inverse().allFinite()))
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

DnnIdentifier::DnnIdentifier(const IdentifierConfig& config) : config_(config) {
  config_.validate();
  if (config_.gain_source == GainSource::direct) {
    K_bar_ = config_.K_bar;
  } else {
    const Eigen::MatrixXd Q = config_.Q0 + config_.D_sigma;  // Q of A3
    if (config_.structure == IdentifierStructure::parallel) {
      const Eigen::MatrixXd R = config_.W_bar + config_.Lambda_f.inverse();  // R of A3
      P_ = solve_riccati(config_.A, R, Q);
    } else {
      P_ = solve_lyapunov(config_.A, Q);  // Remark 2
    }
    K_bar_ = config_.K * P_;
  }
  Eigen::SelfAdjointEigenSolver<Matrix2> q0(config_.Q0, Eigen::EigenvaluesOnly);
  threshold_ = std::sqrt(config_.eta_bar / q0.eigenvalues().minCoeff());  // Erratum 3
  reset();
}

void DnnIdentifier::reset() noexcept {
  xhat_ = config_.xhat0;
  sigma_xhat_ = sigma(xhat_);
  W_ = config_.W0;
  qbar_.setZero();
  delta_.setZero();
  s_ = false;
}

Vector2 DnnIdentifier::sigma(const Vector2& z) const noexcept {
  Vector2 out;
  for (int i = 0; i < 2; ++i)
    out[i] = config_.sigma_a[i] / (1.0 + std::exp(-config_.sigma_b[i] * z[i])) - config_.sigma_c[i];
  return out;
}

Vector2 DnnIdentifier::neural_term() const noexcept {
  return W_ * (config_.structure == IdentifierStructure::parallel ? sigma_xhat_ : sigma(qbar_));
}

Status DnnIdentifier::step(const Vector2& q, const Vector2& qd, const Vector2& u, double dt,
                           bool learn) noexcept {
  const Status measured = measure(q, qd);
  return has(measured, Status::measurement_fault) ? measured : update(u, dt, learn);
}

Status DnnIdentifier::measure(const Vector2& q, const Vector2& qd) noexcept {
  qbar_ = qbar_of(q, qd);
  return qbar_.allFinite() ? Status::ok : Status::measurement_fault;
}

Status DnnIdentifier::update(const Vector2& u, double dt, bool learn) noexcept {
  if (!(qbar_.allFinite() && u.allFinite() && std::isfinite(dt) && dt > 0))
    return Status::measurement_fault;
  const Vector2 sig =
      config_.structure == IdentifierStructure::parallel ? sigma_xhat_ : sigma(qbar_);
  const Vector2 delta = xhat_ - qbar_;
  const bool s = learn && delta.norm() > threshold_;

  const Vector2 xhat_next = xhat_ + dt * (config_.A * xhat_ + W_ * sig + u);
  Matrix2 W_next = W_;
  if (s) W_next.noalias() -= dt * K_bar_ * delta * sig.transpose();  // Erratum 2: Δ σᵀ
  if (learn && config_.leakage > 0) W_next.noalias() -= (dt * config_.leakage) * K_bar_ * W_;
  if (std::isfinite(config_.w_max)) {
    const double norm = W_next.norm();
    if (norm > config_.w_max) W_next *= config_.w_max / norm;
  }

  delta_ = delta;
  s_ = s;
  if (!(xhat_next.allFinite() && W_next.allFinite()) ||
      xhat_next.cwiseAbs().maxCoeff() > config_.xhat_bound || W_next.norm() > config_.w_bound)
    return Status::identifier_fault;
  xhat_ = xhat_next;
  sigma_xhat_ = sigma(xhat_);
  W_ = W_next;
  return Status::ok;
}

}  // namespace neurocore
