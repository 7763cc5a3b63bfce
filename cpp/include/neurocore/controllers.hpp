// The PD baseline (paper eq. 36) and the hybrid neuro / sliding-mode controller (eqs. 26-35),
// docs/theory.md section 4, for N joints; the names without T are the paper's two joints
// (HybridController = HybridControllerT<2>). step_into() is the per-tick call: noexcept, no
// allocation for any N (Dynamic included), status not exceptions.
//
// A sliding-mode controller alone (no neural term, u1 = φ - A x*) is HybridConfig with
// neural_term = false; its identifier still runs (and can be logged), it only leaves u1.
#pragma once

#include <cstdint>
#include <limits>

#include "neurocore/dnn_identifier.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/reference.hpp"

namespace neurocore {

enum class FaultTorque : std::uint8_t {
  hold_last,  // on a fault tick, repeat the last torque computed from valid data
  zero,       // on a fault tick, command zero torque
};

// The docstring of every controller config's safety field.
inline constexpr const char* kSafetyDoc =
    "SafetyConfig: torque limits and what a fault tick commands";

// What every controller does with bad measurements and torque limits. For Dynamic construct
// with the joint count, SafetyConfigT<Dynamic>(n).
template <int N>
struct SafetyConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  SafetyConfigT() : SafetyConfigT(N == Dynamic ? 0 : N) {}
  explicit SafetyConfigT(Eigen::Index n);  // for fixed N, n must be N

  // per-joint |τ_i| ≤ torque_limit_i; infinity turns the limit off (the default)
  Vec torque_limit;
  // measurements with |q_i| or |q'_i|, and reference samples with |q*_i|, |q*'_i| or |q*''_i|,
  // above this are treated like NaN
  double measurement_bound = 1e3;
  FaultTorque fault_torque = FaultTorque::hold_last;
  // A fault must not hold a torque forever: after this many consecutive fault ticks (10 ms at
  // the paper's 10 kHz) the controller commands safe_torque and latches Status::fault_timeout.
  std::int64_t max_hold_ticks = 100;
  Vec safe_torque;  // [N m], finite, within torque_limit; 0
  // consecutive valid ticks that clear the latch; the last of them commands the normal torque
  std::int64_t recovery_ticks = 100;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("torque_limit", &SafetyConfigT::torque_limit,
              "per-joint limit abs(τ_i) <= torque_limit_i: the torque is clipped "
              "(Status.torque_limited); inf is off (the default), (n,) [N m]"),
        field("measurement_bound", &SafetyConfigT::measurement_bound,
              "a measured abs(q_i) or abs(q'_i), or a reference abs(q*_i), abs(q*'_i) or "
              "abs(q*''_i), above this is treated like NaN (Status.measurement_fault) [rad, rad/s "
              "or rad/s², as the quantity]"),
        field("fault_torque", &SafetyConfigT::fault_torque,
              "FaultTorque of a fault tick: hold_last repeats the last valid torque, zero commands "
              "0"),
        field("max_hold_ticks", &SafetyConfigT::max_hold_ticks,
              "consecutive fault ticks after which the controller commands safe_torque and latches "
              "Status.fault_timeout (100: 10 ms at 10 kHz) [ticks]"),
        field("safe_torque", &SafetyConfigT::safe_torque,
              "torque while the fault timeout is latched; finite and within torque_limit, (n,) [N "
              "m]"),
        field("recovery_ticks", &SafetyConfigT::recovery_ticks,
              "consecutive valid ticks that clear the fault-timeout latch; the last of them "
              "commands the normal torque [ticks]"));
  }

  Eigen::Index joints() const noexcept { return N == Dynamic ? n_ : N; }
  // owner prefixes the field names in errors ("HybridConfig" gives HybridConfig.safety.*)
  void validate(const char* owner = nullptr) const;

 private:
  Eigen::Index n_;
};

// The per-tick state behind SafetyConfig, shared by every controller: the fallback torque of
// a fault tick, the fault timeout and its latch, and the torque limits.
template <int N>
class SafetyGuardT : detail::JointCountCheck<N> {
 public:
  using Vec = Vector<N>;
  // validates the config (ConfigError), so that every size below is the joint count
  explicit SafetyGuardT(const SafetyConfigT<N>& config);
  // A fault tick: writes the fallback torque (hold_last / zero) into tau, or safe_torque once
  // the faults have lasted more than max_hold_ticks. Adds the status flags.
  void on_fault_into(Status& status, Vec& tau) noexcept;
  // A tick with valid inputs; tau holds the torque the law computed and is overwritten with
  // the torque to command: clipped to the limits, or safe_torque while the timeout is latched.
  // A non-finite torque is a fault tick (identifier_fault). A Dynamic tau of the wrong size is
  // left as it is and flagged measurement_fault (both calls).
  void on_valid_into(Vec& tau, Status& status) noexcept;
  // The same, returning the torque (allocates it when N = Dynamic).
  Vec on_fault(Status& status) noexcept {
    Vec tau(last_tau_.size());
    on_fault_into(status, tau);
    return tau;
  }
  Vec on_valid(const Vec& tau, Status& status) noexcept {
    Vec out = tau;
    on_valid_into(out, status);
    return out;
  }
  void reset() noexcept;
  bool timed_out() const noexcept { return latched_; }

 private:
  void commit(Vec& tau, const Vec& value) noexcept {
    last_tau_ = value;
    tau = value;
  }

  SafetyConfigT<N> c_;
  Vec last_tau_;                // the last torque commanded
  std::int64_t fault_run_ = 0;  // consecutive fault ticks
  std::int64_t valid_run_ = 0;  // consecutive valid ticks while latched
  bool latched_ = false;
};

// What one tick produced, for the actuator and for logging. For Dynamic construct with the
// joint count, ControlOutputT<Dynamic>(n), once, and let step_into() write into it.
template <int N>
struct ControlOutputT : detail::JointCountCheck<N> {
  ControlOutputT() : ControlOutputT(N == Dynamic ? 0 : N) {}
  explicit ControlOutputT(Eigen::Index n)
      : tau(Vector<N>::Zero(N == Dynamic ? detail::constructed_joints("ControlOutput", N, n) : N)),
        u1(Vector<N>::Zero(tau.size())),
        u2(Vector<N>::Zero(tau.size())),
        delta_star(Vector<N>::Zero(tau.size())) {}
  Vector<N> tau;         // torque to apply (after limits), always finite
  Vector<N> u1;          // direct linearization term (hybrid)
  Vector<N> u2;          // sliding-mode term (hybrid)
  Vector<N> delta_star;  // Δ* = q̄ - x* (hybrid)
  Status status = Status::ok;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(field("tau", &ControlOutputT::tau,
                                 "τ: the torque to apply, u1 + u2 after the limits (or the fault "
                                 "torque), always finite, (n,) [N m]"),
                           field("u1", &ControlOutputT::u1,
                                 "u1 of eq. (28): direct linearization φ - A x* - W σ (hybrid; 0 "
                                 "for PD and on a fault tick), (n,) [N m]"),
                           field("u2", &ControlOutputT::u2,
                                 "u2 of eqs. (34)/(35): sliding-mode compensator -k Pc⁻¹ sat(Δ*/δ) "
                                 "(hybrid; 0 for PD and on a fault tick), (n,) [N m]"),
                           field("delta_star", &ControlOutputT::delta_star,
                                 "Δ* = q̄ - x* = e' + Λ e: the sliding variable (hybrid; 0 for PD "
                                 "and on a fault tick), (n,) [rad/s]"),
                           field("status", &ControlOutputT::status,
                                 "Status flags of the tick (flag bits; Status.ok is none)"));
  }
};

// The interface every controller has, and the fault protocol every controller runs.
//
// step_into() is written once, here, and is not virtual: it checks the output's size, lets
// the controller record the measurement (record_measurement), checks the measurement, the
// reference and dt, and then either commands the SafetyGuard's fallback torque (a fault tick:
// the law is not run) or runs the controller's law_into() and hands its torque to the guard
// (clipping, fault timeout, a non-finite torque is a fault), and finally tells the controller
// the torque actually applied (torque_applied). A controller implements only its law.
//
// Writing a controller (a new file, e.g. cpp/include/neurocore/my_controller.hpp + cpp/src):
//   template <int N>
//   class MyControllerT final : public ControllerT<N> {
//    public:
//     explicit MyControllerT(const MyConfigT<N>& config)  // validate the whole config first,
//         : ControllerT<N>(ControllerT<N>::validated(config).safety), config_(config) {}
//    protected:
//     void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
//                   Output& out) noexcept override;  // writes out.tau (u1, u2, delta_star
//                                                    // are zero unless the law sets them)
//   };
// law_into() runs only on a tick whose inputs are finite, within measurement_bound and of
// joints() values each, so it needs no checks of its own; it must be noexcept and allocate
// nothing (size any workspace in the constructor). Override reset_law() when the law keeps
// state, and record_measurement() / torque_applied() when it needs the measurement of a fault
// tick or the torque the guard let through (HybridControllerT does both for its identifier).
// The config holds a SafetyConfigT<N> safety; its joint count is the controller's joints().
template <int N>
class ControllerT : detail::JointCountCheck<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  using Output = ControlOutputT<N>;
  virtual ~ControllerT() = default;
  // One control tick of length dt: measurement (q, q'), reference sample at the same time; the
  // result is written into out. Allocation-free for every N. With Dynamic, inputs of the wrong
  // size are a measurement fault; an out of the wrong size gets only out.status =
  // measurement_fault (there is nowhere to write a torque) and the controller is not stepped.
  void step_into(const Vec& q, const Vec& qd, const Sample& ref, double dt, Output& out) noexcept;
  // Back to the state after construction: the guard's and the law's.
  void reset() noexcept {
    safety_.reset();
    reset_law();
  }
  // N itself for a fixed N: a compile-time count lets step_into()'s input checks unroll, as
  // the per-controller step_into of the design before did (with a run-time n the paper's tick
  // took over 5 % more instructions than before: bench/instructions.py)
  Eigen::Index joints() const noexcept { return N == Dynamic ? n_ : N; }
  // The same tick, returning a new ControlOutput (allocated when N = Dynamic).
  Output step(const Vec& q, const Vec& qd, const Sample& ref, double dt) noexcept {
    if constexpr (N == Dynamic) {
      Output out(joints());
      step_into(q, qd, ref, dt, out);
      return out;
    } else {
      Output out;
      step_into(q, qd, ref, dt, out);
      return out;
    }
  }

 protected:
  // safety is the controller's config's, validated with the rest of it first (see validated)
  explicit ControllerT(const SafetyConfigT<N>& safety)
      : safety_(safety), measurement_bound_(safety.measurement_bound), n_(safety.joints()) {}
  ControllerT(const ControllerT&) = default;
  ControllerT& operator=(const ControllerT&) = default;

  // The control law on a valid tick: writes out.tau (and u1, u2, delta_star if it has them).
  virtual void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                        Output& out) noexcept = 0;
  // Every tick whose output is sized, before the inputs are checked (fault ticks included).
  virtual void record_measurement(const Vec& /*q*/, const Vec& /*qd*/) noexcept {}
  // After the guard on a valid tick: tau is the torque commanded; may add status flags.
  virtual void torque_applied(const Vec& /*tau*/, double /*dt*/, Status& /*status*/) noexcept {}
  virtual void reset_law() noexcept {}

  // The whole config is checked before any member is built from it (the guard included), so
  // that the first error reported is the first bad field: ControllerT<N>(validated(c).safety).
  template <class Config>
  static const Config& validated(const Config& config) {
    config.validate();
    return config;
  }

 private:
  SafetyGuardT<N> safety_;
  double measurement_bound_;  // of the input check
  Eigen::Index n_;
};

// Implemented by controllers that own a DNN identifier, so that a simulator or a user's loop
// can log x̂, W and q̄ without the Controller interface knowing about identifiers.
template <int N>
class HasIdentifierT {
 public:
  virtual ~HasIdentifierT() = default;
  virtual const DnnIdentifierT<N>& identifier() const noexcept = 0;
};

template <int N>
struct PDConfigT : detail::JointCountCheck<N> {
  PDConfigT() = default;
  explicit PDConfigT(Eigen::Index n) : safety(n) {}  // Dynamic: n joints
  double kp = 10.0;                                  // position gain of eq. (36)
  double kd = 5.0;                                   // velocity gain of eq. (36)
  SafetyConfigT<N> safety;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("kp", &PDConfigT::kp,
              "kp of eq. (36), τ = -kp (q - q*) - kd (q' - q*'): position gain [N m/rad]"),
        field("kd", &PDConfigT::kd, "kd of eq. (36): velocity gain [N m s/rad]"),
        field("safety", &PDConfigT::safety, kSafetyDoc));
  }

  Eigen::Index joints() const noexcept { return safety.joints(); }
  void validate() const;
};

// τ = -kp (q - q*) - kd (q' - q*').
template <int N>
class PDControllerT final : public ControllerT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Config = PDConfigT<N>;
  explicit PDControllerT(const Config& config = Config{});
  const Config& config() const noexcept { return config_; }

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;

 private:
  Config config_;
};

enum class SwitchingLaw : std::uint8_t {
  boundary_layer,  // sat(Δ*/δ), eq. (35): continuous inside |Δ*_i| < δ
  sign,            // sign(Δ*), eq. (34): pure sliding mode, chatters
};

// Which σ the neural term W σ of u1 is evaluated on (docs/theory.md section 4). The two agree
// for the parallel structure; for the series-parallel one they are the two readings of eq. (28).
enum class U1Regressor : std::uint8_t {
  identifier,  // the identifier's own regressor: σ(x̂) parallel, σ(q̄) series-parallel
  xhat,        // σ(x̂) for either structure: the control law as printed
};

template <int N>
struct HybridConfigT : detail::JointCountCheck<N> {
  using Mat = Matrix<N>;
  HybridConfigT() : HybridConfigT(N == Dynamic ? 0 : N) {}
  // Dynamic: n joints (identifier, Qc and safety all sized n); fixed N: n must be N
  explicit HybridConfigT(Eigen::Index n) : identifier(n), Qc(Mat::Identity(n, n)), safety(n) {}

  IdentifierConfigT<N> identifier;  // the DNN of eq. (5); its Λ and A are the controller's too
  double k = 10.0;                  // k in eqs. (34)/(35); Theorem 2 needs k > λmax(Pc) sup‖d‖
  double delta = 0.1;               // δ, boundary-layer width in eq. (35)
  Mat Qc;                           // Qc in Aᵀ Pc + Pc A = -Qc; I
  SwitchingLaw switching = SwitchingLaw::boundary_layer;
  bool learning = true;     // false: K̄ = 0, W stays at W(0)
  bool neural_term = true;  // false: u1 = φ - A x*, the sliding-mode compensator alone
  U1Regressor u1_regressor = U1Regressor::identifier;  // σ of u1's W σ
  SafetyConfigT<N> safety;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("identifier", &HybridConfigT::identifier,
              "IdentifierConfig of the DNN of eq. (5) the controller owns; its Λ and A are the "
              "controller's too"),
        field("k", &HybridConfigT::k,
              "k in eqs. (34)/(35): sliding-mode gain, u2 = -k Pc⁻¹ sat(Δ*/δ) [N m]; Theorem 2 "
              "needs k > λmax(Pc)·sup‖d‖"),
        field("delta", &HybridConfigT::delta,
              "δ in eq. (35): boundary-layer width of sat(Δ*/δ); once inside the layer abs(e_i) <= "
              "δ/λ_i [rad/s]"),
        field("Qc", &HybridConfigT::Qc,
              "Qc in Aᵀ Pc + Pc A = -Qc, the Lyapunov equation that gives the Pc of u2, (n, n) "
              "[1/s] (Pc dimensionless)"),
        field("switching", &HybridConfigT::switching,
              "SwitchingLaw of u2: boundary_layer, sat(Δ*/δ) of eq. (35), or sign, sgn(Δ*) of eq. "
              "(34), which chatters"),
        field("learning", &HybridConfigT::learning,
              "flag: False freezes W at W(0) (K̄ = 0, no leakage)"),
        field(
            "neural_term", &HybridConfigT::neural_term,
            "flag: False leaves W σ out of u1 (u1 = φ - A x*): the sliding-mode compensator alone"),
        field("safety", &HybridConfigT::safety, kSafetyDoc),
        field("u1_regressor", &HybridConfigT::u1_regressor,
              "which σ u1 cancels: identifier = the identifier's own regressor (σ(q̄) "
              "series-parallel, σ(x̂) parallel), xhat = σ(x̂) always, the printed law"));
  }

  Eigen::Index joints() const noexcept { return identifier.joints(); }
  void validate() const;
};

// u = u1 + u2 with u1 = φ - A x* - W σ (σ chosen by u1_regressor), u2 = -k Pc⁻¹ sat(Δ*/δ)
// (or sign), x* = q*' + Λ q*, φ = q*'' + Λ q*'. Owns its identifier, which it feeds the torque
// actually applied.
template <int N>
class HybridControllerT final : public ControllerT<N>, public HasIdentifierT<N> {
 public:
  using typename ControllerT<N>::Vec;
  using typename ControllerT<N>::Sample;
  using typename ControllerT<N>::Output;
  using Mat = Matrix<N>;
  using Config = HybridConfigT<N>;
  explicit HybridControllerT(const Config& config = Config{});
  const DnnIdentifierT<N>& identifier() const noexcept override { return identifier_; }
  const Config& config() const noexcept { return config_; }
  const Mat& Pc() const noexcept { return Pc_; }

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;
  // q̄ is recorded even on a fault tick, so that what is logged is what was measured
  void record_measurement(const Vec& q, const Vec& qd) noexcept override;
  // the identifier learns from the torque actually applied, u = τ (valid ticks only)
  void torque_applied(const Vec& tau, double dt, Status& status) noexcept override;
  void reset_law() noexcept override { identifier_.reset(); }

 private:
  Config config_;
  DnnIdentifierT<N> identifier_;
  Mat Pc_;
  Mat k_Pc_inv_;  // k Pc⁻¹
  // step_into()'s workspace, sized at construction
  Vec x_star_, phi_, switching_, neural_;
};

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/controllers.cpp.
#define NEUROCORE_CONTROLLERS_TEMPLATES(X) \
  X(struct, SafetyConfigT, SafetyConfig)   \
  X(class, SafetyGuardT, SafetyGuard)      \
  X(alias, ControlOutputT, ControlOutput)  \
  X(class, ControllerT, Controller)        \
  X(alias, HasIdentifierT, HasIdentifier)  \
  X(struct, PDConfigT, PDConfig)           \
  X(class, PDControllerT, PDController)    \
  X(struct, HybridConfigT, HybridConfig)   \
  X(class, HybridControllerT, HybridController)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_CONTROLLERS_TEMPLATES)

}  // namespace neurocore
