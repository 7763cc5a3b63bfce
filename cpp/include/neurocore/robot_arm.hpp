// A robot arm from a URDF file, simulated by Pinocchio: M(q) q'' + C(q, q') q' + G(q) + F(q') = τ
// with the rigid-body terms from the URDF's links and neurocore's friction F (viscous ν and
// Coulomb κ per joint, as in TwoLinkArm), not the URDF's <dynamics> damping and friction.
//
// Optional component: built only when CMake finds Pinocchio (NEUROCORE_WITH_PINOCCHIO), in the
// library neurocore::robot (CMake package neurocore_robot). Pinocchio's headers stay out of this
// one (pimpl), so code that uses RobotArm compiles without them.
//
// Joints: every unlocked joint must be 1-DoF revolute, continuous or prismatic, so q and q' have
// n_joints() entries each; planar and floating joints are refused at construction (lock them).
// A continuous joint is a revolute joint without position limits (±inf): its q is the angle,
// unwrapped (Pinocchio's RevoluteUnbounded keeps (cos q, sin q) instead; RobotArm builds the
// same rotation with one angle, so the dynamics are equal). The base is fixed. Not thread-safe:
// step() and the dynamics queries share one preallocated Pinocchio workspace, so give each
// thread its own copy.
//
// Forward dynamics (step() and forward_dynamics()): when the model is a serial chain (each
// joint's parent is the joint before it, as in the UR5 and the Panda with its fingers locked),
// RobotArm's own articulated-body algorithm for such chains (cpp/src/serial_aba.hpp: about half
// pinocchio::aba's instructions on the UR5, docs/performance.md) and equal to it to rounding
// (tests/cpp/test_robot_arm_serial_aba.cpp); else pinocchio::aba. RobotArmConfig::dynamics =
// pinocchio keeps pinocchio::aba, the reference; dynamics() and dynamics_reason() say which one
// runs and why. The other dynamics queries (inverse dynamics, M, G, C q') are Pinocchio's.
//
// Eigen objects cross into libpinocchio, so code using RobotArm must allocate as libpinocchio's
// Eigen does: no flags that raise Eigen's alignment (-mavx, -march=native make
// EIGEN_MAX_ALIGN_BYTES 32 against PyPI's 16) and no AddressSanitizer, under which Eigen uses its
// own aligned malloc (the sanitizer build leaves RobotArm out for that reason).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "neurocore/config_error.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/friction.hpp"
#include "neurocore/integrator.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/status.hpp"
#include "neurocore/two_link_arm.hpp"  // kept for code that used it through this header

namespace neurocore {

// Which forward dynamics RobotArm's step() and forward_dynamics() use.
enum class RobotDynamics : std::uint8_t {
  automatic,  // the serial-chain articulated-body algorithm when the model is a serial chain
              // of revolute and prismatic joints, else pinocchio::aba (default)
  pinocchio,  // pinocchio::aba always: the reference the serial path is tested against
};

struct RobotArmConfig {
  // Per-joint viscous ν_i [N m s/rad] and Coulomb κ_i [N m] friction, one value per unlocked
  // joint in joint_names() order; empty means zero for every joint.
  Eigen::VectorXd nu;
  Eigen::VectorXd kappa;
  FrictionModel friction_model = FrictionModel::sign;
  double friction_epsilon = 1e-3;  // ε of the smooth model [rad/s]
  // Point payload of payload_mass [kg] at payload_offset [m], expressed in the frame
  // payload_frame (a link or frame name of the URDF; empty: the child link of the last joint).
  double payload_mass = 0.0;
  std::string payload_frame;
  Eigen::Vector3d payload_offset = Eigen::Vector3d::Zero();
  // Joints held at their neutral position (0) and removed from q, e.g. a gripper's fingers.
  std::vector<std::string> locked_joints;
  // The forward dynamics of step(): RobotArm::dynamics() says which one automatic chose.
  RobotDynamics dynamics = RobotDynamics::automatic;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("nu", &RobotArmConfig::nu,
              "ν_i: viscous friction per unlocked joint, in joint_names() order; empty is zero, "
              "(n,) [N m s/rad]"),
        field("kappa", &RobotArmConfig::kappa,
              "κ_i: Coulomb friction per unlocked joint; empty is zero, (n,) [N m]"),
        field("friction_model", &RobotArmConfig::friction_model,
              "FrictionModel of the Coulomb term: sign, κ sgn(q'), or smooth, κ tanh(q'/ε)"),
        field("friction_epsilon", &RobotArmConfig::friction_epsilon,
              "ε of the smooth friction model κ tanh(q'/ε) [rad/s]"),
        field("payload_mass", &RobotArmConfig::payload_mass,
              "point payload at payload_offset in payload_frame; 0 is none [kg]"),
        field("payload_frame", &RobotArmConfig::payload_frame,
              "name of the URDF link or frame the payload is fixed to; empty: the child link of "
              "the last joint"),
        field("payload_offset", &RobotArmConfig::payload_offset,
              "the payload's position in payload_frame, (3,) [m]"),
        field("locked_joints", &RobotArmConfig::locked_joints,
              "names of the joints held at 0 and removed from q (a gripper's fingers, say)"),
        field("dynamics", &RobotArmConfig::dynamics,
              "RobotDynamics of step and forward_dynamics: automatic (neurocore's serial-chain "
              "articulated-body algorithm when the robot is a serial chain, else Pinocchio's) or "
              "pinocchio (pinocchio.aba always, the reference)"));
  }

  // The checks that need no model (signs, finiteness); RobotArm also checks sizes and names.
  // Throws ConfigError naming the field and its value.
  void validate() const;
};

class RobotArm : public AccelerationPlantT<Dynamic> {
 public:
  // Throw ConfigError on a bad config or a URDF that cannot be parsed or used: a path that is
  // not a regular file, a text over kMaxUrdfBytes or with more than kMaxUrdfLinks links or
  // joints (refused before parsing), a link with a non-finite or negative mass or an inertia
  // that is not finite and positive semidefinite, an <inertial> value urdfdom cannot read as a
  // number (which it would leave zero, a massless link), a moving joint with a zero axis, a
  // planar or floating joint, or more than kMaxJoints movable joints left after locking (each
  // error names the link or joint).
  static RobotArm from_urdf_file(const std::string& path, const RobotArmConfig& config = {});
  static RobotArm from_urdf_string(const std::string& urdf_xml, const RobotArmConfig& config = {});

  // The URDF input bounds. Bytes: real robot descriptions are kilobytes to a few megabytes.
  // Links (and joints): urdfdom and Pinocchio walk the tree recursively, so a chain of some
  // thousands of links would overflow the stack; no arm needs more than a few hundred.
  static constexpr std::int64_t kMaxUrdfBytes = std::int64_t{16} << 20;  // 16 MiB
  static constexpr std::int64_t kMaxUrdfLinks = 1000;
  // A payload the arm holds: at most a thousand tonnes, at most a kilometre from its frame
  // (beyond, m r² overflows long before any arm could hold it; RobotArmConfig::validate).
  static constexpr double kMaxPayloadMass = 1e6;    // [kg]
  static constexpr double kMaxPayloadOffset = 1e3;  // [m]

  RobotArm(const RobotArm& other);
  RobotArm(RobotArm&& other) noexcept;
  RobotArm& operator=(const RobotArm& other);
  RobotArm& operator=(RobotArm&& other) noexcept;
  ~RobotArm();

  // The Pinocchio version this library was compiled against ("4.1.0"): libpinocchio's shared
  // libraries carry no version in their names, so a different one at run time may not fit.
  static const char* pinocchio_version() noexcept;

  int n_joints() const noexcept;
  Eigen::Index joints() const noexcept override { return n_joints(); }  // PlantT's name for it
  const std::vector<std::string>& joint_names() const noexcept;
  const std::string& name() const noexcept;  // the URDF's robot name
  // The URDF text the arm was built from: from_urdf_file's file as read once, the bytes that
  // were parsed (a file changed afterwards changes nothing here), shared by every copy.
  // from_urdf_string(urdf_xml(), config()) builds the same robot.
  const std::string& urdf_xml() const noexcept;
  // The Pinocchio model this arm simulates, immutable and shared by every copy (each copy has
  // its own Pinocchio Data): copies return the same address. For tests and diagnostics.
  const void* shared_model() const noexcept;
  const RobotArmConfig& config() const noexcept;  // nu and kappa filled to n_joints() values
  // The forward dynamics step() and forward_dynamics() run: "serial_aba" (the serial-chain
  // articulated-body algorithm) or "pinocchio" (pinocchio::aba), and why, in a sentence
  // ("config.dynamics is pinocchio", "joint 'b' hangs from joint 'base_joint', ...").
  const char* dynamics() const noexcept;
  const std::string& dynamics_reason() const noexcept;

  // From the URDF's <limit> tags (Pinocchio's defaults where a joint has none; a continuous
  // joint's position limits are ±inf, its velocity and effort limits its <limit>'s or inf).
  const Eigen::VectorXd& position_lower_limit() const noexcept;  // [rad] or [m]
  const Eigen::VectorXd& position_upper_limit() const noexcept;
  const Eigen::VectorXd& velocity_limit() const noexcept;  // [rad/s] or [m/s]
  const Eigen::VectorXd& effort_limit() const noexcept;    // [N m] or [N]

  // Configuration-time dynamics (they allocate their results). A vector of the wrong size
  // throws std::invalid_argument.
  Eigen::VectorXd friction(const Eigen::VectorXd& qd) const;  // F(q')
  // q'' = M⁻¹ (τ − C q' − G − F), by the articulated-body algorithm
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& tau);
  // τ = M q'' + C q' + G + F, by the recursive Newton-Euler algorithm
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd);
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);  // M(q), by CRBA, symmetric
  Eigen::VectorXd gravity(const Eigen::VectorXd& q);      // G(q)
  Eigen::VectorXd coriolis_times_qd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);  // C q'

  // q'' = M⁻¹ (τ − C q' − G − F) into qdd, allocation-free (AccelerationPlantT's interface):
  // step(), inherited, integrates it like TwoLinkArm's, allocation-free. On a non-finite
  // result, a bad dt, or q, q' or τ not of n_joints() values, step() leaves x as it was and
  // returns plant_fault.
  void accel_into(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                  Eigen::VectorXd& qdd) noexcept override;

 private:
  struct Impl;
  explicit RobotArm(std::unique_ptr<Impl> impl);
  static RobotArm from_urdf(const std::string& xml, const std::string& what,
                            const RobotArmConfig& config);
  std::unique_ptr<Impl> impl_;
};

}  // namespace neurocore
