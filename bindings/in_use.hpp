// Objects that a simulate() call is driving right now. The C++ loop runs without the GIL, so
// any other call on them from Python (a second simulate(), step(), reset()) would race with it
// and corrupt both silently: such calls raise instead. The set is only touched with the GIL held,
// which is its lock. Per-tick calls pay one empty() test while nothing runs.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <unordered_set>

namespace neurocore::bind {

namespace py = pybind11;

// One set for every extension module of neurocore (_core runs the loops, _robot's RobotArm
// is a plant they drive): kept in pybind11's data shared between modules, made by the first.
inline std::unordered_set<const void*>& objects_in_use() {
  static auto* in_use = [] {
    constexpr const char* key = "neurocore.objects_in_use";
    void* set = py::get_shared_data(key);
    if (!set) set = py::set_shared_data(key, new std::unordered_set<const void*>());
    return static_cast<std::unordered_set<const void*>*>(set);
  }();
  return *in_use;
}

// Raises RuntimeError when `object` is inside a running simulate().
inline void ensure_not_in_use(const void* object, const char* what) {
  const auto& in_use = objects_in_use();
  if (!in_use.empty() && in_use.count(object))
    throw std::runtime_error(std::string(what) +
                             " is inside a running simulate() call (another thread); use a "
                             "separate object per run");
}

// Marks objects as in use for its lifetime; construct and destroy it with the GIL held.
class InUse {
 public:
  InUse(std::initializer_list<std::pair<const void*, const char*>> objects) {
    for (const auto& [p, what] : objects)
      if (p) ensure_not_in_use(p, what);
    for (const auto& [p, what] : objects)
      if (p) {
        objects_in_use().insert(p);
        held_[count_++] = p;
      }
  }
  ~InUse() {
    for (int i = 0; i < count_; ++i) objects_in_use().erase(held_[i]);
  }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  const void* held_[4] = {};
  int count_ = 0;
};

}  // namespace neurocore::bind
