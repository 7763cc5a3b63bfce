#include "neurocore/vector_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "check.hpp"
#include "sim_noise.hpp"

namespace neurocore {

void EnvConfig::validate(Eigen::Index n) const {
  if (control_ticks < 1)
    check::fail("EnvConfig.control_ticks", "at least 1", std::to_string(control_ticks));
  if (max_steps < 1) check::fail("EnvConfig.max_steps", "at least 1", std::to_string(max_steps));
  check::vector_size("EnvConfig.torque_limit", torque_limit.size(), n);
  check::vector_size("EnvConfig.tracking_weight", tracking_weight.size(), n);
  check::vector_size("EnvConfig.velocity_weight", velocity_weight.size(), n);
  check::finite("EnvConfig.torque_limit", torque_limit);
  check::positive("EnvConfig.torque_limit", torque_limit);
  check::finite("EnvConfig.tracking_weight", tracking_weight);
  check::nonnegative("EnvConfig.tracking_weight", tracking_weight);
  check::finite("EnvConfig.velocity_weight", velocity_weight);
  check::nonnegative("EnvConfig.velocity_weight", velocity_weight);
  check::finite("EnvConfig.torque_weight", torque_weight);
  check::nonnegative("EnvConfig.torque_weight", torque_weight);
  check::finite("EnvConfig.state_bound", state_bound);
  check::positive("EnvConfig.state_bound", state_bound);
}

template <int N>
struct VectorEnvT<N>::Copy {
  Copy(const SimConfigT<N>& sim, const EnvPartsT<N>& p)
      : parts(p),
        noise(sim),
        x{Vec::Zero(sim.joints()), Vec::Zero(sim.joints())},
        before(x),
        q_meas(Vec::Zero(sim.joints())),
        qd_meas(Vec::Zero(sim.joints())),
        action(Vec::Zero(sim.joints())),
        tau(Vec::Zero(sim.joints())),
        d_t(Vec::Zero(sim.joints())),
        tau_applied(Vec::Zero(sim.joints())),
        ref(sim.joints()),
        out(sim.joints()) {}

  EnvPartsT<N> parts;
  detail::Noise<N> noise;
  ArmStateT<N> x, before;
  Vec q_meas, qd_meas, action, tau, d_t, tau_applied;
  ReferenceSampleT<N> ref;
  ControlOutputT<N> out;
  std::int64_t tick = 0, steps = 0;
  bool done = true;
};

template <int N>
VectorEnvT<N>::VectorEnvT(const SimConfigT<N>& sim, const EnvConfig& env,
                          const std::vector<EnvPartsT<N>>& parts)
    : sim_(sim), env_(env) {
  sim_.validate();
  const Eigen::Index n = sim_.joints();
  env_.validate(n);
  if (sim_.control_every != 1)
    check::fail("SimConfig.control_every",
                "1 in an environment (its control period is control_ticks)",
                std::to_string(sim_.control_every));
  if (sim_.actuator_time_constant > 0)
    check::fail("SimConfig.actuator_time_constant", "0 in an environment (it models no actuator)",
                check::format(sim_.actuator_time_constant));
  if (sim_.torque_rate_limit.minCoeff() < std::numeric_limits<double>::infinity())
    check::fail("SimConfig.torque_rate_limit", "inf in an environment (it models no actuator)",
                check::format(sim_.torque_rate_limit.minCoeff()));
  if (sim_.encoder_resolution > 0)
    check::fail("SimConfig.encoder_resolution", "0 in an environment (it models no encoder)",
                check::format(sim_.encoder_resolution));
  if (parts.empty()) check::fail("VectorEnv.parts", "at least one copy", "none");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const EnvPartsT<N>& p = parts[i];
    const std::string at = "VectorEnv.parts[" + std::to_string(i) + "]";
    if (!p.plant || !p.reference) check::fail(at, "a plant and a reference", "a null pointer");
    check::same_joints(at + ".plant", p.plant->joints(), n, "those of SimConfig");
    check::same_joints(at + ".reference", p.reference->joints(), n, "those of SimConfig");
    if (p.controller)
      check::same_joints(at + ".controller", p.controller->joints(), n, "those of SimConfig");
    p.plant->check_step(sim_.dt);
    p.plant->check_integrator(sim_.integrator);  // a MujocoArm's is fixed when it is built
  }
  limit_ = env_.torque_limit;
  w_q_ = env_.tracking_weight;
  w_qd_ = env_.velocity_weight;
  // what simulate() tests, once: noise and disturbance that are off draw nothing
  noisy_ = sim_.noise_std_q.maxCoeff() > 0 || sim_.noise_std_qd.maxCoeff() > 0;
  const DisturbanceT<N>& d = sim_.disturbance;
  disturbed_ = !d.constant.isZero(0) || !d.sine_amplitude.isZero(0) || !d.step.isZero(0) ||
               d.random_std.maxCoeff() > 0;
  copies_.reserve(parts.size());
  for (const EnvPartsT<N>& p : parts) copies_.push_back(std::make_unique<Copy>(sim_, p));
}

template <int N>
VectorEnvT<N>::~VectorEnvT() = default;

template <int N>
Eigen::Index VectorEnvT<N>::size() const noexcept {
  return static_cast<Eigen::Index>(copies_.size());
}

template <int N>
Eigen::Index VectorEnvT<N>::joints() const noexcept {
  return sim_.joints();
}

template <int N>
bool VectorEnvT<N>::done(Eigen::Index i) const noexcept {
  return i < 0 || i >= size() || copies_[static_cast<std::size_t>(i)]->done;
}

template <int N>
const ArmStateT<N>& VectorEnvT<N>::state(Eigen::Index i) const noexcept {
  return copies_[static_cast<std::size_t>(i)]->x;
}

template <int N>
bool VectorEnvT<N>::reset(Eigen::Index i, const Vec& q0, const Vec& qd0,
                          std::uint64_t seed) noexcept {
  const Eigen::Index n = joints();
  if (i < 0 || i >= size() || q0.size() != n || qd0.size() != n || !q0.allFinite() ||
      !qd0.allFinite())
    return false;
  Copy& c = *copies_[static_cast<std::size_t>(i)];
  c.x.q = q0;
  c.x.qd = qd0;
  c.noise.reseed(seed);
  if (c.parts.controller) c.parts.controller->reset();
  c.tick = 0;
  c.steps = 0;
  c.done = false;
  if (noisy_) {  // the measurement of tick 0, drawn first as simulate() draws it
    c.noise.add_gauss_into(c.x.q, sim_.noise_std_q, c.q_meas);
    c.noise.add_gauss_into(c.x.qd, sim_.noise_std_qd, c.qd_meas);
  }
  return true;
}

template <int N>
void VectorEnvT<N>::observe(Eigen::Index i, double* obs) noexcept {
  if (i < 0 || i >= size()) return;
  Copy& c = *copies_[static_cast<std::size_t>(i)];
  const Eigen::Index n = joints();
  c.parts.reference->sample_into(static_cast<double>(c.tick) * sim_.dt, c.ref);
  const Vec& q = noisy_ ? c.q_meas : c.x.q;
  const Vec& qd = noisy_ ? c.qd_meas : c.x.qd;
  const double bound = env_.state_bound;
  for (Eigen::Index j = 0; j < n; ++j) {
    obs[j] = std::clamp(q[j], -bound, bound);
    obs[n + j] = std::clamp(qd[j], -bound, bound);
    obs[2 * n + j] = std::clamp(c.ref.q[j], -bound, bound);
    obs[3 * n + j] = std::clamp(c.ref.qd[j], -bound, bound);
  }
}

template <int N>
void VectorEnvT<N>::step(const double* action, const bool* active, const EnvStepOut& out) noexcept {
  const Eigen::Index n = joints();
  const double dt = sim_.dt, bound = env_.state_bound;
  // abs(v_i) <= bound for every i (false for a NaN)
  const auto inside = [bound](const Vec& v) { return (v.array().abs() <= bound).all(); };
  for (Eigen::Index i = 0; i < size(); ++i) {
    Copy& c = *copies_[static_cast<std::size_t>(i)];
    double* obs = out.obs + 4 * n * i;
    out.reward[i] = 0.0;
    out.terminated[i] = out.truncated[i] = false;
    out.status[i] = 0;
    out.t[i] = static_cast<double>(c.tick) * dt;
    if (c.done || (active && !active[i])) {
      observe(i, obs);
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j) c.action[j] = action[n * i + j] * limit_[j];  // [N m]
    double effort = 0.0;
    unsigned status = 0;
    bool diverged = false;
    std::int64_t ticks = 0;
    for (int k = 0; k < env_.control_ticks; ++k) {
      const double t = static_cast<double>(c.tick) * dt;
      if (c.parts.controller) {
        c.parts.reference->sample_into(t, c.ref);
        c.parts.controller->step_into(noisy_ ? c.q_meas : c.x.q, noisy_ ? c.qd_meas : c.x.qd, c.ref,
                                      dt, c.out);
        status |= static_cast<unsigned>(c.out.status);
        c.tau = c.out.tau + c.action;
      } else {
        c.tau = c.action;
      }
      for (Eigen::Index j = 0; j < n; ++j)  // the limits, and never a NaN torque
        c.tau[j] = std::isfinite(c.tau[j]) ? std::clamp(c.tau[j], -limit_[j], limit_[j]) : 0.0;
      if (disturbed_) {
        c.noise.disturbance_into(t, c.d_t);
        c.tau_applied = c.tau + c.d_t;
      }
      c.before.q = c.x.q;
      c.before.qd = c.x.qd;
      const Status plant =
          c.parts.plant->step(c.x, disturbed_ ? c.tau_applied : c.tau, dt, sim_.integrator);
      status |= static_cast<unsigned>(plant);
      if (has(plant, Status::plant_fault) || !inside(c.x.q) || !inside(c.x.qd)) {
        // a fault or a state beyond the bound: the episode ends on the last state inside, at
        // its time (the tick that left the box is undone, so it counts no effort either)
        c.x.q = c.before.q;
        c.x.qd = c.before.qd;
        diverged = true;
        break;
      }
      ++c.tick;
      ++ticks;
      effort += c.tau.cwiseQuotient(limit_).squaredNorm();
      if (noisy_) {  // the next tick's measurement, in simulate()'s order
        c.noise.add_gauss_into(c.x.q, sim_.noise_std_q, c.q_meas);
        c.noise.add_gauss_into(c.x.qd, sim_.noise_std_qd, c.qd_meas);
      }
    }
    ++c.steps;
    c.parts.reference->sample_into(static_cast<double>(c.tick) * dt, c.ref);
    const Vec& q = noisy_ ? c.q_meas : c.x.q;
    const Vec& qd = noisy_ ? c.qd_meas : c.x.qd;
    // the reference (or a measurement) beyond the box ends the episode too, observed clipped
    if (!inside(q) || !inside(qd) || !inside(c.ref.q) || !inside(c.ref.qd)) diverged = true;
    observe(i, obs);
    // the error of the true state (the measurement's without noise), both clipped as observed
    double tracking = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double e = std::clamp(c.x.q[j], -bound, bound) - obs[2 * n + j];
      const double ed = std::clamp(c.x.qd[j], -bound, bound) - obs[3 * n + j];
      tracking += w_q_[j] * e * e + w_qd_[j] * ed * ed;
    }
    // a step whose first tick left the box applied no tick: no effort (not 0 / 0)
    const double mean_effort = ticks > 0 ? effort / static_cast<double>(ticks) : 0.0;
    out.reward[i] = -(tracking + env_.torque_weight * mean_effort);
    out.terminated[i] = diverged;
    out.truncated[i] = !diverged && c.steps >= env_.max_steps;
    out.status[i] = static_cast<std::uint8_t>(status);
    out.t[i] = static_cast<double>(c.tick) * dt;
    c.done = out.terminated[i] || out.truncated[i];
  }
}

NEUROCORE_INSTANTIATE(template class, VectorEnvT)

}  // namespace neurocore
