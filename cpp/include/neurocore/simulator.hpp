// Closed-loop simulator: plant, controller and reference at a fixed step, torque held over the
// step (zero-order hold), every log_every-th tick recorded into buffers sized before the loop.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "neurocore/controllers.hpp"
#include "neurocore/two_link_arm.hpp"

namespace neurocore {

// External torque on the joints, the sum of every part (each off at zero):
//   d(t) = constant + sine_amplitude ∘ sin(sine_frequency t) + [t ≥ step_time] step
//          + band-limited Gaussian noise (first-order, corner random_bandwidth, std random_std)
struct Disturbance {
  Vector2 constant = Vector2::Zero();        // [N m]
  Vector2 sine_amplitude = Vector2::Zero();  // [N m]
  Vector2 sine_frequency = Vector2::Ones();  // [rad/s]
  Vector2 step = Vector2::Zero();            // [N m], applied from step_time on
  double step_time = 0.0;                    // [s]
  Vector2 random_std = Vector2::Zero();      // stationary standard deviation [N m]
  double random_bandwidth = 10.0;            // corner frequency [Hz]

  void validate() const;
};

struct SimConfig {
  double dt = 1e-4;        // control and integration step [s] (10 kHz)
  double duration = 20.0;  // simulated time [s]
  int log_every = 1;       // record every log_every-th tick
  Integrator integrator = Integrator::rk4;
  Vector2 q0{0.0, 0.0};                    // q(0) [rad]
  Vector2 qd0{3.14, 0.6};                  // q'(0) [rad/s]
  Vector2 noise_std_q = Vector2::Zero();   // Gaussian measurement noise on q [rad]
  Vector2 noise_std_qd = Vector2::Zero();  // Gaussian measurement noise on q' [rad/s]
  Disturbance disturbance;
  std::uint64_t seed = 0;  // seeds the noise and the random disturbance
  // The log is allocated before the loop: a run whose log would need more is refused, with the
  // bytes it needs and the log_every that would fit. 4 GiB by default.
  std::int64_t max_log_bytes = std::int64_t{4} << 30;

  static constexpr double kMaxDt = 1e-2;  // beyond this RK4 is unreliable on the stiff loop
  // t, s, q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar (2 each), W (4) doubles and a status byte
  static constexpr std::int64_t kLogBytesPerSample = 8 * (2 + 9 * 2 + 4) + 1;
  void validate() const;
  std::int64_t steps() const noexcept;        // round(duration / dt)
  std::int64_t log_samples() const noexcept;  // ceil(steps / log_every)
  std::int64_t log_bytes() const noexcept;    // log_samples() · kLogBytesPerSample
};

// Every recorded tick k: the true state at t_k, the reference, and what the controller did over
// [t_k, t_k + dt]. Vectors are row-major: q[2i + j] is joint j of sample i, W[4i + 2r + c].
struct SimLog {
  std::int64_t samples = 0;
  std::vector<double> t, q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar, W, s;
  std::vector<std::uint8_t> status;
  // how many ticks (not samples) carried each status flag, in bit order of Status
  std::array<std::int64_t, kStatusFlagCount> flag_ticks{};
  std::int64_t ticks = 0;  // ticks run (fewer than steps() when diverged or stopped)
  bool diverged = false;   // the plant state became non-finite; the run stopped there
  bool stopped = false;    // the stop flag was raised; the run stopped there
  // Σ_k Σ_i |τ_i(t_k) - τ_i(t_k-1)| over every tick, logged or not: the chattering measure
  double torque_variation = 0;
  // per joint, how often τ_i changed sign between ticks (zeros skipped), over every tick: the
  // switching frequency is sign_changes / duration
  std::array<std::int64_t, 2> sign_changes{};
  double wall_seconds = 0;  // time spent in the loop
};

// Runs the loop. The controller is used as given (not reset). observer, when given, is an
// identifier run beside the controller on q̄ and the applied torque (the paper's
// identification experiment under PD); x̂, W and q̄ are logged from the controller's own
// identifier if it has one (HasIdentifier), else from observer, else NaN. stop, when given, is
// read every kStopCheckTicks ticks (a relaxed atomic load, no allocation): raising it from any
// thread ends the run there with SimLog::stopped set and the ticks so far kept.
constexpr std::int64_t kStopCheckTicks = 4096;
SimLog simulate(const SimConfig& config, const TwoLinkArm& arm, Controller& controller,
                const Reference& reference, DnnIdentifier* observer = nullptr,
                const std::atomic<bool>* stop = nullptr);

}  // namespace neurocore
