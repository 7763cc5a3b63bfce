// example-robot-data's URDFs for the test programs that use them (RobotArm's and MujocoArm's):
// the folder is NEUROCORE_EXAMPLE_ROBOT_DATA_DIR, found at configure time (tests/cpp/
// robot_arm.cmake), empty when the package was not found, so that those tests skip.
#pragma once

#include <fstream>
#include <string>

namespace nc_test {

// The URDF's path, or "" when the package was not found or lacks the file.
inline std::string robot_urdf(const std::string& relative) {
  const std::string dir = NEUROCORE_EXAMPLE_ROBOT_DATA_DIR;
  if (dir.empty()) return "";
  const std::string path = dir + "/" + relative;
  return std::ifstream(path) ? path : "";
}

inline const char* const kUr5 = "ur_description/urdf/ur5_robot.urdf";
inline const char* const kPanda = "panda_description/urdf/panda.urdf";
// Kinova's Jaco 2 (j2s6s200): six arm joints, of which joints 1, 4 and 6 are continuous
inline const char* const kKinova = "kinova_description/robots/kinova.urdf";

}  // namespace nc_test
