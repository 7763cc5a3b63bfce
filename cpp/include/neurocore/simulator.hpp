// Closed-loop simulator: plant, controller and reference at a fixed step, torque held over the
// step (zero-order hold), every log_every-th tick recorded into buffers sized before the loop.
// Optionally (SimConfigT, all off by default) a slower control period, a lagging and
// rate-limited actuator, and an encoder's quantized angle with a difference-quotient velocity.
// For N joints over any PlantT<N> (TwoLinkArm, RobotArm, a user's plant); the names without T
// are the paper's two joints (SimConfig = SimConfigT<2>).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "neurocore/controllers.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/two_link_arm.hpp"

namespace neurocore {

// External torque on the joints, the sum of every part (each off at zero):
//   d(t) = constant + sine_amplitude ∘ sin(sine_frequency t) + [t ≥ step_time] step
//          + band-limited Gaussian noise (first-order, corner random_bandwidth, std random_std)
// For Dynamic construct with the joint count, DisturbanceT<Dynamic>(n); every vector is then
// sized n (zeros, sine_frequency ones).
template <int N>
struct DisturbanceT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  DisturbanceT() : DisturbanceT(N == Dynamic ? 0 : N) {}
  explicit DisturbanceT(Eigen::Index n);  // for fixed N, n must be N

  Vec constant;                    // [N m]
  Vec sine_amplitude;              // [N m]
  Vec sine_frequency;              // [rad/s]; 1
  Vec step;                        // [N m], applied from step_time on
  double step_time = 0.0;          // [s]
  Vec random_std;                  // stationary standard deviation [N m]
  double random_bandwidth = 10.0;  // corner frequency [Hz]

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("constant", &DisturbanceT::constant, "constant torque, (n,) [N m]"),
        field("sine_amplitude", &DisturbanceT::sine_amplitude,
              "amplitude of the sine torque sine_amplitude_i sin(sine_frequency_i t), (n,) [N m]"),
        field("sine_frequency", &DisturbanceT::sine_frequency,
              "angular frequency ω_i of the sine torque sin(ω_i t), in rad/s, not Hz (ω = 2π f), "
              "(n,) [rad/s]"),
        field("step", &DisturbanceT::step, "step torque, applied from step_time on, (n,) [N m]"),
        field("step_time", &DisturbanceT::step_time, "time the step torque starts [s]"),
        field("random_std", &DisturbanceT::random_std,
              "stationary standard deviation of the band-limited Gaussian torque (first-order "
              "filtered white noise), 0 is off, (n,) [N m]"),
        field("random_bandwidth", &DisturbanceT::random_bandwidth,
              "corner frequency f_c of the random torque's first-order filter, in Hz, not rad/s "
              "(its correlation at a lag h is exp(-2π f_c h)) [Hz]"));
  }

  Eigen::Index joints() const noexcept { return N == Dynamic ? n_ : N; }
  void validate() const;  // throws ConfigError naming the field (sizes first)

 private:
  Eigen::Index n_;
};

// For fixed N the default constructor gives the defaults; for Dynamic construct with the joint
// count, SimConfigT<Dynamic>(n). q0 and qd0 default to the paper's (0, 0) and (3.14, 0.6) for
// N = 2, and to zeros for every other N.
template <int N>
struct SimConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  SimConfigT() : SimConfigT(N == Dynamic ? 0 : N) {}
  explicit SimConfigT(Eigen::Index n);  // for fixed N, n must be N

  double dt = 1e-4;        // control and integration step [s] (10 kHz)
  double duration = 20.0;  // simulated time [s]
  int log_every = 1;       // record every log_every-th tick
  Integrator integrator = Integrator::rk4;
  Vec q0;            // q(0) [rad]
  Vec qd0;           // q'(0) [rad/s]
  Vec noise_std_q;   // Gaussian measurement noise on q [rad]; 0
  Vec noise_std_qd;  // Gaussian measurement noise on q' [rad/s]; 0
  DisturbanceT<N> disturbance;
  std::uint64_t seed = 0;  // seeds the noise and the random disturbance
  // Real actuators and sensors (docs/theory.md section 9.2), each off by default:
  // the control period is control_every plant steps: the controller (and the observer) runs
  // on every control_every-th tick with dt = control_every · dt, its torque held between
  int control_every = 1;
  // T_a of the first-order torque lag τ_applied' = (τ_cmd - τ_applied) / T_a, integrated
  // exactly over each plant step [s]; 0: off (the plant receives the command)
  double actuator_time_constant = 0.0;
  // |τ_applied'| at most this, per joint [N m/s]; inf: off
  Vec torque_rate_limit;
  // the encoder's angle per count [rad]: the controller sees q rounded to a multiple of it and
  // q' = the difference of two such readings / the control period (0 on the first control
  // tick), not the true velocity; 0: off
  double encoder_resolution = 0.0;
  // The log is allocated before the loop: a run whose log would need more is refused, with the
  // bytes it needs and the log_every that would fit. 4 GiB by default.
  std::int64_t max_log_bytes = std::int64_t{4} << 30;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("dt", &SimConfigT::dt,
              "control and integration step, at most 1e-2 (1e-4: 10 kHz) [s]"),
        field("duration", &SimConfigT::duration, "simulated time [s]"),
        field("log_every", &SimConfigT::log_every, "record every log_every-th tick [ticks]"),
        field("integrator", &SimConfigT::integrator,
              "Integrator of the plant: rk4 (the default) or semi_implicit_euler; the torque is "
              "held over the step"),
        field("q0", &SimConfigT::q0, "q(0): initial joint angles, (n,) [rad]"),
        field("qd0", &SimConfigT::qd0, "q'(0): initial joint velocities, (n,) [rad/s]"),
        field("noise_std_q", &SimConfigT::noise_std_q,
              "standard deviation of the Gaussian measurement noise on q, white at the control "
              "rate, (n,) [rad]"),
        field("noise_std_qd", &SimConfigT::noise_std_qd,
              "standard deviation of the Gaussian measurement noise on q', (n,) [rad/s]"),
        field("disturbance", &SimConfigT::disturbance,
              "Disturbance: the external joint torque d(t) on the plant (the controller and "
              "identifier do not see it)"),
        field("seed", &SimConfigT::seed,
              "seeds the measurement noise and the random disturbance (an integer, dimensionless)"),
        field("max_log_bytes", &SimConfigT::max_log_bytes,
              "cap on the log, which is allocated before the loop: a run whose log needs more is "
              "refused (default 4 GiB) [bytes]"),
        field("control_every", &SimConfigT::control_every,
              "the control period in plant steps: the controller (and the observer) runs every "
              "control_every-th tick with dt = control_every dt, its torque held between (1: "
              "every tick) [ticks]"),
        field("actuator_time_constant", &SimConfigT::actuator_time_constant,
              "T_a of the first-order torque lag tau_applied' = (tau_cmd - tau_applied) / T_a, "
              "integrated exactly over each plant step, from rest (0: off) [s]"),
        field("torque_rate_limit", &SimConfigT::torque_rate_limit,
              "bound on abs(tau_applied') per joint, after the lag (inf: off), (n,) [N m/s]"),
        field("encoder_resolution", &SimConfigT::encoder_resolution,
              "angle per encoder count: the controller sees q rounded to a multiple of it and "
              "q' = the difference of two readings / the control period (0 on the first), not "
              "the true velocity (0: off) [rad]"));
  }

  static constexpr double kMaxDt = 1e-2;  // beyond this RK4 is unreliable on the stiff loop
  // One log sample of n joints: t and s, q, qd, q_ref, qd_ref, tau, u1, u2, xhat, qbar (n
  // each), W (n²) doubles and a status byte (193 bytes for the paper's two joints).
  static constexpr std::int64_t bytes_per_sample(Eigen::Index n) noexcept {
    return 8 * (2 + 9 * static_cast<std::int64_t>(n) + static_cast<std::int64_t>(n) * n) + 1;
  }

  Eigen::Index joints() const noexcept { return N == Dynamic ? n_ : N; }
  void validate() const;                      // throws ConfigError naming the field
  std::int64_t steps() const noexcept;        // round(duration / dt)
  std::int64_t log_samples() const noexcept;  // ceil(steps / log_every)
  // log_samples() · bytes_per_sample(joints()), saturating at INT64_MAX
  std::int64_t log_bytes() const noexcept;

 private:
  Eigen::Index n_;
};

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/simulator.cpp (simulate's
// too, NEUROCORE_SIMULATE_ below).
#define NEUROCORE_SIMULATOR_TEMPLATES(X) \
  X(struct, DisturbanceT, Disturbance)   \
  X(struct, SimConfigT, SimConfig)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_SIMULATOR_TEMPLATES)

// Every recorded tick k: the true state at t_k, the reference, and what the controller did over
// [t_k, t_k + dt] (tau is its command, held between control ticks; the plant receives the
// actuator's output, which equals it when the actuator options are off; status is the
// controller's last tick's with this tick's plant status). Vectors of the n = joints joints are
// row-major: q[n i + j] is joint j of sample i, W[n² i + n r + c] is W(r, c) of sample i.
struct SimLog {
  std::int64_t joints = 2;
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
  // per joint (joints entries), how often τ_i changed sign between ticks (zeros skipped), over
  // every tick: the switching frequency is sign_changes / duration
  std::vector<std::int64_t> sign_changes = std::vector<std::int64_t>(2, 0);
  double wall_seconds = 0;  // time spent in the loop
  // the run took a fixed-size loop, simulate<N> for N = joints (2, 6, 7: the counts of
  // NEUROCORE_FOR_EACH_JOINT_COUNT), not simulate<Dynamic>
  bool fixed_size = false;
};

namespace detail {
// Keeps a parameter out of template argument deduction (std::type_identity of C++20), so that
// simulate(config, plant, controller, reference, nullptr, &stop) deduces N from the others.
template <class T>
struct NonDeduced {
  using type = T;
};
}  // namespace detail

// Runs the loop over n = config.joints() joints. The joint counts of config, plant,
// controller, reference and observer must agree (ConfigError naming each part and its count
// otherwise). The controller and plant are used as given (not reset). observer, when given,
// is an identifier run beside the controller on the measurement and the applied torque (the
// paper's identification experiment under PD); x̂, W and q̄ are logged from the controller's
// own identifier if it has one (HasIdentifierT<N>), else from observer, else NaN. stop, when
// given, is read at the start of every tick (a relaxed atomic load, no allocation): raising
// it from any thread ends the run before the next tick, however long a tick takes, with
// SimLog::stopped set and the ticks so far kept. Every buffer the loop uses is allocated
// before it: a tick allocates nothing, Dynamic included.
template <int N>
SimLog simulate(const SimConfigT<N>& config, PlantT<N>& plant, ControllerT<N>& controller,
                const ReferenceT<N>& reference,
                typename detail::NonDeduced<DnnIdentifierT<N>>::type* observer = nullptr,
                const std::atomic<bool>* stop = nullptr);

// The paper's arm: the same loop, stepping the const arm directly (simulate never changes it).
SimLog simulate(const SimConfig& config, const TwoLinkArm& arm, Controller& controller,
                const Reference& reference, DnnIdentifier* observer = nullptr,
                const std::atomic<bool>* stop = nullptr);

// simulate<N> for every joint count: declared extern here (PREFIX extern template), defined in
// cpp/src/simulator.cpp (PREFIX template).
#define NEUROCORE_SIMULATE_(N, PREFIX, _)                                      \
  PREFIX SimLog simulate<N>(const SimConfigT<N>&, PlantT<N>&, ControllerT<N>&, \
                            const ReferenceT<N>&, DnnIdentifierT<N>*, const std::atomic<bool>*);
NEUROCORE_FOR_EACH_JOINT_COUNT_WITH(NEUROCORE_SIMULATE_, extern template, )

}  // namespace neurocore
