// The Pinocchio model RobotArm simulates, built from a URDF and a RobotArmConfig (locked joints
// removed, the payload added), shared by RobotArm and RobotNominalModel. Not installed: it
// includes Pinocchio's headers, which the installed ones keep out (pimpl).
#pragma once

#include <pinocchio/multibody/model.hpp>
#include <string>

#include "neurocore/robot_arm.hpp"

namespace neurocore::detail {

// config is validated and its nu and kappa filled to one value per joint; ConfigError names
// what does not fit.
pinocchio::Model robot_model_from_urdf_file(const std::string& path, RobotArmConfig& config);
pinocchio::Model robot_model_from_urdf_string(const std::string& urdf_xml, RobotArmConfig& config);

}  // namespace neurocore::detail
