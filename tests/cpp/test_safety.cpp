// SafetyConfig's guarantees on the control path, for every controller: a sustained fault never
// holds a torque forever (the fault timeout and its latch, tick by tick), and a control law that
// yields a non-finite torque is replaced by the fallback and flagged.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "neurocore/neurocore.hpp"
#include "test_util.hpp"

namespace {

using namespace neurocore;

using nc_test::kNaN;

const Vector2 kQ(0.3, -0.2), kQd(0.5, 0.1), kBad(kNaN, 0.0);
const Vector2 kSafe(0.5, -0.25);
constexpr double kDt = 1e-4;

template <class Config>
Config timeout_config(std::int64_t hold, std::int64_t recovery) {
  Config cfg;
  cfg.safety.max_hold_ticks = hold;
  cfg.safety.recovery_ticks = recovery;
  cfg.safety.safe_torque = kSafe;
  return cfg;
}

ReferenceSample reference() {
  ReferenceSample ref;
  ref.q = Vector2(0.1, 0.9);
  ref.qd = Vector2(1.0, -0.1);
  return ref;
}

template <class C>
class FaultTimeout : public ::testing::Test {};
using Controllers = ::testing::Types<PDController, HybridController>;
TYPED_TEST_SUITE(FaultTimeout, Controllers);

template <class C>
using ConfigOf = std::decay_t<decltype(std::declval<C>().config())>;

TYPED_TEST(FaultTimeout, SwitchesToTheSafeTorqueOnTheTickAfterMaxHoldTicks) {
  using C = TypeParam;
  C c(timeout_config<ConfigOf<C>>(5, 3));
  const ReferenceSample ref = reference();
  const ControlOutput first = c.step(kQ, kQd, ref, kDt);
  ASSERT_EQ(first.status, Status::ok);
  for (int k = 1; k <= 5; ++k) {  // fault ticks 1..5 hold the last torque
    const ControlOutput out = c.step(kBad, kQd, ref, kDt);
    EXPECT_EQ(out.status, Status::measurement_fault) << "fault tick " << k;
    EXPECT_EQ(out.tau, first.tau) << "fault tick " << k;
  }
  for (int k = 6; k <= 1000; ++k) {  // from fault tick 6 on, and however long it lasts: safe
    const ControlOutput out = c.step(kBad, kQd, ref, kDt);
    ASSERT_EQ(out.status, Status::measurement_fault | Status::fault_timeout) << "tick " << k;
    ASSERT_EQ(out.tau, kSafe) << "fault tick " << k;
  }
  // the latch holds for valid ticks 1 and 2; the 3rd valid tick commands the law again
  for (int k = 1; k <= 2; ++k) {
    const ControlOutput out = c.step(kQ, kQd, ref, kDt);
    EXPECT_EQ(out.status, Status::fault_timeout) << "valid tick " << k;
    EXPECT_EQ(out.tau, kSafe) << "valid tick " << k;
  }
  const ControlOutput back = c.step(kQ, kQd, ref, kDt);
  EXPECT_EQ(back.status, Status::ok);
  EXPECT_NE(back.tau, kSafe);
  EXPECT_TRUE(back.tau.allFinite());
}

TYPED_TEST(FaultTimeout, PdTorqueAfterRecoveryIsTheLaw) {
  if constexpr (std::is_same_v<TypeParam, PDController>) {
    PDController c(timeout_config<PDConfig>(0, 1));
    const ReferenceSample ref = reference();
    EXPECT_EQ(c.step(kBad, kQd, ref, kDt).tau, kSafe);     // max_hold_ticks = 0: safe at once
    const ControlOutput back = c.step(kQ, kQd, ref, kDt);  // recovery_ticks = 1
    EXPECT_EQ(back.status, Status::ok);
    EXPECT_EQ(back.tau, -10.0 * (kQ - ref.q) - 5.0 * (kQd - ref.qd));
  }
}

TYPED_TEST(FaultTimeout, AFaultDuringRecoveryRestartsIt) {
  using C = TypeParam;
  C c(timeout_config<ConfigOf<C>>(2, 3));
  const ReferenceSample ref = reference();
  c.step(kQ, kQd, ref, kDt);
  for (int k = 0; k < 3; ++k) c.step(kBad, kQd, ref, kDt);  // latched on the 3rd
  c.step(kQ, kQd, ref, kDt);
  c.step(kQ, kQd, ref, kDt);
  // one fault tick while latched: still the safe torque, not hold_last of an earlier torque
  const ControlOutput again = c.step(kBad, kQd, ref, kDt);
  EXPECT_EQ(again.status, Status::measurement_fault | Status::fault_timeout);
  EXPECT_EQ(again.tau, kSafe);
  for (int k = 1; k <= 2; ++k) EXPECT_EQ(c.step(kQ, kQd, ref, kDt).status, Status::fault_timeout);
  EXPECT_EQ(c.step(kQ, kQd, ref, kDt).status, Status::ok);
}

TYPED_TEST(FaultTimeout, ResetClearsTheLatch) {
  using C = TypeParam;
  C c(timeout_config<ConfigOf<C>>(1, 50));
  const ReferenceSample ref = reference();
  for (int k = 0; k < 3; ++k) c.step(kBad, kQd, ref, kDt);
  ASSERT_TRUE(has(c.step(kQ, kQd, ref, kDt).status, Status::fault_timeout));
  c.reset();
  EXPECT_EQ(c.step(kQ, kQd, ref, kDt).status, Status::ok);
}

TYPED_TEST(FaultTimeout, ZeroPolicyGivesZeroThenTheSafeTorque) {
  using C = TypeParam;
  auto cfg = timeout_config<ConfigOf<C>>(3, 1);
  cfg.safety.fault_torque = FaultTorque::zero;
  C c(cfg);
  const ReferenceSample ref = reference();
  c.step(kQ, kQd, ref, kDt);
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(c.step(kBad, kQd, ref, kDt).tau, Vector2::Zero());
  EXPECT_EQ(c.step(kBad, kQd, ref, kDt).tau, kSafe);
}

TYPED_TEST(FaultTimeout, DefaultIsTenMillisecondsAtTenKilohertz) {
  using C = TypeParam;
  C c;
  EXPECT_EQ(c.config().safety.max_hold_ticks, 100);
  EXPECT_EQ(c.config().safety.recovery_ticks, 100);
  EXPECT_EQ(c.config().safety.safe_torque, Vector2::Zero());
  const ReferenceSample ref = reference();
  c.step(kQ, kQd, ref, kDt);
  for (int k = 1; k <= 100; ++k)
    ASSERT_FALSE(has(c.step(kBad, kQd, ref, kDt).status, Status::fault_timeout)) << k;
  EXPECT_EQ(c.step(kBad, kQd, ref, kDt).tau, Vector2::Zero());
}

TEST(SafetyConfig, RejectsBadTimeoutFields) {
  auto expect_field = [](SafetyConfig s, const std::string& field) {
    try {
      s.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  SafetyConfig s;
  s.max_hold_ticks = -1;
  expect_field(s, "SafetyConfig.max_hold_ticks");
  s = SafetyConfig{};
  s.recovery_ticks = 0;
  expect_field(s, "SafetyConfig.recovery_ticks");
  s = SafetyConfig{};
  s.safe_torque = kBad;
  expect_field(s, "SafetyConfig.safe_torque");
  s = SafetyConfig{};
  s.torque_limit = Vector2(1.0, 1.0);
  s.safe_torque = Vector2(0.0, -2.0);  // a safe torque the limits would not let through
  expect_field(s, "SafetyConfig.safe_torque");
  s.safe_torque = Vector2(0.0, -1.0);
  EXPECT_NO_THROW(s.validate());
}

// --- the non-finite torque guard -------------------------------------------------------------

// A law whose arithmetic overflows on valid, bounded inputs: kp (q - q*) = 1e306 · 1e3 = inf.
TEST(NonFiniteTorque, PdOverflowIsReplacedByTheFallbackAndFlagged) {
  for (FaultTorque mode : {FaultTorque::hold_last, FaultTorque::zero}) {
    PDConfig cfg;
    cfg.kp = 1e306;
    cfg.safety.fault_torque = mode;
    PDController c(cfg);
    const ReferenceSample ref;
    const ControlOutput first = c.step(Vector2(1e-300, 0.0), Vector2::Zero(), ref, kDt);
    ASSERT_TRUE(first.tau.allFinite());
    const ControlOutput out = c.step(Vector2(1e3, 0.0), Vector2::Zero(), ref, kDt);
    EXPECT_EQ(out.status, Status::identifier_fault);
    EXPECT_EQ(out.tau, mode == FaultTorque::hold_last ? first.tau : Vector2::Zero());
  }
}

// The hybrid law's W σ overflows when W is near the largest double (bounds off): the guard
// replaces the torque, the identifier update overflows as well and is rejected, and the fault
// counts towards the timeout like a measurement fault.
TEST(NonFiniteTorque, HybridOverflowIsReplacedByTheFallbackAndCountsTowardsTheTimeout) {
  HybridConfig cfg = timeout_config<HybridConfig>(2, 1);
  cfg.identifier.w_bound = std::numeric_limits<double>::infinity();
  cfg.identifier.W0 = Matrix2::Constant(1e308);
  cfg.identifier.xhat0 = Vector2(10.0, 10.0);  // σ ≈ 1.5 each: a row of W σ is 3e308 = inf
  HybridController c(cfg);
  const ReferenceSample ref = reference();
  for (int k = 1; k <= 2; ++k) {
    const ControlOutput out = c.step(kQ, kQd, ref, kDt);
    EXPECT_EQ(out.status, Status::identifier_fault) << k;
    EXPECT_EQ(out.tau, Vector2::Zero()) << k;          // hold_last of no torque yet
    EXPECT_EQ(c.identifier().W(), cfg.identifier.W0);  // its update overflows too: rejected
  }
  const ControlOutput out = c.step(kQ, kQd, ref, kDt);
  EXPECT_EQ(out.status, Status::identifier_fault | Status::fault_timeout);
  EXPECT_EQ(out.tau, kSafe);
}

}  // namespace
