// PID + gravity compensation (pid_gravity.hpp): the law over several ticks against a re-statement
// of τ = -Kp e - Ki I - Kd e' + ĝ(q) with I = Σ e dt clamped, the conditional integration on a
// clipped tick, a fault tick, reset and copies, every config check, and no allocation per tick.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/neurocore.hpp"
#include "test_util.hpp"

namespace unevaluated_pid {
template <class T>
T& ref() noexcept;
}  // namespace unevaluated_pid

namespace {

using namespace neurocore;
using nc_test::expect_config_error;
using nc_test::kInf;
using nc_test::kNaN;
using unevaluated_pid::ref;

// A nominal model whose gravity is known in closed form: ĝ_i(q) = c_i sin(q_i) (a pendulum per
// joint); no inertia is needed by the law.
template <int N>
class SinGravity final : public NominalModelT<N> {
 public:
  using Vec = Vector<N>;
  using typename NominalModelT<N>::Regressor;
  explicit SinGravity(const Vec& c) : c_(c), theta_(c) {}
  std::unique_ptr<NominalModelT<N>> clone() const override {
    return std::make_unique<SinGravity>(*this);
  }
  Eigen::Index joints() const noexcept override { return c_.size(); }
  Eigen::Index parameter_count() const noexcept override { return theta_.size(); }
  const Eigen::VectorXd& parameters() const noexcept override { return theta_; }
  void gravity_into(const Vec& q, Vec& g) noexcept override {
    for (Eigen::Index i = 0; i < c_.size(); ++i) g[i] = c_[i] * std::sin(q[i]);
  }
  void inverse_dynamics_into(const Vec& q, const Vec&, const Vec&, const Vec&,
                             Vec& tau) noexcept override {
    gravity_into(q, tau);
  }
  void regressor_into(const Vec& q, const Vec&, const Vec&, const Vec&,
                      Regressor& Y) noexcept override {
    Y.setZero();
    for (Eigen::Index i = 0; i < c_.size(); ++i) Y(i, i) = std::sin(q[i]);
  }

 private:
  Vec c_;
  Eigen::VectorXd theta_;
};

static_assert(noexcept(ref<PIDGravityControllerT<2>>().step_into(ref<Vector2>(), ref<Vector2>(),
                                                                 ref<ReferenceSample>(), 0.0,
                                                                 ref<ControlOutput>())));
static_assert(noexcept(ref<PIDGravityControllerT<Dynamic>>().step_into(
    ref<Eigen::VectorXd>(), ref<Eigen::VectorXd>(), ref<ReferenceSampleT<Dynamic>>(), 0.0,
    ref<ControlOutputT<Dynamic>>())));

struct Tick {
  double q0, q1, qd0, qd1, r0, r1, rd0, rd1;
};

// The ticks of the law test: e = q - q* of both signs, growing on joint 0 so that its clamp
// bites after a few ticks.
const std::vector<Tick> kTicks = {
    {0.3, -0.2, 0.1, 0.4, 0.0, 0.1, 0.0, 0.2},  {0.5, -0.1, -0.2, 0.3, 0.1, 0.0, 0.1, 0.0},
    {0.9, 0.05, 0.0, -0.1, 0.2, 0.2, 0.0, 0.1}, {1.2, 0.4, 0.3, 0.0, 0.0, 0.1, -0.1, 0.0},
    {1.0, 0.2, -0.4, 0.2, 0.1, 0.3, 0.0, 0.0},  {0.7, -0.3, 0.2, -0.2, 0.0, -0.1, 0.1, -0.1},
};

TEST(PIDGravity, LawOverTicksWithTheIntegralAndItsClamp) {
  const double dt = 0.01;
  const double kp[2] = {12.0, 7.0}, ki[2] = {30.0, 4.0}, kd[2] = {2.0, 1.5};
  const double c[2] = {9.0, 3.5}, limit[2] = {0.02, kInf};  // joint 0 clamped, joint 1 not
  PIDGravityConfig config;
  config.kp << kp[0], kp[1];
  config.ki << ki[0], ki[1];
  config.kd << kd[0], kd[1];
  config.integral_limit << limit[0], limit[1];
  PIDGravityController pid(config, SinGravity<2>(Vector2(c[0], c[1])));
  double I[2] = {0.0, 0.0};  // the integral, re-stated
  bool clamped = false;
  for (const Tick& t : kTicks) {
    const double q[2] = {t.q0, t.q1}, qd[2] = {t.qd0, t.qd1}, r[2] = {t.r0, t.r1},
                 rd[2] = {t.rd0, t.rd1};
    ReferenceSample s;
    s.q << r[0], r[1];
    s.qd << rd[0], rd[1];
    s.qdd.setZero();
    const ControlOutput out = pid.step(Vector2(q[0], q[1]), Vector2(qd[0], qd[1]), s, dt);
    EXPECT_EQ(out.status, Status::ok);
    for (int i = 0; i < 2; ++i) {
      const double e = q[i] - r[i];
      const double tau =
          -kp[i] * e - ki[i] * I[i] - kd[i] * (qd[i] - rd[i]) + c[i] * std::sin(q[i]);
      EXPECT_NEAR(out.tau[i], tau, 1e-12) << "joint " << i;
      I[i] += e * dt;  // after the torque: the next tick's integral
      if (std::abs(I[i]) > limit[i]) {
        I[i] = std::copysign(limit[i], I[i]);
        clamped = true;
      }
      EXPECT_NEAR(pid.integral()[i], I[i], 1e-15) << "joint " << i;
    }
  }
  EXPECT_TRUE(clamped);  // the test reached the clamp
  EXPECT_DOUBLE_EQ(pid.integral()[0], 0.02);
}

TEST(PIDGravity, ClippedAndFaultTicksDoNotIntegrate) {
  PIDGravityConfig config;
  config.safety.torque_limit << 1.0, 1.0;
  PIDGravityController pid(config, SinGravity<2>(Vector2(0.0, 0.0)));
  ReferenceSample s;
  const Vector2 zero = Vector2::Zero();
  // a small error: torque -10 * 0.05 = -0.5 within the limit: integrates
  ControlOutput out = pid.step(Vector2(0.05, 0.0), zero, s, 0.1);
  EXPECT_EQ(out.status, Status::ok);
  EXPECT_NEAR(pid.integral()[0], 0.005, 1e-15);
  // a large error: -10 * 0.5 = -5 clipped to -1 (torque_limited): conditional integration skips
  out = pid.step(Vector2(0.5, 0.0), zero, s, 0.1);
  EXPECT_TRUE(has(out.status, Status::torque_limited));
  EXPECT_NEAR(pid.integral()[0], 0.005, 1e-15);
  // a fault tick (NaN measurement): the law does not run, nothing is integrated
  out = pid.step(Vector2(kNaN, 0.0), zero, s, 0.1);
  EXPECT_TRUE(has(out.status, Status::measurement_fault));
  EXPECT_NEAR(pid.integral()[0], 0.005, 1e-15);
  // a copy carries the integral and is independent afterwards; reset() clears it
  PIDGravityController copy = pid;
  pid.step(Vector2(0.05, 0.0), zero, s, 0.1);
  EXPECT_NEAR(pid.integral()[0], 0.010, 1e-15);
  EXPECT_NEAR(copy.integral()[0], 0.005, 1e-15);
  pid.reset();
  EXPECT_EQ(pid.integral(), Vector2::Zero());
  // after reset the torque is PD + gravity's again: no stored integral term
  out = pid.step(Vector2(0.05, 0.0), zero, s, 0.1);
  EXPECT_NEAR(out.tau[0], -10.0 * 0.05, 1e-15);
}

TEST(PIDGravity, RefusesBadConfigNamingTheField) {
  const SinGravity<2> model(Vector2(1.0, 1.0));
  const std::function<void(PIDGravityConfig&)> bad[] = {
      [](PIDGravityConfig& c) { c.kp[0] = -1.0; },
      [](PIDGravityConfig& c) { c.ki[1] = kNaN; },
      [](PIDGravityConfig& c) { c.ki[0] = kInf; },
      [](PIDGravityConfig& c) { c.kd[0] = -0.1; },
      [](PIDGravityConfig& c) { c.integral_limit[0] = 0.0; },
      [](PIDGravityConfig& c) { c.integral_limit[1] = kNaN; },
      [](PIDGravityConfig& c) { c.integral_limit[1] = -kInf; }};
  const char* names[] = {"PIDGravityConfig.kp",
                         "PIDGravityConfig.ki",
                         "PIDGravityConfig.ki",
                         "PIDGravityConfig.kd",
                         "PIDGravityConfig.integral_limit",
                         "PIDGravityConfig.integral_limit",
                         "PIDGravityConfig.integral_limit"};
  for (int k = 0; k < 7; ++k) {
    PIDGravityConfig c;
    bad[k](c);
    expect_config_error([&] { PIDGravityController(c, model); }, names[k]);
  }
  PIDGravityConfigT<Dynamic> sized(3);
  sized.integral_limit = Eigen::VectorXd::Ones(2);
  expect_config_error([&] { sized.validate(); }, "PIDGravityConfig.integral_limit");
  sized = PIDGravityConfigT<Dynamic>(3);
  sized.ki = Eigen::VectorXd::Ones(4);
  expect_config_error([&] { sized.validate(); }, "PIDGravityConfig.ki");
  const SinGravity<Dynamic> model2(Eigen::VectorXd::Ones(2));
  expect_config_error(
      [&] { PIDGravityControllerT<Dynamic>(PIDGravityConfigT<Dynamic>(3), model2); },
      "PIDGravity model");
}

TEST(PIDGravity, NoAllocationPerTickTwoJointsAndDynamic) {
  PIDGravityConfig two;
  two.safety.torque_limit << 2.0, 2.0;
  two.integral_limit << 0.1, 0.1;
  PIDGravityController pid(two, TwoLinkNominalModel(ArmParams{}));
  nc_test::expect_no_allocation<2>(pid, 2, 0.5);
  const Eigen::Index n = 7;
  PIDGravityConfigT<Dynamic> dyn(n);
  dyn.safety.torque_limit = Eigen::VectorXd::Constant(n, 2.0);
  PIDGravityControllerT<Dynamic> pidd(dyn, SinGravity<Dynamic>(Eigen::VectorXd::Constant(n, 3.0)));
  nc_test::expect_no_allocation<Dynamic>(pidd, n, 0.5);
}

}  // namespace
