// The controllers an engineer would compare the paper's hybrid against (docs/theory.md section
// 10), for N joints, each through a NominalModelT<N> of its own (a clone of the one given):
//   PDGravityControllerT       τ = -Kp e - Kd e' + ĝ(q)
//   ComputedTorqueControllerT  τ = M̂(q)(q*'' - Kd e' - Kp e) + Ĉ(q, q') q' + ĝ(q) + F̂(q*')
//   SlotineLiControllerT       τ = Y(q, q', q'r, q''r) θ̂ - K s, θ̂' = -Γ Yᵀ s
// with e = q - q*, e' = q' - q*'. Friction is compensated at the desired velocity q*' (computed
// torque) or the reference velocity q'r (Slotine-Li, whose Y carries F(q'r)), never at the
// measured q': κ sign(q') held over a tick makes a joint stick at a velocity reversal. Each
// implements only its law_into(): ControllerT<N>::step_into runs the fault protocol around it
// (SafetyConfig / SafetyGuard), as for PD and the hybrid, so a tick is noexcept,
// allocation-free for every N and reports through Status.
#pragma once

#include "neurocore/controllers.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/nominal_model.hpp"

namespace neurocore {
namespace detail {

// Owns a copy of a model, copied again (clone()) when its owner is copied: each controller has
// its own model and so its own workspace.
template <class T>
class Cloned {
 public:
  explicit Cloned(const T& t) : p_(t.clone()) {}
  Cloned(const Cloned& other) : p_(other.p_->clone()) {}
  Cloned& operator=(const Cloned& other) {
    p_ = other.p_->clone();
    return *this;
  }
  Cloned(Cloned&&) noexcept = default;
  Cloned& operator=(Cloned&&) noexcept = default;
  ~Cloned() = default;
  T& operator*() const noexcept { return *p_; }
  T* operator->() const noexcept { return p_.get(); }

 private:
  std::unique_ptr<T> p_;
};

// ModelBasedPDConfigT's checks of its gains, for the config named type: at least one joint, kp
// and kd of n values each, finite and >= 0 (ConfigError naming "type.kp", ...).
// (baseline_controllers.cpp)
void validate_pd_gains(const char* type, Eigen::Index n,
                       const Eigen::Ref<const Eigen::VectorXd>& kp,
                       const Eigen::Ref<const Eigen::VectorXd>& kd);
}  // namespace detail

// The config of a model-based PD law, kp and kd per joint and the safety: the one struct of PD +
// gravity's and computed torque's configs, whose Law (PDGravityLaw, ComputedTorqueLaw) gives
// what differs, the defaults, the gains' docstrings (their meaning and units) and the name in
// errors. One template, two types: Python keeps PDGravityConfig and ComputedTorqueConfig as two
// classes (pybind11 binds one Python class per C++ type, so one type could not be both).
template <int N, class Law>
struct ModelBasedPDConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  ModelBasedPDConfigT() : ModelBasedPDConfigT(N == Dynamic ? 0 : N) {}
  explicit ModelBasedPDConfigT(Eigen::Index n)  // Dynamic: n joints; fixed N: n must be N
      : kp(Vec::Constant(n, Law::kp)), kd(Vec::Constant(n, Law::kd)), safety(n) {}
  Vec kp;  // Kp, per joint (diagonal)
  Vec kd;  // Kd, per joint (diagonal)
  SafetyConfigT<N> safety;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(field("kp", &ModelBasedPDConfigT::kp, Law::kp_doc),
                           field("kd", &ModelBasedPDConfigT::kd, Law::kd_doc),
                           field("safety", &ModelBasedPDConfigT::safety, kSafetyDoc));
  }

  Eigen::Index joints() const noexcept { return safety.joints(); }
  void validate() const {  // throws ConfigError naming the field
    detail::validate_pd_gains(Law::name, joints(), kp, kd);
    safety.validate(Law::name);
  }
};

// PD + gravity: τ = -Kp e - Kd e' + ĝ(q), PD's gains by default.
struct PDGravityLaw {
  static constexpr const char* name = "PDGravityConfig";
  static constexpr double kp = 10.0;  // PD's
  static constexpr double kd = 5.0;   // PD's
  static constexpr const char* kp_doc = "Kp of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m/rad]";
  static constexpr const char* kd_doc =
      "Kd of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m s/rad]";
};
template <int N>
using PDGravityConfigT = ModelBasedPDConfigT<N, PDGravityLaw>;

// PD + gravity compensation: τ = -Kp e - Kd e' + ĝ(q). Model dependence: the gravity ĝ only
// (masses, centres of mass, payload); an error in it leaves a steady-state error of about
// Kp⁻¹ (g - ĝ) at rest; inertia and friction are left to the feedback.
template <int N>
class PDGravityControllerT final : public ControllerT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Config = PDGravityConfigT<N>;
  using Model = NominalModelT<N>;
  PDGravityControllerT(const Config& config, const Model& model);
  const Config& config() const noexcept { return config_; }
  const Model& model() const noexcept { return *model_; }

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;

 private:
  Config config_;
  detail::Cloned<Model> model_;
  Vec g_;  // workspace
};

// Computed torque: e'' + Kd e' + Kp e = 0 with an exact model; the defaults put both poles at
// -10 rad/s.
struct ComputedTorqueLaw {
  static constexpr const char* name = "ComputedTorqueConfig";
  static constexpr double kp = 100.0;  // Kp = ω²
  static constexpr double kd = 20.0;   // Kd = 2ω
  static constexpr const char* kp_doc =
      "Kp = ω² of e'' + Kd e' + Kp e = 0 (exact model), per joint, (n,) [1/s²]";
  static constexpr const char* kd_doc = "Kd = 2ω of e'' + Kd e' + Kp e = 0, per joint, (n,) [1/s]";
};
template <int N>
using ComputedTorqueConfigT = ModelBasedPDConfigT<N, ComputedTorqueLaw>;

// Computed torque (inverse-dynamics feedback linearization, PD on the error):
// τ = M̂(q)(q*'' - Kd e' - Kp e) + Ĉ(q, q') q' + ĝ(q) + F̂(q*'). Model dependence: all of it
// (M̂, Ĉ, ĝ, F̂); with the exact model the error obeys M (e'' + Kd e' + Kp e) = F(q*') - F(q'),
// which is -ν e' (extra damping) except at velocity reversals, where the Coulomb part of the two
// differs for as long as q' and q*' have opposite signs; with a wrong model M̂⁻¹ times the
// model error drives it too.
template <int N>
class ComputedTorqueControllerT final : public ControllerT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Config = ComputedTorqueConfigT<N>;
  using Model = NominalModelT<N>;
  ComputedTorqueControllerT(const Config& config, const Model& model);
  const Config& config() const noexcept { return config_; }
  const Model& model() const noexcept { return *model_; }

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;

 private:
  Config config_;
  detail::Cloned<Model> model_;
  Vec a_;  // workspace: the commanded acceleration
};

template <int N>
struct SlotineLiConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  SlotineLiConfigT() : SlotineLiConfigT(N == Dynamic ? 0 : N) {}
  explicit SlotineLiConfigT(Eigen::Index n)
      : Lambda(Vec::Constant(n, 5.0)), k(Vec::Constant(n, 20.0)), safety(n) {}
  Vec Lambda;  // Λ, per joint: s = e' + Λ e [1/s]
  Vec k;       // K, per joint: the feedback -K s [N m s/rad]
  // Γ, the adaptation gain: parameter_count() x parameter_count() of the model, symmetric
  // positive semidefinite. 0 turns adaptation off (θ̂ stays at the model's θ); a zero row and
  // column freeze that parameter.
  Eigen::MatrixXd Gamma;
  // Optional projection of θ̂ onto the box theta_min ≤ θ̂ ≤ theta_max after each update (the
  // Euclidean projection for a diagonal Γ); both empty: no projection. The model's θ must lie
  // inside.
  Eigen::VectorXd theta_min, theta_max;
  SafetyConfigT<N> safety;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("Lambda", &SlotineLiConfigT::Lambda,
              "Λ of s = e' + Λ e and q'r = q*' - Λ e, per joint, (n,) [1/s]"),
        field("k", &SlotineLiConfigT::k, "K of the feedback -K s, per joint, (n,) [N m s/rad]"),
        any_size_field("Gamma", &SlotineLiConfigT::Gamma,
                       "Γ of θ̂' = -Γ Yᵀ s: symmetric positive semidefinite, (p, p); 0 turns "
                       "adaptation off [θ² per (N m rad/s s), per entry]"),
        any_size_field("theta_min", &SlotineLiConfigT::theta_min,
                       "lower bounds of the projection box of θ̂, (p,) or empty (no projection); "
                       "-inf leaves one open [θ's units]"),
        any_size_field("theta_max", &SlotineLiConfigT::theta_max,
                       "upper bounds of the projection box of θ̂, (p,) or empty; the model's θ must "
                       "lie in the box [θ's units]"),
        field("safety", &SlotineLiConfigT::safety, kSafetyDoc));
  }

  Eigen::Index joints() const noexcept { return safety.joints(); }
  // parameters: the model's parameter_count(), which fixes the sizes of Γ and the bounds
  void validate(Eigen::Index parameters) const;
};

// Slotine & Li, "On the adaptive control of robot manipulators", IJRR 6(3), 1987:
// q'r = q*' - Λ e, q''r = q*'' - Λ e', s = q' - q'r = e' + Λ e,
// τ = Y(q, q', q'r, q''r) θ̂ - K s, θ̂' = -Γ Yᵀ s (explicit Euler over the tick, after τ),
// θ̂(0) = the model's θ, Y θ = M q''r + C(q, q') q'r + g + F(q'r): friction at the reference
// velocity, which keeps V' = -sᵀ K s - sᵀ (F(q') - F(q'r)) ≤ -sᵀ K s for a monotone friction
// (docs/theory.md section 11). Model dependence: the structure of the dynamics (the regressor Y,
// exact for a rigid arm with the modelled friction) and θ̂(0); the parameter values are learnt, so
// mass errors and an unknown payload are adapted away along the trajectory. θ̂ is frozen on
// fault ticks and on torque-limited ticks (the applied torque is not the law's: adapting on it
// winds θ̂ up under saturation), and a non-finite update is refused (identifier_fault, θ̂ kept).
template <int N>
class SlotineLiControllerT final : public ControllerT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Config = SlotineLiConfigT<N>;
  using Model = NominalModelT<N>;
  SlotineLiControllerT(const Config& config, const Model& model);
  const Config& config() const noexcept { return config_; }
  const Model& model() const noexcept { return *model_; }
  const Eigen::VectorXd& theta_hat() const noexcept { return theta_hat_; }  // θ̂
  const Vec& s() const noexcept { return s_; }  // the last valid tick's s

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;
  // θ̂' = -Γ Yᵀ s with this tick's Y and s, after the guard: frozen when it reported a fault
  // or clipped the torque
  void torque_applied(const Vec& tau, double dt, Status& status) noexcept override;
  void reset_law() noexcept override;  // θ̂ = the model's θ

 private:
  Config config_;
  detail::Cloned<Model> model_;
  bool adapting_;  // Γ ≠ 0
  bool projecting_;
  Eigen::VectorXd theta_hat_;
  // workspace, sized at construction
  typename Model::Regressor Y_;
  Vec qr_d_, qr_dd_, s_, ks_;
  Eigen::VectorXd yts_, theta_next_;
};

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/baseline_controllers.cpp
// (the two model-based PD configs are inline: alias).
#define NEUROCORE_BASELINES_TEMPLATES(X)                        \
  X(alias, PDGravityConfigT, PDGravityConfig)                   \
  X(class, PDGravityControllerT, PDGravityController)           \
  X(alias, ComputedTorqueConfigT, ComputedTorqueConfig)         \
  X(class, ComputedTorqueControllerT, ComputedTorqueController) \
  X(struct, SlotineLiConfigT, SlotineLiConfig)                  \
  X(class, SlotineLiControllerT, SlotineLiController)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_BASELINES_TEMPLATES)

}  // namespace neurocore
