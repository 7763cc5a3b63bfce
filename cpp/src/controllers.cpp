#include "neurocore/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore {
namespace {

bool inputs_valid(const SafetyConfig& safety, const Vector2& q, const Vector2& qd,
                  const ReferenceSample& ref, double dt) noexcept {
  // |v| ≤ min(bound, DBL_MAX) is false for NaN and ±inf, so one comparison per value checks
  // "finite and within the bound". The reference is bounded too, since a finite but absurd
  // sample (1e300) would otherwise become the torque and, under hold_last, stick.
  const double bound = std::min(safety.measurement_bound, std::numeric_limits<double>::max());
  bool ok = std::isfinite(dt) && dt > 0;
  for (const Vector2* v : {&q, &qd, &ref.q, &ref.qd, &ref.qdd})
    ok &= (std::abs((*v)[0]) <= bound) & (std::abs((*v)[1]) <= bound);
  return ok;
}

Vector2 fallback_torque(const SafetyConfig& safety, const Vector2& last) noexcept {
  return safety.fault_torque == FaultTorque::hold_last ? last : Vector2::Zero();
}

// Clips to the limits; a non-finite torque is replaced by the fallback and flagged.
Vector2 limit_torque(const SafetyConfig& safety, const Vector2& tau, const Vector2& last,
                     Status& status) noexcept {
  if (!tau.allFinite()) {
    status |= Status::identifier_fault;
    return fallback_torque(safety, last);
  }
  const Vector2 clipped = tau.cwiseMax(-safety.torque_limit).cwiseMin(safety.torque_limit);
  if (clipped != tau) status |= Status::torque_limited;
  return clipped;
}

}  // namespace

void SafetyConfig::validate(const char* owner) const {
  const std::string o = owner ? std::string(owner) + ".safety" : "SafetyConfig";
  check::positive_or_inf(o + ".torque_limit", torque_limit);
  check::positive_or_inf(o + ".measurement_bound", measurement_bound);
}

void PDConfig::validate() const {
  check::nonnegative("PDConfig.kp", kp);
  check::nonnegative("PDConfig.kd", kd);
  safety.validate("PDConfig");
}

PDController::PDController(const PDConfig& config) : config_(config) { config_.validate(); }

void PDController::reset() noexcept { last_tau_.setZero(); }

ControlOutput PDController::step(const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
                                 double dt) noexcept {
  ControlOutput out;
  if (!inputs_valid(config_.safety, q, qd, ref, dt)) {
    out.status = Status::measurement_fault;
    out.tau = fallback_torque(config_.safety, last_tau_);
    return out;
  }
  const Vector2 tau = -config_.kp * (q - ref.q) - config_.kd * (qd - ref.qd);
  out.tau = limit_torque(config_.safety, tau, last_tau_, out.status);
  last_tau_ = out.tau;
  return out;
}

void HybridConfig::validate() const {
  identifier.validate();
  check::nonnegative("HybridConfig.k", k);
  check::positive("HybridConfig.delta", delta);
  check::positive_definite("HybridConfig.Qc", Qc);
  safety.validate("HybridConfig");
}

namespace {
// The whole config is checked before any member is built from it, so that Pc is never solved
// for an invalid A and the first error reported is the first bad field.
const HybridConfig& validated(const HybridConfig& config) {
  config.validate();
  return config;
}
}  // namespace

HybridController::HybridController(const HybridConfig& config)
    : config_(validated(config)), identifier_(config_.identifier) {
  Pc_ = solve_lyapunov(config_.identifier.A, config_.Qc);
  k_Pc_inv_ = config_.k * Pc_.inverse();
}

void HybridController::reset() noexcept {
  identifier_.reset();
  last_tau_.setZero();
}

ControlOutput HybridController::step(const Vector2& q, const Vector2& qd,
                                     const ReferenceSample& ref, double dt) noexcept {
  ControlOutput out;
  // q̄ is recorded even on a fault tick, so that what is logged is what was measured
  identifier_.measure(q, qd);
  if (!inputs_valid(config_.safety, q, qd, ref, dt)) {
    // learning is frozen and x̂ held: nothing trustworthy to learn from this tick
    out.status = Status::measurement_fault;
    out.tau = fallback_torque(config_.safety, last_tau_);
    return out;
  }
  const Vector2& lambda = config_.identifier.Lambda;
  const Vector2 x_star = ref.qd + lambda.cwiseProduct(ref.q);      // x* = q̄*
  const Vector2 phi = ref.qdd + lambda.cwiseProduct(ref.qd);       // φ = x*'
  out.u1 = phi - config_.identifier.A * x_star;                    // eq. (28)
  if (config_.neural_term) out.u1 -= identifier_.neural_term();
  out.delta_star = identifier_.qbar() - x_star;                    // Erratum 5
  Vector2 switching;
  for (int i = 0; i < 2; ++i) {
    const double z = out.delta_star[i];
    if (config_.switching == SwitchingLaw::boundary_layer) {
      const double r = z / config_.delta;  // sat of eq. (35)
      switching[i] = std::abs(r) < 1.0 ? r : (r > 0 ? 1.0 : -1.0);
    } else {
      switching[i] = z > 0 ? 1.0 : (z < 0 ? -1.0 : 0.0);  // sign of eq. (34)
    }
  }
  out.u2 = -k_Pc_inv_ * switching;
  out.tau = limit_torque(config_.safety, out.u1 + out.u2, last_tau_, out.status);
  // the identifier sees the torque actually applied, u = τ
  out.status |= identifier_.update(out.tau, dt, config_.learning);
  last_tau_ = out.tau;
  return out;
}

}  // namespace neurocore
