// The plant of docs/theory.md section 2, checked against an independent derivation from the link
// geometry (solid cylinders plus a point payload), against its structural properties, and
// against the behaviour of its integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "neurocore/config_error.hpp"
#include "neurocore/two_link_arm.hpp"

namespace {

using namespace neurocore;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Random but physical parameters: every property below must hold for any of them.
ArmParams random_params(std::mt19937_64& rng, bool payload) {
  std::uniform_real_distribution<double> mass(0.1, 5.0), length(0.2, 2.0), radius(0.01, 0.6);
  ArmParams p;
  p.m1 = mass(rng);
  p.m2 = mass(rng);
  p.l1 = length(rng);
  p.l2 = length(rng);
  p.r1 = radius(rng);
  p.r2 = radius(rng);
  p.m_load = payload ? mass(rng) : 0.0;
  return p;
}

ArmParams frictionless(ArmParams p) {
  p.nu.setZero();
  p.kappa.setZero();
  return p;
}

Vector2 random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng)};
}

// --- an independent model: energies from the geometry, not from M, V, G ----------------------

// Kinetic and potential energy of the arm written from first principles: link i is a solid
// cylinder rotating about an axis through its centre of mass perpendicular to its length,
// I_i = m_i (r_i²/4 + l_i²/12); link 2's centre of mass and the payload move with the chain.
struct FirstPrinciples {
  ArmParams p;

  double kinetic(const Vector2& q, const Vector2& qd) const {
    const double w1 = qd[0], w12 = qd[0] + qd[1];
    const double I1 = p.m1 * (p.r1 * p.r1 / 4 + p.l1 * p.l1 / 12);
    const double I2 = p.m2 * (p.r2 * p.r2 / 4 + p.l2 * p.l2 / 12);
    // link 1 turns about joint 1: parallel-axis theorem with the centre at l1/2
    const double t1 = 0.5 * (I1 + p.m1 * p.l1 * p.l1 / 4) * w1 * w1;
    // velocity of a point at distance d along link 2: d/dt [l1 (c1, s1) + d (c12, s12)]
    auto speed2 = [&](double d) {
      const double vx = -p.l1 * std::sin(q[0]) * w1 - d * std::sin(q[0] + q[1]) * w12;
      const double vy = p.l1 * std::cos(q[0]) * w1 + d * std::cos(q[0] + q[1]) * w12;
      return vx * vx + vy * vy;
    };
    const double t2 = 0.5 * p.m2 * speed2(p.l2 / 2) + 0.5 * I2 * w12 * w12;
    const double tl = 0.5 * p.m_load * speed2(p.l2);
    return t1 + t2 + tl;
  }

  // heights measured up from joint 1, zero with both links horizontal
  double potential(const Vector2& q) const {
    const double y1 = p.l1 * std::sin(q[0]), y12 = p.l2 * std::sin(q[0] + q[1]);
    return p.g * (p.m1 * y1 / 2 + p.m2 * (y1 + y12 / 2) + p.m_load * (y1 + y12));
  }

  double lagrangian(const Vector2& q, const Vector2& qd) const {
    return kinetic(q, qd) - potential(q);
  }

  // ∂L/∂q' by central differences. L is quadratic in q', so the difference is exact up to
  // rounding and h can be large (rounding error ~ eps |L| / h).
  Vector2 dL_dqd(const Vector2& q, const Vector2& qd) const {
    const double h = 1e-3;
    Vector2 g;
    for (int i = 0; i < 2; ++i) {
      Vector2 e = Vector2::Zero();
      e[i] = h;
      g[i] = (lagrangian(q, qd + e) - lagrangian(q, qd - e)) / (2 * h);
    }
    return g;
  }

  Vector2 dL_dq(const Vector2& q, const Vector2& qd) const {
    const double h = 1e-5;  // truncation h² |L'''| ~ 1e-10, rounding eps |L| / h ~ 1e-10
    Vector2 g;
    for (int i = 0; i < 2; ++i) {
      Vector2 e = Vector2::Zero();
      e[i] = h;
      g[i] = (lagrangian(q + e, qd) - lagrangian(q - e, qd)) / (2 * h);
    }
    return g;
  }

  // The Euler-Lagrange torque d/dt ∂L/∂q' - ∂L/∂q along the motion (q, q', q''): the time
  // derivative is a central difference along (q + s q', q' + s q'').
  Vector2 euler_lagrange(const Vector2& q, const Vector2& qd, const Vector2& qdd) const {
    const double h = 1e-4;
    const Vector2 ddt =
        (dL_dqd(q + h * qd, qd + h * qdd) - dL_dqd(q - h * qd, qd - h * qdd)) / (2 * h);
    return ddt - dL_dq(q, qd);
  }
};

// --- M, V, G, F ------------------------------------------------------------------------------

TEST(TwoLinkArm, MassMatrixMatchesTheoryFormulaAndIsSymmetricPositiveDefinite) {
  std::mt19937_64 rng(1);
  std::vector<ArmParams> params{ArmParams{}};
  for (int i = 0; i < 20; ++i) params.push_back(random_params(rng, i % 2 == 1));
  for (const ArmParams& p : params) {
    const TwoLinkArm arm(p);
    for (int k = 0; k < 200; ++k) {
      const Vector2 q = random_vector(rng, 10.0);
      const Matrix2 M = arm.mass_matrix(q);
      // docs/theory.md section 2, typed in from the text
      const double c2 = std::cos(q[1]), l1 = p.l1, l2 = p.l2, mL = p.m_load;
      const double m11 = p.m1 * (p.r1 * p.r1 / 4 + l1 * l1 / 3) +
                         p.m2 * (l1 * l1 + p.r2 * p.r2 / 4 + l2 * l2 / 3 + l1 * l2 * c2) +
                         mL * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2);
      const double m12 =
          p.m2 * (p.r2 * p.r2 / 4 + l2 * l2 / 3 + l1 * l2 * c2 / 2) + mL * (l2 * l2 + l1 * l2 * c2);
      const double m22 = p.m2 * (p.r2 * p.r2 / 4 + l2 * l2 / 3) + mL * l2 * l2;
      const double tol = 1e-13 * m11;  // a few roundings of sums of the same terms
      EXPECT_NEAR(M(0, 0), m11, tol);
      EXPECT_NEAR(M(0, 1), m12, tol);
      EXPECT_NEAR(M(1, 1), m22, tol);
      EXPECT_EQ(M(0, 1), M(1, 0));
      // a symmetric 2x2 matrix is positive definite iff M11 > 0 and det M > 0
      EXPECT_GT(M(0, 0), 0.0);
      EXPECT_GT(M.determinant(), 1e-9 * M(0, 0) * M(1, 1));
      // and the kinetic energy it defines is the one of the geometry
      const Vector2 qd = random_vector(rng, 5.0);
      const FirstPrinciples fp{p};
      EXPECT_NEAR(arm.kinetic_energy(q, qd), fp.kinetic(q, qd), 1e-12 * (1 + fp.kinetic(q, qd)));
      EXPECT_NEAR(arm.potential_energy(q), fp.potential(q), 1e-12 * (1 + p.g * 10 * (l1 + l2)));
    }
  }
}

TEST(TwoLinkArm, MdotMinusTwoVIsSkewSymmetric) {
  std::mt19937_64 rng(2);
  for (int c = 0; c < 20; ++c) {
    const TwoLinkArm arm(c == 0 ? ArmParams{} : random_params(rng, c % 2 == 0));
    for (int k = 0; k < 100; ++k) {
      const Vector2 q = random_vector(rng, 10.0), qd = random_vector(rng, 5.0);
      // M' = dM/dt = directional derivative of M(q) along q', central difference: truncation
      // h² |M'''| |q'|³ ~ 1e-10 |M| |q'|³, rounding eps |M| / h ~ 1e-11 |M|
      const double h = 1e-5;
      const Matrix2 Mdot = (arm.mass_matrix(q + h * qd) - arm.mass_matrix(q - h * qd)) / (2 * h);
      const Matrix2 N = Mdot - 2 * arm.coriolis_matrix(q, qd);
      const double scale = arm.mass_matrix(q).norm() * (1 + qd.squaredNorm() * qd.norm());
      EXPECT_LT((N + N.transpose()).norm(), 1e-8 * scale)
          << "q = " << q.transpose() << ", qd = " << qd.transpose();
      // and the skew part is not trivially zero: the property is about V, not about nothing
      if (std::abs(std::sin(q[1])) > 0.1 && qd.norm() > 1.0) {
        EXPECT_GT(N.norm(), 1e-3);
      }
    }
  }
}

TEST(TwoLinkArm, ClosedFormEqualsEulerLagrangeOfTheGeometry) {
  std::mt19937_64 rng(3);
  for (int c = 0; c < 20; ++c) {
    // friction is not part of the Lagrangian: off here
    const ArmParams p = frictionless(c == 0 ? ArmParams{} : random_params(rng, c % 2 == 1));
    const TwoLinkArm arm(p);
    const FirstPrinciples fp{p};
    for (int k = 0; k < 50; ++k) {
      const Vector2 q = random_vector(rng, 4.0), qd = random_vector(rng, 3.0),
                    qdd = random_vector(rng, 10.0);
      const Vector2 closed = arm.inverse_dynamics(q, qd, qdd);  // M q'' + V q' + G
      const Vector2 lagrange = fp.euler_lagrange(q, qd, qdd);
      // nested differences: outer truncation h² ~ 1e-8 and inner rounding / h ~ 1e-8, relative
      // to the size of the terms; a wrong coefficient anywhere is an O(1) relative error
      const double scale = 1 + (arm.mass_matrix(q) * qdd).norm() +
                           (arm.coriolis_matrix(q, qd) * qd).norm() + arm.gravity(q).norm();
      EXPECT_LT((closed - lagrange).norm(), 1e-6 * scale)
          << "closed " << closed.transpose() << " vs Euler-Lagrange " << lagrange.transpose();
      // G alone is the gradient of the potential
      EXPECT_LT((arm.gravity(q) + fp.dL_dq(q, Vector2::Zero())).norm(), 1e-8 * scale);
    }
  }
}

TEST(TwoLinkArm, FrictionModels) {
  ArmParams p;
  p.nu = Vector2(0.3, 0.7);
  p.kappa = Vector2(0.8, 1.1);
  const TwoLinkArm sign_arm(p);
  const Vector2 f = sign_arm.friction(Vector2(2.0, -0.5));
  EXPECT_DOUBLE_EQ(f[0], 0.3 * 2.0 + 0.8);
  EXPECT_DOUBLE_EQ(f[1], 0.7 * -0.5 - 1.1);
  EXPECT_EQ(sign_arm.friction(Vector2::Zero()), Vector2::Zero());  // sign(0) = 0

  p.friction_model = FrictionModel::smooth;
  double previous_gap = kInf;
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6}) {
    p.friction_epsilon = eps;
    const TwoLinkArm arm(p);
    const Vector2 qd(0.01, -0.003);
    const Vector2 smooth = arm.friction(qd);
    for (int i = 0; i < 2; ++i)
      EXPECT_DOUBLE_EQ(smooth[i], p.nu[i] * qd[i] + p.kappa[i] * std::tanh(qd[i] / eps));
    EXPECT_EQ(arm.friction(Vector2::Zero()), Vector2::Zero());  // tanh(0) = 0, odd
    EXPECT_EQ(arm.friction(-qd), -smooth);
    // approaches the sign model as ε -> 0, monotonically
    const double gap = (smooth - sign_arm.friction(qd)).norm();
    EXPECT_TRUE(gap < previous_gap || gap == 0) << gap << " after " << previous_gap;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-12);  // tanh(3000) is 1 in double precision
}

TEST(TwoLinkArm, ForwardAndInverseDynamicsRoundTrip) {
  std::mt19937_64 rng(4);
  for (int c = 0; c < 20; ++c) {
    ArmParams p = c == 0 ? ArmParams{} : random_params(rng, c % 2 == 1);
    if (c % 3 == 0) p.friction_model = FrictionModel::smooth;
    const TwoLinkArm arm(p);
    for (int k = 0; k < 100; ++k) {
      const Vector2 q = random_vector(rng, 10.0), qd = random_vector(rng, 5.0),
                    tau = random_vector(rng, 50.0);
      const Vector2 qdd = arm.forward_dynamics(q, qd, tau);
      const Vector2 back = arm.inverse_dynamics(q, qd, qdd);
      // one 2x2 solve and one product, both well conditioned (cond M < 1e3 here), on terms of
      // size |τ| + |V q'| + |G| ≤ ~1e3: about 1e-13 absolute
      const double scale =
          1 + tau.norm() + (arm.coriolis_matrix(q, qd) * qd).norm() + arm.gravity(q).norm();
      EXPECT_LT((back - tau).norm(), 1e-12 * scale);
      // and the other way round
      const Vector2 qdd2 = arm.forward_dynamics(q, qd, arm.inverse_dynamics(q, qd, qdd));
      EXPECT_LT((qdd2 - qdd).norm(), 1e-12 * (1 + qdd.norm()) * scale);
    }
  }
}

// --- integration -----------------------------------------------------------------------------

TEST(TwoLinkArm, Rk4ConservesEnergyWithoutFriction) {
  for (double payload : {0.0, 1.5}) {
    ArmParams p = frictionless(ArmParams{});
    p.m_load = payload;
    const TwoLinkArm arm(p);
    ArmState x{Vector2(0.3, -0.5), Vector2(3.14, 0.6)};  // a whirling, chaotic motion
    const double e0 = arm.energy(x.q, x.qd);
    // relative to the energy scale of the motion: kinetic plus the potential's range
    const double scale = arm.kinetic_energy(x.q, x.qd) + arm.gravity(Vector2::Zero()).sum();
    double worst = 0;
    for (int k = 0; k < 100000; ++k) {  // 10 s at dt = 1e-4
      ASSERT_EQ(arm.step(x, Vector2::Zero(), 1e-4), Status::ok);
      worst = std::max(worst, std::abs(arm.energy(x.q, x.qd) - e0));
    }
    // RK4's local error is O(dt⁵) ~ 1e-20 per step, so what is left is rounding
    EXPECT_LT(worst / scale, 1e-8) << "payload " << payload;
    EXPECT_GT(x.qd.norm(), 0.1);  // it really moved
  }
}

TEST(TwoLinkArm, FrictionNeverIncreasesEnergy) {
  for (FrictionModel model : {FrictionModel::sign, FrictionModel::smooth}) {
    ArmParams p;  // the paper's friction: ν = 0.4, κ = 0.8
    p.friction_model = model;
    p.friction_epsilon = 1e-2;
    const TwoLinkArm arm(p);
    ArmState x{Vector2(0.3, -0.5), Vector2(3.14, 0.6)};
    double e = arm.energy(x.q, x.qd);
    const double e0 = e;
    const double scale = arm.kinetic_energy(x.q, x.qd) + arm.gravity(Vector2::Zero()).sum();
    double worst_increase = 0;
    for (int k = 0; k < 100000; ++k) {  // 10 s at dt = 1e-4: it ends near rest, hanging down
      ASSERT_EQ(arm.step(x, Vector2::Zero(), 1e-4), Status::ok);
      const double next = arm.energy(x.q, x.qd);
      worst_increase = std::max(worst_increase, next - e);
      e = next;
    }
    // rounding of the energy evaluation itself, ~ eps times its terms
    EXPECT_LT(worst_increase, 1e-12 * scale) << "friction model " << int(model);
    EXPECT_LT(e, e0 - 0.5 * scale);  // and it did dissipate
  }
}

// End state after integrating to t = 1 s with n steps.
ArmState integrate(const TwoLinkArm& arm, int n, Integrator method) {
  ArmState x{Vector2(0.3, -0.5), Vector2(1.0, 0.6)};
  const double dt = 1.0 / n;
  for (int k = 0; k < n; ++k) arm.step(x, Vector2(1.0, -0.5), dt, method);
  return x;
}

double distance(const ArmState& a, const ArmState& b) {
  return std::sqrt((a.q - b.q).squaredNorm() + (a.qd - b.qd).squaredNorm());
}

TEST(TwoLinkArm, IntegratorsConvergeAtTheirOrder) {
  ArmParams p;
  p.kappa.setZero();  // Coulomb's discontinuity would cap the order; viscous friction stays
  const TwoLinkArm arm(p);
  // Richardson: for error C dt^p, (x_h - x_h/2) / (x_h/2 - x_h/4) -> 2^p
  auto ratio = [&](Integrator method, int n) {
    const ArmState a = integrate(arm, n, method), b = integrate(arm, 2 * n, method),
                   c = integrate(arm, 4 * n, method);
    return distance(a, b) / distance(b, c);
  };
  const double euler = ratio(Integrator::semi_implicit_euler, 2000);
  const double rk4 = ratio(Integrator::rk4, 100);
  // asymptotic ratios 2 and 16; the next term of the expansion shifts them by O(dt)
  EXPECT_NEAR(euler, 2.0, 0.1);
  EXPECT_NEAR(rk4, 16.0, 1.0);
}

TEST(TwoLinkArm, StepRejectsNonFiniteResultAndKeepsState) {
  const TwoLinkArm arm;
  ArmState x{Vector2(0.1, 0.2), Vector2(0.3, 0.4)};
  const ArmState before = x;
  for (Integrator method : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    EXPECT_EQ(arm.step(x, Vector2(kNaN, 0.0), 1e-3, method), Status::plant_fault);
    EXPECT_EQ(arm.step(x, Vector2(0.0, kInf), 1e-3, method), Status::plant_fault);
    EXPECT_EQ(x.q, before.q);
    EXPECT_EQ(x.qd, before.qd);
  }
}

// --- configuration ---------------------------------------------------------------------------

// Expects the constructor to throw ConfigError whose message names the field and shows value.
void expect_rejected(const ArmParams& p, const std::string& field, const std::string& value) {
  try {
    TwoLinkArm arm(p);
    ADD_FAILURE() << field << " = " << value << " was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
  }
}

TEST(TwoLinkArm, RejectsBadParametersNamingTheField) {
  struct Scalar {
    const char* name;
    double ArmParams::*field;
    bool zero_allowed;
  };
  const Scalar scalars[] = {
      {"m1", &ArmParams::m1, false},
      {"m2", &ArmParams::m2, false},
      {"l1", &ArmParams::l1, false},
      {"l2", &ArmParams::l2, false},
      {"r1", &ArmParams::r1, false},
      {"r2", &ArmParams::r2, false},
      {"m_load", &ArmParams::m_load, true},
      {"g", &ArmParams::g, true},
      {"friction_epsilon", &ArmParams::friction_epsilon, false},
  };
  const std::pair<double, const char*> bad[] = {
      {kNaN, "nan"}, {kInf, "inf"}, {-kInf, "-inf"}, {-1.5, "-1.5"}};
  for (const Scalar& s : scalars) {
    const std::string field = std::string("ArmParams.") + s.name;
    for (const auto& [v, text] : bad) {
      ArmParams p;
      p.*s.field = v;
      expect_rejected(p, field, text);
    }
    ArmParams p;
    p.*s.field = 0.0;
    if (s.zero_allowed) {
      EXPECT_NO_THROW(TwoLinkArm{p}) << field;
    } else {
      expect_rejected(p, field, "got 0");
    }
  }
  for (auto field : {&ArmParams::nu, &ArmParams::kappa}) {
    const std::string name = field == &ArmParams::nu ? "ArmParams.nu" : "ArmParams.kappa";
    for (int i = 0; i < 2; ++i) {
      for (const auto& [v, text] : bad) {
        ArmParams p;
        (p.*field)[i] = v;
        expect_rejected(p, name, text);
      }
    }
    ArmParams p;
    (p.*field).setZero();  // friction may be off
    EXPECT_NO_THROW(TwoLinkArm{p}) << name;
  }
}

// Each field valid on its own, but the arm they build would have a NaN forward dynamics.
TEST(TwoLinkArm, RejectsParametersWhoseDynamicsOverflow) {
  ArmParams p;
  p.l2 = 1e300;  // M22 = m2 l2² / 3 = inf
  expect_rejected(p, "ArmParams.l2", "invertible");
  p = ArmParams{};
  p.r1 = 1e200;
  expect_rejected(p, "ArmParams.r1", "invertible");
  p = ArmParams{};
  p.m1 = p.m2 = 1e200;  // M finite, but det M = inf: no usable inverse
  expect_rejected(p, "ArmParams.m1", "invertible");
  p = ArmParams{};
  p.g = 1e308;  // (m1/2 + m2) g l1 = inf
  expect_rejected(p, "ArmParams", "gravity");
  // large but physical arms pass, and their dynamics is finite
  p = ArmParams{};
  p.m1 = p.m2 = 1e4;
  p.l1 = p.l2 = 50.0;
  const TwoLinkArm big(p);
  EXPECT_TRUE(
      big.forward_dynamics(Vector2(0.3, 1.0), Vector2(1.0, -1.0), Vector2(5.0, 1.0)).allFinite());
}

TEST(TwoLinkArm, StepRefusesABadTimeStepAndKeepsTheState) {
  const TwoLinkArm arm;
  for (Integrator method : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    for (double dt : {0.0, -1e-3, -1.0, kNaN, kInf, -kInf}) {
      ArmState x{Vector2(0.3, -0.2), Vector2(1.0, 0.5)};
      const ArmState before = x;
      EXPECT_EQ(arm.step(x, Vector2(1.0, 2.0), dt, method), Status::plant_fault) << dt;
      EXPECT_EQ(x.q, before.q) << dt;
      EXPECT_EQ(x.qd, before.qd) << dt;
    }
  }
}

}  // namespace
