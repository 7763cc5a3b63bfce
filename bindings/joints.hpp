// What the bindings of the joint-count templates share: Python sees one family for every joint
// count, whose arguments are checked against the joint count of the object they are given to.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "neurocore/types.hpp"

namespace neurocore::bind {

namespace py = pybind11;

// A Dynamic argument must have the joint count of the object it is given to (ValueError naming
// it); fixed sizes were checked by the type caster already.
template <class V>
void expect_size(const V& v, Eigen::Index n, const char* what) {
  if constexpr (V::SizeAtCompileTime == Eigen::Dynamic) {
    if (v.size() != n)
      throw py::value_error(std::string(what) + ": expected " + std::to_string(n) +
                            " values, got " + std::to_string(v.size()));
  }
}

}  // namespace neurocore::bind
