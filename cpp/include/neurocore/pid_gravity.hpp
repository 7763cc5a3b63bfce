// PID + gravity compensation, for N joints, through a NominalModelT<N> of its own (a clone of
// the one given), docs/baselines.md:
//   τ = -Kp e - Ki I - Kd e' + ĝ(q),  e = q - q*, e' = q' - q*', I ≈ ∫e dt
// Kp, Ki, Kd per joint (diagonal). The integral I has two anti-windup rules: it is clamped per
// joint to ±integral_limit after every update (inf: no clamp), and it is not integrated on a
// tick whose torque the safety guard clipped (Status::torque_limited: conditional integration)
// or turned into a fault. It is updated after the guard (torque_applied, explicit Euler over
// the tick: I += e dt), so a tick's torque uses the integral of the ticks before it; reset()
// sets it back to 0. The worked example of docs/adding.md.
#pragma once

#include <limits>

#include "neurocore/baseline_controllers.hpp"  // detail::Cloned
#include "neurocore/controllers.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/nominal_model.hpp"

namespace neurocore {

template <int N>
struct PIDGravityConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  PIDGravityConfigT() : PIDGravityConfigT(N == Dynamic ? 0 : N) {}
  explicit PIDGravityConfigT(Eigen::Index n)  // Dynamic: n joints; fixed N: n must be N
      : kp(Vec::Constant(n, 10.0)),
        ki(Vec::Constant(n, 5.0)),
        kd(Vec::Constant(n, 5.0)),
        integral_limit(Vec::Constant(n, std::numeric_limits<double>::infinity())),
        safety(n) {}
  Vec kp;              // Kp, per joint; PD's 10 [N m/rad]
  Vec ki;              // Ki, per joint [N m/(rad s)]
  Vec kd;              // Kd, per joint; PD's 5 [N m s/rad]
  Vec integral_limit;  // |I_i| ≤ integral_limit_i; inf: no clamp [rad s]
  SafetyConfigT<N> safety;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("kp", &PIDGravityConfigT::kp,
              "Kp of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m/rad]"),
        field("ki", &PIDGravityConfigT::ki,
              "Ki of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m/(rad s)]"),
        field("kd", &PIDGravityConfigT::kd,
              "Kd of τ = -Kp e - Ki ∫e dt - Kd e' + ĝ(q), per joint, (n,) [N m s/rad]"),
        field("integral_limit", &PIDGravityConfigT::integral_limit,
              "anti-windup clamp abs(∫e_i dt) <= integral_limit_i, > 0; inf is off (the "
              "default), (n,) [rad s]"),
        field("safety", &PIDGravityConfigT::safety, kSafetyDoc));
  }

  Eigen::Index joints() const noexcept { return safety.joints(); }
  void validate() const;
};

// PID + gravity compensation: τ = -Kp e - Ki I - Kd e' + ĝ(q), I the clamped, conditionally
// integrated ∫e dt. Model dependence: the gravity ĝ only; the integral removes the
// steady-state error Kp⁻¹ (g - ĝ) that PD + gravity leaves at rest under a gravity-model error.
template <int N>
class PIDGravityControllerT final : public ControllerT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Config = PIDGravityConfigT<N>;
  using Model = NominalModelT<N>;
  PIDGravityControllerT(const Config& config, const Model& model);
  const Config& config() const noexcept { return config_; }
  const Model& model() const noexcept { return *model_; }
  const Vec& integral() const noexcept { return integral_; }  // I ≈ ∫e dt [rad s]

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;
  // I += e dt with this tick's e, clamped; not on a clipped (torque_limited) or fault tick
  void torque_applied(const Vec& tau, double dt, Status& status) noexcept override;
  void reset_law() noexcept override { integral_.setZero(); }  // I = 0

 private:
  Config config_;
  detail::Cloned<Model> model_;
  Vec integral_;
  Vec e_, g_;  // workspace: this tick's e, ĝ(q)
};

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/pid_gravity.cpp.
#define NEUROCORE_PID_GRAVITY_TEMPLATES(X)       \
  X(struct, PIDGravityConfigT, PIDGravityConfig) \
  X(class, PIDGravityControllerT, PIDGravityController)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_PID_GRAVITY_TEMPLATES)

}  // namespace neurocore
