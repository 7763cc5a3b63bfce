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

// The largest entry of k Pc⁻¹ a HybridConfig may give: so large a gain saturates every torque
// for any Δ* above 1e-150, and its products with bounded values stay finite.
constexpr double kMaxSwitchingGain = 1e150;

template <int N>
bool inputs_valid(double measurement_bound, const Vector<N>& q, const Vector<N>& qd,
                  const ReferenceSampleT<N>& ref, double dt, Eigen::Index n) noexcept {
  // a Dynamic input of the wrong size is a fault like a NaN (never read past its end)
  if (!(q.size() == n && qd.size() == n && ref.q.size() == n && ref.qd.size() == n &&
        ref.qdd.size() == n))
    return false;
  // |v| ≤ min(bound, DBL_MAX) is false for NaN and ±inf, so one comparison per value checks
  // "finite and within the bound". The reference is bounded too, since a finite but absurd
  // sample (1e300) would otherwise become the torque and, under hold_last, stick.
  const double bound = std::min(measurement_bound, std::numeric_limits<double>::max());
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

}  // namespace

template <int N>
SafetyConfigT<N>::SafetyConfigT(Eigen::Index n)
    : n_(detail::constructed_joints("SafetyConfig", N, n)) {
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
  check::enum_value(o + ".fault_torque", fault_torque, {"hold_last", "zero"});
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
SafetyGuardT<N>::SafetyGuardT(const SafetyConfigT<N>& config) : c_((config.validate(), config)) {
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
void ControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                               Output& out) noexcept {
  const Eigen::Index n = joints();
  out.status = Status::ok;
  if (!output_sized(out, n)) {
    out.status = Status::measurement_fault;
    return;
  }
  record_measurement(q, qd);
  out.u1.setZero();
  out.u2.setZero();
  out.delta_star.setZero();
  if (!inputs_valid(measurement_bound_, q, qd, ref, dt, n)) {
    // the law is not run: nothing trustworthy to compute (or learn) from this tick
    out.status = Status::measurement_fault;
    safety_.on_fault_into(out.status, out.tau);
    return;
  }
  law_into(q, qd, ref, dt, out);
  safety_.on_valid_into(out.tau, out.status);
  torque_applied(out.tau, dt, out.status);
}

template <int N>
PDControllerT<N>::PDControllerT(const Config& config)
    : ControllerT<N>(ControllerT<N>::validated(config).safety), config_(config) {}

template <int N>
void PDControllerT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref, double /*dt*/,
                                Output& out) noexcept {
  out.tau = -config_.kp * (q - ref.q) - config_.kd * (qd - ref.qd);
}

template <int N>
void HybridConfigT<N>::validate() const {
  identifier.validate();
  check::same_joints("HybridConfig.safety", safety.joints(), joints(),
                     "those of HybridConfig.identifier");
  check::matrix_size("HybridConfig.Qc", Qc.rows(), Qc.cols(), joints());
  check::nonnegative("HybridConfig.k", k);
  check::positive("HybridConfig.delta", delta);
  check::enum_value("HybridConfig.switching", switching, {"boundary_layer", "sign"});
  check::enum_value("HybridConfig.u1_regressor", u1_regressor, {"identifier", "xhat"});
  check::positive_definite("HybridConfig.Qc", Qc);
  safety.validate("HybridConfig");
  // Qc = 1e-300 I is positive definite, but k Pc⁻¹ is then ~1e301: every torque would sit at
  // its limit (or be replaced by the fallback), a controller that never acts. The bound is on
  // the gain itself, so that every joint count gets the same answer: the 2x2 closed-form
  // inverse used to overflow there while the LU of larger sizes stayed finite.
  const Eigen::MatrixXd k_Pc_inv = k * detail::inverse(solve_lyapunov(identifier.A, Qc));
  if (!k_Pc_inv.allFinite() || k_Pc_inv.cwiseAbs().maxCoeff() > kMaxSwitchingGain)
    check::fail("HybridConfig.Qc",
                "a scale for which every entry of k Pc^-1 (A^T Pc + Pc A = -Qc) is at most " +
                    check::format(kMaxSwitchingGain) + ", with k = " + check::format(k),
                check::format(Qc));
}

template <int N>
HybridControllerT<N>::HybridControllerT(const Config& config)
    : ControllerT<N>(ControllerT<N>::validated(config).safety),
      config_(config),
      identifier_(config_.identifier) {
  const Eigen::MatrixXd Pc = solve_lyapunov(config_.identifier.A, config_.Qc);
  Pc_ = Pc;
  k_Pc_inv_ = config_.k * detail::inverse(Pc);
  const Eigen::Index n = this->joints();
  x_star_.resize(n);
  phi_.resize(n);
  switching_.resize(n);
  neural_.resize(n);
}

template <int N>
void HybridControllerT<N>::record_measurement(const Vec& q, const Vec& qd) noexcept {
  identifier_.measure(q, qd);
}

template <int N>
void HybridControllerT<N>::torque_applied(const Vec& tau, double dt, Status& status) noexcept {
  status |= identifier_.update(tau, dt, config_.learning);
}

template <int N>
void HybridControllerT<N>::law_into([[maybe_unused]] const Vec& q, [[maybe_unused]] const Vec& qd,
                                    const Sample& ref, double /*dt*/, Output& out) noexcept {
  const Eigen::Index n = this->joints();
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
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_CONTROLLERS_TEMPLATES)

}  // namespace neurocore
