// The baselines of baseline_controllers.hpp and the nominal model of nominal_model.hpp
// (docs/theory.md section 11): the two-link regressor against the arm's dynamics, each law
// against a hand computation, the fault protocol, every config check, the real-time rules, and
// Slotine-Li's adaptation against its ablation (Γ = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>

#include "alloc_counter.hpp"
#include "decoupled_joints.hpp"
#include "neurocore/neurocore.hpp"
#include "test_util.hpp"

namespace unevaluated_baselines {
template <class T>
T& ref() noexcept;
}  // namespace unevaluated_baselines

namespace {

using namespace neurocore;
using nc_test::expect_config_error;
using nc_test::kInf;
using nc_test::kNaN;
using unevaluated_baselines::ref;

// The nominal model of examples/decoupled_joints.hpp's plant, m_i q_i'' + ν_i q_i' = τ_i:
// θ = (m_1 .. m_n, ν_1 .. ν_n), no gravity, no Coriolis.
template <int N>
class DecoupledNominal final : public NominalModelT<N> {
 public:
  using Vec = Vector<N>;
  using typename NominalModelT<N>::Regressor;
  DecoupledNominal(const Vec& inertia, const Vec& damping) : m_(inertia), nu_(damping) {
    theta_.resize(2 * m_.size());
    theta_ << m_, nu_;
  }
  std::unique_ptr<NominalModelT<N>> clone() const override {
    return std::make_unique<DecoupledNominal>(*this);
  }
  Eigen::Index joints() const noexcept override { return m_.size(); }
  Eigen::Index parameter_count() const noexcept override { return theta_.size(); }
  const Eigen::VectorXd& parameters() const noexcept override { return theta_; }
  void gravity_into(const Vec&, Vec& g) noexcept override { g.setZero(); }
  void inverse_dynamics_into(const Vec&, const Vec&, const Vec& qdd, const Vec& v,
                             Vec& tau) noexcept override {
    tau = m_.cwiseProduct(qdd) + nu_.cwiseProduct(v);  // friction at v
  }
  void regressor_into(const Vec&, const Vec&, const Vec& qr_d, const Vec& qr_dd,
                      Regressor& Y) noexcept override {
    const Eigen::Index n = m_.size();
    Y.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      Y(i, i) = qr_dd[i];
      Y(i, n + i) = qr_d[i];  // friction at q'r
    }
  }

 private:
  Vec m_, nu_;
  Eigen::VectorXd theta_;
};

// --- the per-tick calls are noexcept ----------------------------------------------------------

template <int N>
constexpr bool per_tick_noexcept() {
  using V = Vector<N>;
  using S = ReferenceSampleT<N>;
  using O = ControlOutputT<N>;
  return noexcept(ref<PDGravityControllerT<N>>().step_into(ref<V>(), ref<V>(), ref<S>(), 0.0, ref<O>()))&& noexcept(
      ref<ComputedTorqueControllerT<N>>().step_into(
          ref<V>(), ref<V>(), ref<S>(), 0.0,
          ref<O>()))&& noexcept(ref<SlotineLiControllerT<N>>()
                                    .step_into(
                                        ref<V>(), ref<V>(), ref<S>(), 0.0,
                                        ref<O>()))&& noexcept(ref<NominalModelT<N>>()
                                                                  .gravity_into(
                                                                      ref<V>(),
                                                                      ref<V>()))&& noexcept(ref<NominalModelT<N>>()
                                                                                                .inverse_dynamics_into(
                                                                                                    ref<V>(),
                                                                                                    ref<V>(),
                                                                                                    ref<V>(),
                                                                                                    ref<V>(),
                                                                                                    ref<V>()))&& noexcept(ref<NominalModelT<N>>()
                                                                                                                              .regressor_into(
                                                                                                                                  ref<V>(),
                                                                                                                                  ref<V>(),
                                                                                                                                  ref<V>(),
                                                                                                                                  ref<V>(),
                                                                                                                                  ref<typename NominalModelT<
                                                                                                                                      N>::Regressor>()));
}
static_assert(per_tick_noexcept<2>());
static_assert(per_tick_noexcept<6>());
static_assert(per_tick_noexcept<7>());
static_assert(per_tick_noexcept<Dynamic>());

// --- the two-link dynamics written out again from docs/theory.md section 2 ---------------------

struct Dynamics2 {
  Matrix2 M, V;
  Vector2 G, F;
};

Dynamics2 theory_dynamics(const ArmParams& p, const Vector2& q, const Vector2& qd) {
  const double m1 = p.m1, m2 = p.m2, mL = p.m_load, l1 = p.l1, l2 = p.l2;
  const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]);
  const double I1 = m1 * (p.r1 * p.r1 / 4 + l1 * l1 / 3), I2 = m2 * (p.r2 * p.r2 / 4 + l2 * l2 / 3);
  Dynamics2 d;
  d.M(0, 0) =
      I1 + I2 + m2 * l1 * l1 + m2 * l1 * l2 * c2 + mL * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2);
  d.M(0, 1) = d.M(1, 0) = I2 + m2 * l1 * l2 * c2 / 2 + mL * (l2 * l2 + l1 * l2 * c2);
  d.M(1, 1) = I2 + mL * l2 * l2;
  const double h = (m2 / 2 + mL) * l1 * l2 * s2;
  d.V << -h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], 0.0;
  d.G << (m1 / 2 + m2 + mL) * p.g * l1 * c1 + (m2 / 2 + mL) * p.g * l2 * c12,
      (m2 / 2 + mL) * p.g * l2 * c12;
  for (int i = 0; i < 2; ++i) {
    const double sigma = p.friction_model == FrictionModel::sign
                             ? (qd[i] > 0) - (qd[i] < 0)
                             : std::tanh(qd[i] / p.friction_epsilon);
    d.F[i] = p.nu[i] * qd[i] + p.kappa[i] * sigma;
  }
  return d;
}

ArmParams loaded_arm(FrictionModel friction) {
  ArmParams p;
  p.m1 = 0.8 * 1.2;  // masses +20 %
  p.m2 = 2.3 * 1.2;
  p.m_load = 0.5;
  p.nu = Vector2(0.3, 0.5);
  p.kappa = Vector2(0.7, 0.9);
  p.friction_model = friction;
  p.friction_epsilon = 0.05;
  return p;
}

struct RandomState {
  Vector2 q, qd, qr_d, qr_dd;
};

std::vector<RandomState> random_states(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<RandomState> states;
  for (int k = 0; k < count; ++k)
    states.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}});
  return states;
}

TEST(TwoLinkNominalModel, RegressorTimesThetaIsTheArmsInverseDynamics) {
  for (FrictionModel friction : {FrictionModel::sign, FrictionModel::smooth}) {
    const ArmParams p = loaded_arm(friction);
    TwoLinkNominalModel model(p);
    const TwoLinkArm arm(p);
    NominalModel::Regressor Y(2, model.parameter_count());
    for (const RandomState& x : random_states(200, 7)) {
      // q'r = q', q''r = q'': the inverse dynamics of the plant's own code
      model.regressor_into(x.q, x.qd, x.qd, x.qr_dd, Y);
      const Vector2 tau = arm.inverse_dynamics(x.q, x.qd, x.qr_dd);
      EXPECT_LT((Y * model.parameters() - tau).cwiseAbs().maxCoeff(), 1e-12 * (1 + tau.norm()));
      // any q'r, q''r: M q''r + C(q, q') q'r + g + F(q'r) from the theory's formulas (the
      // friction at the reference velocity)
      model.regressor_into(x.q, x.qd, x.qr_d, x.qr_dd, Y);
      const Dynamics2 d = theory_dynamics(p, x.q, x.qd);
      const Vector2 expected =
          d.M * x.qr_dd + d.V * x.qr_d + d.G + theory_dynamics(p, x.q, x.qr_d).F;
      EXPECT_LT((Y * model.parameters() - expected).cwiseAbs().maxCoeff(),
                1e-12 * (1 + expected.norm()));
      // and the model's own inverse dynamics (friction at v = q')
      Vector2 id;
      model.inverse_dynamics_into(x.q, x.qd, x.qr_dd, x.qd, id);
      EXPECT_LT((id - tau).cwiseAbs().maxCoeff(), 1e-12 * (1 + tau.norm()));
      // friction at another velocity v (here q'r): M q'' + V q' + G + F(v)
      model.inverse_dynamics_into(x.q, x.qd, x.qr_dd, x.qr_d, id);
      const Vector2 at_v = d.M * x.qr_dd + d.V * x.qd + d.G + theory_dynamics(p, x.q, x.qr_d).F;
      EXPECT_LT((id - at_v).cwiseAbs().maxCoeff(), 1e-12 * (1 + at_v.norm()));
    }
  }
}

TEST(TwoLinkNominalModel, CoriolisTermIsSymmetricAndMdotMinus2CIsSkew) {
  // Slotine-Li's proof needs the Christoffel C: Ṁ - 2C skew-symmetric. Ṁ by a central
  // difference of M along q'.
  const ArmParams p = loaded_arm(FrictionModel::sign);
  for (const RandomState& x : random_states(50, 11)) {
    const double h = 1e-6;
    const Matrix2 Mdot =
        (theory_dynamics(p, x.q + h * x.qd, x.qd).M - theory_dynamics(p, x.q - h * x.qd, x.qd).M) /
        (2 * h);
    const Matrix2 S = Mdot - 2 * theory_dynamics(p, x.q, x.qd).V;
    EXPECT_LT((S + S.transpose()).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(TwoLinkNominalModel, ErrorsAreAppliedAsStated) {
  const ArmParams truth = loaded_arm(FrictionModel::sign);
  ModelErrors e;
  e.mass_scale = 1 / 1.2;
  e.payload_known = false;
  e.friction_scale = 0.0;
  const ArmParams m = TwoLinkNominalModel::apply(truth, e);
  EXPECT_DOUBLE_EQ(m.m1, 0.8);
  EXPECT_DOUBLE_EQ(m.m2, 2.3);
  EXPECT_EQ(m.m_load, 0.0);
  EXPECT_EQ(m.nu, Vector2::Zero());
  EXPECT_EQ(m.kappa, Vector2::Zero());
  EXPECT_EQ(m.l1, truth.l1);
  EXPECT_EQ(m.r2, truth.r2);
  // the exact model is the truth's parameters
  EXPECT_EQ(TwoLinkNominalModel::with_errors(truth, ModelErrors{}).parameters(),
            TwoLinkNominalModel(truth).parameters());
  // θ of the wrong model: gravity loses the payload and the 20 %
  const TwoLinkNominalModel wrong = TwoLinkNominalModel::with_errors(truth, e);
  EXPECT_NEAR(wrong.parameters()[4], (2.3 / 2) * 9.81, 1e-12);  // f = (m2/2) g l2
}

TEST(TwoLinkNominalModel, RefusesBadErrors) {
  for (double v : {0.0, -1.0, kNaN, kInf}) {
    ModelErrors e;
    e.mass_scale = v;
    expect_config_error([&] { TwoLinkNominalModel::with_errors(ArmParams{}, e); },
                        "ModelErrors.mass_scale");
  }
  for (double v : {-0.1, kNaN, kInf}) {
    ModelErrors e;
    e.friction_scale = v;
    expect_config_error([&] { TwoLinkNominalModel::with_errors(ArmParams{}, e); },
                        "ModelErrors.friction_scale");
  }
  ArmParams bad;
  bad.m1 = -1;
  expect_config_error([&] { TwoLinkNominalModel{bad}; }, "ArmParams.m1");
}

// --- the laws against hand computations ------------------------------------------------------

struct Tick {
  Vector2 q, qd;
  ReferenceSample ref;
};

std::vector<Tick> hand_ticks() {
  std::vector<Tick> ticks;
  for (const RandomState& x : random_states(5, 3)) {
    Tick t;
    t.q = x.q;
    t.qd = x.qd;
    t.ref.q = x.qr_d;
    t.ref.qd = x.qr_dd;
    t.ref.qdd = Vector2(0.3 * x.q[1], -0.7 * x.qd[0]);
    ticks.push_back(t);
  }
  return ticks;
}

TEST(PDGravityController, IsPdPlusTheModelsGravity) {
  const ArmParams nominal = loaded_arm(FrictionModel::sign);
  PDGravityConfig cfg;
  cfg.kp = Vector2(30.0, 12.0);
  cfg.kd = Vector2(4.0, 7.0);
  PDGravityController c(cfg, TwoLinkNominalModel(nominal));
  for (const Tick& t : hand_ticks()) {
    const ControlOutput out = c.step(t.q, t.qd, t.ref, 1e-3);
    const Vector2 e = t.q - t.ref.q, ed = t.qd - t.ref.qd;
    const Vector2 g = theory_dynamics(nominal, t.q, t.qd).G;
    const Vector2 expected(-30 * e[0] - 4 * ed[0] + g[0], -12 * e[1] - 7 * ed[1] + g[1]);
    EXPECT_EQ(out.status, Status::ok);
    EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-12 * (1 + expected.norm()));
    EXPECT_EQ(out.u1, Vector2::Zero());
    EXPECT_EQ(out.u2, Vector2::Zero());
  }
}

TEST(ComputedTorqueController, IsTheModelsInverseDynamicsOfTheCommandedAcceleration) {
  const ArmParams nominal = loaded_arm(FrictionModel::smooth);
  ComputedTorqueConfig cfg;
  cfg.kp = Vector2(81.0, 49.0);
  cfg.kd = Vector2(18.0, 14.0);
  ComputedTorqueController c(cfg, TwoLinkNominalModel(nominal));
  for (const Tick& t : hand_ticks()) {
    const ControlOutput out = c.step(t.q, t.qd, t.ref, 1e-3);
    const Vector2 e = t.q - t.ref.q, ed = t.qd - t.ref.qd;
    const Vector2 a(t.ref.qdd[0] - 18 * ed[0] - 81 * e[0], t.ref.qdd[1] - 14 * ed[1] - 49 * e[1]);
    const Dynamics2 d = theory_dynamics(nominal, t.q, t.qd);
    // the friction compensated at the desired velocity q*', not the measured q'
    const Vector2 expected = d.M * a + d.V * t.qd + d.G + theory_dynamics(nominal, t.q, t.ref.qd).F;
    EXPECT_EQ(out.status, Status::ok);
    EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-12 * (1 + expected.norm()));
  }
}

// M(θ) q''r + C(θ) q'r + g(θ) + F(θ; q'r) for the grouped parameters θ = (a, b, d, e, f, ν, κ) of
// nominal_model.hpp, from their definition there: the regressor's column j is this at θ = e_j.
Vector2 grouped_dynamics(const Eigen::VectorXd& th, const RandomState& x) {
  const double a = th[0], b = th[1], d = th[2], e = th[3], f = th[4];
  const double c1 = std::cos(x.q[0]), c2 = std::cos(x.q[1]), s2 = std::sin(x.q[1]);
  const double c12 = std::cos(x.q[0] + x.q[1]);
  Matrix2 M, C;
  M << a + 2 * b * c2, d + b * c2, d + b * c2, d;
  const double h = b * s2;
  C << -h * x.qd[1], -h * (x.qd[0] + x.qd[1]), h * x.qd[0], 0.0;
  const Vector2 g(e * c1 + f * c12, f * c12);
  const auto sign = [](double v) { return static_cast<double>((v > 0) - (v < 0)); };
  const Vector2 F(th[5] * x.qr_d[0] + th[7] * sign(x.qr_d[0]),
                  th[6] * x.qr_d[1] + th[8] * sign(x.qr_d[1]));
  return M * x.qr_dd + C * x.qr_d + g + F;
}

TEST(SlotineLiController, FirstTickIsYThetaMinusKsAndThetaMovesByMinusGammaYts) {
  const ArmParams nominal = loaded_arm(FrictionModel::sign);
  const TwoLinkNominalModel model(nominal);
  SlotineLiConfig cfg;
  cfg.Lambda = Vector2(4.0, 6.0);
  cfg.k = Vector2(15.0, 25.0);
  Eigen::MatrixXd Gamma = Eigen::MatrixXd::Zero(9, 9);
  Gamma.diagonal() << 1, 2, 3, 4, 5, 0.5, 0.25, 0.1, 0.2;
  Gamma(0, 1) = Gamma(1, 0) = 0.3;
  cfg.Gamma = Gamma;
  const double dt = 1e-3;
  for (const Tick& t : hand_ticks()) {
    SlotineLiController c(cfg, model);
    const ControlOutput out = c.step(t.q, t.qd, t.ref, dt);
    const Vector2 lambda(4.0, 6.0), k(15.0, 25.0);
    const Vector2 e = t.q - t.ref.q, ed = t.qd - t.ref.qd;
    RandomState x;
    x.q = t.q;
    x.qd = t.qd;
    x.qr_d = t.ref.qd - lambda.cwiseProduct(e);
    x.qr_dd = t.ref.qdd - lambda.cwiseProduct(ed);
    const Vector2 s = ed + lambda.cwiseProduct(e);
    const Dynamics2 d = theory_dynamics(nominal, t.q, t.qd);
    const Vector2 expected = d.M * x.qr_dd + d.V * x.qr_d + d.G +
                             theory_dynamics(nominal, t.q, x.qr_d).F - k.cwiseProduct(s);
    EXPECT_EQ(out.status, Status::ok);
    EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-12 * (1 + expected.norm()));
    EXPECT_LT((c.s() - s).cwiseAbs().maxCoeff(), 1e-15 * (1 + s.norm()));
    Eigen::VectorXd yts(9);
    for (int j = 0; j < 9; ++j) yts[j] = grouped_dynamics(Eigen::VectorXd::Unit(9, j), x).dot(s);
    const Eigen::VectorXd expected_theta = model.parameters() - dt * Gamma * yts;
    EXPECT_LT((c.theta_hat() - expected_theta).cwiseAbs().maxCoeff(),
              1e-12 * (1 + expected_theta.norm()));
    // reset: θ̂ back to the model's
    c.reset();
    EXPECT_EQ(c.theta_hat(), model.parameters());
  }
}

TEST(SlotineLiController, ProjectionKeepsThetaInItsBox) {
  const TwoLinkNominalModel model(ArmParams{});
  SlotineLiConfig cfg;
  cfg.Gamma = 1e3 * Eigen::MatrixXd::Identity(9, 9);  // large: the update leaves the box at once
  cfg.theta_min = model.parameters().array() - 0.01;
  cfg.theta_max = model.parameters().array() + 0.01;
  cfg.theta_min[3] = -kInf;  // one side open
  SlotineLiController c(cfg, model);
  SlotineLiConfig free_cfg = cfg;
  free_cfg.theta_min.resize(0);
  free_cfg.theta_max.resize(0);
  SlotineLiController free(free_cfg, model);
  for (const Tick& t : hand_ticks()) {
    c.step(t.q, t.qd, t.ref, 1e-2);
    free.step(t.q, t.qd, t.ref, 1e-2);
    EXPECT_TRUE((c.theta_hat().array() >= cfg.theta_min.array()).all());
    EXPECT_TRUE((c.theta_hat().array() <= cfg.theta_max.array()).all());
  }
  // without it the same run leaves the box: the bound did something
  EXPECT_GT((free.theta_hat() - model.parameters()).cwiseAbs().maxCoeff(), 0.01);
}

TEST(SlotineLiController, ZeroGammaNeverAdapts) {
  const TwoLinkNominalModel model(ArmParams{});
  SlotineLiConfig cfg;
  cfg.Gamma = Eigen::MatrixXd::Zero(9, 9);
  SlotineLiController c(cfg, model);
  for (const Tick& t : hand_ticks()) c.step(t.q, t.qd, t.ref, 1e-3);
  EXPECT_EQ(c.theta_hat(), model.parameters());
}

TEST(SlotineLiController, ANonFiniteUpdateIsRefusedAndThetaKept) {
  const TwoLinkNominalModel model(ArmParams{});
  SlotineLiConfig cfg;
  cfg.Gamma = 1.7e308 * Eigen::MatrixXd::Identity(9, 9);  // finite, but Γ Yᵀ s dt overflows
  SlotineLiController c(cfg, model);
  const Tick t = hand_ticks()[0];
  const ControlOutput out = c.step(t.q, t.qd, t.ref, 1.0);
  EXPECT_TRUE(has(out.status, Status::identifier_fault));
  EXPECT_TRUE(out.tau.allFinite());  // τ came from the θ̂ before the update
  EXPECT_EQ(c.theta_hat(), model.parameters());
}

TEST(SlotineLiController, ThetaIsFrozenWhileTheFaultTimeoutIsLatched) {
  const TwoLinkNominalModel model(ArmParams{});
  SlotineLiConfig cfg;
  cfg.Gamma = Eigen::MatrixXd::Identity(9, 9);
  cfg.safety.max_hold_ticks = 0;  // the first fault latches
  cfg.safety.recovery_ticks = 3;
  SlotineLiController c(cfg, model);
  const std::vector<Tick> ticks = hand_ticks();
  c.step(Vector2(kNaN, 0), ticks[0].qd, ticks[0].ref, 1e-3);
  // valid ticks while latched command safe_torque and must not adapt on it
  for (int k = 1; k < 3; ++k) {
    const ControlOutput out = c.step(ticks[k].q, ticks[k].qd, ticks[k].ref, 1e-3);
    EXPECT_TRUE(has(out.status, Status::fault_timeout)) << k;
    EXPECT_EQ(c.theta_hat(), model.parameters()) << k;
  }
  const ControlOutput out = c.step(ticks[3].q, ticks[3].qd, ticks[3].ref, 1e-3);
  EXPECT_FALSE(is_fault(out.status));
  EXPECT_NE(c.theta_hat(), model.parameters());  // recovered: adapting again
}

// Adaptive control under saturation: on a tick whose torque the guard clipped, the adaptation
// law's premise (τ = Y θ̂ - K s was applied) fails, so θ̂ is held, as on fault ticks; on the next
// unclipped tick it adapts again, by exactly the unclipped update.
TEST(SlotineLiController, ThetaIsFrozenOnATorqueLimitedTick) {
  const TwoLinkNominalModel model(loaded_arm(FrictionModel::sign));
  SlotineLiConfig cfg;
  cfg.Gamma = Eigen::MatrixXd::Identity(9, 9);
  SlotineLiConfig limited_cfg = cfg;
  limited_cfg.safety.torque_limit = Vector2(2.0, 2.0);  // below each hand tick's largest |τ_i|
  const std::vector<Tick> ticks = hand_ticks();
  SlotineLiController limited(limited_cfg, model), free(cfg, model);
  for (const Tick& t : ticks) {
    const ControlOutput out = limited.step(t.q, t.qd, t.ref, 1e-3);
    ASSERT_TRUE(has(out.status, Status::torque_limited));
    ASSERT_FALSE(is_fault(out.status));
    EXPECT_EQ(limited.theta_hat(), model.parameters());  // held over every clipped tick
    free.step(t.q, t.qd, t.ref, 1e-3);
  }
  // without the limit the same ticks adapt: the freeze did something
  EXPECT_GT((free.theta_hat() - model.parameters()).cwiseAbs().maxCoeff(), 1e-6);
  // a tick within the limit adapts again, by the update of a controller that never saturated:
  // the arm upright (ĝ = 0), at rest on the reference but moving slowly (e = 0, e' = s = 0.01,
  // q'r = 0: no friction), so τ = M̂ q''r - K s is small and Yᵀ s is not zero
  Tick small;
  small.q = small.ref.q = Vector2(M_PI / 2, 0.0);
  small.qd = Vector2(0.01, 0.01);
  small.ref.qd = small.ref.qdd = Vector2::Zero();
  SlotineLiController fresh(cfg, model);
  const ControlOutput a = limited.step(small.q, small.qd, small.ref, 1e-3);
  const ControlOutput b = fresh.step(small.q, small.qd, small.ref, 1e-3);
  ASSERT_FALSE(has(a.status, Status::torque_limited));
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(limited.theta_hat(), fresh.theta_hat());
}

// --- the fault protocol ------------------------------------------------------------------------

using Make2 = std::function<std::unique_ptr<Controller>(FaultTorque)>;

std::vector<std::pair<std::string, Make2>> two_joint_controllers() {
  const TwoLinkNominalModel model(loaded_arm(FrictionModel::sign));
  return {
      {"PDGravity",
       [model](FaultTorque f) {
         PDGravityConfig c;
         c.safety.fault_torque = f;
         return std::make_unique<PDGravityController>(c, model);
       }},
      {"ComputedTorque",
       [model](FaultTorque f) {
         ComputedTorqueConfig c;
         c.safety.fault_torque = f;
         return std::make_unique<ComputedTorqueController>(c, model);
       }},
      {"SlotineLi",
       [model](FaultTorque f) {
         SlotineLiConfig c;
         c.Gamma = 0.5 * Eigen::MatrixXd::Identity(9, 9);
         c.safety.fault_torque = f;
         return std::make_unique<SlotineLiController>(c, model);
       }},
  };
}

TEST(Baselines, FaultTickGivesTheFallbackAndRecoveryMatchesAnUndisturbedTwin) {
  const std::vector<Tick> ticks = hand_ticks();
  for (const auto& [name, make] : two_joint_controllers()) {
    for (FaultTorque mode : {FaultTorque::hold_last, FaultTorque::zero}) {
      for (int channel = 0; channel < 6; ++channel) {
        for (double value : {kNaN, kInf, 1e300}) {
          const std::unique_ptr<Controller> c = make(mode), twin = make(mode);
          const ControlOutput first = c->step(ticks[0].q, ticks[0].qd, ticks[0].ref, 1e-3);
          twin->step(ticks[0].q, ticks[0].qd, ticks[0].ref, 1e-3);
          Tick bad = ticks[1];
          double dt = 1e-3;
          Vector2* targets[] = {&bad.q, &bad.qd, &bad.ref.q, &bad.ref.qd, &bad.ref.qdd};
          if (channel < 5)
            (*targets[channel])[1] = value;
          else
            dt = value == 1e300 ? -1e-3 : value;  // a bad period
          const std::string where = name + " channel " + std::to_string(channel);
          const ControlOutput out = c->step(bad.q, bad.qd, bad.ref, dt);
          EXPECT_TRUE(has(out.status, Status::measurement_fault)) << where;
          EXPECT_EQ(out.tau, mode == FaultTorque::hold_last ? first.tau : Vector2::Zero()) << where;
          // the next valid ticks are bit for bit what a twin that never saw the fault computes
          for (std::size_t k = 2; k < ticks.size(); ++k) {
            const ControlOutput a = c->step(ticks[k].q, ticks[k].qd, ticks[k].ref, 1e-3);
            const ControlOutput b = twin->step(ticks[k].q, ticks[k].qd, ticks[k].ref, 1e-3);
            EXPECT_FALSE(is_fault(a.status)) << where;
            EXPECT_EQ(a.tau, b.tau) << where;
          }
          if (name == "SlotineLi")
            EXPECT_EQ(dynamic_cast<SlotineLiController&>(*c).theta_hat(),
                      dynamic_cast<SlotineLiController&>(*twin).theta_hat())
                << where;
        }
      }
    }
  }
}

TEST(Baselines, TorqueLimitsClipAsForPd) {
  PDGravityConfig cfg;
  cfg.safety.torque_limit = Vector2(1.0, 2.0);
  PDGravityController c(cfg, TwoLinkNominalModel(ArmParams{}));
  const ControlOutput out = c.step(Vector2(0, 0), Vector2(0, 0), ReferenceSample{}, 1e-3);
  // ĝ(0) = (e + f, f) = (31.4, 11.3) N m exceeds both limits
  EXPECT_TRUE(has(out.status, Status::torque_limited));
  EXPECT_EQ(out.tau, Vector2(1.0, 2.0));
}

// A Dynamic output of the wrong size is refused without stepping.
TEST(Baselines, DynamicSizesAreMeasurementFaults) {
  DecoupledNominal<Dynamic> model(Eigen::VectorXd::Constant(3, 2.0),
                                  Eigen::VectorXd::Constant(3, 1.0));
  SlotineLiConfigT<Dynamic> cfg(3);
  cfg.Gamma = Eigen::MatrixXd::Identity(6, 6);
  SlotineLiControllerT<Dynamic> c(cfg, model);
  ControlOutputT<Dynamic> wrong(2), right(3);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  ReferenceSampleT<Dynamic> r(3);
  c.step_into(q, q, r, 1e-3, wrong);
  EXPECT_EQ(wrong.status, Status::measurement_fault);
  c.step_into(Eigen::VectorXd::Zero(2), q, r, 1e-3, right);
  EXPECT_TRUE(has(right.status, Status::measurement_fault));
  EXPECT_EQ(c.theta_hat(), model.parameters());
}

// --- every config check ----------------------------------------------------------------------

TEST(Baselines, EveryConfigCheckNamesItsField) {
  const TwoLinkNominalModel model(ArmParams{});
  for (double bad : {-1.0, kNaN, kInf}) {
    {
      PDGravityConfig c;
      c.kp[1] = bad;
      expect_config_error([&] { PDGravityController(c, model); }, "PDGravityConfig.kp");
      c = PDGravityConfig{};
      c.kd[0] = bad;
      expect_config_error([&] { PDGravityController(c, model); }, "PDGravityConfig.kd");
    }
    {
      ComputedTorqueConfig c;
      c.kp[0] = bad;
      expect_config_error([&] { ComputedTorqueController(c, model); }, "ComputedTorqueConfig.kp");
      c = ComputedTorqueConfig{};
      c.kd[1] = bad;
      expect_config_error([&] { ComputedTorqueController(c, model); }, "ComputedTorqueConfig.kd");
    }
    {
      SlotineLiConfig c;
      c.Gamma = Eigen::MatrixXd::Identity(9, 9);
      c.Lambda[0] = bad;
      expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Lambda");
      c.Lambda = Vector2(5, 5);
      c.k[1] = bad;
      expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.k");
      c.k = Vector2(20, 20);
      c.Gamma(2, 2) = bad;
      expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Gamma");
    }
  }
  SlotineLiConfig c;
  // Γ: missing, wrong size, not symmetric, not positive semidefinite
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Gamma");
  c.Gamma = Eigen::MatrixXd::Identity(8, 8);
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Gamma");
  c.Gamma = Eigen::MatrixXd::Identity(9, 9);
  c.Gamma(0, 1) = 0.5;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Gamma");
  c.Gamma = Eigen::MatrixXd::Identity(9, 9);
  c.Gamma(4, 4) = -1e-3;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.Gamma");
  c.Gamma = Eigen::MatrixXd::Identity(9, 9);
  EXPECT_NO_THROW(SlotineLiController(c, model));
  // projection bounds: one missing, wrong size, inverted, NaN, not holding the model's θ
  const Eigen::VectorXd theta = model.parameters();
  c.theta_min = theta.array() - 1;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.theta_max");
  c.theta_max = theta.head(8).array() + 1;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.theta_max");
  c.theta_max = theta.array() + 1;
  EXPECT_NO_THROW(SlotineLiController(c, model));
  c.theta_max[3] = c.theta_min[3] - 1;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.theta_min");
  c.theta_max[3] = kNaN;
  expect_config_error([&] { SlotineLiController(c, model); }, "SlotineLiConfig.theta_min");
  c.theta_max = theta.array() + 1;
  c.theta_min[6] = theta[6] + 0.5;  // min ≤ max, but θ(0) below the box
  expect_config_error([&] { SlotineLiController(c, model); },
                      "SlotineLiConfig.theta_min, theta_max");
  // the safety sub-config carries its owner's name
  PDGravityConfig p;
  p.safety.measurement_bound = -1;
  expect_config_error([&] { PDGravityController(p, model); },
                      "PDGravityConfig.safety.measurement_bound");
  ComputedTorqueConfig ct;
  ct.safety.max_hold_ticks = -1;
  expect_config_error([&] { ComputedTorqueController(ct, model); },
                      "ComputedTorqueConfig.safety.max_hold_ticks");
  SlotineLiConfig sl;
  sl.Gamma = Eigen::MatrixXd::Identity(9, 9);
  sl.safety.recovery_ticks = 0;
  expect_config_error([&] { SlotineLiController(sl, model); },
                      "SlotineLiConfig.safety.recovery_ticks");
}

// PD + gravity's and computed torque's configs are one struct over two laws, and two types: the
// bindings make one Python class per C++ type (PDGravityConfig, ComputedTorqueConfig).
static_assert(
    std::is_same_v<PDGravityConfigT<Dynamic>, ModelBasedPDConfigT<Dynamic, PDGravityLaw>>);
static_assert(std::is_same_v<ComputedTorqueConfig, ModelBasedPDConfigT<2, ComputedTorqueLaw>>);
static_assert(!std::is_same_v<PDGravityConfigT<2>, ComputedTorqueConfigT<2>>);

template <int N>
void expect_law_defaults_and_names() {
  const Eigen::Index n = N == Dynamic ? 3 : N;
  PDGravityConfigT<N> pg(n);
  ComputedTorqueConfigT<N> ct(n);
  EXPECT_EQ(pg.kp, Vector<N>::Constant(n, 10.0));  // PD's gains
  EXPECT_EQ(pg.kd, Vector<N>::Constant(n, 5.0));
  EXPECT_EQ(ct.kp, Vector<N>::Constant(n, 100.0));  // both poles at -10 rad/s
  EXPECT_EQ(ct.kd, Vector<N>::Constant(n, 20.0));
  EXPECT_NE(std::string(std::get<0>(PDGravityConfigT<N>::fields()).doc),
            std::get<0>(ComputedTorqueConfigT<N>::fields()).doc);  // units of their own
  pg.kd[0] = -1.0;
  expect_config_error([&] { pg.validate(); }, "PDGravityConfig.kd");
  ct.kp[n - 1] = std::numeric_limits<double>::quiet_NaN();
  expect_config_error([&] { ct.validate(); }, "ComputedTorqueConfig.kp");
  ct = ComputedTorqueConfigT<N>(n);
  ct.safety.recovery_ticks = 0;
  expect_config_error([&] { ct.validate(); }, "ComputedTorqueConfig.safety.recovery_ticks");
}

TEST(Baselines, TheModelBasedPDConfigsKeepTheirLawsDefaultsAndNames) {
  expect_law_defaults_and_names<2>();
  expect_law_defaults_and_names<Dynamic>();
}

TEST(Baselines, DynamicSizesAreChecked) {
  const DecoupledNominal<Dynamic> model3(Eigen::VectorXd::Constant(3, 2.0),
                                         Eigen::VectorXd::Constant(3, 1.0));
  // gains of the wrong size
  PDGravityConfigT<Dynamic> p(3);
  p.kp = Eigen::VectorXd::Constant(2, 1.0);
  expect_config_error([&] { PDGravityControllerT<Dynamic>(p, model3); }, "PDGravityConfig.kp");
  ComputedTorqueConfigT<Dynamic> ct(3);
  ct.kd = Eigen::VectorXd::Constant(4, 1.0);
  expect_config_error([&] { ComputedTorqueControllerT<Dynamic>(ct, model3); },
                      "ComputedTorqueConfig.kd");
  SlotineLiConfigT<Dynamic> sl(3);
  sl.Gamma = Eigen::MatrixXd::Identity(6, 6);
  sl.Lambda = Eigen::VectorXd::Constant(2, 1.0);
  expect_config_error([&] { SlotineLiControllerT<Dynamic>(sl, model3); }, "SlotineLiConfig.Lambda");
  // no joints
  expect_config_error([&] { PDGravityControllerT<Dynamic>(PDGravityConfigT<Dynamic>(), model3); },
                      "PDGravityConfig");
  // a model of another joint count
  const DecoupledNominal<Dynamic> model2(Eigen::VectorXd::Constant(2, 2.0),
                                         Eigen::VectorXd::Constant(2, 1.0));
  expect_config_error([&] { PDGravityControllerT<Dynamic>(PDGravityConfigT<Dynamic>(3), model2); },
                      "PDGravity model");
  expect_config_error(
      [&] { ComputedTorqueControllerT<Dynamic>(ComputedTorqueConfigT<Dynamic>(3), model2); },
      "ComputedTorque model");
  SlotineLiConfigT<Dynamic> sl2(3);
  sl2.Gamma = Eigen::MatrixXd::Identity(4, 4);
  expect_config_error([&] { SlotineLiControllerT<Dynamic>(sl2, model2); }, "SlotineLi model");
}

// --- the real-time rules: no allocation per tick ------------------------------------------------

TEST(Baselines, NoAllocationPerTickTwoJointsAndDynamic) {
  const TwoLinkNominalModel two(loaded_arm(FrictionModel::smooth));
  SlotineLiConfig sl;
  sl.Gamma = Eigen::MatrixXd::Identity(9, 9);
  sl.theta_min = two.parameters().array() - 10;
  sl.theta_max = two.parameters().array() + 10;
  PDGravityController pg(PDGravityConfig{}, two);
  ComputedTorqueController ct(ComputedTorqueConfig{}, two);
  SlotineLiController sli(sl, two);
  nc_test::expect_no_allocation<2>(pg, 2, 0.9);
  nc_test::expect_no_allocation<2>(ct, 2, 0.9);
  nc_test::expect_no_allocation<2>(sli, 2, 0.9);
  const Eigen::Index n = 7;
  const DecoupledNominal<Dynamic> dyn(Eigen::VectorXd::Constant(n, 2.0),
                                      Eigen::VectorXd::Constant(n, 1.0));
  SlotineLiConfigT<Dynamic> sld(n);
  sld.Gamma = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  sld.theta_min = Eigen::VectorXd::Zero(2 * n);
  sld.theta_max = Eigen::VectorXd::Constant(2 * n, 10.0);
  PDGravityControllerT<Dynamic> pgd(PDGravityConfigT<Dynamic>(n), dyn);
  ComputedTorqueControllerT<Dynamic> ctd(ComputedTorqueConfigT<Dynamic>(n), dyn);
  SlotineLiControllerT<Dynamic> slid(sld, dyn);
  nc_test::expect_no_allocation<Dynamic>(pgd, n, 0.9);
  nc_test::expect_no_allocation<Dynamic>(ctd, n, 0.9);
  nc_test::expect_no_allocation<Dynamic>(slid, n, 0.9);
}

// --- closed loop ------------------------------------------------------------------------------

double rms_error(const SimLog& log, double from_t) {
  double sum = 0;
  std::int64_t count = 0;
  const std::int64_t n = log.joints;
  for (std::int64_t k = 0; k < log.samples; ++k) {
    if (log.t[k] < from_t) continue;
    for (std::int64_t j = 0; j < n; ++j) {
      const double e = log.q[n * k + j] - log.q_ref[n * k + j];
      sum += e * e;
    }
    ++count;
  }
  return std::sqrt(sum / static_cast<double>(count));
}

// With the exact model, computed torque makes e'' + Kd e' + Kp e = 0: started on the
// reference, the error stays at the integrator's (here 6 joints, fixed N and Dynamic alike).
template <int N>
void computed_torque_with_exact_model_tracks(Eigen::Index n) {
  using Vec = Vector<N>;
  Vec m(n), nu(n), amp(n), freq(n), phase(n), offset(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    m[i] = 0.5 + 0.3 * static_cast<double>(i);
    nu[i] = 0.2 + 0.1 * static_cast<double>(i);
    amp[i] = 0.5;
    freq[i] = 1.0 + 0.2 * static_cast<double>(i);
    phase[i] = 0.0;
    offset[i] = 0.0;
  }
  DecoupledJoints<N> plant(m, nu);
  const SinusoidReferenceT<N> ref(amp, freq, phase, offset);
  SimConfigT<N> sim(n);
  sim.dt = 1e-3;
  sim.duration = 5.0;
  sim.q0 = ref.sample(0).q;
  sim.qd0 = ref.sample(0).qd;
  ComputedTorqueControllerT<N> exact(ComputedTorqueConfigT<N>(n), DecoupledNominal<N>(m, nu));
  ComputedTorqueControllerT<N> wrong(ComputedTorqueConfigT<N>(n),
                                     DecoupledNominal<N>(0.5 * m, Vec::Zero(n)));
  const double rms_exact = rms_error(simulate(sim, plant, exact, ref), 0.0);
  const double rms_wrong = rms_error(simulate(sim, plant, wrong, ref), 0.0);
  // the torque is held over a tick: the error is O(dt), far below the wrong model's
  EXPECT_LT(rms_exact, 1e-3);
  EXPECT_GT(rms_wrong, 10 * rms_exact);
}

TEST(ComputedTorqueController, ExactModelTracksSixJoints) {
  computed_torque_with_exact_model_tracks<6>(6);
  computed_torque_with_exact_model_tracks<Dynamic>(6);
}

// --- friction compensation at a velocity reversal ---------------------------------------------

// The law computed torque had before: the model's inverse dynamics with the friction at the
// measured velocity, F̂(q'), held over the tick (what TwoLinkNominalModel's inverse dynamics
// gives with v = q').
class MeasuredFrictionComputedTorque final : public Controller {
 public:
  MeasuredFrictionComputedTorque(const ComputedTorqueConfig& c, const TwoLinkNominalModel& m)
      : Controller(c.safety), config_(c), model_(m) {}

 protected:
  void law_into(const Vector2& q, const Vector2& qd, const ReferenceSample& ref, double,
                ControlOutput& out) noexcept override {
    const Vector2 a =
        ref.qdd - config_.kd.cwiseProduct(qd - ref.qd) - config_.kp.cwiseProduct(q - ref.q);
    model_.inverse_dynamics_into(q, qd, a, qd, out.tau);
  }

 private:
  ComputedTorqueConfig config_;
  TwoLinkNominalModel model_;
};

// Ticks at which joint i sticks: |q'_i| below 1e-2 rad/s while the reference moves at more than
// 0.1 rad/s; and the largest |e| over the run.
struct Sticking {
  std::int64_t stuck_ticks = 0;
  double max_error = 0;
};
Sticking sticking(const SimLog& log) {
  Sticking r;
  for (std::int64_t k = 0; k < log.samples; ++k)
    for (int j = 0; j < 2; ++j) {
      const std::int64_t i = 2 * k + j;
      r.stuck_ticks += std::abs(log.qd[i]) < 1e-2 && std::abs(log.qd_ref[i]) > 0.1;
      r.max_error = std::max(r.max_error, std::abs(log.q[i] - log.q_ref[i]));
    }
  return r;
}

// A light two-link arm (0.3 kg links of 0.3 m: M22 ≈ 2.4e-3 kg m², a wrist's inertia) with
// Coulomb friction κ sign(q'), κ = 1 N m, under computed torque on its exact model, started on
// the paper's reference (q* = (sin t, cos t): every joint reverses every π s). Compensating
// κ sign(q') on the measured velocity, held over the 0.1 ms tick, traps each reversal: q'
// crosses zero within the tick, the plant's friction flips while the held compensation does not,
// and the 2κ difference pushes q' back, so the joint stays at q' ≈ 0 while q*' grows, until the
// PD terms M (Kp e + Kd e') outgrow 2κ (an error of order 2κ / (M Kp), here above a radian).
// Compensating F̂(q*') (the law now) does not stick. (On the paper's heavier arm the same trap
// costs less, a largest |e| of 8e-4 rad against 1.7e-5; issue 26 found it on the UR5's wrist.)
TEST(ComputedTorqueController, FrictionAtTheDesiredVelocityDoesNotStickAtAReversal) {
  ArmParams p;
  p.m1 = p.m2 = 0.3;
  p.l1 = p.l2 = 0.3;
  p.r1 = p.r2 = 0.05;
  p.nu = Vector2(0.05, 0.05);
  p.kappa = Vector2(1.0, 1.0);
  const TwoLinkNominalModel exact(p);
  const TwoLinkArm arm(p);
  const SinusoidReference ref = SinusoidReference::paper();
  SimConfig sim;
  sim.duration = 4.0;  // a reversal of each joint
  sim.q0 = ref.sample(0).q;
  sim.qd0 = ref.sample(0).qd;
  const ComputedTorqueConfig cfg;
  ComputedTorqueController now(cfg, exact);
  MeasuredFrictionComputedTorque before(cfg, exact);
  const Sticking a = sticking(simulate(sim, arm, now, ref));
  const Sticking b = sticking(simulate(sim, arm, before, ref));
  std::cout << "stuck ticks: F(q*') " << a.stuck_ticks << ", F(q') " << b.stuck_ticks
            << "; max |e|: " << a.max_error << " against " << b.max_error << " rad\n";
  // |q*'| passes 1e-2 -> 0.1 rad/s in about 0.09 s at each reversal: a joint that follows spends
  // no tick with |q'| < 1e-2 while |q*'| > 0.1; the stuck one spends thousands (measured: 0
  // against 21544, max |e| 2.2e-4 against 1.24 rad)
  EXPECT_EQ(a.stuck_ticks, 0);
  EXPECT_GT(b.stuck_ticks, 5000);
  EXPECT_LT(a.max_error, 1e-3);
  EXPECT_GT(b.max_error, 0.5);
}

// Slotine-Li on the paper's arm and reference, 20 s at 10 kHz, with a wrong nominal model (the
// truth's masses +20 % and a 0.5 kg payload the model does not know): adaptation on tracks
// better than adaptation off (Γ = 0), the ablation that must lose.
TEST(SlotineLiController, AdaptationBeatsItsAblationWithAWrongModel) {
  const ArmParams truth = loaded_arm(FrictionModel::sign);
  ModelErrors errors;
  errors.mass_scale = 1 / 1.2;
  errors.payload_known = false;
  const TwoLinkNominalModel model = TwoLinkNominalModel::with_errors(truth, errors);
  const TwoLinkArm arm(truth);
  const SinusoidReference ref = SinusoidReference::paper();
  SimConfig sim;
  sim.log_every = 100;
  const auto run = [&](double gamma) {
    SlotineLiConfig cfg;
    cfg.Gamma = gamma * Eigen::MatrixXd::Identity(9, 9);
    SlotineLiController c(cfg, model);
    const SimLog log = simulate(sim, arm, c, ref);
    EXPECT_FALSE(log.diverged);
    return std::pair{rms_error(log, 10.0), c.theta_hat()};
  };
  const auto [rms_on, theta_on] = run(10.0);
  const auto [rms_off, theta_off] = run(0.0);
  RecordProperty("rms_adaptive", std::to_string(rms_on));
  RecordProperty("rms_fixed", std::to_string(rms_off));
  std::cout << "Slotine-Li RMS over 10-20 s: adaptive " << rms_on << " rad, Gamma = 0 " << rms_off
            << " rad\n";
  // measured: 0.0069 against 0.128 rad (Γ = 0.3 I gives 0.104: too slow to call a win)
  EXPECT_LT(rms_on, 0.5 * rms_off);
  // the ablation really did not adapt, and adaptation moved θ̂ (toward the heavier truth's
  // gravity parameter f)
  EXPECT_EQ(theta_off, model.parameters());
  const double f_truth = TwoLinkNominalModel(truth).parameters()[4];
  EXPECT_LT(std::abs(theta_on[4] - f_truth), std::abs(model.parameters()[4] - f_truth));
}

}  // namespace
