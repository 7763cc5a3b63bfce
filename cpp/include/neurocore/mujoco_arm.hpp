// A robot simulated by MuJoCo, from an MJCF model or a URDF: the plant of a user's own MuJoCo
// model, with its joint damping, armature, friction loss and contact.
//
// Optional component: built only when CMake finds MuJoCo (NEUROCORE_WITH_MUJOCO; PyPI's
// `mujoco` ships the library and headers), in the library neurocore::mujoco. MuJoCo's headers
// stay out of this one (pimpl), so code that uses MujocoArm compiles without them.
//
// How the torque is applied: τ goes into mjData.qfrc_applied, a generalized force on each
// joint, and the model's actuators are switched off (mjDSBL_ACTUATION), so that only
// neurocore's torque drives the joints (a position actuator would otherwise add its own).
// Torque limits are the controller's (SafetyConfig.torque_limit). Everything else the model
// carries acts as MuJoCo computes it: gravity, joint damping (viscous, −b q'), armature (added
// to M's diagonal), friction loss (a dry-friction constraint), joint limits and contact.
//
// Integration: MuJoCo's own, at opt.timestep h = MujocoArmConfig.timestep (the simulation's dt
// by default) with MujocoArmConfig.integrator (RK4 by default, as the other plants). step(x, τ,
// dt) runs dt / h mj_step calls, so dt must be a whole multiple of h, at most kMaxSubsteps of
// them (check_step says so at configuration time). MuJoCo's integrator is a model option, fixed
// at construction (the compiled model is shared between copies), so step()'s `method` must name
// it: integrator() is the neurocore Integrator it is, rk4 for MuJoCo's RK4 and
// semi_implicit_euler for its euler, implicit and implicitfast (first-order semi-implicit Euler
// steps, differing in how much of the velocity dependence they take implicitly). simulate()
// refuses another SimConfig.integrator at configuration time (check_integrator), and step()
// with another method returns plant_fault: the method is never silently ignored.
//
// Bounds: a model is refused (ConfigError) before it is compiled when it asks for more than
// kMaxDataBytes of data memory, kMaxBodies bodies, kMaxElements other elements or kMaxSamples
// height-field samples or texture pixels, and after, when it compiles to more than
// kMaxModelBytes or has a non-finite number (a "nan" attribute). MuJoCo's warnings never reach
// stdout or MUJOCO_LOG.TXT: warning_count() and last_warning() keep them.
//
// Joints: every joint must be a hinge or a slide (1 DoF, nq = nv), so q = qpos and q' = qvel
// have n_joints() entries in the model's joint order; lock the others (a gripper's fingers)
// with MujocoArmConfig.locked_joints, which removes them before compiling (their body is then
// welded to its parent at the joint's reference position). Meshes are dropped at load (mesh
// geoms and mesh assets): the dynamics need the bodies' inertias only, and a URDF's meshes are
// rarely where MuJoCo would look; a geom that matters for contact must be a primitive.
//
// The compiled model is shared, immutable, between copies; each copy owns its mjData (MuJoCo's
// workspace, allocated once at construction: step() allocates nothing). Not thread-safe: give
// each thread its own copy.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "neurocore/config_error.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/status.hpp"

namespace neurocore {

enum class MujocoIntegrator : std::uint8_t {
  model,         // the model's own <option integrator> (MuJoCo's default: Euler)
  euler,         // mjINT_EULER: semi-implicit Euler, joint damping implicit
  rk4,           // mjINT_RK4: classic 4th-order Runge-Kutta, τ held (default)
  implicit,      // mjINT_IMPLICIT: implicit in velocity
  implicitfast,  // mjINT_IMPLICITFAST: implicit in velocity, no RNE derivative
};

struct MujocoArmConfig {
  // MuJoCo's opt.timestep h [s]: the default is SimConfig.dt's (the paper's 10 kHz); 0 keeps
  // the model's <option timestep>. step(dt) needs dt = k h for a whole k >= 1.
  double timestep = 1e-4;
  MujocoIntegrator integrator = MujocoIntegrator::rk4;
  bool contact = true;        // false: mjDSBL_CONTACT, no contact forces
  bool joint_limits = true;   // false: mjDSBL_LIMIT, joint ranges not enforced
  bool friction_loss = true;  // false: mjDSBL_FRICTIONLOSS, the joints' dry friction dropped
  // Joints removed before compiling, e.g. a gripper's fingers (their bodies welded).
  std::vector<std::string> locked_joints;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("timestep", &MujocoArmConfig::timestep,
              "MuJoCo's opt.timestep h; step(dt) runs dt/h MuJoCo steps, so dt must be a whole "
              "multiple; 0 keeps the model's [s]"),
        field("integrator", &MujocoArmConfig::integrator,
              "MujocoIntegrator: rk4 (default), euler, implicit, implicitfast, or model (the "
              "model's <option>)"),
        field("contact", &MujocoArmConfig::contact,
              "flag: False disables contact forces (mjDSBL_CONTACT)"),
        field("joint_limits", &MujocoArmConfig::joint_limits,
              "flag: False stops enforcing joint ranges (mjDSBL_LIMIT)"),
        field("friction_loss", &MujocoArmConfig::friction_loss,
              "flag: False drops the joints' dry friction (mjDSBL_FRICTIONLOSS)"),
        field("locked_joints", &MujocoArmConfig::locked_joints,
              "names of the joints removed before compiling, their bodies welded at the reference "
              "pose"));
  }

  // The checks that need no model (signs, finiteness, names); MujocoArm checks the names
  // against the model. Throws ConfigError naming the field and its value.
  void validate() const;
};

class MujocoArm : public PlantT<Dynamic> {
 public:
  using State = ArmStateT<Dynamic>;

  // Throw ConfigError on a bad config or a model MuJoCo cannot load or neurocore cannot use.
  // A file may be MJCF or URDF (MuJoCo tells them by their root element), its relative paths
  // taken from its folder; a string is MJCF or URDF text.
  static MujocoArm from_file(const std::string& path, const MujocoArmConfig& config = {});
  static MujocoArm from_string(const std::string& xml, const MujocoArmConfig& config = {});

  MujocoArm(const MujocoArm& other);  // shares the model, makes its own mjData
  MujocoArm(MujocoArm&& other) noexcept;
  MujocoArm& operator=(const MujocoArm& other);
  MujocoArm& operator=(MujocoArm&& other) noexcept;
  ~MujocoArm();

  // The bounds above. The timestep: 1e-7 s (10 MHz) to 1e-2 s; a step: kMaxSubsteps mj_steps.
  static constexpr double kMinTimestep = 1e-7;
  static constexpr double kMaxTimestep = 1e-2;
  static constexpr int kMaxSubsteps = 10000;
  static constexpr std::int64_t kMaxDataBytes = std::int64_t{256} << 20;   // 256 MiB
  static constexpr std::int64_t kMaxModelBytes = std::int64_t{256} << 20;  // 256 MiB
  static constexpr std::int64_t kMaxBodies = 1000;  // like RobotArm::kMaxUrdfLinks
  static constexpr std::int64_t kMaxElements = 100000;
  static constexpr std::int64_t kMaxSamples = std::int64_t{1} << 24;
  static constexpr std::size_t kWarningChars = 256;  // of last_warning(), the rest cut

  // The MuJoCo version of the loaded library ("4.2.0") and the header's it was built with.
  static std::string mujoco_version();
  static int mujoco_header_version() noexcept;  // mjVERSION_HEADER, e.g. 4002000

  int n_joints() const noexcept;
  Eigen::Index joints() const noexcept override { return n_joints(); }
  const std::vector<std::string>& joint_names() const noexcept;
  const MujocoArmConfig& config() const noexcept;
  double timestep() const noexcept;  // the model's opt.timestep h [s] in use
  // The Integrator this arm steps with, the SimConfig.integrator a run of it takes: rk4 when
  // MuJoCo's integrator (MujocoArmConfig.integrator, or the model's for `model`) is RK4,
  // semi_implicit_euler when it is euler, implicit or implicitfast.
  Integrator integrator() const noexcept;
  // The model's joint ranges (±∞ where a joint has none) [rad] or [m], n_joints() values each.
  const Eigen::VectorXd& position_lower_limit() const noexcept;
  const Eigen::VectorXd& position_upper_limit() const noexcept;
  // The model's joint damping b (viscous, −b q') [N m s/rad] and armature (rotor inertia added
  // to M's diagonal) [kg m²], n_joints() values each.
  const Eigen::VectorXd& damping() const noexcept;
  const Eigen::VectorXd& armature() const noexcept;
  // The model's joint force limits [N m] or [N], n_joints() values, +∞ where a joint has none:
  // a URDF's <limit effort> (MuJoCo reads it into the joint's actuatorfrcrange) or an MJCF
  // joint's actuatorfrcrange, the smaller magnitude of the range's two ends. MuJoCo does not
  // clip the generalized force neurocore applies: the controller's torque_limit does, and
  // Scenario.paper sets it from these, as it does from a RobotArm's.
  const Eigen::VectorXd& effort_limit() const noexcept;
  // The model's reference configuration qpos0 (the state a fresh mjData starts in).
  Eigen::VectorXd home() const;
  // The model as self-contained MJCF (includes expanded, a URDF converted, meshes and locks not
  // yet applied): from_string(model_xml(), config()) builds the same robot anywhere.
  const std::string& model_xml() const noexcept;
  // MuJoCo's warnings on this object: at construction (the compiler's) and in its steps (an
  // instability found by mj_step, which step() reports as plant_fault), and the last one's text.
  std::int64_t warning_count() const noexcept;
  std::string last_warning() const;
  // The shared compiled model and this copy's data, as `const mjModel*` / `mjData*` behind
  // void (MuJoCo's types stay out of this header): for callers that use MuJoCo's API directly
  // (contact forces, site positions). Writing to the data between steps is the caller's risk.
  const void* mj_model() const noexcept;
  void* mj_data() noexcept;

  // Configuration-time dynamics through mj_forward at (q, q', τ): they allocate their results.
  // A vector of the wrong size throws std::invalid_argument.
  // q'' from mj_forward, constraints included (contact, limits, friction loss as enabled).
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& tau);
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);  // M(q) by mj_fullM, armature included
  // C(q, q') q' + G(q): mjData.qfrc_bias (passive forces such as damping excluded)
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  // Advances x by dt with τ held: dt / h calls of mj_step, allocation-free. On a non-finite
  // input or result, a MuJoCo warning (its instability checks), dt not a whole multiple of h,
  // q, q' or τ not of n_joints() values, or a method other than integrator(), x is left as it
  // was and plant_fault is returned.
  Status step(State& x, const Eigen::VectorXd& tau, double dt,
              Integrator method = Integrator::rk4) noexcept override;
  // ConfigError naming SimConfig.dt unless dt = k h with 1 <= k <= kMaxSubsteps.
  void check_step(double dt) const override;
  // ConfigError naming SimConfig.integrator, the arm's integrator() and how to change it,
  // unless method is integrator().
  void check_integrator(Integrator method) const override;

 private:
  struct Impl;
  explicit MujocoArm(std::unique_ptr<Impl> impl);
  static MujocoArm build(void* spec, const MujocoArmConfig& config, const std::string& source);
  std::unique_ptr<Impl> impl_;
};

}  // namespace neurocore
