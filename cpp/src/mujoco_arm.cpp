// MujocoArm: the only translation unit that includes MuJoCo's headers.
#include "neurocore/mujoco_arm.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "check.hpp"

namespace neurocore {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct SpecDeleter {
  void operator()(mjSpec* s) const noexcept { mj_deleteSpec(s); }
};
struct ModelDeleter {
  void operator()(const mjModel* m) const noexcept { mj_deleteModel(const_cast<mjModel*>(m)); }
};
struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};
using SpecPtr = std::unique_ptr<mjSpec, SpecDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

const char* joint_type_name(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    case mjJNT_HINGE:
      return "hinge";
    default:
      return "unknown";
  }
}

std::string element_name(mjsElement* e) {
  const mjString* name = mjs_getName(e);
  return name ? std::string(mjs_getString(name)) : std::string();
}

// Mesh geoms and mesh assets out of the spec: the dynamics need the bodies' inertias only (a
// URDF's <inertial>, or the MJCF's), and a URDF's package:// meshes are not where MuJoCo looks.
// A body whose mass came from its mesh geoms alone would lose it: the compiler then refuses a
// moving body without mass, which is reported as such.
void drop_meshes(mjSpec* spec) {
  std::vector<mjsElement*> doomed;
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_GEOM); e; e = mjs_nextElement(spec, e))
    if (mjs_asGeom(e)->type == mjGEOM_MESH) doomed.push_back(e);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_MESH); e; e = mjs_nextElement(spec, e))
    doomed.push_back(e);
  for (mjsElement* e : doomed) mjs_delete(spec, e);
}

void lock_joints(mjSpec* spec, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    mjsElement* joint = mjs_findElement(spec, mjOBJ_JOINT, name.c_str());
    if (!joint) {
      std::vector<std::string> all;
      for (mjsElement* e = mjs_firstElement(spec, mjOBJ_JOINT); e; e = mjs_nextElement(spec, e))
        all.push_back(element_name(e));
      check::fail("MujocoArmConfig.locked_joints",
                  "names of the model's joints (" + join(all) + ")", "'" + name + "'");
    }
    mjs_delete(spec, joint);
  }
  // Joint equalities that name a locked joint (a URDF's <mimic>, as the Panda's second finger
  // follows the first) would not compile without it: they go with it.
  std::vector<mjsElement*> doomed;
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_EQUALITY); e; e = mjs_nextElement(spec, e)) {
    const mjsEquality* eq = mjs_asEquality(e);
    if (eq->type != mjEQ_JOINT) continue;
    for (const auto& name : names)
      if (name == mjs_getString(eq->name1) || name == mjs_getString(eq->name2)) {
        doomed.push_back(e);
        break;
      }
  }
  for (mjsElement* e : doomed) mjs_delete(spec, e);
}

int integrator_of(MujocoIntegrator i, int model_default) {
  switch (i) {
    case MujocoIntegrator::euler:
      return mjINT_EULER;
    case MujocoIntegrator::rk4:
      return mjINT_RK4;
    case MujocoIntegrator::implicit:
      return mjINT_IMPLICIT;
    case MujocoIntegrator::implicitfast:
      return mjINT_IMPLICITFAST;
    case MujocoIntegrator::model:
      break;
  }
  return model_default;
}

int warning_count(const mjData* d) noexcept {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

}  // namespace

void MujocoArmConfig::validate() const {
  check::nonnegative("MujocoArmConfig.timestep", timestep);
  if (timestep > 1e-2)
    check::fail("MujocoArmConfig.timestep", "at most 1e-2 s (or 0: the model's)",
                check::format(timestep));
  if (static_cast<int>(integrator) > static_cast<int>(MujocoIntegrator::implicitfast))
    check::fail("MujocoArmConfig.integrator", "a MujocoIntegrator",
                std::to_string(static_cast<int>(integrator)));
  std::set<std::string> seen;
  for (const auto& name : locked_joints) {
    if (name.empty()) check::fail("MujocoArmConfig.locked_joints", "joint names", "an empty name");
    if (!seen.insert(name).second)
      check::fail("MujocoArmConfig.locked_joints", "distinct joint names", "'" + name + "' twice");
  }
}

struct MujocoArm::Impl {
  std::shared_ptr<const mjModel> model;  // shared and immutable between copies
  DataPtr data;                          // this copy's workspace
  MujocoArmConfig config;
  std::vector<std::string> joint_names;
  VectorXd lower, upper, damping, armature;
  int n = 0;

  Impl(std::shared_ptr<const mjModel> m, MujocoArmConfig c)
      : model(std::move(m)), data(make_data(*model)), config(std::move(c)), n(model->nv) {
    const double inf = std::numeric_limits<double>::infinity();
    lower.setConstant(n, -inf);
    upper.setConstant(n, inf);
    damping = Eigen::Map<const VectorXd>(model->dof_damping, n);
    armature = Eigen::Map<const VectorXd>(model->dof_armature, n);
    for (int j = 0; j < model->njnt; ++j) {
      const char* name = mj_id2name(model.get(), mjOBJ_JOINT, j);
      joint_names.emplace_back(name ? name : "joint" + std::to_string(j));
      if (model->jnt_limited[j]) {
        lower[model->jnt_dofadr[j]] = model->jnt_range[2 * j];
        upper[model->jnt_dofadr[j]] = model->jnt_range[2 * j + 1];
      }
    }
  }
  Impl(const Impl& other)
      : model(other.model),
        data(make_data(*model)),
        config(other.config),
        joint_names(other.joint_names),
        lower(other.lower),
        upper(other.upper),
        damping(other.damping),
        armature(other.armature),
        n(other.n) {}

  static DataPtr make_data(const mjModel& m) {
    DataPtr d(mj_makeData(&m));
    if (!d) throw ConfigError("MujocoArm: MuJoCo could not allocate its data (mj_makeData)");
    return d;
  }

  void expect_size(const char* what, const char* arg, const VectorXd& v) const {
    if (v.size() != n)
      throw std::invalid_argument(std::string("MujocoArm.") + what + ": " + arg + " has " +
                                  std::to_string(v.size()) + " values, expected " +
                                  std::to_string(n) + " (one per joint)");
  }

  // mj_forward at (q, q', τ) on this copy's data, for the configuration-time queries.
  void forward(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    mjData* d = data.get();
    Eigen::Map<VectorXd>(d->qpos, n) = q;
    Eigen::Map<VectorXd>(d->qvel, n) = qd;
    Eigen::Map<VectorXd>(d->qfrc_applied, n) = tau;
    mj_forward(model.get(), d);
  }
};

namespace {

// The spec's model, prepared: meshes dropped, joints locked, options set, joints checked.
std::shared_ptr<const mjModel> compile(mjSpec* spec, const MujocoArmConfig& config,
                                       const std::string& source) {
  drop_meshes(spec);
  lock_joints(spec, config.locked_joints);
  mjModel* raw = mj_compile(spec, nullptr);
  if (!raw)
    throw ConfigError("MujocoArm: MuJoCo cannot compile " + source + ": " + mjs_getError(spec));
  std::shared_ptr<mjModel> m(raw, ModelDeleter{});
  if (m->nv < 1)
    throw ConfigError("MujocoArm: " + source + " has no movable joint" +
                      (config.locked_joints.empty() ? "" : " after MujocoArmConfig.locked_joints"));
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      const char* name = mj_id2name(m.get(), mjOBJ_JOINT, j);
      throw ConfigError("MujocoArm: joint '" + std::string(name ? name : "") + "' of " + source +
                        " is a " + joint_type_name(type) +
                        " joint; only hinge and slide joints (1 DoF) are supported: lock it "
                        "with MujocoArmConfig.locked_joints");
    }
  }
  if (config.timestep > 0) m->opt.timestep = config.timestep;
  m->opt.integrator = integrator_of(config.integrator, m->opt.integrator);
  m->opt.disableflags |= mjDSBL_ACTUATION;  // neurocore's τ (qfrc_applied) drives the joints
  if (!config.contact) m->opt.disableflags |= mjDSBL_CONTACT;
  if (!config.joint_limits) m->opt.disableflags |= mjDSBL_LIMIT;
  if (!config.friction_loss) m->opt.disableflags |= mjDSBL_FRICTIONLOSS;
  return m;
}

}  // namespace

MujocoArm::MujocoArm(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoArm::MujocoArm(const MujocoArm& other)
    : PlantT(other), impl_(std::make_unique<Impl>(*other.impl_)) {}
MujocoArm::MujocoArm(MujocoArm&& other) noexcept = default;
MujocoArm& MujocoArm::operator=(const MujocoArm& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
MujocoArm& MujocoArm::operator=(MujocoArm&& other) noexcept = default;
MujocoArm::~MujocoArm() = default;

MujocoArm MujocoArm::from_file(const std::string& path, const MujocoArmConfig& config) {
  config.validate();
  if (!std::ifstream(path))
    throw ConfigError("MujocoArm: cannot open the model file '" + path + "'");
  char error[1024] = "";
  SpecPtr spec(mj_parseXML(path.c_str(), nullptr, error, sizeof error));
  if (!spec) throw ConfigError("MujocoArm: MuJoCo cannot parse '" + path + "': " + error);
  auto model = compile(spec.get(), config, "'" + path + "'");
  return MujocoArm(std::make_unique<Impl>(std::move(model), config));
}

MujocoArm MujocoArm::from_string(const std::string& xml, const MujocoArmConfig& config) {
  config.validate();
  char error[1024] = "";
  SpecPtr spec(mj_parseXMLString(xml.c_str(), nullptr, error, sizeof error));
  if (!spec)
    throw ConfigError(std::string("MujocoArm: MuJoCo cannot parse the model text: ") + error);
  auto model = compile(spec.get(), config, "the model text");
  return MujocoArm(std::make_unique<Impl>(std::move(model), config));
}

std::string MujocoArm::mujoco_version() {
  return mj_versionString();
}
int MujocoArm::mujoco_header_version() noexcept {
  return mjVERSION_HEADER;
}

int MujocoArm::n_joints() const noexcept {
  return impl_->n;
}
const std::vector<std::string>& MujocoArm::joint_names() const noexcept {
  return impl_->joint_names;
}
const MujocoArmConfig& MujocoArm::config() const noexcept {
  return impl_->config;
}
double MujocoArm::timestep() const noexcept {
  return impl_->model->opt.timestep;
}
const VectorXd& MujocoArm::position_lower_limit() const noexcept {
  return impl_->lower;
}
const VectorXd& MujocoArm::position_upper_limit() const noexcept {
  return impl_->upper;
}
const VectorXd& MujocoArm::damping() const noexcept {
  return impl_->damping;
}
const VectorXd& MujocoArm::armature() const noexcept {
  return impl_->armature;
}
VectorXd MujocoArm::home() const {
  return Eigen::Map<const VectorXd>(impl_->model->qpos0, impl_->n);
}
const void* MujocoArm::mj_model() const noexcept {
  return impl_->model.get();
}
void* MujocoArm::mj_data() noexcept {
  return impl_->data.get();
}

VectorXd MujocoArm::forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
  Impl& s = *impl_;
  s.expect_size("forward_dynamics", "q", q);
  s.expect_size("forward_dynamics", "qd", qd);
  s.expect_size("forward_dynamics", "tau", tau);
  s.forward(q, qd, tau);
  return Eigen::Map<const VectorXd>(s.data->qacc, s.n);
}

MatrixXd MujocoArm::mass_matrix(const VectorXd& q) {
  Impl& s = *impl_;
  s.expect_size("mass_matrix", "q", q);
  s.forward(q, VectorXd::Zero(s.n), VectorXd::Zero(s.n));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(s.n, s.n);
  mj_fullM(s.model.get(), s.data.get(), M.data());
  return M;
}

VectorXd MujocoArm::bias(const VectorXd& q, const VectorXd& qd) {
  Impl& s = *impl_;
  s.expect_size("bias", "q", q);
  s.expect_size("bias", "qd", qd);
  s.forward(q, qd, VectorXd::Zero(s.n));
  return Eigen::Map<const VectorXd>(s.data->qfrc_bias, s.n);
}

Status MujocoArm::step(State& x, const VectorXd& tau, double dt, Integrator) noexcept {
  Impl& s = *impl_;
  const mjModel* m = s.model.get();
  mjData* d = s.data.get();
  if (!(std::isfinite(dt) && dt > 0)) return Status::plant_fault;
  if (x.q.size() != s.n || x.qd.size() != s.n || tau.size() != s.n) return Status::plant_fault;
  // Inputs that MuJoCo's own checks would refuse (NaN, or above mjMAXVAL) never reach it: it
  // would reset its state and print a warning (stdout and MUJOCO_LOG.TXT, through its log
  // handler). Only an acceleration above mjMAXVAL, found inside mj_step, still gets there.
  if (!(x.q.allFinite() && x.qd.allFinite() && tau.allFinite())) return Status::plant_fault;
  if (x.q.cwiseAbs().maxCoeff() > mjMAXVAL || x.qd.cwiseAbs().maxCoeff() > mjMAXVAL)
    return Status::plant_fault;
  const double h = m->opt.timestep;
  const double substeps = std::round(dt / h);
  if (substeps < 1 || std::abs(substeps * h - dt) > 1e-9 * dt) return Status::plant_fault;

  Eigen::Map<VectorXd>(d->qpos, s.n) = x.q;
  Eigen::Map<VectorXd>(d->qvel, s.n) = x.qd;
  Eigen::Map<VectorXd>(d->qfrc_applied, s.n) = tau;
  const int warnings = warning_count(d);
  for (int k = 0; k < static_cast<int>(substeps); ++k) mj_step(m, d);
  // MuJoCo's instability checks (bad qpos, qvel, qacc: it would reset the state) warn
  const Eigen::Map<const VectorXd> q(d->qpos, s.n), qd(d->qvel, s.n);
  if (warning_count(d) != warnings || !(q.allFinite() && qd.allFinite()))
    return Status::plant_fault;
  x.q = q;
  x.qd = qd;
  return Status::ok;
}

}  // namespace neurocore
