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

// The whole config is checked before any member is built from it, so that Pc is never solved
// for an invalid A and the first error reported is the first bad field.
template <class Config>
const Config& validated(const Config& config) {
  config.validate();
  return config;
}

}  // namespace

void SafetyConfig::validate(const char* owner) const {
  const std::string o = owner ? std::string(owner) + ".safety" : "SafetyConfig";
  check::positive_or_inf(o + ".torque_limit", torque_limit);
  check::positive_or_inf(o + ".measurement_bound", measurement_bound);
  if (max_hold_ticks < 0)
    check::fail(o + ".max_hold_ticks", "at least 0", std::to_string(max_hold_ticks));
  if (recovery_ticks < 1)
    check::fail(o + ".recovery_ticks", "at least 1", std::to_string(recovery_ticks));
  check::finite(o + ".safe_torque", safe_torque);
  if ((safe_torque.cwiseAbs().array() > torque_limit.array()).any())
    check::fail(o + ".safe_torque", "within torque_limit = " + check::format(torque_limit),
                check::format(safe_torque));
}

Vector2 SafetyGuard::on_fault(Status& status) noexcept {
  valid_run_ = 0;  // a fault during recovery restarts it
  if (!latched_ && fault_run_ < c_.max_hold_ticks) {
    ++fault_run_;
    return commit(c_.fault_torque == FaultTorque::hold_last ? last_tau_ : Vector2::Zero());
  }
  latched_ = true;
  status |= Status::fault_timeout;
  return commit(c_.safe_torque);
}

Vector2 SafetyGuard::on_valid(const Vector2& tau, Status& status) noexcept {
  if (!tau.allFinite()) {
    status |= Status::identifier_fault;
    return on_fault(status);
  }
  fault_run_ = 0;
  if (latched_ && ++valid_run_ < c_.recovery_ticks) {
    status |= Status::fault_timeout;
    return commit(c_.safe_torque);
  }
  latched_ = false;
  valid_run_ = 0;
  const Vector2 clipped = tau.cwiseMax(-c_.torque_limit).cwiseMin(c_.torque_limit);
  if (clipped != tau) status |= Status::torque_limited;
  return commit(clipped);
}

void SafetyGuard::reset() noexcept {
  last_tau_.setZero();
  fault_run_ = valid_run_ = 0;
  latched_ = false;
}

void PDConfig::validate() const {
  check::nonnegative("PDConfig.kp", kp);
  check::nonnegative("PDConfig.kd", kd);
  safety.validate("PDConfig");
}

PDController::PDController(const PDConfig& config)
    : config_(validated(config)), safety_(config_.safety) {}

void PDController::reset() noexcept { safety_.reset(); }

ControlOutput PDController::step(const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
                                 double dt) noexcept {
  ControlOutput out;
  if (!inputs_valid(config_.safety, q, qd, ref, dt)) {
    out.status = Status::measurement_fault;
    out.tau = safety_.on_fault(out.status);
    return out;
  }
  const Vector2 tau = -config_.kp * (q - ref.q) - config_.kd * (qd - ref.qd);
  out.tau = safety_.on_valid(tau, out.status);
  return out;
}

void HybridConfig::validate() const {
  identifier.validate();
  check::nonnegative("HybridConfig.k", k);
  check::positive("HybridConfig.delta", delta);
  check::positive_definite("HybridConfig.Qc", Qc);
  safety.validate("HybridConfig");
  // Qc = 1e-300 I is positive definite, but k Pc⁻¹ overflows and every torque would be replaced
  // by the fallback: a controller that never acts
  const Matrix2 k_Pc_inv = k * Matrix2(solve_lyapunov(identifier.A, Qc)).inverse();
  if (!k_Pc_inv.allFinite())
    check::fail("HybridConfig.Qc",
                "a scale for which k Pc^-1 (A^T Pc + Pc A = -Qc) is finite, with k = " +
                    check::format(k),
                check::format(Qc));
}

HybridController::HybridController(const HybridConfig& config)
    : config_(validated(config)), identifier_(config_.identifier), safety_(config_.safety) {
  Pc_ = solve_lyapunov(config_.identifier.A, config_.Qc);
  k_Pc_inv_ = config_.k * Pc_.inverse();
}

void HybridController::reset() noexcept {
  identifier_.reset();
  safety_.reset();
}

ControlOutput HybridController::step(const Vector2& q, const Vector2& qd,
                                     const ReferenceSample& ref, double dt) noexcept {
  ControlOutput out;
  // q̄ is recorded even on a fault tick, so that what is logged is what was measured
  identifier_.measure(q, qd);
  if (!inputs_valid(config_.safety, q, qd, ref, dt)) {
    // learning is frozen and x̂ held: nothing trustworthy to learn from this tick
    out.status = Status::measurement_fault;
    out.tau = safety_.on_fault(out.status);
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
  out.tau = safety_.on_valid(out.u1 + out.u2, out.status);
  // the identifier sees the torque actually applied, u = τ
  out.status |= identifier_.update(out.tau, dt, config_.learning);
  return out;
}

}  // namespace neurocore
