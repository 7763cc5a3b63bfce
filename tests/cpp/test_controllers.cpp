// The PD baseline (eq. 36) and the hybrid controller (eqs. 26-35) of docs/theory.md section 4, each
// term checked against a hand computation, plus torque limits and the measurement-fault path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>

#include "neurocore/neurocore.hpp"
#include "test_util.hpp"

namespace {

using namespace neurocore;
using Eigen::VectorXd;

using nc_test::kInf;
using nc_test::kNaN;
using nc_test::sigma_ref;

ReferenceSample make_ref(const Vector2& q, const Vector2& qd, const Vector2& qdd) {
  ReferenceSample r;
  r.q = q;
  r.qd = qd;
  r.qdd = qdd;
  return r;
}

// --- the fault protocol, written once in ControllerT ------------------------------------------

// A controller written as controllers.hpp tells a new one to be: only its law (τ = q* - q, or
// whatever it was told to return) and a counter of the ticks the law ran.
struct EchoConfig {
  SafetyConfig safety;
  void validate() const { safety.validate("EchoConfig"); }
};
class EchoController final : public Controller {
 public:
  explicit EchoController(const EchoConfig& c) : Controller(Controller::validated(c).safety) {}
  Vector2 next = Vector2::Zero();  // the torque the law returns
  int law_ticks = 0, applied_ticks = 0, resets = 0;
  Vector2 applied = Vector2::Zero();

 protected:
  void law_into(const Vector2&, const Vector2&, const ReferenceSample&, double,
                ControlOutput& out) noexcept override {
    ++law_ticks;
    out.tau = next;
  }
  void torque_applied(const Vector2& tau, double, Status&) noexcept override {
    ++applied_ticks;
    applied = tau;
  }
  void reset_law() noexcept override { ++resets; }
};

TEST(ControllerProtocol, ANewControllerGetsTheFaultPathClippingAndTimeoutForFree) {
  EchoConfig cfg;
  cfg.safety.torque_limit = Vector2(5.0, 5.0);
  cfg.safety.max_hold_ticks = 2;
  cfg.safety.recovery_ticks = 1;
  EchoController c(cfg);
  const ReferenceSample ref;
  ControlOutput out;
  out.u1 = out.u2 = out.delta_star = Vector2(9.0, 9.0);  // stale values the protocol clears
  c.next = Vector2(1.0, -7.0);
  c.step_into(Vector2::Zero(), Vector2::Zero(), ref, 1e-4, out);
  EXPECT_EQ(out.status, Status::torque_limited);
  EXPECT_EQ(out.tau, Vector2(1.0, -5.0));    // clipped by the guard
  EXPECT_EQ(c.applied, Vector2(1.0, -5.0));  // the hook sees the torque commanded
  EXPECT_EQ(out.u1, Vector2::Zero());
  EXPECT_EQ(out.delta_star, Vector2::Zero());
  // a NaN measurement, a reference beyond the bound and a bad dt: the law does not run, the
  // last torque is held, then the timeout commands safe_torque (zero) and latches
  const int ran = c.law_ticks;
  c.step_into(Vector2(kNaN, 0.0), Vector2::Zero(), ref, 1e-4, out);
  EXPECT_EQ(out.status, Status::measurement_fault);
  EXPECT_EQ(out.tau, Vector2(1.0, -5.0));
  ReferenceSample far = ref;
  far.qd[1] = 2e3;  // measurement_bound 1e3
  c.step_into(Vector2::Zero(), Vector2::Zero(), far, 1e-4, out);
  EXPECT_EQ(out.status, Status::measurement_fault);
  c.step_into(Vector2::Zero(), Vector2::Zero(), ref, 0.0, out);
  EXPECT_EQ(out.status, Status::measurement_fault | Status::fault_timeout);
  EXPECT_EQ(out.tau, Vector2::Zero());
  EXPECT_EQ(c.law_ticks, ran);
  EXPECT_EQ(c.applied_ticks, ran);  // torque_applied runs on valid ticks only
  // a non-finite law torque is a fault too (identifier_fault), never commanded
  c.reset();
  EXPECT_EQ(c.resets, 1);
  c.next = Vector2(kInf, 0.0);
  c.step_into(Vector2::Zero(), Vector2::Zero(), ref, 1e-4, out);
  EXPECT_TRUE(has(out.status, Status::identifier_fault));
  EXPECT_TRUE(out.tau.allFinite());
  // an output of the wrong size (Dynamic) is refused before anything runs
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(3)};
  ControlOutputT<Dynamic> small(2);
  pd.step_into(VectorXd::Zero(3), VectorXd::Zero(3), ReferenceSampleT<Dynamic>(3), 1e-4, small);
  EXPECT_EQ(small.status, Status::measurement_fault);
  // the config is validated before the guard is built: its first bad field is named
  cfg.safety.recovery_ticks = 0;
  try {
    EchoController bad(cfg);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("EchoConfig.safety.recovery_ticks"), std::string::npos)
        << e.what();
  }
}

// --- PD --------------------------------------------------------------------------------------

TEST(PDController, TorqueIsMinusKpEMinusKdEdot) {
  PDConfig cfg;
  cfg.kp = 7.0;
  cfg.kd = 3.0;
  PDController pd(cfg);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int k = 0; k < 100; ++k) {
    const Vector2 q(u(rng), u(rng)), qd(u(rng), u(rng));
    const ReferenceSample ref = make_ref({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)});
    const ControlOutput out = pd.step(q, qd, ref, 1e-4);
    EXPECT_EQ(out.status, Status::ok);
    const Vector2 expected = -7.0 * (q - ref.q) - 3.0 * (qd - ref.qd);
    EXPECT_LT((out.tau - expected).norm(), 1e-13 * (1 + expected.norm()));
  }
  // the paper's gains by default: τ = -10 e - 5 e'
  PDController paper;
  const ControlOutput out =
      paper.step(Vector2(1.0, 0.0), Vector2(0.0, 2.0), ReferenceSample{}, 1e-4);
  EXPECT_EQ(out.tau, Vector2(-10.0, -10.0));
}

TEST(PDController, RejectsBadGains) {
  PDConfig cfg;
  cfg.kp = -1.0;
  EXPECT_THROW(PDController{cfg}, ConfigError);
  cfg = PDConfig{};
  cfg.kd = kNaN;
  EXPECT_THROW(PDController{cfg}, ConfigError);
  cfg = PDConfig{};
  cfg.safety.torque_limit[1] = 0.0;
  try {
    PDController pd(cfg);
    ADD_FAILURE() << "zero torque limit accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("PDConfig.safety.torque_limit"), std::string::npos);
  }
}

// --- hybrid ----------------------------------------------------------------------------------

// A state and reference for which Δ*_1 sits inside the boundary layer and Δ*_2 outside it.
struct Scenario {
  Vector2 q{0.3, -0.4}, qd{1.1, 0.25};
  ReferenceSample ref = make_ref({0.35, -0.2}, {1.0, 0.6}, {-0.5, 2.0});
};

TEST(HybridController, TermsMatchAHandComputation) {
  for (SwitchingLaw law : {SwitchingLaw::boundary_layer, SwitchingLaw::sign}) {
    for (IdentifierStructure structure :
         {IdentifierStructure::parallel, IdentifierStructure::series_parallel}) {
      HybridConfig cfg;
      cfg.switching = law;
      cfg.identifier.structure = structure;
      cfg.identifier.Lambda = Vector2(1.5, 0.8);
      cfg.identifier.A << -3.0, 0.5, 0.0, -2.0;
      cfg.identifier.xhat0 = Vector2(0.2, -0.1);
      cfg.Qc << 2.0, 0.5, 0.5, 1.0;
      cfg.k = 7.0;
      cfg.delta = 0.1;
      HybridController hybrid(cfg);
      const Scenario s;
      const ControlOutput out = hybrid.step(s.q, s.qd, s.ref, 1e-4);

      const Matrix2 L = cfg.identifier.Lambda.asDiagonal();
      const Matrix2& A = cfg.identifier.A;
      const Vector2 qbar = s.qd + L * s.q;
      const Vector2 x_star = s.ref.qd + L * s.ref.q;  // (1.525, 0.44)
      const Vector2 phi = s.ref.qdd + L * s.ref.qd;
      const Vector2 sig = sigma_ref(
          cfg.identifier, structure == IdentifierStructure::parallel ? cfg.identifier.xhat0 : qbar);
      const Vector2 u1 = phi - A * x_star - cfg.identifier.W0 * sig;
      const Vector2 delta_star = qbar - x_star;  // (0.025, -0.27): inside, outside δ = 0.1
      ASSERT_LT(std::abs(delta_star[0]), cfg.delta);
      ASSERT_GT(std::abs(delta_star[1]), cfg.delta);
      const Vector2 sw = law == SwitchingLaw::boundary_layer
                             ? Vector2(delta_star[0] / cfg.delta, -1.0)  // sat
                             : Vector2(1.0, -1.0);                       // sign
      const Matrix2 Pc = hybrid.Pc();
      const Vector2 u2 = -cfg.k * Pc.inverse() * sw;

      EXPECT_LT((out.delta_star - delta_star).norm(), 1e-15);
      EXPECT_LT((out.u1 - u1).norm(), 1e-13);
      EXPECT_LT((out.u2 - u2).norm(), 1e-12);
      EXPECT_LT((out.tau - (u1 + u2)).norm(), 1e-12);
      EXPECT_EQ(out.status, Status::ok);
      // Pc solves Aᵀ Pc + Pc A = -Qc
      EXPECT_LT((A.transpose() * Pc + Pc * A + cfg.Qc).norm(), 1e-14);
      EXPECT_LT((Pc - Pc.transpose()).norm(), 1e-15);
    }
  }
}

TEST(HybridController, DefaultPcIsQuarterIdentity) {
  // Aᵀ Pc + Pc A = -4 Pc = -I
  HybridController hybrid;
  EXPECT_LT((hybrid.Pc() - 0.25 * Matrix2::Identity()).norm(), 1e-15);
  // so u2 = -k Pc⁻¹ sat(Δ*/δ) = -40 sat(Δ*/0.1); Δ* = q̄ - x* = (0.05, -3)
  const ControlOutput out =
      hybrid.step(Vector2::Zero(), Vector2(0.05, -3.0), ReferenceSample{}, 1e-4);
  EXPECT_NEAR(out.u2[0], -40.0 * 0.5, 1e-12);
  EXPECT_NEAR(out.u2[1], 40.0, 1e-12);
}

TEST(HybridController, NeuralTermOffLeavesPhiMinusAXStar) {
  HybridConfig cfg;
  cfg.neural_term = false;
  HybridController hybrid(cfg);
  const Scenario s;
  for (int k = 0; k < 3; ++k) {  // also after W has changed
    const ControlOutput out = hybrid.step(s.q, s.qd, s.ref, 1e-3);
    const Vector2 x_star = s.ref.qd + s.ref.q, phi = s.ref.qdd + s.ref.qd;  // Λ = I
    EXPECT_LT((out.u1 - (phi - cfg.identifier.A * x_star)).norm(), 1e-15);
  }
}

// u1_regressor = xhat is the control law as printed, u1 = φ - A x* - W σ(x̂), for the
// series-parallel structure too, tick after tick (W and x̂ moving); the identifier still learns
// on its own regressor σ(q̄).
TEST(HybridController, U1RegressorXhatUsesSigmaOfXhatForSeriesParallel) {
  HybridConfig cfg;
  cfg.identifier.structure = IdentifierStructure::series_parallel;
  cfg.identifier.Lambda = Vector2(1.5, 0.8);
  cfg.identifier.A << -3.0, 0.5, 0.0, -2.0;
  cfg.identifier.xhat0 = Vector2(0.2, -0.1);
  cfg.identifier.W0 << 0.5, -1.0, 2.0, 0.1;
  cfg.u1_regressor = U1Regressor::xhat;
  HybridController printed(cfg);
  HybridConfig own_cfg = cfg;
  own_cfg.u1_regressor = U1Regressor::identifier;
  HybridController own(own_cfg);
  const Scenario s;
  const Matrix2 L = cfg.identifier.Lambda.asDiagonal();
  const Matrix2& A = cfg.identifier.A;
  const double dt = 1e-3;
  for (int k = 0; k < 5; ++k) {
    const Vector2 q = s.q + Vector2(0.05 * k, -0.02 * k), qd = s.qd + Vector2(-0.1 * k, 0.3 * k);
    const Vector2 xhat = printed.identifier().xhat();  // the state the tick starts from
    const Matrix2 W = printed.identifier().W();
    const ControlOutput out = printed.step(q, qd, s.ref, dt);
    ASSERT_EQ(out.status, Status::ok);

    const Vector2 qbar = qd + L * q;
    const Vector2 x_star = s.ref.qd + L * s.ref.q;
    const Vector2 phi = s.ref.qdd + L * s.ref.qd;
    const Vector2 u1 = phi - A * x_star - W * sigma_ref(cfg.identifier, xhat);
    EXPECT_LT((out.u1 - u1).norm(), 1e-13) << "tick " << k;
    // the identifier's update is untouched: x̂' = A x̂ + W σ(q̄) + τ
    const Vector2 xhat_next =
        xhat + dt * (A * xhat + W * sigma_ref(cfg.identifier, qbar) + out.tau);
    EXPECT_LT((printed.identifier().xhat() - xhat_next).norm(), 1e-14) << "tick " << k;
    ASSERT_GT((xhat - qbar).norm(), 0.5);  // x̂ ≠ q̄, so σ(x̂) ≠ σ(q̄)
    if (k == 0) {
      // the same state in both controllers: u1 differs by exactly W (σ(q̄) - σ(x̂)), all of
      // it in u1 (u2 depends on q̄ and x* only)
      const ControlOutput mine = own.step(q, qd, s.ref, dt);
      const Vector2 gap = W * (sigma_ref(cfg.identifier, qbar) - sigma_ref(cfg.identifier, xhat));
      EXPECT_GT(gap.norm(), 0.5);
      EXPECT_LT((out.u1 - mine.u1 - gap).norm(), 1e-13);
      EXPECT_EQ(out.u2, mine.u2);
    }
  }
}

// For the parallel structure the identifier's regressor is σ(x̂): both options are one law, to
// the bit, over a run in which W and x̂ move.
TEST(HybridController, U1RegressorOptionsAgreeForParallel) {
  HybridConfig cfg;
  cfg.identifier.xhat0 = Vector2(0.2, -0.1);
  HybridController own(cfg);
  cfg.u1_regressor = U1Regressor::xhat;
  HybridController printed(cfg);
  for (int k = 0; k < 2000; ++k) {
    const double t = 1e-3 * k;
    const Vector2 q(std::sin(t) + 0.3, std::cos(2 * t)), qd(std::cos(t), -2 * std::sin(2 * t));
    const ReferenceSample ref = make_ref({std::sin(t), std::cos(t)}, {std::cos(t), -std::sin(t)},
                                         {-std::sin(t), -std::cos(t)});
    const ControlOutput a = own.step(q, qd, ref, 1e-3), b = printed.step(q, qd, ref, 1e-3);
    ASSERT_EQ(a.tau, b.tau) << "tick " << k;
    ASSERT_EQ(a.u1, b.u1) << "tick " << k;
  }
  EXPECT_GT((own.identifier().W() - cfg.identifier.W0).norm(), 1e-2);  // W moved
  EXPECT_EQ(own.identifier().W(), printed.identifier().W());
}

TEST(HybridController, LearningOffKeepsW0) {
  HybridConfig cfg;
  cfg.learning = false;
  HybridController hybrid(cfg);
  for (int k = 0; k < 1000; ++k) {
    // far from the reference, so learning would otherwise be on (‖Δ‖ > 1)
    const ControlOutput out =
        hybrid.step(Vector2(2.0, -2.0), Vector2(3.0, 1.0), ReferenceSample{}, 1e-3);
    ASSERT_EQ(out.status, Status::ok);
  }
  EXPECT_EQ(hybrid.identifier().W(), cfg.identifier.W0);
  EXPECT_NE(hybrid.identifier().xhat(), cfg.identifier.xhat0);  // x̂ still runs
  // control: the same with learning on moves W
  HybridController learning{HybridConfig{}};
  for (int k = 0; k < 10; ++k)
    learning.step(Vector2(2.0, -2.0), Vector2(3.0, 1.0), ReferenceSample{}, 1e-3);
  EXPECT_GT((learning.identifier().W() - cfg.identifier.W0).norm(), 1e-3);
}

TEST(HybridController, TorqueLimitsClipAndTheIdentifierSeesTheClippedTorque) {
  HybridConfig cfg;
  cfg.safety.torque_limit = Vector2(1.0, 2.0);
  HybridController hybrid(cfg);
  HybridConfig unlimited_cfg;
  HybridController unlimited(unlimited_cfg);
  const Scenario s;
  const double dt = 1e-3;
  const ControlOutput raw = unlimited.step(s.q, s.qd, s.ref, dt);
  ASSERT_GT(std::abs(raw.tau[0]), 1.0);  // the scenario really needs clipping on both joints
  ASSERT_GT(std::abs(raw.tau[1]), 2.0);
  const ControlOutput out = hybrid.step(s.q, s.qd, s.ref, dt);
  EXPECT_TRUE(has(out.status, Status::torque_limited));
  EXPECT_FALSE(is_fault(out.status));
  const Vector2 clipped(std::copysign(1.0, raw.tau[0]), std::copysign(2.0, raw.tau[1]));
  EXPECT_EQ(out.tau, clipped);
  // x̂ after one step: x̂0 + dt (A x̂0 + W0 σ(x̂0) + τ_clipped)
  const IdentifierConfig& ic = cfg.identifier;
  const Vector2 expected =
      ic.xhat0 + dt * (ic.A * ic.xhat0 + ic.W0 * sigma_ref(ic, ic.xhat0) + clipped);
  EXPECT_LT((hybrid.identifier().xhat() - expected).norm(), 1e-15);
  EXPECT_GT((unlimited.identifier().xhat() - expected).norm(), 1e-3);  // the raw τ differs

  // PD clips the same way
  PDConfig pcfg;
  pcfg.safety.torque_limit = Vector2(0.5, kInf);  // joint 2 unlimited
  PDController pd(pcfg);
  const ControlOutput pout = pd.step(Vector2(1.0, 1.0), Vector2::Zero(), ReferenceSample{}, dt);
  EXPECT_EQ(pout.tau, Vector2(-0.5, -10.0));
  EXPECT_EQ(pout.status, Status::torque_limited);
}

// --- measurement faults ----------------------------------------------------------------------

// Every way a measurement or reference sample can be bad, one channel and one joint at a time.
struct Injection {
  int channel;  // 0 q, 1 qd, 2 ref.q, 3 ref.qd, 4 ref.qdd
  int joint;
  double value;
};

void inject(const Injection& inj, Vector2& q, Vector2& qd, ReferenceSample& ref) {
  Vector2* targets[] = {&q, &qd, &ref.q, &ref.qd, &ref.qdd};
  (*targets[inj.channel])[inj.joint] = inj.value;
}

template <class C, class Config>
void check_fault_path(const Config& base) {
  for (FaultTorque mode : {FaultTorque::hold_last, FaultTorque::zero}) {
    for (int channel = 0; channel < 5; ++channel) {
      for (int joint = 0; joint < 2; ++joint) {
        for (double value : {kNaN, kInf, -kInf, 1e300}) {
          Config cfg = base;
          cfg.safety.fault_torque = mode;
          C controller(cfg), twin(cfg);  // twin never sees the fault
          const Scenario s;
          const ControlOutput first = controller.step(s.q, s.qd, s.ref, 1e-3);
          twin.step(s.q, s.qd, s.ref, 1e-3);
          Vector2 q = s.q, qd = s.qd;
          ReferenceSample ref = s.ref;
          inject({channel, joint, value}, q, qd, ref);
          const DnnIdentifier* id = nullptr;
          if constexpr (std::is_base_of_v<HasIdentifier, C>) id = &controller.identifier();
          const Vector2 xhat = id ? id->xhat() : Vector2::Zero();
          const Matrix2 W = id ? id->W() : Matrix2::Zero();

          const ControlOutput bad = controller.step(q, qd, ref, 1e-3);
          std::ostringstream where_os;
          where_os << "channel " << channel << " joint " << joint << " value " << value;
          const std::string where = where_os.str();
          EXPECT_TRUE(has(bad.status, Status::measurement_fault)) << where;
          EXPECT_TRUE(bad.tau.allFinite()) << where;
          EXPECT_EQ(bad.tau, mode == FaultTorque::hold_last ? first.tau : Vector2::Zero()) << where;
          if (id) {
            EXPECT_EQ(id->xhat(), xhat) << where;
            EXPECT_EQ(id->W(), W) << where;
          }
          // recovery: the next valid tick is exactly what an undisturbed twin computes
          const ControlOutput next = controller.step(s.q, s.qd, s.ref, 1e-3);
          const ControlOutput twin_next = twin.step(s.q, s.qd, s.ref, 1e-3);
          EXPECT_FALSE(is_fault(next.status)) << where;
          EXPECT_EQ(next.tau, twin_next.tau) << where;
        }
      }
    }
    // a bad control period is a fault as well
    for (double dt : {0.0, -1e-3, kNaN, kInf}) {
      Config cfg = base;
      cfg.safety.fault_torque = mode;
      C controller(cfg);
      const Scenario s;
      const ControlOutput first = controller.step(s.q, s.qd, s.ref, 1e-3);
      const ControlOutput bad = controller.step(s.q, s.qd, s.ref, dt);
      EXPECT_TRUE(has(bad.status, Status::measurement_fault)) << "dt " << dt;
      EXPECT_EQ(bad.tau, mode == FaultTorque::hold_last ? first.tau : Vector2::Zero());
    }
  }
}

TEST(PDController, MeasurementFaultsGiveTheSafeTorqueAndRecover) {
  check_fault_path<PDController>(PDConfig{});
}

TEST(HybridController, MeasurementFaultsGiveTheSafeTorqueAndRecover) {
  check_fault_path<HybridController>(HybridConfig{});
  HybridConfig sign;
  sign.switching = SwitchingLaw::sign;
  sign.identifier.structure = IdentifierStructure::series_parallel;
  check_fault_path<HybridController>(sign);
}

TEST(HybridController, RejectsBadConfig) {
  auto expect_field = [](HybridConfig cfg, const char* field) {
    try {
      HybridController h(cfg);
      ADD_FAILURE() << field << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  HybridConfig c;
  c.k = -1.0;
  expect_field(c, "HybridConfig.k");
  c = HybridConfig{};
  c.delta = 0.0;
  expect_field(c, "HybridConfig.delta");
  c = HybridConfig{};
  c.Qc(0, 1) = 1.0;
  expect_field(c, "HybridConfig.Qc");
  c = HybridConfig{};
  c.safety.measurement_bound = kNaN;
  expect_field(c, "HybridConfig.safety.measurement_bound");
  c = HybridConfig{};
  c.identifier.A(0, 0) = 1.0;
  expect_field(c, "IdentifierConfig.A");
}

TEST(HybridController, RejectsAQcWhoseSwitchingGainOverflows) {
  HybridConfig c;
  c.Qc = 1e-300 * Matrix2::Identity();  // positive definite, but k Pc⁻¹ = inf
  try {
    HybridController h(c);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("HybridConfig.Qc"), std::string::npos) << e.what();
  }
  c.Qc = 1e-6 * Matrix2::Identity();  // small but usable: k Pc⁻¹ = 4e7 I
  const HybridController ok(c);
  EXPECT_NEAR(ok.Pc()(0, 0), 2.5e-7, 1e-20);
}

}  // namespace
