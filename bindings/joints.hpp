// What the bindings of the joint-count templates share: one binding definition per type serves
// the paper's two joints (neurocore._core) and any n (the Dynamic instantiations, in
// neurocore._core.njoint), so that the two families cannot drift apart.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "neurocore/types.hpp"

namespace neurocore::bind {

namespace py = pybind11;

// A docstring written for two joints, for N joints: shapes (2,) and (2, 2) become (n,) and
// (n, n) when N is Dynamic.
template <int N>
std::string sized_doc(std::string doc) {
  if constexpr (N == Dynamic) {
    for (const auto& [two, n] : {std::pair<const char*, const char*>{"(2,)", "(n,)"},
                                 {"(2, 2)", "(n, n)"},
                                 {"(N, 2)", "(N, n)"}}) {
      const std::string from = two, to = n;
      for (auto at = doc.find(from); at != std::string::npos; at = doc.find(from, at + to.size()))
        doc.replace(at, from.size(), to);
    }
  }
  return doc;
}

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
