// The simulator's real actuators and sensors (SimConfigT: control_every, actuator_time_constant,
// torque_rate_limit, encoder_resolution), each against an independent derivation: the lag's
// step response 1 - exp(-t/T_a), the rate limit's bound on |Δτ|/dt, the torque held between
// control ticks, the encoder's counts and difference quotient; every option validated by name;
// off by default, and at their off values the run is the one without them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "neurocore/neurocore.hpp"
#include "test_plants.hpp"

namespace {

using namespace neurocore;
using nc_test::DecoupledJoints;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Steps another plant and records the torque of every step and the state before it.
template <int N>
class RecordingPlant final : public PlantT<N> {
 public:
  explicit RecordingPlant(PlantT<N>& inner) : inner_(inner) {}
  Eigen::Index joints() const noexcept override { return inner_.joints(); }
  Status step(ArmStateT<N>& x, const Vector<N>& tau, double dt,
              Integrator method) noexcept override {
    tau_.push_back(tau);  // a test plant: allocation is fine here
    q_.push_back(x.q);
    return inner_.step(x, tau, dt, method);
  }
  std::vector<Vector<N>> tau_, q_;

 private:
  PlantT<N>& inner_;
};

// A controller whose law a test gives as a function of its call count and inputs; it records
// what it was given.
template <int N>
class ScriptedController final : public ControllerT<N> {
 public:
  using Vec = Vector<N>;
  using Law = std::function<Vec(std::int64_t call, const Vec& q, const Vec& qd)>;
  ScriptedController(Eigen::Index n, Law law, const SafetyConfigT<N>& safety)
      : ControllerT<N>(safety), law_(std::move(law)) {
    (void)n;
  }
  std::vector<Vec> q_, qd_;
  std::vector<double> dt_;

 protected:
  void law_into(const Vec& q, const Vec& qd, const ReferenceSampleT<N>&, double dt,
                ControlOutputT<N>& out) noexcept override {
    out.tau = law_(static_cast<std::int64_t>(dt_.size()), q, qd);
    q_.push_back(q);
    qd_.push_back(qd);
    dt_.push_back(dt);
  }

 private:
  Law law_;
};

SafetyConfigT<2> no_limits() {
  return SafetyConfigT<2>(2);
}

DecoupledJoints<2> two_joints() {
  return {Vector2(1.0, 2.0), Vector2(0.3, 0.1)};
}

const SinusoidReference kRef = SinusoidReference::paper();

// --- the torque lag: the exact response to a step ----------------------------------------------

TEST(Actuators, TheLagsStepResponseIsOneMinusExpAtTheSamples) {
  const double T_a = 1 / (2 * M_PI * 200.0);  // a 200 Hz current loop
  SimConfig c;
  c.duration = 0.01;  // 100 steps, 12.6 T_a
  c.actuator_time_constant = T_a;
  DecoupledJoints<2> inner = two_joints();
  RecordingPlant<2> plant(inner);
  // a torque step at t = 0 from the actuator at rest: (1, -3) N m
  ScriptedController<2> step(
      2, [](std::int64_t, const Vector2&, const Vector2&) { return Vector2(1.0, -3.0); },
      no_limits());
  const SimLog log = simulate(c, plant, step, kRef);
  ASSERT_EQ(plant.tau_.size(), 100u);
  // the plant's step k holds the lag's exact value at its end, t_{k+1} = (k + 1) dt
  for (std::size_t k = 0; k < plant.tau_.size(); ++k) {
    const double expected = 1 - std::exp(-static_cast<double>(k + 1) * c.dt / T_a);
    EXPECT_NEAR(plant.tau_[k][0], expected, 1e-13) << k;
    EXPECT_NEAR(plant.tau_[k][1], -3 * expected, 3e-13) << k;
  }
  // the log keeps the command (held by the controller), not the actuator's output
  EXPECT_EQ(log.tau[0], 1.0);
  EXPECT_EQ(log.tau[1], -3.0);
}

// --- the rate limit: |Δτ| per step at most r dt ----------------------------------------------

TEST(Actuators, TheRateLimitBoundsTheTorquesSlopeAndReachesTheCommand) {
  SimConfig c;
  c.duration = 0.2;                              // 2000 steps
  c.torque_rate_limit = Vector2(1000.0, 250.0);  // [N m/s]: 0.1 and 0.025 N m a step
  DecoupledJoints<2> inner = two_joints();
  RecordingPlant<2> plant(inner);
  // a square wave of ±10 N m, switching every 500 ticks
  ScriptedController<2> square(
      2,
      [](std::int64_t k, const Vector2&, const Vector2&) {
        const double v = (k / 500) % 2 == 0 ? 10.0 : -10.0;
        return Vector2(v, v);
      },
      no_limits());
  simulate(c, plant, square, kRef);
  double largest[2] = {0, 0};
  Vector2 last = Vector2::Zero();  // from rest
  for (const Vector2& tau : plant.tau_) {
    for (int j = 0; j < 2; ++j) {
      const double slope = std::abs(tau[j] - last[j]) / c.dt;
      EXPECT_LE(slope, c.torque_rate_limit[j] * (1 + 1e-12));
      largest[j] = std::max(largest[j], slope);
    }
    last = tau;
  }
  // the bound is met, not just respected: the slope is the limit while the torque slews
  EXPECT_NEAR(largest[0], 1000.0, 1e-6);
  EXPECT_NEAR(largest[1], 250.0, 1e-6);
  // joint 1 slews 20 N m in 200 steps and then holds the command; joint 2 needs 800 steps
  // and never gets there within a 500-tick half period
  EXPECT_EQ(plant.tau_[499][0], 10.0);
  EXPECT_NEAR(plant.tau_[699][0], -10.0, 1e-12);
  EXPECT_NEAR(plant.tau_[399][1], 10.0, 1e-12);  // 400 steps of 0.025 from 0
  EXPECT_NEAR(plant.tau_[999][1], 10.0 - 500 * 0.025, 1e-9);
}

TEST(Actuators, LagAndRateLimitTogetherKeepBoth) {
  const double T_a = 1e-3;
  SimConfig c;
  c.duration = 0.05;
  c.actuator_time_constant = T_a;
  c.torque_rate_limit = Vector2(2000.0, kInf);  // the second joint: the lag alone
  DecoupledJoints<2> inner = two_joints();
  RecordingPlant<2> plant(inner);
  ScriptedController<2> step(
      2, [](std::int64_t, const Vector2&, const Vector2&) { return Vector2(5.0, 5.0); },
      no_limits());
  simulate(c, plant, step, kRef);
  Vector2 last = Vector2::Zero();
  for (std::size_t k = 0; k < plant.tau_.size(); ++k) {
    const Vector2& tau = plant.tau_[k];
    EXPECT_LE(std::abs(tau[0] - last[0]) / c.dt, 2000.0 * (1 + 1e-12)) << k;
    // the lag alone slews faster than the limit at first (5 / T_a = 5000 N m/s)...
    const double lag = 5 * (1 - std::exp(-static_cast<double>(k + 1) * c.dt / T_a));
    EXPECT_NEAR(tau[1], lag, 1e-13) << k;
    // ...so the limited joint lags it, and never passes it
    EXPECT_LE(tau[0], tau[1] + 1e-12) << k;
    last = tau;
  }
  EXPECT_NEAR(plant.tau_[0][0], 2000.0 * c.dt, 1e-12);  // limited on the first step
  EXPECT_NEAR(plant.tau_.back()[0], 5.0, 1e-6);         // and at the command in the end
}

// --- the control period: the torque held between control ticks -------------------------------

TEST(Actuators, TheControllerRunsEveryKthTickAndItsTorqueIsHeld) {
  SimConfig c;
  c.duration = 0.0103;  // 103 ticks: 11 control ticks of 10, the last one cut short
  c.control_every = 10;
  c.log_every = 1;
  DecoupledJoints<2> inner = two_joints();
  RecordingPlant<2> plant(inner);
  ScriptedController<2> counting(
      2,
      [](std::int64_t k, const Vector2&, const Vector2&) {
        return Vector2(static_cast<double>(k) + 1, -2.0 * static_cast<double>(k));
      },
      no_limits());
  const SimLog log = simulate(c, plant, counting, kRef);
  ASSERT_EQ(plant.tau_.size(), 103u);
  ASSERT_EQ(counting.dt_.size(), 11u);                      // ticks 0, 10, ..., 100
  for (double dt : counting.dt_) EXPECT_EQ(dt, 10 * c.dt);  // the control period
  for (std::size_t k = 0; k < plant.tau_.size(); ++k) {
    const double call = static_cast<double>(k / 10);  // the last control tick at or before k
    EXPECT_EQ(plant.tau_[k], Vector2(call + 1, -2 * call)) << k;
    EXPECT_EQ(log.tau[2 * k], call + 1) << k;  // the log holds it too
    // the controller measured the state of its own tick
    if (k % 10 == 0) EXPECT_EQ(counting.q_[k / 10], plant.q_[k]) << k;
  }
  // the status of a held tick is the controller's last (here ok)
  for (std::uint8_t s : log.status) EXPECT_EQ(s, 0);
}

TEST(Actuators, HeldTicksCarryTheLastControlTicksFlags) {
  SimConfig c;
  c.duration = 0.003;  // 30 ticks, 3 control ticks
  c.control_every = 10;
  SafetyConfigT<2> safety = no_limits();
  safety.torque_limit = Vector2(1.0, 1.0);
  DecoupledJoints<2> inner = two_joints();
  // clipped on the second control tick only
  ScriptedController<2> law(
      2,
      [](std::int64_t k, const Vector2&, const Vector2&) {
        return Vector2(k == 1 ? 5.0 : 0.5, 0.0);
      },
      safety);
  const SimLog log = simulate(c, inner, law, kRef);
  EXPECT_EQ(log.flag_ticks[0], 10);  // torque_limited on ticks 10..19, the clipped torque held
  for (int k = 0; k < 30; ++k) EXPECT_EQ(log.status[k], k >= 10 && k < 20 ? 1 : 0) << k;
}

// --- the encoder: counts and the difference quotient ------------------------------------------

TEST(Actuators, TheEncodersAngleIsCountsAndItsVelocityTheDifferenceQuotient) {
  const double res = 2 * M_PI / 4096;  // a 12-bit encoder
  for (int every : {1, 4}) {
    SimConfig c;
    c.duration = 0.5;
    c.encoder_resolution = res;
    c.control_every = every;
    const double period = every * c.dt;
    TwoLinkArm arm;
    RecordingPlant<2> plant(arm);
    ScriptedController<2> pd_like(
        2,
        [&](std::int64_t, const Vector2& q, const Vector2& qd) {
          return Vector2(-10 * (q[0] - 0.3) - 5 * qd[0], -10 * (q[1] + 0.2) - 5 * qd[1]);
        },
        no_limits());
    simulate(c, plant, pd_like, kRef);
    const std::size_t calls = pd_like.q_.size();
    ASSERT_EQ(calls, static_cast<std::size_t>((c.steps() + every - 1) / every));
    std::int64_t distinct = 0;
    for (std::size_t m = 0; m < calls; ++m) {
      const Vector2& q = pd_like.q_[m];
      const Vector2& truth = plant.q_[m * every];
      for (int j = 0; j < 2; ++j) {
        // a whole number of counts, the one nearest the true angle
        const double counts = q[j] / res;
        EXPECT_NEAR(counts, std::round(counts), 1e-9 * (1 + std::abs(counts))) << m;
        EXPECT_LE(std::abs(q[j] - truth[j]), res / 2 * (1 + 1e-9)) << m;
      }
      // q' = (q_m - q_{m-1}) / the control period, 0 on the first control tick
      const Vector2 expected = m == 0 ? Vector2::Zero() : Vector2((q - pd_like.q_[m - 1]) / period);
      EXPECT_EQ(pd_like.qd_[m], expected) << m;
      distinct += m > 0 && pd_like.qd_[m] != pd_like.qd_[m - 1];
    }
    EXPECT_GT(distinct, 10);  // the arm moved through many counts
  }
}

TEST(Actuators, TheEncoderQuantizesTheNoisyAngle) {
  SimConfig c;
  c.duration = 0.05;
  c.encoder_resolution = 1e-3;
  c.noise_std_q = Vector2(1e-2, 0.0);  // ten counts of noise on joint 1
  DecoupledJoints<2> inner = two_joints();
  RecordingPlant<2> plant(inner);
  ScriptedController<2> zero(
      2, [](std::int64_t, const Vector2&, const Vector2&) { return Vector2(0.0, 0.0); },
      no_limits());
  simulate(c, plant, zero, kRef);
  double spread = 0;
  for (std::size_t m = 0; m < zero.q_.size(); ++m) {
    const double counts = zero.q_[m][0] / 1e-3;
    EXPECT_NEAR(counts, std::round(counts), 1e-9 * (1 + std::abs(counts)));
    spread = std::max(spread, std::abs(zero.q_[m][0] - plant.q_[m][0]));
  }
  EXPECT_GT(spread, 5e-3);  // the noise, not only the rounding, reached the reading
}

// --- validation: each option named with its bad value -----------------------------------------

std::string config_error(const SimConfig& c) {
  try {
    c.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Actuators, EveryOptionIsValidatedByName) {
  const auto with = [](auto set) {
    SimConfig c;
    set(c);
    return config_error(c);
  };
  for (int bad : {0, -1}) {
    const std::string e = with([&](SimConfig& c) { c.control_every = bad; });
    EXPECT_NE(e.find("SimConfig.control_every"), std::string::npos) << e;
    EXPECT_NE(e.find(std::to_string(bad)), std::string::npos) << e;
  }
  for (double bad : {-1e-3, kNaN, kInf}) {
    EXPECT_NE(with([&](SimConfig& c) {
                c.actuator_time_constant = bad;
              }).find("SimConfig.actuator_time_constant"),
              std::string::npos);
    EXPECT_NE(with([&](SimConfig& c) {
                c.encoder_resolution = bad;
              }).find("SimConfig.encoder_resolution"),
              std::string::npos);
  }
  for (double bad : {0.0, -5.0, kNaN}) {
    EXPECT_NE(with([&](SimConfig& c) {
                c.torque_rate_limit = Vector2(100.0, bad);
              }).find("SimConfig.torque_rate_limit"),
              std::string::npos);
  }
  SimConfigT<Dynamic> d(3);
  d.torque_rate_limit = VectorX::Constant(2, 1.0);
  try {
    d.validate();
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "SimConfig.torque_rate_limit: expected 3, got 2");
  }
  // the encoder's velocity is its difference quotient: velocity noise on top is refused
  const std::string e = with([](SimConfig& c) {
    c.encoder_resolution = 1e-3;
    c.noise_std_qd = Vector2(0.0, 1e-2);
  });
  EXPECT_NE(e.find("SimConfig.noise_std_qd"), std::string::npos) << e;
  EXPECT_NE(e.find("encoder_resolution"), std::string::npos) << e;
  // and the values that are fine
  EXPECT_EQ(with([](SimConfig& c) {
              c.control_every = 10;
              c.actuator_time_constant = 1e-3;
              c.torque_rate_limit = Vector2(1e4, kInf);
              c.encoder_resolution = 1e-4;
              c.noise_std_q = Vector2(1e-4, 1e-4);
            }),
            "");
}

// --- off by default ---------------------------------------------------------------------------

TEST(Actuators, OffByDefaultAndTheOffValuesAreTheRunWithoutThem) {
  const SimConfig c;
  EXPECT_EQ(c.control_every, 1);
  EXPECT_EQ(c.actuator_time_constant, 0.0);
  EXPECT_EQ(c.torque_rate_limit, Vector2(kInf, kInf));
  EXPECT_EQ(c.encoder_resolution, 0.0);
  EXPECT_EQ(SimConfigT<Dynamic>(5).torque_rate_limit, VectorX::Constant(5, kInf));
  // the paper's hybrid with the options set to their off values, one by one, is bit for bit
  // the default run (tests/cpp/test_simulator.cpp pins the default run's bits)
  SimConfig base;
  base.duration = 1.0;
  HybridController h0;
  const SimLog ref_log = simulate(base, TwoLinkArm{}, h0, kRef);
  SimConfig off = base;
  off.control_every = 1;
  off.actuator_time_constant = 0.0;
  off.torque_rate_limit = Vector2(kInf, kInf);
  off.encoder_resolution = 0.0;
  HybridController h1;
  const SimLog off_log = simulate(off, TwoLinkArm{}, h1, kRef);
  EXPECT_EQ(off_log.q, ref_log.q);
  EXPECT_EQ(off_log.tau, ref_log.tau);
  EXPECT_EQ(off_log.W, ref_log.W);
}

}  // namespace
