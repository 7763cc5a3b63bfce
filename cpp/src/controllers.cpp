#include "neurocore/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "joint_math.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore {
namespace {

template <int N>
bool inputs_valid(const SafetyConfigT<N>& safety, const Vector<N>& q, const Vector<N>& qd,
                  const ReferenceSampleT<N>& ref, double dt, Eigen::Index n) noexcept {
  // a Dynamic input of the wrong size is a fault like a NaN (never read past its end)
  if (!(q.size() == n && qd.size() == n && ref.q.size() == n && ref.qd.size() == n &&
        ref.qdd.size() == n))
    return false;
  // |v| ≤ min(bound, DBL_MAX) is false for NaN and ±inf, so one comparison per value checks
  // "finite and within the bound". The reference is bounded too, since a finite but absurd
  // sample (1e300) would otherwise become the torque and, under hold_last, stick.
  const double bound = std::min(safety.measurement_bound, std::numeric_limits<double>::max());
  bool ok = std::isfinite(dt) && dt > 0;
  for (const Vector<N>* v : {&q, &qd, &ref.q, &ref.qd, &ref.qdd})
    for (Eigen::Index i = 0; i < n; ++i) ok &= std::abs((*v)[i]) <= bound;
  return ok;
}

template <int N>
bool output_sized(const ControlOutputT<N>& out, Eigen::Index n) noexcept {
  return out.tau.size() == n && out.u1.size() == n && out.u2.size() == n &&
         out.delta_star.size() == n;
}

// The whole config is checked before any member is built from it, so that Pc is never solved
// for an invalid A and the first error reported is the first bad field.
template <class Config>
const Config& validated(const Config& config) {
  config.validate();
  return config;
}

std::string fixed_joints_message(const char* type, int expected, Eigen::Index n) {
  return std::string(type) + ": expected " +
         (expected == Dynamic ? std::string("a joint count >= 0") : std::to_string(expected)) +
         " joints, got " + std::to_string(n);
}

}  // namespace

template <int N>
SafetyConfigT<N>::SafetyConfigT(Eigen::Index n) : n_(n) {
  if ((N != Dynamic && n != N) || n < 0)
    throw ConfigError(fixed_joints_message("SafetyConfig", N, n));
  torque_limit = Vec::Constant(n, std::numeric_limits<double>::infinity());
  safe_torque = Vec::Zero(n);
}

template <int N>
void SafetyConfigT<N>::validate(const char* owner) const {
  const std::string o = owner ? std::string(owner) + ".safety" : "SafetyConfig";
  check::joint_count(o, joints());
  check::vector_size(o + ".torque_limit", torque_limit.size(), joints());
  check::vector_size(o + ".safe_torque", safe_torque.size(), joints());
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

template <int N>
SafetyGuardT<N>::SafetyGuardT(const SafetyConfigT<N>& config) : c_(validated(config)) {
  last_tau_ = Vec::Zero(c_.joints());
}

template <int N>
void SafetyGuardT<N>::on_fault_into(Status& status, Vec& tau) noexcept {
  if (tau.size() != last_tau_.size()) {
    status |= Status::measurement_fault;
    return;
  }
  valid_run_ = 0;  // a fault during recovery restarts it
  if (!latched_ && fault_run_ < c_.max_hold_ticks) {
    ++fault_run_;
    if (c_.fault_torque == FaultTorque::hold_last) {
      tau = last_tau_;
    } else {
      last_tau_.setZero();
      tau.setZero();
    }
    return;
  }
  latched_ = true;
  status |= Status::fault_timeout;
  commit(tau, c_.safe_torque);
}

template <int N>
void SafetyGuardT<N>::on_valid_into(Vec& tau, Status& status) noexcept {
  if (tau.size() != last_tau_.size()) {
    status |= Status::measurement_fault;
    return;
  }
  if (!tau.allFinite()) {
    status |= Status::identifier_fault;
    on_fault_into(status, tau);
    return;
  }
  fault_run_ = 0;
  if (latched_ && ++valid_run_ < c_.recovery_ticks) {
    status |= Status::fault_timeout;
    commit(tau, c_.safe_torque);
    return;
  }
  latched_ = false;
  valid_run_ = 0;
  // clipping changes τ_i exactly when |τ_i| > limit_i (τ is finite here)
  if ((tau.array().abs() > c_.torque_limit.array()).any()) {
    tau = tau.cwiseMax(-c_.torque_limit).cwiseMin(c_.torque_limit);
    status |= Status::torque_limited;
  }
  last_tau_ = tau;
}

template <int N>
void SafetyGuardT<N>::reset() noexcept {
  last_tau_.setZero();
  fault_run_ = valid_run_ = 0;
  latched_ = false;
}

template <int N>
void PDConfigT<N>::validate() const {
  check::nonnegative("PDConfig.kp", kp);
  check::nonnegative("PDConfig.kd", kd);
  safety.validate("PDConfig");
}

template <int N>
PDControllerT<N>::PDControllerT(const Config& config)
    : config_(validated(config)), safety_(config_.safety) {}

template <int N>
void PDControllerT<N>::reset() noexcept {
  safety_.reset();
}

template <int N>
void PDControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                                 Output& out) noexcept {
  const Eigen::Index n = joints();
  out.status = Status::ok;
  if (!output_sized(out, n)) {
    out.status = Status::measurement_fault;
    return;
  }
  out.u1.setZero();
  out.u2.setZero();
  out.delta_star.setZero();
  if (!inputs_valid(config_.safety, q, qd, ref, dt, n)) {
    out.status = Status::measurement_fault;
    safety_.on_fault_into(out.status, out.tau);
    return;
  }
  out.tau = -config_.kp * (q - ref.q) - config_.kd * (qd - ref.qd);
  safety_.on_valid_into(out.tau, out.status);
}

template <int N>
void HybridConfigT<N>::validate() const {
  identifier.validate();
  check::same_joints("HybridConfig.safety", safety.joints(), joints(),
                     "those of HybridConfig.identifier");
  check::matrix_size("HybridConfig.Qc", Qc.rows(), Qc.cols(), joints());
  check::nonnegative("HybridConfig.k", k);
  check::positive("HybridConfig.delta", delta);
  check::positive_definite("HybridConfig.Qc", Qc);
  safety.validate("HybridConfig");
  // Qc = 1e-300 I is positive definite, but k Pc⁻¹ overflows and every torque would be replaced
  // by the fallback: a controller that never acts
  const Eigen::MatrixXd k_Pc_inv = k * detail::inverse(solve_lyapunov(identifier.A, Qc));
  if (!k_Pc_inv.allFinite())
    check::fail(
        "HybridConfig.Qc",
        "a scale for which k Pc^-1 (A^T Pc + Pc A = -Qc) is finite, with k = " + check::format(k),
        check::format(Qc));
}

template <int N>
HybridControllerT<N>::HybridControllerT(const Config& config)
    : config_(validated(config)), identifier_(config_.identifier), safety_(config_.safety) {
  const Eigen::MatrixXd Pc = solve_lyapunov(config_.identifier.A, config_.Qc);
  Pc_ = Pc;
  k_Pc_inv_ = config_.k * detail::inverse(Pc);
  const Eigen::Index n = joints();
  x_star_.resize(n);
  phi_.resize(n);
  switching_.resize(n);
  neural_.resize(n);
}

template <int N>
void HybridControllerT<N>::reset() noexcept {
  identifier_.reset();
  safety_.reset();
}

template <int N>
void HybridControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                                     Output& out) noexcept {
  const Eigen::Index n = joints();
  out.status = Status::ok;
  if (!output_sized(out, n)) {
    out.status = Status::measurement_fault;
    return;
  }
  // q̄ is recorded even on a fault tick, so that what is logged is what was measured
  identifier_.measure(q, qd);
  if (!inputs_valid(config_.safety, q, qd, ref, dt, n)) {
    // learning is frozen and x̂ held: nothing trustworthy to learn from this tick
    out.status = Status::measurement_fault;
    out.u1.setZero();
    out.u2.setZero();
    out.delta_star.setZero();
    safety_.on_fault_into(out.status, out.tau);
    return;
  }
  // workspace: on the stack for fixed N (registers, as the two-joint code had), the members
  // sized at construction for Dynamic (where the locals stay empty and allocate nothing)
  Vec local_x_star, local_phi, local_switching, local_neural;
  Vec& x_star = N == Dynamic ? x_star_ : local_x_star;
  Vec& phi = N == Dynamic ? phi_ : local_phi;
  Vec& switching = N == Dynamic ? switching_ : local_switching;
  Vec& neural = N == Dynamic ? neural_ : local_neural;
  const Vec& lambda = config_.identifier.Lambda;
  x_star = ref.qd + lambda.cwiseProduct(ref.q);  // x* = q̄*
  phi = ref.qdd + lambda.cwiseProduct(ref.qd);   // φ = x*'
  detail::mat_vec(config_.identifier.A, x_star, out.u1);
  out.u1 = phi - out.u1;  // eq. (28): φ - A x*
  if (config_.neural_term) {
    if (config_.u1_regressor == U1Regressor::xhat)
      identifier_.neural_term_xhat_into(neural);  // - W σ(x̂), as printed
    else
      identifier_.neural_term_into(neural);  // - W σ, the identifier's own regressor
    out.u1 -= neural;
  }
  out.delta_star = identifier_.qbar() - x_star;  // Erratum 5
  for (Eigen::Index i = 0; i < n; ++i) {
    const double z = out.delta_star[i];
    if (config_.switching == SwitchingLaw::boundary_layer) {
      const double r = z / config_.delta;  // sat of eq. (35)
      switching[i] = std::abs(r) < 1.0 ? r : (r > 0 ? 1.0 : -1.0);
    } else {
      switching[i] = z > 0 ? 1.0 : (z < 0 ? -1.0 : 0.0);  // sign of eq. (34)
    }
  }
  detail::scaled_mat_vec(-1.0, k_Pc_inv_, switching, out.u2);  // u2 = -k Pc⁻¹ sw
  out.tau = out.u1 + out.u2;
  safety_.on_valid_into(out.tau, out.status);
  // the identifier sees the torque actually applied, u = τ
  out.status |= identifier_.update(out.tau, dt, config_.learning);
}

template struct SafetyConfigT<2>;
template struct SafetyConfigT<6>;
template struct SafetyConfigT<7>;
template struct SafetyConfigT<Dynamic>;
template class SafetyGuardT<2>;
template class SafetyGuardT<6>;
template class SafetyGuardT<7>;
template class SafetyGuardT<Dynamic>;
template struct PDConfigT<2>;
template struct PDConfigT<6>;
template struct PDConfigT<7>;
template struct PDConfigT<Dynamic>;
template class PDControllerT<2>;
template class PDControllerT<6>;
template class PDControllerT<7>;
template class PDControllerT<Dynamic>;
template struct HybridConfigT<2>;
template struct HybridConfigT<6>;
template struct HybridConfigT<7>;
template struct HybridConfigT<Dynamic>;
template class HybridControllerT<2>;
template class HybridControllerT<6>;
template class HybridControllerT<7>;
template class HybridControllerT<Dynamic>;

}  // namespace neurocore
