// RobotNominalModel: Pinocchio's joint-torque regressor, polarized into Slotine-Li's
// Y(q, q', q'r, q''r). Calls Pinocchio with Eigen::Ref<const VectorXd>, as robot_arm.cpp does.
#include "neurocore/robot_nominal_model.hpp"

#include <cmath>
#include <memory>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <utility>

#include "robot_model.hpp"

namespace neurocore {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using CRef = Eigen::Ref<const VectorXd>;

}  // namespace

// Like RobotArm::Impl: the model is immutable once built and shared by every copy (a controller
// clones its model), and each copy computes in its own Data.
struct RobotNominalModel::Impl {
  std::shared_ptr<const pinocchio::Model> model;
  pinocchio::Data data;  // this copy's own
  RobotArmConfig config;
  Eigen::Index n;
  VectorXd theta;
  VectorXd zero, v_sum, v_diff;  // per-tick workspace

  Impl(pinocchio::Model m, RobotArmConfig c)
      : model(std::make_shared<const pinocchio::Model>(std::move(m))),
        data(*model),
        config(std::move(c)),
        n(model->nv) {
    theta.resize(12 * n);
    for (Eigen::Index j = 0; j < n; ++j)
      theta.segment<10>(10 * j) =
          model->inertias[static_cast<pinocchio::JointIndex>(j + 1)].toDynamicParameters();
    theta.segment(10 * n, n) = config.nu;
    theta.segment(11 * n, n) = config.kappa;
    zero.setZero(n);
    v_sum.setZero(n);
    v_diff.setZero(n);
  }
  // a copy shares the model and builds its own Data
  Impl(const Impl& other)
      : model(other.model),
        data(*model),
        config(other.config),
        n(other.n),
        theta(other.theta),
        zero(other.zero),
        v_sum(other.v_sum),
        v_diff(other.v_diff) {}
  Impl& operator=(const Impl&) = delete;

  // σ(v) of the friction model: sign (sign(0) = 0) or tanh(v/ε), as RobotArm's friction
  double sigma(double v) const noexcept {
    if (config.friction_model == FrictionModel::sign) return static_cast<double>((v > 0) - (v < 0));
    return std::tanh(v / config.friction_epsilon);
  }

  const MatrixXd& y0(const VectorXd& q, const VectorXd& v, const VectorXd& a) noexcept {
    return pinocchio::computeJointTorqueRegressor(*model, data, CRef(q), CRef(v), CRef(a));
  }
};

namespace {

// The truth's model (locked joints, payload) with the errors applied; build(config) gives the
// Pinocchio model RobotArm would simulate for config.
template <class Build>
std::pair<pinocchio::Model, RobotArmConfig> nominal(Build build, const RobotArmConfig& truth,
                                                    const ModelErrors& errors) {
  errors.validate();
  RobotArmConfig loaded_config = truth;
  pinocchio::Model model = build(loaded_config);  // validates, fills ν and κ
  RobotArmConfig bare_config = truth;
  bare_config.payload_mass = 0.0;
  const pinocchio::Model bare = build(bare_config);
  // dynamic parameters are linear in the inertia: scale the links', keep or drop the payload's
  for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    const Eigen::Matrix<double, 10, 1> link = bare.inertias[j].toDynamicParameters();
    const Eigen::Matrix<double, 10, 1> payload = model.inertias[j].toDynamicParameters() - link;
    const Eigen::Matrix<double, 10, 1> pi =
        errors.mass_scale * link + (errors.payload_known ? 1.0 : 0.0) * payload;
    model.inertias[j] = pinocchio::Inertia::FromDynamicParameters(pi);
  }
  RobotArmConfig config = loaded_config;
  if (!errors.payload_known) config.payload_mass = 0.0;
  config.nu *= errors.friction_scale;
  config.kappa *= errors.friction_scale;
  return {std::move(model), std::move(config)};
}

}  // namespace

RobotNominalModel RobotNominalModel::from_urdf_file(const std::string& path,
                                                    const RobotArmConfig& truth,
                                                    const ModelErrors& errors) {
  auto [model, config] =
      nominal([&](RobotArmConfig& c) { return detail::robot_model_from_urdf_file(path, c); }, truth,
              errors);
  return RobotNominalModel(std::make_unique<Impl>(std::move(model), std::move(config)));
}

RobotNominalModel RobotNominalModel::from_urdf_string(const std::string& urdf_xml,
                                                      const RobotArmConfig& truth,
                                                      const ModelErrors& errors) {
  auto [model, config] =
      nominal([&](RobotArmConfig& c) { return detail::robot_model_from_urdf_string(urdf_xml, c); },
              truth, errors);
  return RobotNominalModel(std::make_unique<Impl>(std::move(model), std::move(config)));
}

RobotNominalModel::RobotNominalModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotNominalModel::RobotNominalModel(const RobotNominalModel& other)
    : NominalModelT(other), impl_(std::make_unique<Impl>(*other.impl_)) {}
RobotNominalModel::RobotNominalModel(RobotNominalModel&& other) noexcept = default;
RobotNominalModel& RobotNominalModel::operator=(const RobotNominalModel& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
RobotNominalModel& RobotNominalModel::operator=(RobotNominalModel&& other) noexcept = default;
RobotNominalModel::~RobotNominalModel() = default;

std::unique_ptr<NominalModelT<Dynamic>> RobotNominalModel::clone() const {
  return std::make_unique<RobotNominalModel>(*this);
}
Eigen::Index RobotNominalModel::joints() const noexcept {
  return impl_->n;
}
Eigen::Index RobotNominalModel::parameter_count() const noexcept {
  return impl_->theta.size();
}
const VectorXd& RobotNominalModel::parameters() const noexcept {
  return impl_->theta;
}
const RobotArmConfig& RobotNominalModel::config() const noexcept {
  return impl_->config;
}

void RobotNominalModel::gravity_into(const VectorXd& q, VectorXd& g) noexcept {
  g = pinocchio::computeGeneralizedGravity(*impl_->model, impl_->data, CRef(q));
}

void RobotNominalModel::inverse_dynamics_into(const VectorXd& q, const VectorXd& qd,
                                              const VectorXd& qdd, const VectorXd& v,
                                              VectorXd& tau) noexcept {
  Impl& s = *impl_;
  tau = pinocchio::rnea(*s.model, s.data, CRef(q), CRef(qd), CRef(qdd));
  for (Eigen::Index i = 0; i < s.n; ++i)
    tau[i] += s.config.nu[i] * v[i] + s.config.kappa[i] * s.sigma(v[i]);
}

void RobotNominalModel::regressor_into(const VectorXd& q, const VectorXd& qd, const VectorXd& qr_d,
                                       const VectorXd& qr_dd, Regressor& Y) noexcept {
  Impl& s = *impl_;
  const Eigen::Index n = s.n, rigid = 10 * n;
  auto Yr = Y.leftCols(rigid);
  Yr = s.y0(q, s.zero, qr_dd);  // M q''r + g
  // C(q, q') q'r = Γ(q', q'r), the Christoffel form, symmetric and bilinear in its two
  // velocities; y0(q, v, 0) = Γ(v, v) + g, so ¼ [y0(q, q'+q'r, 0) - y0(q, q'-q'r, 0)] is
  // Γ(q', q'r), the g's cancelling: three regressor calls a tick (the
  // ½ [B(q'+q'r) - B(q') - B(q'r)] form took five, most of a Slotine-Li tick on a robot)
  s.v_sum = qd + qr_d;
  s.v_diff = qd - qr_d;
  Yr += 0.25 * s.y0(q, s.v_sum, s.zero);
  Yr -= 0.25 * s.y0(q, s.v_diff, s.zero);
  Y.rightCols(2 * n).setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    Y(i, rigid + i) = qr_d[i];  // friction at q'r
    Y(i, rigid + n + i) = s.sigma(qr_d[i]);
  }
}

MatrixXd RobotNominalModel::rigid_body_regressor(const VectorXd& q, const VectorXd& v,
                                                 const VectorXd& a) {
  return impl_->y0(q, v, a);
}

MatrixXd RobotNominalModel::mass_matrix(const VectorXd& q) {
  Impl& s = *impl_;
  pinocchio::crba(*s.model, s.data, CRef(q), pinocchio::Convention::WORLD);
  MatrixXd M = s.data.M;
  M.triangularView<Eigen::StrictlyLower>() = s.data.M.transpose();
  return M;
}

MatrixXd RobotNominalModel::coriolis_matrix(const VectorXd& q, const VectorXd& qd) {
  return pinocchio::computeCoriolisMatrix(*impl_->model, impl_->data, CRef(q), CRef(qd));
}

}  // namespace neurocore
