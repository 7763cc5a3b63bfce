// VectorEnvT (neurocore/vector_env.hpp), the environments' closed loop: with a base controller
// and a zero action each copy runs what simulate() runs from the same seed, noise and
// disturbance included, bit for bit; copies do not share their random sources; a step (and an
// autoreset between steps) allocates nothing; a NaN action never reaches the plant; a divergence
// ends the episode on the last state inside; configurations it cannot run are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/neurocore.hpp"
#include "neurocore/vector_env.hpp"
#include "test_plants.hpp"

namespace {

using namespace neurocore;
using nc_test::CountAllocations;
using nc_test::DecoupledJoints;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The options of an environment of n joints: limits of `limit`, the tracking error only.
EnvConfig env_config(Eigen::Index n, int control_ticks, std::int64_t max_steps, double limit) {
  EnvConfig env;
  env.control_ticks = control_ticks;
  env.max_steps = max_steps;
  env.torque_limit = Eigen::VectorXd::Constant(n, limit);
  env.tracking_weight = Eigen::VectorXd::Ones(n);
  env.velocity_weight = Eigen::VectorXd::Zero(n);
  env.torque_weight = 0.0;
  return env;
}

// The paper's two-joint run with every random part of SimConfig on: measurement noise, a sine,
// a step and the band-limited random torque.
SimConfig noisy_config(int log_every, double duration) {
  SimConfig sim;
  sim.duration = duration;
  sim.log_every = log_every;
  sim.noise_std_q = Vector2(1e-3, 2e-3);
  sim.noise_std_qd = Vector2(1e-2, 1e-2);
  sim.disturbance.sine_amplitude = Vector2(0.5, 0.2);
  sim.disturbance.sine_frequency = Vector2(3.0, 5.0);
  sim.disturbance.step = Vector2(1.0, -0.5);
  sim.disturbance.step_time = duration / 2;
  sim.disturbance.random_std = Vector2(0.2, 0.1);
  return sim;
}

HybridConfig limited_hybrid(double limit) {
  HybridConfig config;
  config.safety.torque_limit = Vector2::Constant(limit);
  return config;
}

TEST(VectorEnv, ZeroActionWithABaseIsSimulateFromTheSameSeedBitForBit) {
  const double limit = 100.0;
  for (int ticks : {1, 10}) {
    const int steps = 200 / ticks;
    const double duration = steps * ticks * 1e-4;
    SimConfig sim = noisy_config(ticks, duration);
    const TwoLinkArm arm;
    const SinusoidReference reference = SinusoidReference::paper();
    // two copies of different seeds, stepped together, against two simulate() runs
    HybridController c0(limited_hybrid(limit)), c1(limited_hybrid(limit));
    TwoLinkArm p0, p1;
    VectorEnv env(sim, env_config(2, ticks, steps, limit),
                  {{&p0, &reference, &c0}, {&p1, &reference, &c1}});
    const std::uint64_t seeds[2] = {42, 43};
    ASSERT_TRUE(env.reset(0, sim.q0, sim.qd0, seeds[0]));
    ASSERT_TRUE(env.reset(1, sim.q0, sim.qd0, seeds[1]));
    std::vector<SimLog> logs;
    for (std::uint64_t seed : seeds) {
      SimConfig s = sim;
      s.seed = seed;
      HybridController c(limited_hybrid(limit));
      logs.push_back(simulate(s, arm, c, reference));
      ASSERT_EQ(logs.back().samples, steps);
    }
    std::vector<double> action(4, 0.0), obs(16), reward(2), t(2);
    bool terminated[2], truncated[2];
    std::uint8_t status[2];
    for (int j = 0; j + 1 < steps; ++j) {
      env.step(action.data(), nullptr,
               {obs.data(), reward.data(), terminated, truncated, status, t.data()});
      for (int i = 0; i < 2; ++i) {
        ASSERT_FALSE(terminated[i] || truncated[i]) << j;
        const SimLog& log = logs[i];
        for (int q = 0; q < 2; ++q) {  // simulate logs x(t_k) before tick k: row j + 1
          ASSERT_EQ(env.state(i).q[q], log.q[2 * (j + 1) + q]) << ticks << " " << j;
          ASSERT_EQ(env.state(i).qd[q], log.qd[2 * (j + 1) + q]) << ticks << " " << j;
          ASSERT_EQ(obs[8 * i + 4 + q], log.q_ref[2 * (j + 1) + q]);
        }
        ASSERT_EQ(t[i], log.t[j + 1]);
        // the reward is the tracking error of the true state, the observation the measurement
        const double e0 = log.q[2 * (j + 1)] - log.q_ref[2 * (j + 1)];
        const double e1 = log.q[2 * (j + 1) + 1] - log.q_ref[2 * (j + 1) + 1];
        ASSERT_EQ(reward[i], -(e0 * e0 + e1 * e1));
        ASSERT_NE(obs[8 * i], env.state(i).q[0]);
        ASSERT_LT(std::abs(obs[8 * i] - env.state(i).q[0]), 1e-2);
      }
    }
    // the two seeds ran two different noises (their runs are the two simulate() runs above)
    EXPECT_NE(env.state(0).q[0], env.state(1).q[0]);
    env.step(action.data(), nullptr,
             {obs.data(), reward.data(), terminated, truncated, status, t.data()});
    EXPECT_TRUE(truncated[0] && truncated[1] && !terminated[0] && !terminated[1]);
    EXPECT_TRUE(env.done(0) && env.done(1));
  }
}

TEST(VectorEnv, ADynamicCopyIsSimulateOfDynamicSize) {
  const Eigen::Index n = 3;
  SimConfigT<Dynamic> sim(n);
  sim.duration = 0.05;
  sim.log_every = 5;
  sim.qd0 = Eigen::VectorXd::Constant(n, 0.3);
  sim.noise_std_q = Eigen::VectorXd::Constant(n, 1e-3);
  sim.disturbance.random_std = Eigen::VectorXd::Constant(n, 0.1);
  sim.seed = 7;
  DecoupledJoints<Dynamic> plant(Eigen::VectorXd::Constant(n, 0.5),
                                 Eigen::VectorXd::Constant(n, 0.1));
  DecoupledJoints<Dynamic> plant2 = plant;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n), zeros = Eigen::VectorXd::Zero(n);
  const SinusoidReferenceT<Dynamic> reference(ones, ones, zeros, zeros);
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(n)}, pd2{PDConfigT<Dynamic>(n)};
  const SimLog log = simulate<Dynamic>(sim, plant, pd, reference);
  VectorEnvT<Dynamic> env(sim, env_config(n, 5, 100, 50.0), {{&plant2, &reference, &pd2}});
  ASSERT_TRUE(env.reset(0, sim.q0, sim.qd0, 7));
  std::vector<double> action(n, 0.0), obs(4 * n), reward(1), t(1);
  bool terminated, truncated;
  std::uint8_t status;
  for (std::int64_t j = 1; j < log.samples; ++j) {
    env.step(action.data(), nullptr,
             {obs.data(), reward.data(), &terminated, &truncated, &status, t.data()});
    for (Eigen::Index q = 0; q < n; ++q) ASSERT_EQ(env.state(0).q[q], log.q[n * j + q]) << j;
  }
}

TEST(VectorEnv, AStepAndAnAutoresetAllocateNothing) {
  // two joints (fixed size, the hybrid's identifier) and six (Dynamic), noise and disturbance on
  SimConfig sim = noisy_config(1, 1.0);
  const SinusoidReference reference = SinusoidReference::paper();
  HybridController c0(limited_hybrid(50.0)), c1(limited_hybrid(50.0));
  TwoLinkArm p0, p1;
  VectorEnv two(sim, env_config(2, 10, 5, 50.0),
                {{&p0, &reference, &c0}, {&p1, &reference, nullptr}});
  const Eigen::Index n = 6;
  SimConfigT<Dynamic> dsim(n);
  dsim.noise_std_qd = Eigen::VectorXd::Constant(n, 1e-2);
  dsim.disturbance.sine_amplitude = Eigen::VectorXd::Constant(n, 0.1);
  DecoupledJoints<Dynamic> d0(Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n));
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n), zeros = Eigen::VectorXd::Zero(n);
  const SinusoidReferenceT<Dynamic> dref(ones, ones, zeros, zeros);
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(n)};
  VectorEnvT<Dynamic> six(dsim, env_config(n, 10, 5, 50.0), {{&d0, &dref, &pd}});
  std::vector<double> action(2 * n, 0.1), obs(8 * n), reward(2), t(2);
  bool terminated[2], truncated[2], active[2] = {true, true};
  std::uint8_t status[2];
  const EnvStepOut out{obs.data(), reward.data(), terminated, truncated, status, t.data()};
  for (Eigen::Index i = 0; i < 2; ++i) two.reset(i, sim.q0, sim.qd0, 1);
  six.reset(0, zeros, zeros, 1);
  two.step(action.data(), nullptr, out);  // warm up
  six.step(action.data(), nullptr, out);
  std::int64_t allocations = 0;
  int resets = 0;
  {
    CountAllocations count;
    for (int k = 0; k < 40; ++k) {  // episodes of 5 steps: every copy autoresets 7 times
      for (Eigen::Index i = 0; i < 2; ++i) {
        active[i] = !two.done(i);
        if (two.done(i)) resets += two.reset(i, sim.q0, sim.qd0, static_cast<std::uint64_t>(k));
      }
      two.step(action.data(), active, out);
      if (six.done(0)) resets += six.reset(0, zeros, zeros, static_cast<std::uint64_t>(k));
      six.step(action.data(), nullptr, out);
    }
    allocations = count.stop().total();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GE(resets, 14);
  EXPECT_TRUE(std::isfinite(reward[0]));
}

TEST(VectorEnv, ANaNActionNeverReachesThePlant) {
  SimConfig sim;
  const SinusoidReference reference = SinusoidReference::paper();
  TwoLinkArm p0, p1;
  VectorEnv env(sim, env_config(2, 10, 100, 20.0),
                {{&p0, &reference, nullptr}, {&p1, &reference, nullptr}});
  env.reset(0, sim.q0, sim.qd0, 0);
  env.reset(1, sim.q0, sim.qd0, 0);
  // copy 0: (NaN, 0.5); copy 1: (0, 0.5): the NaN component is held at 0, the other is applied
  const double action[4] = {kNaN, 0.5, 0.0, 0.5};
  std::vector<double> obs(16), reward(2), t(2);
  bool terminated[2], truncated[2];
  std::uint8_t status[2];
  env.step(action, nullptr, {obs.data(), reward.data(), terminated, truncated, status, t.data()});
  EXPECT_TRUE(env.state(0).q.allFinite() && env.state(0).qd.allFinite());
  EXPECT_EQ(env.state(0).q, env.state(1).q);
  EXPECT_EQ(env.state(0).qd, env.state(1).qd);
  EXPECT_NE(env.state(0).qd, sim.qd0);  // it moved
  EXPECT_TRUE(std::isfinite(reward[0]));
}

TEST(VectorEnv, ADivergenceEndsTheEpisodeOnTheLastStateInside) {
  SimConfig sim;
  const SinusoidReference reference = SinusoidReference::paper();
  TwoLinkArm p0;
  EnvConfig config = env_config(2, 10, 1000, 1e9);  // 1e9 N m: q' passes 1e3 within ticks
  VectorEnv env(sim, config, {{&p0, &reference, nullptr}});
  env.reset(0, sim.q0, sim.qd0, 0);
  const double action[2] = {1.0, 1.0};
  std::vector<double> obs(8), reward(1), t(1);
  bool terminated = false, truncated = false;
  std::uint8_t status = 0;
  int steps = 0;
  while (!terminated && steps < 100) {
    env.step(action, nullptr,
             {obs.data(), reward.data(), &terminated, &truncated, &status, t.data()});
    ++steps;
    for (double v : obs) ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= config.state_bound);
  }
  EXPECT_TRUE(terminated && !truncated && env.done(0));
  EXPECT_TRUE(std::isfinite(reward[0]));
  EXPECT_LE(env.state(0).qd.cwiseAbs().maxCoeff(), config.state_bound);
  // the same ticks stepped here: the kept state is the last inside the box, and the time is
  // that state's (the tick that left the box is undone, its time with it)
  TwoLinkArm p1;
  ArmState x;
  x.q = sim.q0;
  x.qd = sim.qd0;
  const Eigen::Vector2d tau = Eigen::Vector2d::Constant(1e9);
  std::int64_t k = 0;
  for (;; ++k) {
    ArmState next = x;
    const Status s = p1.step(next, tau, sim.dt, sim.integrator);
    const double bound = config.state_bound;
    if (has(s, Status::plant_fault) ||
        !((next.q.array().abs() <= bound).all() && (next.qd.array().abs() <= bound).all()))
      break;
    x = next;
  }
  EXPECT_EQ(env.state(0).q, x.q);
  EXPECT_EQ(env.state(0).qd, x.qd);
  EXPECT_EQ(t[0], static_cast<double>(k) * sim.dt);
  // a done copy is not stepped: its state and time stay
  const ArmState last = env.state(0);
  env.step(action, nullptr,
           {obs.data(), reward.data(), &terminated, &truncated, &status, t.data()});
  EXPECT_EQ(env.state(0).q, last.q);
  EXPECT_FALSE(terminated || truncated);
  EXPECT_EQ(reward[0], 0.0);
}

TEST(VectorEnv, ResetRefusesABadStartAndReseedsTheNoise) {
  SimConfig sim = noisy_config(1, 1.0);
  const SinusoidReference reference = SinusoidReference::paper();
  TwoLinkArm p0;
  VectorEnv env(sim, env_config(2, 10, 100, 20.0), {{&p0, &reference, nullptr}});
  EXPECT_FALSE(env.reset(0, Vector2(kNaN, 0.0), sim.qd0, 0));
  EXPECT_FALSE(env.reset(1, sim.q0, sim.qd0, 0));  // no copy 1
  EXPECT_TRUE(env.done(0));
  auto first_obs = [&](std::uint64_t seed) {
    env.reset(0, sim.q0, sim.qd0, seed);
    std::vector<double> obs(8);
    env.observe(0, obs.data());
    return obs;
  };
  EXPECT_EQ(first_obs(5), first_obs(5));
  EXPECT_NE(first_obs(5), first_obs(6));
}

// A plant that steps by RK4 only, as a MujocoArm built with RK4 does: it refuses another
// method at configuration time (PlantT::check_integrator).
struct Rk4OnlyArm : TwoLinkArm {
  void check_integrator(Integrator method) const override {
    if (method != Integrator::rk4)
      throw ConfigError("SimConfig.integrator must be this plant's rk4");
  }
};

TEST(VectorEnv, AsksEachPlantAboutTheIntegratorAsSimulateDoes) {
  SimConfig sim;
  sim.integrator = Integrator::semi_implicit_euler;
  const SinusoidReference reference = SinusoidReference::paper();
  TwoLinkArm any;
  Rk4OnlyArm rk4_only;
  const EnvConfig env = env_config(2, 10, 100, 20.0);
  EXPECT_NO_THROW(VectorEnv(sim, env, {{&any, &reference, nullptr}}));
  EXPECT_THROW(VectorEnv(sim, env, {{&any, &reference, nullptr}, {&rk4_only, &reference, nullptr}}),
               ConfigError);
  sim.integrator = Integrator::rk4;
  EXPECT_NO_THROW(VectorEnv(sim, env, {{&rk4_only, &reference, nullptr}}));
}

TEST(VectorEnv, RefusesWhatItCannotRunByName) {
  const SinusoidReference reference = SinusoidReference::paper();
  TwoLinkArm p0;
  auto message = [&](SimConfig sim, EnvConfig env) -> std::string {
    try {
      VectorEnv v(sim, env, {{&p0, &reference, nullptr}});
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const SimConfig sim;
  const EnvConfig env = env_config(2, 10, 100, 20.0);
  SimConfig s = sim;
  s.control_every = 2;
  EXPECT_NE(message(s, env).find("SimConfig.control_every"), std::string::npos);
  s = sim;
  s.actuator_time_constant = 0.01;
  EXPECT_NE(message(s, env).find("SimConfig.actuator_time_constant"), std::string::npos);
  s = sim;
  s.torque_rate_limit.setConstant(100.0);
  EXPECT_NE(message(s, env).find("SimConfig.torque_rate_limit must be inf"), std::string::npos);
  s = sim;
  s.encoder_resolution = 1e-3;
  EXPECT_NE(message(s, env).find("SimConfig.encoder_resolution"), std::string::npos);
  EnvConfig e = env;
  e.torque_limit[1] = 0.0;
  EXPECT_NE(message(sim, e).find("EnvConfig.torque_limit"), std::string::npos);
  e = env;
  e.control_ticks = 0;
  EXPECT_NE(message(sim, e).find("EnvConfig.control_ticks"), std::string::npos);
  e = env;
  e.tracking_weight[0] = -1.0;
  EXPECT_NE(message(sim, e).find("EnvConfig.tracking_weight"), std::string::npos);
  e = env;
  e.state_bound = 0.0;
  EXPECT_NE(message(sim, e).find("EnvConfig.state_bound"), std::string::npos);
  EXPECT_THROW(VectorEnv(sim, env, {}), ConfigError);
  EXPECT_THROW(VectorEnv(sim, env, {{&p0, nullptr, nullptr}}), ConfigError);
}

}  // namespace
