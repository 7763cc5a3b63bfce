#include "neurocore/nominal_model.hpp"

#include <cmath>

#include "check.hpp"

namespace neurocore {

void ModelErrors::validate() const {
  check::positive("ModelErrors.mass_scale", mass_scale);
  check::nonnegative("ModelErrors.friction_scale", friction_scale);
}

ArmParams TwoLinkNominalModel::apply(const ArmParams& truth, const ModelErrors& errors) {
  errors.validate();
  ArmParams p = truth;
  p.m1 *= errors.mass_scale;  // a solid cylinder's inertia scales with its mass
  p.m2 *= errors.mass_scale;
  if (!errors.payload_known) p.m_load = 0.0;
  p.nu *= errors.friction_scale;
  p.kappa *= errors.friction_scale;
  return p;
}

TwoLinkNominalModel TwoLinkNominalModel::with_errors(const ArmParams& truth,
                                                     const ModelErrors& errors) {
  return TwoLinkNominalModel(apply(truth, errors));
}

TwoLinkNominalModel::TwoLinkNominalModel(const ArmParams& model) : arm_(model) {
  const ArmParams& p = arm_.params();
  const double mL = p.m_load;
  // docs/theory.md section 2, grouped into the parameters the dynamics are linear in
  const double d = p.m2 * (p.r2 * p.r2 / 4 + p.l2 * p.l2 / 3) + mL * p.l2 * p.l2;
  const double a = p.m1 * (p.r1 * p.r1 / 4 + p.l1 * p.l1 / 3) + (p.m2 + mL) * p.l1 * p.l1 + d;
  const double b = (p.m2 / 2 + mL) * p.l1 * p.l2;
  const double e = (p.m1 / 2 + p.m2 + mL) * p.g * p.l1;
  const double f = (p.m2 / 2 + mL) * p.g * p.l2;
  theta_.resize(kParameters);
  theta_ << a, b, d, e, f, p.nu[0], p.nu[1], p.kappa[0], p.kappa[1];
}

std::unique_ptr<NominalModelT<2>> TwoLinkNominalModel::clone() const {
  return std::make_unique<TwoLinkNominalModel>(*this);
}

void TwoLinkNominalModel::gravity_into(const Vector2& q, Vector2& g) noexcept {
  g = arm_.gravity(q);
}

void TwoLinkNominalModel::inverse_dynamics_into(const Vector2& q, const Vector2& qd,
                                                const Vector2& qdd, const Vector2& v,
                                                Vector2& tau) noexcept {
  // TwoLinkArm::inverse_dynamics with the friction at v
  tau = arm_.mass_matrix(q) * qdd + arm_.coriolis_matrix(q, qd) * qd + arm_.gravity(q) +
        arm_.friction(v);
}

void TwoLinkNominalModel::regressor_into(const Vector2& q, const Vector2& qd, const Vector2& qr_d,
                                         const Vector2& qr_dd, Regressor& Y) noexcept {
  const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]);
  const ArmParams& p = arm_.params();
  const auto sigma = [&](double v) {
    if (p.friction_model == FrictionModel::sign) return static_cast<double>((v > 0) - (v < 0));
    return std::tanh(v / p.friction_epsilon);
  };
  // (C q'r)/b: C(q, q') q'r is symmetric in q' and q'r (Christoffel symbols)
  const double c_row1 = -s2 * (qd[1] * qr_d[0] + (qd[0] + qd[1]) * qr_d[1]);
  const double c_row2 = s2 * qd[0] * qr_d[0];
  // columns a, b, d, e, f, ν1, ν2, κ1, κ2
  Y(0, 0) = qr_dd[0];
  Y(0, 1) = c2 * (2 * qr_dd[0] + qr_dd[1]) + c_row1;
  Y(0, 2) = qr_dd[1];
  Y(0, 3) = c1;
  Y(0, 4) = c12;
  Y(0, 5) = qr_d[0];  // friction at q'r
  Y(0, 6) = 0.0;
  Y(0, 7) = sigma(qr_d[0]);
  Y(0, 8) = 0.0;
  Y(1, 0) = 0.0;
  Y(1, 1) = c2 * qr_dd[0] + c_row2;
  Y(1, 2) = qr_dd[0] + qr_dd[1];
  Y(1, 3) = 0.0;
  Y(1, 4) = c12;
  Y(1, 5) = 0.0;
  Y(1, 6) = qr_d[1];
  Y(1, 7) = 0.0;
  Y(1, 8) = sigma(qr_d[1]);
}

}  // namespace neurocore
