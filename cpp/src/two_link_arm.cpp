#include "neurocore/two_link_arm.hpp"

#include <cmath>

#include "check.hpp"

namespace neurocore {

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
}

TwoLinkArm::TwoLinkArm(const ArmParams& params) : p_(params) {
  p_.validate();
  const double l1 = p_.l1, l2 = p_.l2, m1 = p_.m1, m2 = p_.m2, mL = p_.m_load;
  // SPEC section 1, split into the parts that do and do not depend on cos q2.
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
  for (int i = 0; i < 2; ++i) {
    const double coulomb = p_.friction_model == FrictionModel::sign
                               ? (qd[i] > 0 ? 1.0 : (qd[i] < 0 ? -1.0 : 0.0))
                               : std::tanh(qd[i] / p_.friction_epsilon);
    f[i] = p_.nu[i] * qd[i] + p_.kappa[i] * coulomb;
  }
  return f;
}

Vector2 TwoLinkArm::forward_dynamics(const Vector2& q, const Vector2& qd,
                                     const Vector2& tau) const noexcept {
  const Vector2 rhs = tau - coriolis_matrix(q, qd) * qd - gravity(q) - friction(qd);
  // M is SPD with det ≥ m11_min m22 - m12² > 0, so the closed-form 2x2 inverse is safe.
  return mass_matrix(q).inverse() * rhs;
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
  ArmState next;
  if (method == Integrator::semi_implicit_euler) {
    next.qd = x.qd + dt * forward_dynamics(x.q, x.qd, tau);
    next.q = x.q + dt * next.qd;
  } else {
    const Vector2 k1q = x.qd;
    const Vector2 k1v = forward_dynamics(x.q, x.qd, tau);
    const Vector2 k2q = x.qd + 0.5 * dt * k1v;
    const Vector2 k2v = forward_dynamics(x.q + 0.5 * dt * k1q, k2q, tau);
    const Vector2 k3q = x.qd + 0.5 * dt * k2v;
    const Vector2 k3v = forward_dynamics(x.q + 0.5 * dt * k2q, k3q, tau);
    const Vector2 k4q = x.qd + dt * k3v;
    const Vector2 k4v = forward_dynamics(x.q + dt * k3q, k4q, tau);
    next.q = x.q + (dt / 6) * (k1q + 2 * k2q + 2 * k3q + k4q);
    next.qd = x.qd + (dt / 6) * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  if (!(next.q.allFinite() && next.qd.allFinite())) return Status::plant_fault;
  x = next;
  return Status::ok;
}

}  // namespace neurocore
