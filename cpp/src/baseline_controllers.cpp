#include "neurocore/baseline_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "joint_math.hpp"

namespace neurocore {
namespace {

// The input and output checks of PDControllerT::step_into (controllers.cpp), the same fault
// protocol: a Dynamic input of the wrong size, a non-finite or out-of-bound measurement or
// reference, or a bad dt is a measurement fault.
template <int N>
bool inputs_valid(const SafetyConfigT<N>& safety, const Vector<N>& q, const Vector<N>& qd,
                  const ReferenceSampleT<N>& ref, double dt, Eigen::Index n) noexcept {
  if (!(q.size() == n && qd.size() == n && ref.q.size() == n && ref.qd.size() == n &&
        ref.qdd.size() == n))
    return false;
  const double bound = std::min(safety.measurement_bound, std::numeric_limits<double>::max());
  bool ok = std::isfinite(dt) && dt > 0;
  for (const Vector<N>* v : {&q, &qd, &ref.q, &ref.qd, &ref.qdd})
    for (Eigen::Index i = 0; i < n; ++i) ok &= std::abs((*v)[i]) <= bound;
  return ok;
}

// The start of every tick: false (with out.status set, the torque the fallback) when the law
// must not run.
template <int N>
bool begin_tick(SafetyGuardT<N>& safety, const SafetyConfigT<N>& config, const Vector<N>& q,
                const Vector<N>& qd, const ReferenceSampleT<N>& ref, double dt, Eigen::Index n,
                ControlOutputT<N>& out) noexcept {
  out.status = Status::ok;
  if (!(out.tau.size() == n && out.u1.size() == n && out.u2.size() == n &&
        out.delta_star.size() == n)) {
    out.status = Status::measurement_fault;
    return false;
  }
  out.u1.setZero();  // the hybrid's terms; none here
  out.u2.setZero();
  out.delta_star.setZero();
  if (!inputs_valid(config, q, qd, ref, dt, n)) {
    out.status = Status::measurement_fault;
    safety.on_fault_into(out.status, out.tau);
    return false;
  }
  return true;
}

template <class Config>
const Config& validated(const Config& config) {
  config.validate();
  return config;
}

// Per-joint gains: n values, finite and >= 0.
void check_gains(const std::string& field, const Eigen::MatrixXd& gains, Eigen::Index n) {
  check::vector_size(field, gains.size(), n);
  check::nonnegative(field, gains);
}

template <int N>
void check_model(const char* owner, const NominalModelT<N>& model, Eigen::Index n) {
  check::same_joints(std::string(owner) + " model", model.joints(), n,
                     std::string("those of the ") + owner + "Config");
}

}  // namespace

// --- PD + gravity compensation ---------------------------------------------------------------

template <int N>
void PDGravityConfigT<N>::validate() const {
  check::joint_count("PDGravityConfig", joints());
  check_gains("PDGravityConfig.kp", kp, joints());
  check_gains("PDGravityConfig.kd", kd, joints());
  safety.validate("PDGravityConfig");
}

template <int N>
PDGravityControllerT<N>::PDGravityControllerT(const Config& config, const Model& model)
    : config_(validated(config)), model_(model), safety_(config_.safety) {
  check_model("PDGravity", model, joints());
  g_.setZero(joints());
}

template <int N>
void PDGravityControllerT<N>::reset() noexcept {
  safety_.reset();
}

template <int N>
void PDGravityControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                                        Output& out) noexcept {
  if (!begin_tick(safety_, config_.safety, q, qd, ref, dt, joints(), out)) return;
  model_->gravity_into(q, g_);
  out.tau = g_ - config_.kp.cwiseProduct(q - ref.q) - config_.kd.cwiseProduct(qd - ref.qd);
  safety_.on_valid_into(out.tau, out.status);
}

// --- computed torque -------------------------------------------------------------------------

template <int N>
void ComputedTorqueConfigT<N>::validate() const {
  check::joint_count("ComputedTorqueConfig", joints());
  check_gains("ComputedTorqueConfig.kp", kp, joints());
  check_gains("ComputedTorqueConfig.kd", kd, joints());
  safety.validate("ComputedTorqueConfig");
}

template <int N>
ComputedTorqueControllerT<N>::ComputedTorqueControllerT(const Config& config, const Model& model)
    : config_(validated(config)), model_(model), safety_(config_.safety) {
  check_model("ComputedTorque", model, joints());
  a_.setZero(joints());
}

template <int N>
void ComputedTorqueControllerT<N>::reset() noexcept {
  safety_.reset();
}

template <int N>
void ComputedTorqueControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref,
                                             double dt, Output& out) noexcept {
  if (!begin_tick(safety_, config_.safety, q, qd, ref, dt, joints(), out)) return;
  a_ = ref.qdd - config_.kd.cwiseProduct(qd - ref.qd) - config_.kp.cwiseProduct(q - ref.q);
  model_->inverse_dynamics_into(q, qd, a_, out.tau);  // M̂ a + Ĉ q' + ĝ + F̂
  safety_.on_valid_into(out.tau, out.status);
}

// --- Slotine-Li ------------------------------------------------------------------------------

template <int N>
void SlotineLiConfigT<N>::validate(Eigen::Index parameters) const {
  check::joint_count("SlotineLiConfig", joints());
  check_gains("SlotineLiConfig.lambda", lambda, joints());
  check_gains("SlotineLiConfig.k", k, joints());
  check::matrix_size("SlotineLiConfig.Gamma", Gamma.rows(), Gamma.cols(), parameters);
  check::positive_semidefinite("SlotineLiConfig.Gamma", Gamma);
  if (theta_min.size() != 0 || theta_max.size() != 0) {
    check::vector_size("SlotineLiConfig.theta_min", theta_min.size(), parameters);
    check::vector_size("SlotineLiConfig.theta_max", theta_max.size(), parameters);
    // -inf / +inf leave one side of a parameter open; NaN is refused
    for (Eigen::Index i = 0; i < parameters; ++i)
      if (!(theta_min[i] <= theta_max[i]))
        check::fail("SlotineLiConfig.theta_min",
                    "at most theta_max = " + check::format(theta_max.transpose()) +
                        " in every entry (entry " + std::to_string(i) + ")",
                    check::format(theta_min.transpose()));
  }
  safety.validate("SlotineLiConfig");
}

namespace {
// Validated against the model's parameter count before any member is built from it, so that
// the first error reported is the first bad field.
template <int N>
const SlotineLiConfigT<N>& validated_for(const SlotineLiConfigT<N>& config,
                                         const NominalModelT<N>& model) {
  config.validate(model.parameter_count());
  return config;
}
}  // namespace

template <int N>
SlotineLiControllerT<N>::SlotineLiControllerT(const Config& config, const Model& model)
    : config_(validated_for(config, model)), model_(model), safety_(config_.safety) {
  const Eigen::Index n = config_.joints(), p = model.parameter_count();
  check_model("SlotineLi", model, n);
  theta_hat_ = model.parameters();
  projecting_ = config_.theta_min.size() != 0;
  if (projecting_ && ((theta_hat_.array() < config_.theta_min.array()) ||
                      (theta_hat_.array() > config_.theta_max.array()))
                         .any())
    check::fail("SlotineLiConfig.theta_min, theta_max",
                "bounds that hold the model's parameters " + check::format(theta_hat_.transpose()),
                check::format(config_.theta_min.transpose()) + " .. " +
                    check::format(config_.theta_max.transpose()));
  adapting_ = (config_.Gamma.array() != 0.0).any();
  Y_.setZero(n, p);
  for (Vec* v : {&qr_d_, &qr_dd_, &s_, &ks_}) v->setZero(n);
  yts_.setZero(p);
  theta_next_.setZero(p);
}

template <int N>
void SlotineLiControllerT<N>::reset() noexcept {
  safety_.reset();
  theta_hat_ = model_->parameters();
  s_.setZero();
}

template <int N>
void SlotineLiControllerT<N>::step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                                        Output& out) noexcept {
  // θ̂ stays frozen on a fault tick: nothing trustworthy to adapt from
  if (!begin_tick(safety_, config_.safety, q, qd, ref, dt, joints(), out)) return;
  const Eigen::Index n = joints(), p = theta_hat_.size();
  qr_d_ = ref.qd - config_.lambda.cwiseProduct(q - ref.q);      // q'r = q*' - Λ e
  qr_dd_ = ref.qdd - config_.lambda.cwiseProduct(qd - ref.qd);  // q''r = q*'' - Λ e'
  s_ = qd - qr_d_;                                              // s = e' + Λ e
  model_->regressor_into(q, qd, qr_d_, qr_dd_, Y_);
  detail::mat_vec(Y_, theta_hat_, out.tau);
  ks_ = config_.k.cwiseProduct(s_);
  out.tau -= ks_;  // τ = Y θ̂ - K s
  safety_.on_valid_into(out.tau, out.status);
  if (!adapting_ || is_fault(out.status)) return;
  // θ̂ += dt (-Γ Yᵀ s), in loops (no temporaries for the dynamic sizes)
  for (Eigen::Index j = 0; j < p; ++j) {
    double sum = Y_(0, j) * s_[0];
    for (Eigen::Index i = 1; i < n; ++i) sum += Y_(i, j) * s_[i];
    yts_[j] = sum;
  }
  detail::scaled_mat_vec(-dt, config_.Gamma, yts_, theta_next_);
  theta_next_ += theta_hat_;
  if (projecting_)
    theta_next_ = theta_next_.cwiseMax(config_.theta_min).cwiseMin(config_.theta_max);
  if (!theta_next_.allFinite()) {
    out.status |= Status::identifier_fault;  // refused: θ̂ kept
    return;
  }
  theta_hat_ = theta_next_;
}

template struct PDGravityConfigT<2>;
template struct PDGravityConfigT<6>;
template struct PDGravityConfigT<7>;
template struct PDGravityConfigT<Dynamic>;
template class PDGravityControllerT<2>;
template class PDGravityControllerT<6>;
template class PDGravityControllerT<7>;
template class PDGravityControllerT<Dynamic>;
template struct ComputedTorqueConfigT<2>;
template struct ComputedTorqueConfigT<6>;
template struct ComputedTorqueConfigT<7>;
template struct ComputedTorqueConfigT<Dynamic>;
template class ComputedTorqueControllerT<2>;
template class ComputedTorqueControllerT<6>;
template class ComputedTorqueControllerT<7>;
template class ComputedTorqueControllerT<Dynamic>;
template struct SlotineLiConfigT<2>;
template struct SlotineLiConfigT<6>;
template struct SlotineLiConfigT<7>;
template struct SlotineLiConfigT<Dynamic>;
template class SlotineLiControllerT<2>;
template class SlotineLiControllerT<6>;
template class SlotineLiControllerT<7>;
template class SlotineLiControllerT<Dynamic>;

}  // namespace neurocore
