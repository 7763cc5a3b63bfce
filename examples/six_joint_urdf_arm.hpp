// A URDF arm of six joints as a PlantT<6>, the fixed size of a HybridControllerT<6>: RobotArm is
// a PlantT<Dynamic> (its joint count comes from the URDF), so each step copies the state and the
// torque across the Vector<6> / VectorXd boundary, into buffers sized once at construction, and
// allocates nothing. Needs a build with Pinocchio (neurocore::robot).
#pragma once

#include <string>

#include "neurocore/plant.hpp"
#include "neurocore/robot_arm.hpp"

class SixJointUrdfArm final : public neurocore::PlantT<6> {
 public:
  static constexpr int kJoints = 6;
  using Vec6 = neurocore::Vector<kJoints>;

  // The paper's friction on every joint; nu and kappa of six values, so a URDF of another joint
  // count is refused (ConfigError).
  static neurocore::RobotArmConfig config() {
    neurocore::RobotArmConfig c;
    c.nu = Eigen::VectorXd::Constant(kJoints, 0.4);
    c.kappa = Eigen::VectorXd::Constant(kJoints, 0.8);
    return c;
  }

  explicit SixJointUrdfArm(const std::string& urdf)
      : arm_(neurocore::RobotArm::from_urdf_file(urdf, config())) {
    state_.q.setZero(kJoints);
    state_.qd.setZero(kJoints);
    tau_.setZero(kJoints);
  }
  const std::string& name() const { return arm_.name(); }
  Eigen::Index joints() const noexcept override { return kJoints; }
  neurocore::Status step(neurocore::ArmStateT<kJoints>& x, const Vec6& tau, double dt,
                         neurocore::Integrator method) noexcept override {
    state_.q = x.q;  // Vector<6> -> VectorXd of size 6: a copy, no allocation
    state_.qd = x.qd;
    tau_ = tau;
    const neurocore::Status s = arm_.step(state_, tau_, dt, method);  // keeps state_ on a fault
    x.q = state_.q;                                                   // and back
    x.qd = state_.qd;
    return s;
  }

 private:
  neurocore::RobotArm arm_;
  neurocore::ArmStateT<neurocore::Dynamic> state_;
  Eigen::VectorXd tau_;
};
