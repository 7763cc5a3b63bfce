// Checks that an installed neurocore::robot works without Pinocchio's headers: the shipped
// two-link URDF steps like TwoLinkArm.
#include <cmath>
#include <cstdio>

#include "neurocore/robot_arm.hpp"

int main() {
  namespace nc = neurocore;
  nc::RobotArmConfig cfg;
  cfg.nu = Eigen::VectorXd::Constant(2, 0.4);
  cfg.kappa = Eigen::VectorXd::Constant(2, 0.8);
  nc::RobotArm robot = nc::RobotArm::from_urdf_file(NEUROCORE_TWO_LINK_URDF, cfg);
  const nc::TwoLinkArm arm;
  nc::ArmState x{nc::Vector2(0.0, 0.0), nc::Vector2(3.14, 0.6)};
  nc::ArmStateT<nc::Dynamic> y{Eigen::VectorXd(x.q), Eigen::VectorXd(x.qd)};
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(2, 1.0);
  for (int k = 0; k < 10000; ++k) {
    if (arm.step(x, nc::Vector2(1.0, 1.0), 1e-4) != nc::Status::ok ||
        robot.step(y, tau, 1e-4) != nc::Status::ok)
      return 1;
  }
  const double err = (y.q - Eigen::VectorXd(x.q)).cwiseAbs().maxCoeff();
  std::printf("RobotArm (Pinocchio %s) against TwoLinkArm after 1 s: %g\n",
              nc::RobotArm::pinocchio_version(), err);
  return err < 1e-9 ? 0 : 1;
}
