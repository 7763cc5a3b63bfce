// The one exception type of neurocore: thrown only while building objects, never per tick.
#pragma once

#include <stdexcept>
#include <string>

namespace neurocore {

// Derives from std::invalid_argument, so pybind11 maps it to Python's ValueError.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace neurocore
