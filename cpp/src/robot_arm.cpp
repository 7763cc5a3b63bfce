// RobotArm: the only translation unit that compiles Pinocchio's headers.
//
// Compile time: every Pinocchio algorithm is called with Eigen::Ref<const VectorXd> arguments,
// the types libpinocchio_default instantiates explicitly (its headers declare those
// instantiations extern under PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, which its CMake target
// defines). Called with VectorXd directly, this file would instantiate ABA, RNEA and CRBA itself:
// about 90 s and 3 GB of compiler memory instead of about 12 s and 1 GB.
#include "neurocore/robot_arm.hpp"

#include <cmath>
#include <fstream>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <set>
#include <stdexcept>
#include <utility>

#include "check.hpp"
#include "robot_model.hpp"

namespace neurocore {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using CRef = Eigen::Ref<const VectorXd>;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// F(q') into out (sized n), written exactly like TwoLinkArm's friction.
[[gnu::always_inline]] inline void friction_into(const RobotArmConfig& c, const VectorXd& qd,
                                                 VectorXd& out) noexcept {
  const Eigen::Index n = qd.size();
  if (c.friction_model == FrictionModel::sign) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double v = qd[i];
      out[i] = c.nu[i] * v + c.kappa[i] * static_cast<double>((v > 0) - (v < 0));
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i)
      out[i] = c.nu[i] * qd[i] + c.kappa[i] * std::tanh(qd[i] / c.friction_epsilon);
  }
}

}  // namespace

void RobotArmConfig::validate() const {
  check::nonnegative("RobotArmConfig.nu", nu);
  check::nonnegative("RobotArmConfig.kappa", kappa);
  check::positive("RobotArmConfig.friction_epsilon", friction_epsilon);
  check::nonnegative("RobotArmConfig.payload_mass", payload_mass);
  check::finite("RobotArmConfig.payload_offset", payload_offset);
  std::set<std::string> seen;
  for (const auto& name : locked_joints) {
    if (name.empty()) check::fail("RobotArmConfig.locked_joints", "joint names", "an empty name");
    if (!seen.insert(name).second)
      check::fail("RobotArmConfig.locked_joints", "distinct joint names", "'" + name + "' twice");
  }
}

struct RobotArm::Impl {
  pinocchio::Model model;
  pinocchio::Data data;
  RobotArmConfig config;
  std::vector<std::string> joint_names;
  int n = 0;
  VectorXd lower, upper, velocity, effort;
  // step() workspace: every vector it touches, sized at construction
  VectorXd tau_net, k1v, k2v, k3v, k4v, q2, v2, q3, v3, q4, v4, q_next, v_next;

  Impl(pinocchio::Model m, RobotArmConfig c)
      : model(std::move(m)), data(model), config(std::move(c)), n(model.nv) {
    for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j)
      joint_names.push_back(model.names[j]);
    lower = model.lowerPositionLimit;
    upper = model.upperPositionLimit;
    velocity = model.upperVelocityLimit;
    effort = model.upperEffortLimit;
    for (VectorXd* v :
         {&tau_net, &k1v, &k2v, &k3v, &k4v, &q2, &v2, &q3, &v3, &q4, &v4, &q_next, &v_next})
      v->setZero(n);
  }

  // q'' = M⁻¹ (τ − C q' − G − F) into out, by ABA; q, v, tau have n entries. The WORLD
  // convention measured ~15 % faster than LOCAL on the UR5 (bench/bench_robot.cpp).
  [[gnu::always_inline]] inline void accel(const VectorXd& q, const VectorXd& v,
                                           const VectorXd& tau, VectorXd& out) noexcept {
    friction_into(config, v, tau_net);
    tau_net = tau - tau_net;
    pinocchio::aba(model, data, CRef(q), CRef(v), CRef(tau_net), pinocchio::Convention::WORLD);
    out = data.ddq;
  }

  void expect_size(const char* what, const char* arg, const VectorXd& v) const {
    if (v.size() != n)
      throw std::invalid_argument(std::string("RobotArm.") + what + ": " + arg + " has " +
                                  std::to_string(v.size()) + " values, expected " +
                                  std::to_string(n) + " (one per joint)");
  }
};

namespace {

// The model of `full` with config's locked joints removed and its payload added, or
// ConfigError naming what does not fit.
pinocchio::Model prepare(const pinocchio::Model& full, RobotArmConfig& config) {
  config.validate();
  std::vector<pinocchio::JointIndex> locked;
  std::vector<std::string> all_names(full.names.begin() + 1, full.names.end());
  for (const auto& name : config.locked_joints) {
    if (!full.existJointName(name))
      check::fail("RobotArmConfig.locked_joints",
                  "names of the URDF's joints (" + join(all_names) + ")", "'" + name + "'");
    locked.push_back(full.getJointId(name));
  }
  pinocchio::Model model;
  if (locked.empty())
    model = full;
  else
    pinocchio::buildReducedModel(full, locked, pinocchio::neutral(full), model);

  if (model.njoints < 2)
    throw ConfigError("RobotArm: the URDF '" + full.name + "' has no movable joint left" +
                      (locked.empty() ? "" : " after locking RobotArmConfig.locked_joints"));
  for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    const auto& joint = model.joints[j];
    if (joint.nq() != 1 || joint.nv() != 1)
      throw ConfigError("RobotArm: joint '" + model.names[j] + "' (" + joint.shortname() +
                        ") has " + std::to_string(joint.nq()) + " position and " +
                        std::to_string(joint.nv()) +
                        " velocity coordinates; only 1-DoF revolute and prismatic joints are "
                        "supported (a continuous joint has 2): lock it with "
                        "RobotArmConfig.locked_joints");
  }
  const int n = model.nv;
  std::vector<std::string> names(model.names.begin() + 1, model.names.end());
  for (auto [field, v] : {std::pair{"RobotArmConfig.nu", &config.nu},
                          std::pair{"RobotArmConfig.kappa", &config.kappa}}) {
    if (v->size() == 0) {
      v->setZero(n);
    } else if (v->size() != n) {
      throw ConfigError(std::string(field) + ": expected " + std::to_string(n) +
                        " values (one per joint: " + join(names) + "), got " +
                        std::to_string(v->size()));
    }
  }

  // The payload: a point mass on the body of the frame's parent joint.
  pinocchio::FrameIndex frame = model.frames.size();
  if (config.payload_frame.empty()) {
    const auto last = static_cast<pinocchio::JointIndex>(model.njoints - 1);
    for (pinocchio::FrameIndex f = 0; f < model.frames.size(); ++f) {
      if (model.frames[f].type == pinocchio::BODY && model.frames[f].parentJoint == last) {
        frame = f;
        break;
      }
    }
    if (frame == model.frames.size() && config.payload_mass > 0)
      throw ConfigError("RobotArm: the last joint '" + model.names.back() +
                        "' has no child link to carry the payload: set "
                        "RobotArmConfig.payload_frame");
  } else {
    if (!model.existFrame(config.payload_frame)) {
      std::vector<std::string> frames;
      for (const auto& f : model.frames)
        if (f.type == pinocchio::BODY || f.type == pinocchio::FIXED_JOINT) frames.push_back(f.name);
      check::fail("RobotArmConfig.payload_frame",
                  "a link or frame of the URDF (" + join(frames) + ")",
                  "'" + config.payload_frame + "'");
    }
    frame = model.getFrameId(config.payload_frame);
  }
  if (config.payload_mass > 0) {
    const pinocchio::Frame& f = model.frames[frame];
    if (f.parentJoint == 0)
      check::fail("RobotArmConfig.payload_frame", "a frame that moves with a joint",
                  "'" + f.name + "', fixed to the base");
    const Eigen::Vector3d at = f.placement.act(config.payload_offset);
    model.inertias[f.parentJoint] +=
        pinocchio::Inertia(config.payload_mass, at, Eigen::Matrix3d::Zero());
  }
  return model;
}

}  // namespace

RobotArm::RobotArm(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotArm::RobotArm(const RobotArm& other)
    : PlantT(other), impl_(std::make_unique<Impl>(*other.impl_)) {}
RobotArm::RobotArm(RobotArm&& other) noexcept = default;
RobotArm& RobotArm::operator=(const RobotArm& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
RobotArm& RobotArm::operator=(RobotArm&& other) noexcept = default;
RobotArm::~RobotArm() = default;

pinocchio::Model detail::robot_model_from_urdf_file(const std::string& path,
                                                    RobotArmConfig& config) {
  if (!std::ifstream(path)) throw ConfigError("RobotArm: cannot open the URDF file '" + path + "'");
  pinocchio::Model full;
  try {
    pinocchio::urdf::buildModel(path, full);
  } catch (const std::exception& e) {
    throw ConfigError("RobotArm: cannot build a model from the URDF file '" + path +
                      "': " + e.what());
  }
  return prepare(full, config);
}

pinocchio::Model detail::robot_model_from_urdf_string(const std::string& urdf_xml,
                                                      RobotArmConfig& config) {
  pinocchio::Model full;
  try {
    pinocchio::urdf::buildModelFromXML(urdf_xml, full);
  } catch (const std::exception& e) {
    throw ConfigError(std::string("RobotArm: cannot build a model from the URDF text: ") +
                      e.what());
  }
  return prepare(full, config);
}

RobotArm RobotArm::from_urdf_file(const std::string& path, const RobotArmConfig& config) {
  RobotArmConfig c = config;
  pinocchio::Model model = detail::robot_model_from_urdf_file(path, c);
  return RobotArm(std::make_unique<Impl>(std::move(model), std::move(c)));
}

RobotArm RobotArm::from_urdf_string(const std::string& urdf_xml, const RobotArmConfig& config) {
  RobotArmConfig c = config;
  pinocchio::Model model = detail::robot_model_from_urdf_string(urdf_xml, c);
  return RobotArm(std::make_unique<Impl>(std::move(model), std::move(c)));
}

const char* RobotArm::pinocchio_version() noexcept {
  return PINOCCHIO_VERSION;
}

int RobotArm::n_joints() const noexcept {
  return impl_->n;
}
const std::vector<std::string>& RobotArm::joint_names() const noexcept {
  return impl_->joint_names;
}
const std::string& RobotArm::name() const noexcept {
  return impl_->model.name;
}
const RobotArmConfig& RobotArm::config() const noexcept {
  return impl_->config;
}
const VectorXd& RobotArm::position_lower_limit() const noexcept {
  return impl_->lower;
}
const VectorXd& RobotArm::position_upper_limit() const noexcept {
  return impl_->upper;
}
const VectorXd& RobotArm::velocity_limit() const noexcept {
  return impl_->velocity;
}
const VectorXd& RobotArm::effort_limit() const noexcept {
  return impl_->effort;
}

VectorXd RobotArm::friction(const VectorXd& qd) const {
  impl_->expect_size("friction", "qd", qd);
  VectorXd f(impl_->n);
  friction_into(impl_->config, qd, f);
  return f;
}

VectorXd RobotArm::forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
  Impl& s = *impl_;
  s.expect_size("forward_dynamics", "q", q);
  s.expect_size("forward_dynamics", "qd", qd);
  s.expect_size("forward_dynamics", "tau", tau);
  VectorXd qdd(s.n);
  s.accel(q, qd, tau, qdd);
  return qdd;
}

VectorXd RobotArm::inverse_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
  Impl& s = *impl_;
  s.expect_size("inverse_dynamics", "q", q);
  s.expect_size("inverse_dynamics", "qd", qd);
  s.expect_size("inverse_dynamics", "qdd", qdd);
  VectorXd tau = pinocchio::rnea(s.model, s.data, CRef(q), CRef(qd), CRef(qdd));
  VectorXd f(s.n);
  friction_into(s.config, qd, f);
  return tau + f;
}

MatrixXd RobotArm::mass_matrix(const VectorXd& q) {
  Impl& s = *impl_;
  s.expect_size("mass_matrix", "q", q);
  pinocchio::crba(s.model, s.data, CRef(q), pinocchio::Convention::WORLD);
  MatrixXd M = s.data.M;  // CRBA fills the upper triangle
  M.triangularView<Eigen::StrictlyLower>() = s.data.M.transpose();
  return M;
}

VectorXd RobotArm::gravity(const VectorXd& q) {
  Impl& s = *impl_;
  s.expect_size("gravity", "q", q);
  return pinocchio::computeGeneralizedGravity(s.model, s.data, CRef(q));
}

VectorXd RobotArm::coriolis_times_qd(const VectorXd& q, const VectorXd& qd) {
  Impl& s = *impl_;
  s.expect_size("coriolis_times_qd", "q", q);
  s.expect_size("coriolis_times_qd", "qd", qd);
  VectorXd nle = pinocchio::nonLinearEffects(s.model, s.data, CRef(q), CRef(qd));  // C q' + G
  return nle - pinocchio::computeGeneralizedGravity(s.model, s.data, CRef(q));
}

Status RobotArm::step(RobotState& x, const VectorXd& tau, double dt, Integrator method) noexcept {
  Impl& s = *impl_;
  if (!(std::isfinite(dt) && dt > 0)) return Status::plant_fault;  // state kept, like a NaN
  if (x.q.size() != s.n || x.qd.size() != s.n || tau.size() != s.n) return Status::plant_fault;
  if (method == Integrator::semi_implicit_euler) {
    s.accel(x.q, x.qd, tau, s.k1v);
    s.v_next = x.qd + dt * s.k1v;
    s.q_next = x.q + dt * s.v_next;
  } else {
    // classic RK4 with τ held, the stages of TwoLinkArm::step
    const double h = 0.5 * dt;
    s.accel(x.q, x.qd, tau, s.k1v);
    s.q2 = x.q + h * x.qd;
    s.v2 = x.qd + h * s.k1v;
    s.accel(s.q2, s.v2, tau, s.k2v);
    s.q3 = x.q + h * s.v2;
    s.v3 = x.qd + h * s.k2v;
    s.accel(s.q3, s.v3, tau, s.k3v);
    s.q4 = x.q + dt * s.v3;
    s.v4 = x.qd + dt * s.k3v;
    s.accel(s.q4, s.v4, tau, s.k4v);
    s.q_next = x.q + (dt / 6) * (x.qd + 2 * s.v2 + 2 * s.v3 + s.v4);
    s.v_next = x.qd + (dt / 6) * (s.k1v + 2 * s.k2v + 2 * s.k3v + s.k4v);
  }
  if (!(s.q_next.allFinite() && s.v_next.allFinite())) return Status::plant_fault;
  x.q = s.q_next;
  x.qd = s.v_next;
  return Status::ok;
}

}  // namespace neurocore
