// Several copies of one closed loop, each advanced by one control period per call: the C++ side
// of neurocore.gym's Gymnasium environments (NeurocoreEnv is one copy, neurocore.gym.VectorEnv
// many, each step() one call for all of them).
//
// Each copy ticks as simulate() does (simulator.hpp), with a policy's torque a ∘ τmax held over
// the control period: per plant tick t_k = k dt,
//   q*(t_k) from the reference; the base controller, when there is one, on the measurement
//   (the true state, plus SimConfig's Gaussian noise when it has any), its torque plus the
//   policy's; the sum clipped to ±τmax (a non-finite component held at 0: never a NaN torque);
//   SimConfig's disturbance d(t_k) added; plant.step(x, τ + d, dt, SimConfig's integrator);
// the noise and the disturbance drawn from the simulator's own random source (one per copy,
// reseeded at every reset), in simulate()'s order, so that a copy with a zero action and a base
// controller runs what simulate() runs from the same seed. A plant fault, or abs(q_i) or
// abs(q'_i) beyond state_bound, ends the episode on the state before that tick (terminated);
// reaching max_steps ends it otherwise (truncated).
//
// Everything is checked and allocated at construction (ConfigError naming the field); reset()
// and step() are noexcept and allocate nothing (the base controllers' and plants' own ticks
// are the core's, which allocate nothing either).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "neurocore/controllers.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/simulator.hpp"

namespace neurocore {

// The options every copy shares (neurocore.gym.NeurocoreEnv's of the same names).
struct EnvConfig {
  int control_ticks = 10;           // plant ticks per step (10: a 1 kHz policy over a 10 kHz plant)
  std::int64_t max_steps = 1;       // steps per episode (truncated after them)
  Eigen::VectorXd torque_limit;     // τmax (n,), finite and > 0 [N m]
  Eigen::VectorXd tracking_weight;  // w_q (n,), >= 0
  Eigen::VectorXd velocity_weight;  // w_qd (n,), >= 0
  double torque_weight = 1e-3;      // w_tau >= 0
  double state_bound = 1e3;         // > 0 [rad, rad/s]

  void validate(Eigen::Index joints) const;  // throws ConfigError naming the field
};

// One copy's parts, not owned (they must outlive the VectorEnvT): its plant, its reference and
// its base controller (nullptr: the action is the torque itself).
template <int N>
struct EnvPartsT {
  PlantT<N>* plant = nullptr;
  const ReferenceT<N>* reference = nullptr;
  ControllerT<N>* controller = nullptr;
};

// Where step() writes, one entry (obs: one row of 4 n) per copy, in copy order.
struct EnvStepOut {
  double* obs;       // (q, q', q*, q*') at the step's end: the measurement and the reference
  double* reward;    // -(Σ w_q e² + Σ w_qd e'²) - w_tau mean over the ticks of Σ (τ/τmax)²
  bool* terminated;  // a fault or a state beyond state_bound
  bool* truncated;   // max_steps reached
  std::uint8_t* status;  // the Status bits of the step's ticks (controller | plant), OR-ed
  double* t;             // the copy's time at the step's end [s]
};

template <int N>
class VectorEnvT {
 public:
  using Vec = Vector<N>;
  // sim: dt, integrator, the noise and the disturbance (its seed is replaced by reset()'s);
  // control_every, the actuator and the encoder options are refused (ConfigError). Every
  // copy starts done: reset() each one before stepping it.
  VectorEnvT(const SimConfigT<N>& sim, const EnvConfig& env,
             const std::vector<EnvPartsT<N>>& parts);
  ~VectorEnvT();
  VectorEnvT(const VectorEnvT&) = delete;
  VectorEnvT& operator=(const VectorEnvT&) = delete;

  Eigen::Index size() const noexcept;
  Eigen::Index joints() const noexcept;
  const SimConfigT<N>& sim() const noexcept { return sim_; }
  const EnvConfig& env() const noexcept { return env_; }
  // Starts copy i's episode at (q0, q'0) at t = 0, its noise drawn from seed, its base
  // controller reset; false (nothing changed) for an i out of range or a start of the wrong
  // size or not finite.
  bool reset(Eigen::Index i, const Vec& q0, const Vec& qd0, std::uint64_t seed) noexcept;
  // Copy i's observation now, 4 n values into obs (nothing for an i out of range). Not const:
  // it samples the copy's reference into the copy's own workspace.
  void observe(Eigen::Index i, double* obs) noexcept;
  bool done(Eigen::Index i) const noexcept;
  // Copy i's true state (what the measurement is of); i in [0, size()).
  const ArmStateT<N>& state(Eigen::Index i) const noexcept;
  // Advances every copy i with active[i] (every copy when active is nullptr) that is not done
  // by control_ticks plant ticks under action row i (size() x n, row-major, in [-1, 1] times
  // τmax); writes every copy's entry of out: a copy not advanced gets its observation, reward
  // 0, no flags, status 0.
  void step(const double* action, const bool* active, const EnvStepOut& out) noexcept;

 private:
  struct Copy;  // one copy's state and workspace (vector_env.cpp)
  SimConfigT<N> sim_;
  EnvConfig env_;
  Vec limit_, w_q_, w_qd_;
  bool noisy_ = false, disturbed_ = false;
  std::vector<std::unique_ptr<Copy>> copies_;
};

using VectorEnv = VectorEnvT<2>;

// compiled for every joint count (types.hpp), as the closed loop is
NEUROCORE_INSTANTIATE(extern template class, VectorEnvT)

}  // namespace neurocore
