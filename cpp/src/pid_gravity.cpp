#include "neurocore/pid_gravity.hpp"

#include <string>

#include "check.hpp"

namespace neurocore {
namespace {

// Per-joint gains: n values, finite and >= 0.
void check_gains(const std::string& field, const Eigen::MatrixXd& gains, Eigen::Index n) {
  check::vector_size(field, gains.size(), n);
  check::nonnegative(field, gains);
}

}  // namespace

template <int N>
void PIDGravityConfigT<N>::validate() const {
  check::joint_count("PIDGravityConfig", joints());
  check_gains("PIDGravityConfig.kp", kp, joints());
  check_gains("PIDGravityConfig.ki", ki, joints());
  check_gains("PIDGravityConfig.kd", kd, joints());
  check::vector_size("PIDGravityConfig.integral_limit", integral_limit.size(), joints());
  check::positive_or_inf("PIDGravityConfig.integral_limit", integral_limit);
  safety.validate("PIDGravityConfig");
}

template <int N>
PIDGravityControllerT<N>::PIDGravityControllerT(const Config& config, const Model& model)
    : ControllerT<N>(ControllerT<N>::validated(config).safety), config_(config), model_(model) {
  check::same_joints("PIDGravity model", model.joints(), this->joints(),
                     "those of the PIDGravityConfig");
  for (Vec* v : {&integral_, &e_, &g_}) v->setZero(this->joints());
}

template <int N>
void PIDGravityControllerT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref,
                                        double /*dt*/, Output& out) noexcept {
  e_ = q - ref.q;
  model_->gravity_into(q, g_);
  out.tau = g_ - config_.kp.cwiseProduct(e_) - config_.ki.cwiseProduct(integral_) -
            config_.kd.cwiseProduct(qd - ref.qd);
}

template <int N>
void PIDGravityControllerT<N>::torque_applied(const Vec& /*tau*/, double dt,
                                              Status& status) noexcept {
  // Runs on valid ticks only, after law_into() set e_. Conditional integration: a tick whose
  // torque the guard clipped (or replaced: a non-finite torque, the fault timeout) does not
  // integrate, so the integral cannot wind up against a saturated actuator.
  if (has(status, Status::torque_limited) || is_fault(status)) return;
  integral_ =
      (integral_ + dt * e_).cwiseMax(-config_.integral_limit).cwiseMin(config_.integral_limit);
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_PID_GRAVITY_TEMPLATES)

}  // namespace neurocore
