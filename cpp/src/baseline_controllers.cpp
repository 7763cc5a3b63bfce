#include "neurocore/baseline_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "joint_math.hpp"

namespace neurocore {
namespace {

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

// --- the model-based PD configs (PD + gravity, computed torque) -------------------------------

void detail::validate_pd_gains(const char* type, Eigen::Index n,
                               const Eigen::Ref<const Eigen::VectorXd>& kp,
                               const Eigen::Ref<const Eigen::VectorXd>& kd) {
  check::joint_count(type, n);
  check_gains(std::string(type) + ".kp", kp, n);
  check_gains(std::string(type) + ".kd", kd, n);
}

// --- PD + gravity compensation ---------------------------------------------------------------

template <int N>
PDGravityControllerT<N>::PDGravityControllerT(const Config& config, const Model& model)
    : ControllerT<N>(ControllerT<N>::validated(config).safety), config_(config), model_(model) {
  check_model("PDGravity", model, this->joints());
  g_.setZero(this->joints());
}

template <int N>
void PDGravityControllerT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref,
                                       double /*dt*/, Output& out) noexcept {
  model_->gravity_into(q, g_);
  out.tau = g_ - config_.kp.cwiseProduct(q - ref.q) - config_.kd.cwiseProduct(qd - ref.qd);
}

// --- computed torque -------------------------------------------------------------------------

template <int N>
ComputedTorqueControllerT<N>::ComputedTorqueControllerT(const Config& config, const Model& model)
    : ControllerT<N>(ControllerT<N>::validated(config).safety), config_(config), model_(model) {
  check_model("ComputedTorque", model, this->joints());
  a_.setZero(this->joints());
}

template <int N>
void ComputedTorqueControllerT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref,
                                            double /*dt*/, Output& out) noexcept {
  a_ = ref.qdd - config_.kd.cwiseProduct(qd - ref.qd) - config_.kp.cwiseProduct(q - ref.q);
  // M̂ a + Ĉ q' + ĝ + F̂(q*'): the friction at the desired velocity, not the measured one, which
  // held over the tick makes a joint stick at a reversal (docs/theory.md section 11)
  model_->inverse_dynamics_into(q, qd, a_, ref.qd, out.tau);
}

// --- Slotine-Li ------------------------------------------------------------------------------

template <int N>
void SlotineLiConfigT<N>::validate(Eigen::Index parameters) const {
  check::joint_count("SlotineLiConfig", joints());
  check_gains("SlotineLiConfig.Lambda", Lambda, joints());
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
    : ControllerT<N>(validated_for(config, model).safety), config_(config), model_(model) {
  const Eigen::Index n = this->joints(), p = model.parameter_count();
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
void SlotineLiControllerT<N>::reset_law() noexcept {
  theta_hat_ = model_->parameters();
  s_.setZero();
}

template <int N>
void SlotineLiControllerT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref,
                                       double /*dt*/, Output& out) noexcept {
  qr_d_ = ref.qd - config_.Lambda.cwiseProduct(q - ref.q);      // q'r = q*' - Λ e
  qr_dd_ = ref.qdd - config_.Lambda.cwiseProduct(qd - ref.qd);  // q''r = q*'' - Λ e'
  s_ = qd - qr_d_;                                              // s = e' + Λ e
  model_->regressor_into(q, qd, qr_d_, qr_dd_, Y_);             // its friction columns at q'r
  detail::mat_vec(Y_, theta_hat_, out.tau);
  ks_ = config_.k.cwiseProduct(s_);
  out.tau -= ks_;  // τ = Y θ̂ - K s
}

template <int N>
void SlotineLiControllerT<N>::torque_applied(const Vec& /*tau*/, double dt,
                                             Status& status) noexcept {
  // Runs on valid ticks only, after law_into() set Y_ and s_. θ̂ stays frozen whenever the
  // torque applied is not the one the law computed: when the guard turned this tick into a
  // fault (a non-finite torque, the fault timeout latched) and when it clipped the torque
  // (torque_limited, not a fault): the adaptation law assumes τ = Y θ̂ - K s was applied, and
  // under saturation its Y and s would wind θ̂ up on a torque the arm never received.
  if (!adapting_ || is_fault(status) || has(status, Status::torque_limited)) return;
  const Eigen::Index n = this->joints(), p = theta_hat_.size();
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
    status |= Status::identifier_fault;  // refused: θ̂ kept
    return;
  }
  theta_hat_ = theta_next_;
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_BASELINES_TEMPLATES)

}  // namespace neurocore
