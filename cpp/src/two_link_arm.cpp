#include "neurocore/two_link_arm.hpp"

#include <cmath>
#include <utility>

#include "check.hpp"
#include "fast_sincos.hpp"

namespace neurocore {
namespace {

using detail::sin_cos;
using detail::SinCos;

// sin and cos of both joint angles.
struct JointTrig {
  Eigen::Array2d s, c;
};

JointTrig joint_trig(const Vector2& q) noexcept {
  const SinCos a = sin_cos(q[0]), b = sin_cos(q[1]);
  return {{a.s, b.s}, {a.c, b.c}};
}

// sin and cos of q + h from those of q, both joints in one SIMD register. For |h| ≤ 1e-2 (an RK4
// stage offset dt q', up to 100 rad/s at 10 kHz) the Taylor series of sin h and cos h to h⁷
// leave a truncation error below 1e-20, so angle addition is exact to rounding; a larger (or
// non-finite) h recomputes from q + h.
JointTrig rotate(const JointTrig& base, const Vector2& q, const Vector2& h) noexcept {
  const Eigen::Array2d a = h.array();
  if (!(a.abs() <= 1e-2).all()) return joint_trig(q + h);
  const Eigen::Array2d a2 = a * a;
  // Horner form with constant coefficients: multiplications only, no divisions
  const Eigen::Array2d sh = a + a * a2 * (-1.0 / 6 + a2 * (1.0 / 120 + a2 * (-1.0 / 5040)));
  const Eigen::Array2d ch = 1 + a2 * (-1.0 / 2 + a2 * (1.0 / 24 + a2 * (-1.0 / 720)));
  return {base.s * ch + base.c * sh, base.c * ch - base.s * sh};
}

}  // namespace

void ArmParams::validate() const {
  check::positive("ArmParams.m1", m1);
  check::positive("ArmParams.m2", m2);
  check::positive("ArmParams.l1", l1);
  check::positive("ArmParams.l2", l2);
  check::positive("ArmParams.r1", r1);
  check::positive("ArmParams.r2", r2);
  check::nonnegative("ArmParams.m_load", m_load);
  check::nonnegative("ArmParams.g", g);
  check::nonnegative("ArmParams.nu", nu);
  check::nonnegative("ArmParams.kappa", kappa);
  check::positive("ArmParams.friction_epsilon", friction_epsilon);
  check::enum_value("ArmParams.friction_model", friction_model, {"sign", "smooth"});
  // Fields valid one by one can still give an arm whose dynamics overflows (l2 = 1e300 makes
  // M22 = inf, so q'' = NaN): M must be finite and invertible for every q2 and gravity finite.
  // det M is concave in cos q2, so the ends cos q2 = ±1 decide.
  const TwoLinkArm arm(*this, TwoLinkArm::Unchecked{});
  const char* culprit = "ArmParams.m1, m2, m_load, l1, l2, r1, r2, g";
  for (const auto& [name, v] : {std::pair{"ArmParams.l1", l1},
                                {"ArmParams.l2", l2},
                                {"ArmParams.r1", r1},
                                {"ArmParams.r2", r2}})
    if (!std::isfinite(v * v * (m1 + m2 + m_load))) culprit = name;
  for (double q2 : {0.0, M_PI}) {
    const Matrix2 M = arm.mass_matrix(Vector2(0.0, q2));
    const double det = M.determinant();
    if (!(M.allFinite() && det > 1e-12 * M(0, 0) * M(1, 1) && std::isfinite(1.0 / det)))
      check::fail(culprit, "values whose mass matrix is finite and invertible for every q2",
                  "M(q2 = " + check::format(q2) + ") = " + check::format(M));
  }
  if (!arm.gravity(Vector2::Zero()).allFinite())
    check::fail(culprit, "values whose gravity torque is finite", "g = " + check::format(g));
}

TwoLinkArm::TwoLinkArm(const ArmParams& params) : TwoLinkArm(params, Unchecked{}) {
  p_.validate();
}

TwoLinkArm::TwoLinkArm(const ArmParams& params, Unchecked) : AccelerationPlantT(2), p_(params) {
  const double l1 = p_.l1, l2 = p_.l2, m1 = p_.m1, m2 = p_.m2, mL = p_.m_load;
  // docs/theory.md section 2, split into the parts that do and do not depend on cos q2.
  m22_ = m2 * (p_.r2 * p_.r2 / 4 + l2 * l2 / 3) + mL * l2 * l2;
  m11_const_ = m1 * (p_.r1 * p_.r1 / 4 + l1 * l1 / 3) + m2 * l1 * l1 + mL * l1 * l1 + m22_;
  m11_cos_ = (m2 + 2 * mL) * l1 * l2;
  m12_const_ = m22_;
  m12_cos_ = (m2 / 2 + mL) * l1 * l2;
  vm_ = m2 * l1 * l2 / 2 + mL * l1 * l2;
  g1_ = (m1 / 2 + m2 + mL) * p_.g * l1;
  g12_ = (m2 / 2 + mL) * p_.g * l2;
}

Matrix2 TwoLinkArm::mass_matrix(const Vector2& q) const noexcept {
  const double c2 = std::cos(q[1]);
  Matrix2 M;
  M(0, 0) = m11_const_ + m11_cos_ * c2;
  M(0, 1) = M(1, 0) = m12_const_ + m12_cos_ * c2;
  M(1, 1) = m22_;
  return M;
}

Matrix2 TwoLinkArm::coriolis_matrix(const Vector2& q, const Vector2& qd) const noexcept {
  const double h = vm_ * std::sin(q[1]);
  Matrix2 V;
  V << -h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], 0.0;
  return V;
}

Vector2 TwoLinkArm::gravity(const Vector2& q) const noexcept {
  const double c12 = std::cos(q[0] + q[1]);
  return {g1_ * std::cos(q[0]) + g12_ * c12, g12_ * c12};
}

Vector2 TwoLinkArm::friction(const Vector2& qd) const noexcept {
  Vector2 f;
  detail::friction_into(p_.friction_model, p_.friction_epsilon, p_.nu, p_.kappa, qd, f);
  return f;
}

// Inline in step(): as four calls, the stages could not overlap.
[[gnu::always_inline]] inline Vector2 TwoLinkArm::accel(const Angles& a, const Vector2& qd,
                                                        const Vector2& tau) const noexcept {
  const double m11 = m11_const_ + m11_cos_ * a.c2, m12 = m12_const_ + m12_cos_ * a.c2;
  const double h = vm_ * a.s2;
  const double c12 = a.c1 * a.c2 - a.s1 * a.s2;  // cos(q1 + q2)
  Vector2 f;
  detail::friction_into(p_.friction_model, p_.friction_epsilon, p_.nu, p_.kappa, qd, f);
  // rhs = τ - V q' - G - F, written out from docs/theory.md section 2
  const double r1 =
      tau[0] + h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1] - (g1_ * a.c1 + g12_ * c12) - f[0];
  const double r2 = tau[1] - h * qd[0] * qd[0] - g12_ * c12 - f[1];
  // M is SPD with det ≥ m11_min m22 - m12² > 0, so Cramer's rule is safe.
  const double inv_det = 1.0 / (m11 * m22_ - m12 * m12);
  return {(m22_ * r1 - m12 * r2) * inv_det, (m11 * r2 - m12 * r1) * inv_det};
}

Vector2 TwoLinkArm::forward_dynamics(const Vector2& q, const Vector2& qd,
                                     const Vector2& tau) const noexcept {
  const SinCos a1 = sin_cos(q[0]), a2 = sin_cos(q[1]);
  return accel({a1.c, a1.s, a2.c, a2.s}, qd, tau);
}

Vector2 TwoLinkArm::inverse_dynamics(const Vector2& q, const Vector2& qd,
                                     const Vector2& qdd) const noexcept {
  return mass_matrix(q) * qdd + coriolis_matrix(q, qd) * qd + gravity(q) + friction(qd);
}

double TwoLinkArm::kinetic_energy(const Vector2& q, const Vector2& qd) const noexcept {
  return 0.5 * qd.dot(mass_matrix(q) * qd);
}

double TwoLinkArm::potential_energy(const Vector2& q) const noexcept {
  // ∂U/∂q = G(q): U = g1 sin q1 + g12 sin(q1 + q2)
  return g1_ * std::sin(q[0]) + g12_ * std::sin(q[0] + q[1]);
}

double TwoLinkArm::energy(const Vector2& q, const Vector2& qd) const noexcept {
  return kinetic_energy(q, qd) + potential_energy(q);
}

Status TwoLinkArm::step(ArmState& x, const Vector2& tau, double dt,
                        Integrator method) const noexcept {
  // The trigonometry is most of the cost: sin and cos of q once, at the step's first stage,
  // then each later stage rotates them by its small offset c·dir (exact to rounding, see
  // rotate()).
  JointTrig base{};
  const auto stage = [&](const StagePosition<2>& at, const Vector2& v, Vector2& qdd) noexcept {
    const JointTrig t = at.dir ? rotate(base, at.q0, at.c * *at.dir) : (base = joint_trig(at.q0));
    qdd = accel({t.c[0], t.s[0], t.c[1], t.s[1]}, v, tau);
  };
  IntegratorWorkspaceT<2> w(2);
  return integrate<2>(stage, x, tau, dt, method, w);
}

}  // namespace neurocore
