#include "neurocore/simulator.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "check.hpp"

namespace neurocore {

void Disturbance::validate() const {
  check::finite("Disturbance.constant", constant);
  check::finite("Disturbance.sine_amplitude", sine_amplitude);
  check::finite("Disturbance.sine_frequency", sine_frequency);
  check::finite("Disturbance.step", step);
  check::finite("Disturbance.step_time", step_time);
  check::nonnegative("Disturbance.random_std", random_std);
  check::positive("Disturbance.random_bandwidth", random_bandwidth);
}

void SimConfig::validate() const {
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
  if (max_log_bytes < kLogBytesPerSample)
    check::fail("SimConfig.max_log_bytes",
                "at least one sample (" + std::to_string(kLogBytesPerSample) + " bytes)",
                std::to_string(max_log_bytes));
  if (log_bytes() > max_log_bytes) {
    const std::int64_t fits = max_log_bytes / kLogBytesPerSample;  // samples that fit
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
  disturbance.validate();
}

std::int64_t SimConfig::steps() const noexcept {
  return static_cast<std::int64_t>(std::llround(duration / dt));
}

std::int64_t SimConfig::log_samples() const noexcept {
  return (steps() + log_every - 1) / log_every;
}

std::int64_t SimConfig::log_bytes() const noexcept {
  return log_samples() * kLogBytesPerSample;
}

namespace {

// Per-tick random sources, owned by one run so that a seed reproduces it.
class Noise {
 public:
  Noise(const SimConfig& c) : c_(c), rng_(c.seed) {
    decay_ = std::exp(-2 * M_PI * c.disturbance.random_bandwidth * c.dt);
    drive_ = std::sqrt(1 - decay_ * decay_);
    // parts that are off cost nothing per tick (the sine alone would be two libm calls)
    has_sine_ = c.disturbance.sine_amplitude.cwiseAbs().maxCoeff() > 0;
    has_random_ = c.disturbance.random_std.maxCoeff() > 0;
  }
  Vector2 gauss(const Vector2& std) {
    return {std[0] > 0 ? std[0] * normal_(rng_) : 0.0, std[1] > 0 ? std[1] * normal_(rng_) : 0.0};
  }
  // d(t_k); advances the band-limited part (a first-order Gauss-Markov process, exact
  // discretization, stationary standard deviation random_std).
  Vector2 disturbance(double t) {
    const Disturbance& d = c_.disturbance;
    Vector2 out = d.constant;
    if (has_sine_)
      out += d.sine_amplitude.cwiseProduct((d.sine_frequency * t).array().sin().matrix());
    if (t >= d.step_time) out += d.step;
    if (has_random_) {
      random_ = decay_ * random_ + drive_ * gauss(d.random_std);
      out += random_;
    }
    return out;
  }

 private:
  const SimConfig& c_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  double decay_, drive_;
  bool has_sine_, has_random_;
  Vector2 random_ = Vector2::Zero();
};

void put(std::vector<double>& v, std::int64_t row, const Vector2& x) {
  v[2 * row] = x[0];
  v[2 * row + 1] = x[1];
}

}  // namespace

SimLog simulate(const SimConfig& config, const TwoLinkArm& arm, Controller& controller,
                const Reference& reference, DnnIdentifier* observer,
                const std::atomic<bool>* stop) {
  config.validate();
  const std::int64_t steps = config.steps(), rows = config.log_samples();
  SimLog log;
  for (auto* v : {&log.t, &log.s}) v->assign(rows, 0.0);
  for (auto* v :
       {&log.q, &log.qd, &log.q_ref, &log.qd_ref, &log.tau, &log.u1, &log.u2, &log.xhat, &log.qbar})
    v->assign(2 * rows, 0.0);
  log.W.assign(4 * rows, 0.0);
  log.status.assign(rows, 0);

  // x̂, W and q̄ all come from one identifier, so that Δ = x̂ - q̄ holds in the log
  const auto* owner = dynamic_cast<const HasIdentifier*>(&controller);
  const DnnIdentifier* logged = owner ? &owner->identifier() : observer;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  Noise noise(config);
  ArmState x{config.q0, config.qd0};
  std::int64_t row = 0;
  Vector2 last_tau = Vector2::Zero();
  int last_sign[2] = {0, 0};  // of the last non-zero τ_i
  const auto start = std::chrono::steady_clock::now();
  // noise and disturbance that are off cost nothing per tick (and draw nothing either way)
  const bool noisy = config.noise_std_q.maxCoeff() > 0 || config.noise_std_qd.maxCoeff() > 0;
  const Disturbance& d = config.disturbance;
  const bool disturbed = d.constant != Vector2::Zero() || d.sine_amplitude != Vector2::Zero() ||
                         d.step != Vector2::Zero() || d.random_std.maxCoeff() > 0;
  std::int64_t k = 0, until_record = 0;  // a countdown, not k % log_every: no division per tick
  std::int64_t until_stop_check = 0;
  for (; k < steps; ++k) {
    if (stop && until_stop_check-- == 0) {
      if (stop->load(std::memory_order_relaxed)) {
        log.stopped = true;
        break;
      }
      until_stop_check = kStopCheckTicks - 1;
    }
    const double t = static_cast<double>(k) * config.dt;
    const bool record = until_record == 0;
    until_record = record ? config.log_every - 1 : until_record - 1;
    const Vector2 q_meas = noisy ? Vector2(x.q + noise.gauss(config.noise_std_q)) : x.q;
    const Vector2 qd_meas = noisy ? Vector2(x.qd + noise.gauss(config.noise_std_qd)) : x.qd;
    const ReferenceSample ref = reference.sample(t);
    if (record) {  // true state and identifier state at t_k, before this tick advances them
      put(log.q, row, x.q);
      put(log.qd, row, x.qd);
      put(log.xhat, row, logged ? logged->xhat() : Vector2(nan, nan));
      const Matrix2 W = logged ? logged->W() : Matrix2::Constant(nan);
      for (int i = 0; i < 4; ++i) log.W[4 * row + i] = W(i / 2, i % 2);
    }

    ControlOutput out = controller.step(q_meas, qd_meas, ref, config.dt);
    if (observer) out.status |= observer->step(q_meas, qd_meas, out.tau, config.dt);
    const Status plant = arm.step(x, disturbed ? Vector2(out.tau + noise.disturbance(t)) : out.tau,
                                  config.dt, config.integrator);
    out.status |= plant;

    if (k > 0) log.torque_variation += (out.tau - last_tau).cwiseAbs().sum();
    last_tau = out.tau;
    for (int i = 0; i < 2; ++i) {
      const int sign = (out.tau[i] > 0) - (out.tau[i] < 0);
      log.sign_changes[i] += sign != 0 && sign == -last_sign[i];
      if (sign != 0) last_sign[i] = sign;
    }
    for (int b = 0; b < kStatusFlagCount; ++b)
      log.flag_ticks[b] += has(out.status, static_cast<Status>(1u << b));
    if (record) {
      log.t[row] = t;
      put(log.q_ref, row, ref.q);
      put(log.qd_ref, row, ref.qd);
      put(log.tau, row, out.tau);
      put(log.u1, row, out.u1);
      put(log.u2, row, out.u2);
      put(log.qbar, row, logged ? logged->qbar() : Vector2(nan, nan));
      log.s[row] = logged && logged->learning_active() ? 1.0 : 0.0;
      log.status[row] = static_cast<std::uint8_t>(out.status);
      ++row;
    }
    if (has(plant, Status::plant_fault)) {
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
    for (auto* v : {&log.q, &log.qd, &log.q_ref, &log.qd_ref, &log.tau, &log.u1, &log.u2, &log.xhat,
                    &log.qbar})
      v->resize(2 * row);
    log.W.resize(4 * row);
    log.status.resize(row);
  }
  return log;
}

}  // namespace neurocore
