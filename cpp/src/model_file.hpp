// Model files named by a user (URDF, MJCF), checked before anything opens them: shared by
// RobotArm and MujocoArm. Configuration time only; each throws ConfigError naming the file.
#pragma once

#include <cstdint>
#include <string>

namespace neurocore::check {

// A path without a NUL byte (the C APIs would read a shorter name), naming a regular file (a
// FIFO would block the open forever, /dev/zero be read until memory runs out, a directory
// fail obscurely). owner and what name it in the errors: "RobotArm: cannot open the URDF file
// 'arm.urdf'".
void model_file(const std::string& owner, const std::string& what, const std::string& path);

// Its text, after model_file(), read in chunks up to one byte past max_bytes whatever stat()
// said (the file may grow meanwhile): ConfigError naming the cap (cap_name) above it.
std::string read_model_file(const std::string& owner, const std::string& what,
                            const std::string& path, std::int64_t max_bytes, const char* cap_name);

}  // namespace neurocore::check
