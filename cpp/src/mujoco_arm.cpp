// MujocoArm: the only translation unit that includes MuJoCo's headers.
#include "neurocore/mujoco_arm.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <utility>

#include "check.hpp"
#include "model_file.hpp"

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

// The neurocore Integrator that MuJoCo's integrator `mj` is (MujocoArm::integrator()).
Integrator method_of(int mj) noexcept {
  return mj == mjINT_RK4 ? Integrator::rk4 : Integrator::semi_implicit_euler;
}

const char* method_name(Integrator method) noexcept {
  return method == Integrator::rk4 ? "rk4" : "semi_implicit_euler";
}

const char* mujoco_integrator_name(int mj) noexcept {
  switch (mj) {
    case mjINT_EULER:
      return "euler";
    case mjINT_RK4:
      return "rk4";
    case mjINT_IMPLICIT:
      return "implicit";
    case mjINT_IMPLICITFAST:
      return "implicitfast";
    default:
      return "unknown";
  }
}

// The first of MuJoCo's warnings counted in d, or -1 for none.
int first_warning(const mjData* d) noexcept {
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number != 0) return i;
  return -1;
}

// The mj_step calls a step of dt takes at timestep h, k = dt / h, or 0 when dt is not a whole
// multiple k h with 1 <= k <= kMaxSubsteps. In double: a huge dt or a tiny h overflowed an int
// (which ran no mj_step and reported ok); bounded: a step must not run for minutes.
int substeps_of(double dt, double h) noexcept {
  if (!(std::isfinite(dt) && dt > 0)) return 0;
  const double k = std::round(dt / h);
  if (!(k >= 1 && k <= MujocoArm::kMaxSubsteps) || std::abs(k * h - dt) > 1e-9 * dt) return 0;
  return static_cast<int>(k);
}

void copy_text(std::array<char, MujocoArm::kWarningChars>& to, const char* text) noexcept {
  std::strncpy(to.data(), text ? text : "", to.size() - 1);
  to.back() = '\0';
}

// MuJoCo's warnings go to its user handler, this one, instead of stdout and MUJOCO_LOG.TXT in
// the working folder. A step's own warnings are read off its mjData (warning[], whose text
// mju_warningText gives), so the handler only silences them; what it keeps is for the
// compiler's warnings during a build, which run on the building thread: a process-wide count
// and the last text, copied under a try-lock (a warning that finds the lock taken keeps its
// count, not its text). No allocation, no TLS (which a dlopen'ed module may allocate lazily).
std::atomic<std::int64_t> warning_messages{0};
std::atomic_flag warning_text_busy = ATOMIC_FLAG_INIT;
std::array<char, MujocoArm::kWarningChars> warning_text{};

void record_warning(const char* message) noexcept {
  if (!warning_text_busy.test_and_set(std::memory_order_acquire)) {
    copy_text(warning_text, message);
    warning_text_busy.clear(std::memory_order_release);
  }
  warning_messages.fetch_add(1, std::memory_order_acq_rel);
}

void install_warning_handler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = record_warning; });
}

}  // namespace

void MujocoArmConfig::validate() const {
  check::nonnegative("MujocoArmConfig.timestep", timestep);
  if (timestep != 0 && (timestep < MujocoArm::kMinTimestep || timestep > MujocoArm::kMaxTimestep))
    check::fail("MujocoArmConfig.timestep",
                "0 (the model's) or " + check::format(MujocoArm::kMinTimestep) + " to " +
                    check::format(MujocoArm::kMaxTimestep) + " s",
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
  VectorXd lower, upper, damping, armature, effort;
  int n = 0;
  Integrator method = Integrator::rk4;  // the one MuJoCo's integrator is
  std::string xml;  // the model as MJCF, includes expanded (what a copy or a pickle rebuilds)
  // MuJoCo's warnings on this copy's steps: how many, and the last one's text
  std::int64_t warnings = 0;
  std::array<char, kWarningChars> last_warning{};

  Impl(std::shared_ptr<const mjModel> m, MujocoArmConfig c)
      : model(std::move(m)),
        data(make_data(*model)),
        config(std::move(c)),
        n(model->nv),
        method(method_of(model->opt.integrator)) {
    const double inf = std::numeric_limits<double>::infinity();
    lower.setConstant(n, -inf);
    upper.setConstant(n, inf);
    effort.setConstant(n, inf);
    damping = Eigen::Map<const VectorXd>(model->dof_damping, n);
    armature = Eigen::Map<const VectorXd>(model->dof_armature, n);
    for (int j = 0; j < model->njnt; ++j) {
      const char* name = mj_id2name(model.get(), mjOBJ_JOINT, j);
      joint_names.emplace_back(name ? name : "joint" + std::to_string(j));
      if (model->jnt_limited[j]) {
        lower[model->jnt_dofadr[j]] = model->jnt_range[2 * j];
        upper[model->jnt_dofadr[j]] = model->jnt_range[2 * j + 1];
      }
      // a range that does not hold 0 limits nothing a torque controller commands around it
      const double lo = model->jnt_actfrcrange[2 * j], hi = model->jnt_actfrcrange[2 * j + 1];
      if (model->jnt_actfrclimited[j] && lo <= 0 && hi >= 0 && std::min(-lo, hi) > 0)
        effort[model->jnt_dofadr[j]] = std::min(-lo, hi);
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
        effort(other.effort),
        n(other.n),
        method(other.method),
        xml(other.xml) {}

  static DataPtr make_data(const mjModel& m) {
    DataPtr d(mj_makeData(&m));
    if (!d) throw ConfigError("MujocoArm: MuJoCo could not allocate its data (mj_makeData)");
    return d;
  }

  // A query's argument: n values, finite (MuJoCo would reset its state on a NaN and answer
  // with the home position's dynamics, silently).
  void expect_size(const char* what, const char* arg, const VectorXd& v) const {
    if (v.size() != n)
      throw std::invalid_argument(std::string("MujocoArm.") + what + ": " + arg + " has " +
                                  std::to_string(v.size()) + " values, expected " +
                                  std::to_string(n) + " (one per joint)");
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > mjMAXVAL)
      throw std::invalid_argument(std::string("MujocoArm.") + what + ": " + arg +
                                  " must be finite and at most " + check::format(mjMAXVAL) +
                                  " in magnitude, got " + check::format(v));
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

// What a spec may ask of memory before it is compiled: a few lines of MJCF can ask for
// gigabytes (<size memory="64G"/>, a 100000 x 100000 height field or builtin texture, a
// <replicate count="1000000">), which the compiler or mj_makeData would try to allocate.
void check_spec_size(mjSpec* spec, const std::string& source) {
  const auto too_big = [&](const std::string& what, double value, double cap,
                           const char* cap_name) {
    if (value > cap)
      throw ConfigError("MujocoArm: " + source + " asks for " + what + " = " +
                        check::format(value) + ", above " + check::format(cap) + " (" + cap_name +
                        ")");
  };
  too_big("<size memory> bytes", static_cast<double>(spec->memory),
          static_cast<double>(MujocoArm::kMaxDataBytes), "MujocoArm::kMaxDataBytes");
  too_big("<size nuserdata>", spec->nuserdata, 1e6, "a million");
  std::int64_t bodies = 0, elements = 0;
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_BODY); e; e = mjs_nextElement(spec, e))
    ++bodies;
  for (int type : {mjOBJ_GEOM, mjOBJ_SITE, mjOBJ_JOINT, mjOBJ_CAMERA, mjOBJ_LIGHT, mjOBJ_FLEX,
                   mjOBJ_SKIN, mjOBJ_TENDON, mjOBJ_ACTUATOR, mjOBJ_SENSOR, mjOBJ_KEY})
    for (mjsElement* e = mjs_firstElement(spec, static_cast<mjtObj>(type)); e;
         e = mjs_nextElement(spec, e))
      ++elements;
  too_big("bodies", static_cast<double>(bodies), static_cast<double>(MujocoArm::kMaxBodies),
          "MujocoArm::kMaxBodies");
  too_big("elements", static_cast<double>(elements), static_cast<double>(MujocoArm::kMaxElements),
          "MujocoArm::kMaxElements");
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_HFIELD); e; e = mjs_nextElement(spec, e)) {
    const mjsHField* h = mjs_asHField(e);
    too_big("height-field samples (nrow x ncol)", double(h->nrow) * double(h->ncol),
            static_cast<double>(MujocoArm::kMaxSamples), "MujocoArm::kMaxSamples");
  }
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_TEXTURE); e; e = mjs_nextElement(spec, e)) {
    const mjsTexture* t = mjs_asTexture(e);
    // a cube or skybox texture is six squares of width x width
    const double pixels = double(t->width) * double(std::max(t->height, t->width)) * 6.0;
    too_big("texture pixels", pixels, static_cast<double>(MujocoArm::kMaxSamples),
            "MujocoArm::kMaxSamples");
  }
}

// A number of the compiled model that is not finite (an attribute given as "nan" or "inf",
// which MuJoCo's parser accepts with at most a warning) is refused, naming the array.
void check_model_finite(const mjModel* m, const std::string& source) {
  const auto finite = [&](const char* name, const mjtNum* v, std::int64_t count) {
    for (std::int64_t i = 0; i < count; ++i)
      if (!std::isfinite(v[i]))
        throw ConfigError("MujocoArm: " + source + " has a non-finite " + name + " (" +
                          check::format(v[i]) + " at index " + std::to_string(i) + ")");
  };
  finite("timestep", &m->opt.timestep, 1);
  finite("gravity", m->opt.gravity, 3);
  finite("wind", m->opt.wind, 3);
  finite("density", &m->opt.density, 1);
  finite("viscosity", &m->opt.viscosity, 1);
  finite("body pos", m->body_pos, 3 * m->nbody);
  finite("body quat", m->body_quat, 4 * m->nbody);
  finite("body ipos", m->body_ipos, 3 * m->nbody);
  finite("body iquat", m->body_iquat, 4 * m->nbody);
  finite("body mass", m->body_mass, m->nbody);
  finite("body inertia", m->body_inertia, 3 * m->nbody);
  finite("joint pos", m->jnt_pos, 3 * m->njnt);
  finite("joint axis", m->jnt_axis, 3 * m->njnt);
  finite("joint stiffness", m->jnt_stiffness, m->njnt);
  finite("joint range", m->jnt_range, 2 * m->njnt);
  finite("qpos0", m->qpos0, m->nq);
  finite("qpos_spring", m->qpos_spring, m->nq);
  finite("dof damping", m->dof_damping, m->nv);
  finite("dof armature", m->dof_armature, m->nv);
  finite("dof frictionloss", m->dof_frictionloss, m->nv);
  finite("geom size", m->geom_size, 3 * m->ngeom);
  finite("geom pos", m->geom_pos, 3 * m->ngeom);
  finite("geom quat", m->geom_quat, 4 * m->ngeom);
  finite("geom friction", m->geom_friction, 3 * m->ngeom);
  finite("geom margin", m->geom_margin, m->ngeom);
}

// The spec as self-contained MJCF (includes expanded, a URDF converted): a copy or a pickle
// rebuilds the robot from it anywhere, whatever the working folder or the files around it
// are by then. Saved before meshes are dropped and joints locked, which the rebuild repeats.
std::string save_xml(const mjSpec* spec, const std::string& source) {
  char error[1024] = "";
  std::string xml(1 << 16, '\0');
  int needed =
      mj_saveXMLString(spec, xml.data(), static_cast<int>(xml.size()), error, sizeof error);
  if (needed > 0) {  // the buffer was too small: needed is the size it takes
    xml.assign(static_cast<std::size_t>(needed) + 1, '\0');
    needed = mj_saveXMLString(spec, xml.data(), static_cast<int>(xml.size()), error, sizeof error);
  }
  if (needed != 0)
    throw ConfigError("MujocoArm: MuJoCo cannot write " + source + " back as MJCF: " + error);
  xml.resize(std::strlen(xml.c_str()));
  return xml;
}

struct Compiled {
  std::shared_ptr<const mjModel> model;
  std::string xml;
};

// The spec's model, prepared: meshes dropped, joints locked, options set, joints checked.
Compiled compile(mjSpec* spec, const MujocoArmConfig& config, const std::string& source) {
  check_spec_size(spec, source);
  drop_meshes(spec);
  const auto compiled = [&] {
    mjModel* raw = mj_compile(spec, nullptr);
    if (!raw)
      throw ConfigError("MujocoArm: MuJoCo cannot compile " + source + ": " + mjs_getError(spec));
    return std::shared_ptr<mjModel>(raw, ModelDeleter{});
  };
  // MuJoCo writes only a compiled spec: the text is of the model as given (a rebuild from it
  // locks the joints again), then the joints are locked and the spec compiled again
  Compiled out;
  std::shared_ptr<mjModel> m = compiled();
  out.xml = save_xml(spec, source);
  if (!config.locked_joints.empty()) {
    lock_joints(spec, config.locked_joints);
    m = compiled();
  }
  if (static_cast<double>(m->nbuffer) > static_cast<double>(MujocoArm::kMaxModelBytes) ||
      static_cast<double>(m->narena) > static_cast<double>(MujocoArm::kMaxDataBytes))
    throw ConfigError("MujocoArm: " + source + " compiles to " + std::to_string(m->nbuffer) +
                      " bytes of model and " + std::to_string(m->narena) +
                      " of data arena, above MujocoArm::kMaxModelBytes = " +
                      std::to_string(MujocoArm::kMaxModelBytes) +
                      " or kMaxDataBytes = " + std::to_string(MujocoArm::kMaxDataBytes));
  check_model_finite(m.get(), source);
  if (m->nv < 1)
    throw ConfigError("MujocoArm: " + source + " has no movable joint" +
                      (config.locked_joints.empty() ? "" : " after MujocoArmConfig.locked_joints"));
  if (m->nv > kMaxJoints)
    throw ConfigError("MujocoArm: " + source + " has " + std::to_string(m->nv) +
                      " movable joints, more than kMaxJoints = " + std::to_string(kMaxJoints) +
                      ": lock some with MujocoArmConfig.locked_joints");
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
  // the model's own <option timestep> when config.timestep is 0: bounded like the config's, so
  // that step()'s substep count is too
  if (!(m->opt.timestep >= MujocoArm::kMinTimestep && m->opt.timestep <= MujocoArm::kMaxTimestep))
    throw ConfigError(
        "MujocoArm: " + source + " has <option timestep=\"" + check::format(m->opt.timestep) +
        "\">, expected " + check::format(MujocoArm::kMinTimestep) + " to " +
        check::format(MujocoArm::kMaxTimestep) + " s (or set MujocoArmConfig.timestep)");
  m->opt.integrator = integrator_of(config.integrator, m->opt.integrator);
  m->opt.disableflags |= mjDSBL_ACTUATION;  // neurocore's τ (qfrc_applied) drives the joints
  if (!config.contact) m->opt.disableflags |= mjDSBL_CONTACT;
  if (!config.joint_limits) m->opt.disableflags |= mjDSBL_LIMIT;
  if (!config.friction_loss) m->opt.disableflags |= mjDSBL_FRICTIONLOSS;
  out.model = std::move(m);
  return out;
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

// The compiler's warnings during a build are kept like a step's (first of them in last_warning).
MujocoArm MujocoArm::build(void* parsed, const MujocoArmConfig& config, const std::string& source) {
  SpecPtr spec(static_cast<mjSpec*>(parsed));
  const std::int64_t before = warning_messages.load();
  Compiled compiled = compile(spec.get(), config, source);
  auto impl = std::make_unique<Impl>(std::move(compiled.model), config);
  impl->xml = std::move(compiled.xml);
  // another thread's build may warn meanwhile: counted here too, at worst (configuration time)
  impl->warnings = warning_messages.load() - before;
  if (impl->warnings > 0 && !warning_text_busy.test_and_set(std::memory_order_acquire)) {
    impl->last_warning = warning_text;
    warning_text_busy.clear(std::memory_order_release);
  }
  return MujocoArm(std::move(impl));
}

MujocoArm MujocoArm::from_file(const std::string& path, const MujocoArmConfig& config) {
  config.validate();
  install_warning_handler();
  check::model_file("MujocoArm", "model file", path);
  char error[1024] = "";
  mjSpec* spec = mj_parseXML(path.c_str(), nullptr, error, sizeof error);
  if (!spec) throw ConfigError("MujocoArm: MuJoCo cannot parse '" + path + "': " + error);
  return build(spec, config, "'" + path + "'");
}

MujocoArm MujocoArm::from_string(const std::string& xml, const MujocoArmConfig& config) {
  config.validate();
  install_warning_handler();
  if (xml.find('\0') != std::string::npos)
    throw ConfigError("MujocoArm: the model text contains a NUL byte");
  char error[1024] = "";
  mjSpec* spec = mj_parseXMLString(xml.c_str(), nullptr, error, sizeof error);
  if (!spec)
    throw ConfigError(std::string("MujocoArm: MuJoCo cannot parse the model text: ") + error);
  return build(spec, config, "the model text");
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
Integrator MujocoArm::integrator() const noexcept {
  return impl_->method;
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
const VectorXd& MujocoArm::effort_limit() const noexcept {
  return impl_->effort;
}
VectorXd MujocoArm::home() const {
  return Eigen::Map<const VectorXd>(impl_->model->qpos0, impl_->n);
}
const std::string& MujocoArm::model_xml() const noexcept {
  return impl_->xml;
}
std::int64_t MujocoArm::warning_count() const noexcept {
  return impl_->warnings;
}
std::string MujocoArm::last_warning() const {
  return impl_->last_warning.data();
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

void MujocoArm::check_step(double dt) const {
  const double h = impl_->model->opt.timestep;
  if (substeps_of(dt, h) == 0)
    check::fail("SimConfig.dt",
                "a whole multiple k h of the MujocoArm's timestep h = " + check::format(h) +
                    " s, with 1 <= k <= " + std::to_string(kMaxSubsteps) +
                    " (MujocoArm::kMaxSubsteps)",
                check::format(dt));
}

void MujocoArm::check_integrator(Integrator method) const {
  if (method == impl_->method) return;
  const int mj = impl_->model->opt.integrator;
  const bool from_model = impl_->config.integrator == MujocoIntegrator::model;
  check::fail("SimConfig.integrator",
              std::string(method_name(impl_->method)) + " for this MujocoArm, which steps with " +
                  "MuJoCo's " + mujoco_integrator_name(mj) + " integrator (" +
                  (from_model ? "the model's <option integrator>, MujocoArmConfig.integrator = "
                                "model"
                              : "MujocoArmConfig.integrator") +
                  "): set SimConfig.integrator = " + method_name(impl_->method) +
                  ", or build the arm with MujocoArmConfig.integrator = " +
                  (method == Integrator::rk4 ? "rk4" : "euler") + " to step with " +
                  method_name(method),
              method_name(method));
}

Status MujocoArm::step(State& x, const VectorXd& tau, double dt, Integrator method) noexcept {
  Impl& s = *impl_;
  const mjModel* m = s.model.get();
  mjData* d = s.data.get();
  // MuJoCo's integrator is the model's, fixed: another method would be ignored, so it faults
  // (simulate() refuses it before the run, check_integrator)
  if (method != s.method) return Status::plant_fault;
  const int substeps = substeps_of(dt, m->opt.timestep);
  if (substeps == 0) return Status::plant_fault;
  if (x.q.size() != s.n || x.qd.size() != s.n || tau.size() != s.n) return Status::plant_fault;
  // Inputs that MuJoCo's own checks would refuse (NaN, or above mjMAXVAL) never reach it: it
  // would reset its state and warn. Only an acceleration above mjMAXVAL, found inside mj_step,
  // still gets there.
  if (!(x.q.allFinite() && x.qd.allFinite() && tau.allFinite())) return Status::plant_fault;
  if (x.q.cwiseAbs().maxCoeff() > mjMAXVAL || x.qd.cwiseAbs().maxCoeff() > mjMAXVAL)
    return Status::plant_fault;

  Eigen::Map<VectorXd>(d->qpos, s.n) = x.q;
  Eigen::Map<VectorXd>(d->qvel, s.n) = x.qd;
  Eigen::Map<VectorXd>(d->qfrc_applied, s.n) = tau;
  // MuJoCo's instability checks (bad qpos, qvel, qacc) reset the data, its warning counters
  // included, and count the warning again: counters left from an earlier fault would hide the
  // next one, so they start each step at zero and any count after a substep is a fault
  for (int i = 0; i < mjNWARNING; ++i) d->warning[i].number = 0;
  int warning = -1;
  for (int k = 0; k < substeps && warning < 0; ++k) {
    mj_step(m, d);
    warning = first_warning(d);
  }
  if (warning >= 0) {
    ++s.warnings;
    copy_text(s.last_warning,
              mju_warningText(warning, static_cast<std::size_t>(d->warning[warning].lastinfo)));
  }
  const Eigen::Map<const VectorXd> q(d->qpos, s.n), qd(d->qvel, s.n);
  if (warning >= 0 || !(q.allFinite() && qd.allFinite())) return Status::plant_fault;
  x.q = q;
  x.qd = qd;
  return Status::ok;
}

}  // namespace neurocore
