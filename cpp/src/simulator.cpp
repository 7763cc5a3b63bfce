#include "neurocore/simulator.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "check.hpp"
#include "sim_noise.hpp"

namespace neurocore {

template <int N>
DisturbanceT<N>::DisturbanceT(Eigen::Index n)
    : n_(detail::constructed_joints("Disturbance", N, n)) {
  constant = Vec::Zero(n);
  sine_amplitude = Vec::Zero(n);
  sine_frequency = Vec::Ones(n);
  step = Vec::Zero(n);
  random_std = Vec::Zero(n);
}

template <int N>
void DisturbanceT<N>::validate() const {
  const Eigen::Index n = joints();
  check::joint_count("Disturbance", n);
  check::vector_size("Disturbance.constant", constant.size(), n);
  check::vector_size("Disturbance.sine_amplitude", sine_amplitude.size(), n);
  check::vector_size("Disturbance.sine_frequency", sine_frequency.size(), n);
  check::vector_size("Disturbance.step", step.size(), n);
  check::vector_size("Disturbance.random_std", random_std.size(), n);
  check::finite("Disturbance.constant", constant);
  check::finite("Disturbance.sine_amplitude", sine_amplitude);
  check::finite("Disturbance.sine_frequency", sine_frequency);
  check::finite("Disturbance.step", step);
  check::finite("Disturbance.step_time", step_time);
  check::nonnegative("Disturbance.random_std", random_std);
  check::positive("Disturbance.random_bandwidth", random_bandwidth);
}

template <int N>
SimConfigT<N>::SimConfigT(Eigen::Index n)
    : disturbance(detail::constructed_joints("SimConfig", N, n)), n_(n) {
  q0 = Vec::Zero(n);
  qd0 = Vec::Zero(n);
  if constexpr (N == 2) qd0 << 3.14, 0.6;  // the paper's initial state
  noise_std_q = Vec::Zero(n);
  noise_std_qd = Vec::Zero(n);
  torque_rate_limit = Vec::Constant(n, std::numeric_limits<double>::infinity());
}

template <int N>
void SimConfigT<N>::validate() const {
  const Eigen::Index n = joints();
  check::joint_count("SimConfig", n);
  check::vector_size("SimConfig.q0", q0.size(), n);
  check::vector_size("SimConfig.qd0", qd0.size(), n);
  check::vector_size("SimConfig.noise_std_q", noise_std_q.size(), n);
  check::vector_size("SimConfig.noise_std_qd", noise_std_qd.size(), n);
  check::vector_size("SimConfig.torque_rate_limit", torque_rate_limit.size(), n);
  check::same_joints("SimConfig.disturbance", disturbance.joints(), n, "those of SimConfig");
  check::enum_value("SimConfig.integrator", integrator, {"rk4", "semi_implicit_euler"});
  check::positive("SimConfig.dt", dt);
  if (dt > kMaxDt)
    check::fail("SimConfig.dt", "at most " + check::format(kMaxDt) + " s for the integrator",
                check::format(dt));
  check::positive("SimConfig.duration", duration);
  if (log_every < 1) check::fail("SimConfig.log_every", "at least 1", std::to_string(log_every));
  if (duration / dt > 1e11)
    check::fail("SimConfig.duration", "at most 1e11 steps of dt", check::format(duration));
  if (steps() < 1)
    check::fail("SimConfig.duration", "at least one step dt", check::format(duration));
  const std::int64_t per_sample = bytes_per_sample(n);
  if (max_log_bytes < per_sample)
    check::fail("SimConfig.max_log_bytes",
                "at least one sample (" + std::to_string(per_sample) + " bytes)",
                std::to_string(max_log_bytes));
  const std::int64_t fits = max_log_bytes / per_sample;  // samples that fit
  if (log_samples() > fits) {
    check::fail("SimConfig.log_every",
                "large enough for the log to fit max_log_bytes = " + std::to_string(max_log_bytes) +
                    " (this run needs " + std::to_string(log_bytes()) + " bytes; log_every >= " +
                    std::to_string((steps() + fits - 1) / fits) + " fits)",
                std::to_string(log_every));
  }
  check::finite("SimConfig.q0", q0);
  check::finite("SimConfig.qd0", qd0);
  check::nonnegative("SimConfig.noise_std_q", noise_std_q);
  check::nonnegative("SimConfig.noise_std_qd", noise_std_qd);
  if (control_every < 1)
    check::fail("SimConfig.control_every", "at least 1", std::to_string(control_every));
  check::nonnegative("SimConfig.actuator_time_constant", actuator_time_constant);
  check::positive_or_inf("SimConfig.torque_rate_limit", torque_rate_limit);
  check::nonnegative("SimConfig.encoder_resolution", encoder_resolution);
  if (encoder_resolution > 0 && noise_std_qd.maxCoeff() > 0)
    check::fail("SimConfig.noise_std_qd",
                "zero when encoder_resolution > 0 (the velocity is then the encoder's difference "
                "quotient)",
                check::format(noise_std_qd));
  disturbance.validate();
}

template <int N>
std::int64_t SimConfigT<N>::steps() const noexcept {
  return static_cast<std::int64_t>(std::llround(duration / dt));
}

template <int N>
std::int64_t SimConfigT<N>::log_samples() const noexcept {
  return (steps() + log_every - 1) / log_every;
}

template <int N>
std::int64_t SimConfigT<N>::log_bytes() const noexcept {
  const std::int64_t per_sample = bytes_per_sample(joints());
  const std::int64_t samples = log_samples();
  // a thousand-joint run over 1e11 steps would overflow: report it as "more than any cap"
  if (samples > std::numeric_limits<std::int64_t>::max() / per_sample)
    return std::numeric_limits<std::int64_t>::max();
  return samples * per_sample;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Row `row` of an n-column buffer.
template <class V>
void put(std::vector<double>& buffer, std::int64_t row, const V& x) {
  const Eigen::Index n = x.size();
  for (Eigen::Index j = 0; j < n; ++j) buffer[n * row + j] = x[j];
}

void put_nan(std::vector<double>& buffer, std::int64_t row, Eigen::Index size) {
  for (Eigen::Index j = 0; j < size; ++j)
    buffer[size * row + j] = std::numeric_limits<double>::quiet_NaN();
}

// Throws ConfigError when the parts were built for different joint counts.
template <int N>
void check_joints(const SimConfigT<N>& config, Eigen::Index plant, const ControllerT<N>& controller,
                  const ReferenceT<N>& reference, const DnnIdentifierT<N>* observer) {
  const Eigen::Index n = config.joints();
  if (plant == n && controller.joints() == n && reference.joints() == n &&
      (!observer || observer->joints() == n))
    return;
  std::string message = "simulate: the joint counts disagree: SimConfig " + std::to_string(n) +
                        ", plant " + std::to_string(plant) + ", controller " +
                        std::to_string(controller.joints()) + ", reference " +
                        std::to_string(reference.joints());
  if (observer) message += ", observer " + std::to_string(observer->joints());
  throw ConfigError(message);
}

// The log's buffers of n values per sample, in one list for sizing them and for trimming them.
std::array<std::vector<double>*, 9> per_joint_buffers(SimLog& log) {
  return {&log.q,  &log.qd, &log.q_ref, &log.qd_ref, &log.tau,
          &log.u1, &log.u2, &log.xhat,  &log.qbar};
}

// The loop, for a plant seen as a PlantT<N> or (the paper's arm) as the concrete const
// TwoLinkArm, whose step is then a direct call.
template <int N, class Plant>
SimLog run(const SimConfigT<N>& config, Plant& plant, ControllerT<N>& controller,
           const ReferenceT<N>& reference, DnnIdentifierT<N>* observer,
           const std::atomic<bool>* stop) {
  using Vec = Vector<N>;
  config.validate();
  check_joints(config, plant.joints(), controller, reference, observer);
  plant.check_step(config.dt);
  plant.check_integrator(config.integrator);
  const Eigen::Index n = config.joints();
  const std::int64_t steps = config.steps(), rows = config.log_samples();
  SimLog log;
  log.joints = n;
  log.fixed_size = N != Dynamic;
  for (auto* v : {&log.t, &log.s}) v->assign(rows, 0.0);
  for (auto* v : per_joint_buffers(log)) v->assign(n * rows, 0.0);
  log.W.assign(n * n * rows, 0.0);
  log.status.assign(rows, 0);
  log.sign_changes.assign(n, 0);

  // x̂, W and q̄ all come from one identifier, so that Δ = x̂ - q̄ holds in the log
  const auto* owner = dynamic_cast<const HasIdentifierT<N>*>(&controller);
  const DnnIdentifierT<N>* logged = owner ? &owner->identifier() : observer;

  // the loop's workspace: sized here, so that no tick allocates (for Dynamic too)
  detail::Noise<N> noise(config);
  ArmStateT<N> x{config.q0, config.qd0};
  Vec q_meas = Vec::Zero(n), qd_meas = Vec::Zero(n);   // the measurement, when noisy
  Vec tau_applied = Vec::Zero(n), d_t = Vec::Zero(n);  // τ + d(t), when disturbed
  Vec last_tau = Vec::Zero(n);
  ReferenceSampleT<N> ref(n);
  ControlOutputT<N> out(n);
  std::vector<int> last_sign(n, 0);  // of the last non-zero τ_i
  std::int64_t row = 0;
  const auto start = std::chrono::steady_clock::now();
  // noise and disturbance that are off cost nothing per tick (and draw nothing either way)
  const bool noisy = config.noise_std_q.maxCoeff() > 0 || config.noise_std_qd.maxCoeff() > 0;
  const DisturbanceT<N>& d = config.disturbance;
  const bool disturbed = !d.constant.isZero(0) || !d.sine_amplitude.isZero(0) ||
                         !d.step.isZero(0) || d.random_std.maxCoeff() > 0;
  // the actuator and the sensor (SimConfig's options; off, the loop is the one before them)
  const int every = config.control_every;
  const double control_dt = static_cast<double>(every) * config.dt;  // dt itself for every = 1
  const bool lagging = config.actuator_time_constant > 0;
  const bool rate_limited = config.torque_rate_limit.minCoeff() < kInf;
  const bool actuated = lagging || rate_limited;
  // the lag's exact step: τ(t + dt) = τ_cmd + (τ(t) - τ_cmd) e^(-dt/T_a), τ_cmd held over it
  const double decay = lagging ? std::exp(-config.dt / config.actuator_time_constant) : 0.0;
  const Vec max_step = config.torque_rate_limit * config.dt;  // |Δτ| per plant step (inf: off)
  Vec actuator = Vec::Zero(n);                                // τ_applied, from rest
  const double resolution = config.encoder_resolution;
  const bool encoded = resolution > 0;
  Vec q_count = Vec::Zero(n), qd_count = Vec::Zero(n), q_count_last = Vec::Zero(n);
  const Vec& q_raw = noisy ? q_meas : x.q;      // what the encoder reads
  const Vec& q_in = encoded ? q_count : q_raw;  // what the controller measures
  const Vec& qd_in = encoded ? qd_count : noisy ? qd_meas : x.qd;
  const Vec& tau_out = actuated ? actuator : out.tau;     // what the actuator delivers
  const Vec& tau_in = disturbed ? tau_applied : tau_out;  // what the plant receives
  std::int64_t k = 0, until_record = 0;  // a countdown, not k % log_every: no division per tick
  int until_control = 0;                 // the same for control_every
  for (; k < steps; ++k) {
    // every tick: one relaxed load, and a stop waits for one tick however slow the plant is
    if (stop && stop->load(std::memory_order_relaxed)) {
      log.stopped = true;
      break;
    }
    const double t = static_cast<double>(k) * config.dt;
    const bool record = until_record == 0;
    until_record = record ? config.log_every - 1 : until_record - 1;
    const bool control = until_control == 0;
    until_control = control ? every - 1 : until_control - 1;
    if (control && noisy) {
      noise.add_gauss_into(x.q, config.noise_std_q, q_meas);
      noise.add_gauss_into(x.qd, config.noise_std_qd, qd_meas);
    }
    if (control && encoded) {
      for (Eigen::Index i = 0; i < n; ++i)
        q_count[i] = resolution * std::round(q_raw[i] / resolution);
      if (k == 0)
        qd_count.setZero();  // no reading before the first
      else
        qd_count = (q_count - q_count_last) / control_dt;
      q_count_last = q_count;
    }
    reference.sample_into(t, ref);
    if (record) {  // true state and identifier state at t_k, before this tick advances them
      put(log.q, row, x.q);
      put(log.qd, row, x.qd);
      if (logged) {
        put(log.xhat, row, logged->xhat());
        const auto& W = logged->W();
        double* w = &log.W[n * n * row];
        for (Eigen::Index r = 0; r < n; ++r)
          for (Eigen::Index c = 0; c < n; ++c) w[n * r + c] = W(r, c);
      } else {
        put_nan(log.xhat, row, n);
        put_nan(log.W, row, n * n);
      }
    }

    if (control) {  // between control ticks out (torque and status) is held
      controller.step_into(q_in, qd_in, ref, control_dt, out);
      if (observer) out.status |= observer->step(q_in, qd_in, out.tau, control_dt);
    }
    if (actuated) {  // the lag's exact step toward the held command, then the rate limit
      for (Eigen::Index i = 0; i < n; ++i) {
        const double target =
            lagging ? out.tau[i] + (actuator[i] - out.tau[i]) * decay : out.tau[i];
        actuator[i] += std::clamp(target - actuator[i], -max_step[i], max_step[i]);
      }
    }
    if (disturbed) {
      noise.disturbance_into(t, d_t);
      tau_applied = tau_out + d_t;
    }
    const Status plant_status = plant.step(x, tau_in, config.dt, config.integrator);
    const Status status = out.status | plant_status;

    if (k > 0) log.torque_variation += (out.tau - last_tau).cwiseAbs().sum();
    last_tau = out.tau;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int sign = (out.tau[i] > 0) - (out.tau[i] < 0);
      log.sign_changes[i] += sign != 0 && sign == -last_sign[i];
      if (sign != 0) last_sign[i] = sign;
    }
    for (int b = 0; b < kStatusFlagCount; ++b)
      log.flag_ticks[b] += has(status, static_cast<Status>(1u << b));
    if (record) {
      log.t[row] = t;
      put(log.q_ref, row, ref.q);
      put(log.qd_ref, row, ref.qd);
      put(log.tau, row, out.tau);
      put(log.u1, row, out.u1);
      put(log.u2, row, out.u2);
      if (logged)
        put(log.qbar, row, logged->qbar());
      else
        put_nan(log.qbar, row, n);
      log.s[row] = logged && logged->learning_active() ? 1.0 : 0.0;
      log.status[row] = static_cast<std::uint8_t>(status);
      ++row;
    }
    if (has(plant_status, Status::plant_fault)) {
      log.diverged = true;
      ++k;
      break;
    }
  }
  log.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log.ticks = k;
  log.samples = row;
  if (row < rows) {  // the run stopped early: drop the rows never written
    for (auto* v : {&log.t, &log.s}) v->resize(row);
    for (auto* v : per_joint_buffers(log)) v->resize(n * row);
    log.W.resize(n * n * row);
    log.status.resize(row);
  }
  return log;
}

}  // namespace

template <int N>
SimLog simulate(const SimConfigT<N>& config, PlantT<N>& plant, ControllerT<N>& controller,
                const ReferenceT<N>& reference,
                typename detail::NonDeduced<DnnIdentifierT<N>>::type* observer,
                const std::atomic<bool>* stop) {
  return run<N>(config, plant, controller, reference, observer, stop);
}

SimLog simulate(const SimConfig& config, const TwoLinkArm& arm, Controller& controller,
                const Reference& reference, DnnIdentifier* observer,
                const std::atomic<bool>* stop) {
  return run<2>(config, arm, controller, reference, observer, stop);
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_SIMULATOR_TEMPLATES)
NEUROCORE_FOR_EACH_JOINT_COUNT_WITH(NEUROCORE_SIMULATE_, template, )

}  // namespace neurocore
