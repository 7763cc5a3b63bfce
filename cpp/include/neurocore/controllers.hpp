// The PD baseline (paper eq. 36) and the hybrid neuro / sliding-mode controller (eqs. 26-35),
// SPEC section 3. step() is the per-tick call: noexcept, no allocation, status not exceptions.
#pragma once

#include <cstdint>
#include <limits>

#include "neurocore/dnn_identifier.hpp"
#include "neurocore/reference.hpp"

namespace neurocore {

enum class FaultTorque : std::uint8_t {
  hold_last,  // on a fault tick, repeat the last torque computed from valid data
  zero,       // on a fault tick, command zero torque
};

// What every controller does with bad measurements and torque limits.
struct SafetyConfig {
  // per-joint |τ_i| ≤ torque_limit_i; infinity turns the limit off
  Vector2 torque_limit = Vector2::Constant(std::numeric_limits<double>::infinity());
  // measurements with |q_i| or |q'_i|, and reference samples with |q*_i|, |q*'_i| or |q*''_i|,
  // above this are treated like NaN
  double measurement_bound = 1e3;
  FaultTorque fault_torque = FaultTorque::hold_last;
  // A fault must not hold a torque forever: after this many consecutive fault ticks (10 ms at
  // the paper's 10 kHz) the controller commands safe_torque and latches Status::fault_timeout.
  std::int64_t max_hold_ticks = 100;
  Vector2 safe_torque = Vector2::Zero();  // [N m], finite, within torque_limit
  // consecutive valid ticks that clear the latch; the last of them commands the normal torque
  std::int64_t recovery_ticks = 100;

  // owner prefixes the field names in errors ("HybridConfig" gives HybridConfig.safety.*)
  void validate(const char* owner = nullptr) const;
};

// The per-tick state behind SafetyConfig, shared by every controller: the fallback torque of
// a fault tick, the fault timeout and its latch, and the torque limits.
class SafetyGuard {
 public:
  explicit SafetyGuard(const SafetyConfig& config) noexcept : c_(config) {}
  // A fault tick: the fallback torque (hold_last / zero), or safe_torque once the faults have
  // lasted more than max_hold_ticks. Adds the status flags.
  Vector2 on_fault(Status& status) noexcept;
  // A tick with valid inputs and the torque the law computed: clipped to the limits, or
  // safe_torque while the timeout is latched. A non-finite torque is a fault tick
  // (identifier_fault).
  Vector2 on_valid(const Vector2& tau, Status& status) noexcept;
  void reset() noexcept;
  bool timed_out() const noexcept { return latched_; }

 private:
  Vector2 commit(const Vector2& tau) noexcept { return last_tau_ = tau; }

  SafetyConfig c_;
  Vector2 last_tau_ = Vector2::Zero();  // the last torque commanded
  std::int64_t fault_run_ = 0;          // consecutive fault ticks
  std::int64_t valid_run_ = 0;          // consecutive valid ticks while latched
  bool latched_ = false;
};

// What one tick produced, for the actuator and for logging.
struct ControlOutput {
  Vector2 tau = Vector2::Zero();         // torque to apply (after limits), always finite
  Vector2 u1 = Vector2::Zero();          // direct linearization term (hybrid)
  Vector2 u2 = Vector2::Zero();          // sliding-mode term (hybrid)
  Vector2 delta_star = Vector2::Zero();  // Δ* = q̄ - x* (hybrid)
  Status status = Status::ok;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // One control tick of length dt: measurement (q, q'), reference sample at the same time.
  virtual ControlOutput step(const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
                             double dt) noexcept = 0;
  virtual void reset() noexcept = 0;
};

// Implemented by controllers that own a DNN identifier, so that a simulator or a user's loop
// can log x̂, W and q̄ without the Controller interface knowing about identifiers.
class HasIdentifier {
 public:
  virtual ~HasIdentifier() = default;
  virtual const DnnIdentifier& identifier() const noexcept = 0;
};

struct PDConfig {
  double kp = 10.0;  // position gain of eq. (36)
  double kd = 5.0;   // velocity gain of eq. (36)
  SafetyConfig safety;

  void validate() const;
};

// τ = -kp (q - q*) - kd (q' - q*').
class PDController final : public Controller {
 public:
  explicit PDController(const PDConfig& config = PDConfig{});
  ControlOutput step(const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
                     double dt) noexcept override;
  void reset() noexcept override;
  const PDConfig& config() const noexcept { return config_; }

 private:
  PDConfig config_;
  SafetyGuard safety_;
};

enum class SwitchingLaw : std::uint8_t {
  boundary_layer,  // sat(Δ*/δ), eq. (35): continuous inside |Δ*_i| < δ
  sign,            // sign(Δ*), eq. (34): pure sliding mode, chatters
};

struct HybridConfig {
  IdentifierConfig identifier;  // the DNN of eq. (5); its Λ and A are the controller's too
  double k = 10.0;              // k in eqs. (34)/(35); Theorem 2 needs k > λmax(Pc) sup‖d‖
  double delta = 0.1;           // δ, boundary-layer width in eq. (35)
  Matrix2 Qc = Matrix2::Identity();  // Qc in Aᵀ Pc + Pc A = -Qc
  SwitchingLaw switching = SwitchingLaw::boundary_layer;
  bool learning = true;     // false: K̄ = 0, W stays at W(0)
  bool neural_term = true;  // false: u1 = φ - A x*, the sliding-mode compensator alone
  SafetyConfig safety;

  void validate() const;
};

// u = u1 + u2 with u1 = φ - A x* - W σ, u2 = -k Pc⁻¹ sat(Δ*/δ) (or sign), x* = q*' + Λ q*,
// φ = q*'' + Λ q*'. Owns its identifier, which it feeds the torque actually applied.
class HybridController final : public Controller, public HasIdentifier {
 public:
  explicit HybridController(const HybridConfig& config = HybridConfig{});
  ControlOutput step(const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
                     double dt) noexcept override;
  void reset() noexcept override;
  const DnnIdentifier& identifier() const noexcept override { return identifier_; }
  const HybridConfig& config() const noexcept { return config_; }
  const Matrix2& Pc() const noexcept { return Pc_; }

 private:
  HybridConfig config_;
  DnnIdentifier identifier_;
  Matrix2 Pc_;
  Matrix2 k_Pc_inv_;  // k Pc⁻¹
  SafetyGuard safety_;
};

}  // namespace neurocore
