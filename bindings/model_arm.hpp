// What the bindings of the arms built from a model file share, RobotArm (neurocore._robot,
// bind_robot_arm.cpp) and MujocoArm (neurocore._mujoco, bind_mujoco_arm.cpp), templated on the
// arm type: the path argument, the Python attributes that remember the arm's source, the guard
// against touching an arm that a simulate() is running, copies and equality. Header-only: each
// extension module compiles its own (neither links the other's library).
#pragma once

#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "fields.hpp"
#include "in_use.hpp"
#include "neurocore/plant.hpp"

namespace neurocore::bind::arm {

namespace py = pybind11;

// A path argument (str or os.PathLike) as a string; os.fspath's errors for anything else.
inline std::string path_string(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

// The absolute path of a model file, as the arm remembers it (os.path.abspath).
inline py::object absolute_path(const std::string& file) {
  return py::module_::import("os").attr("path").attr("abspath")(file);
}

// The Python object of a newly built arm, with the attributes that remember its source (its
// file, its text) set on it (py::dynamic_attr). FieldValue<Arm>: an object that the signatures
// and stubs call an Arm.
template <class Arm>
FieldValue<Arm> with_attributes(
    Arm arm, std::initializer_list<std::pair<const char*, py::object>> attributes) {
  py::object self = py::cast(std::move(arm));
  for (const auto& [name, value] : attributes) self.attr(name) = value;
  return FieldValue<Arm>{self};
}

// RuntimeError naming `what` ("this RobotArm") while a simulate() runs the arm: its workspace
// must not be touched meanwhile.
template <class Arm>
void ensure_idle(const Arm& arm, const char* what) {
  ensure_not_in_use(static_cast<const PlantT<Dynamic>*>(&arm), what);
}

// A copy with the same attributes (immutable strings and paths): the C++ copy, which copies the
// workspace, so not while a simulate() writes it.
template <class Arm>
FieldValue<Arm> copy(const py::object& self, const char* what) {
  const Arm& arm = self.cast<const Arm&>();
  ensure_idle(arm, what);
  py::object other = py::cast(Arm(arm));
  other.attr("__dict__").attr("update")(self.attr("__dict__"));
  return FieldValue<Arm>{other};
}

// __copy__, __deepcopy__ (copy() above), __eq__ and __ne__ on the arm's class: two arms are
// equal when their source texts (source(self), a str) and configs are (NotImplemented for other
// types). what names the arm in copy()'s error.
template <class Arm, class... Options, class Source>
void def_copy_and_equality(py::class_<Arm, Options...>& cls, const char* what, Source source) {
  const auto same = [source](const py::object& a, const py::object& b, bool equal) {
    if (!py::isinstance(b, py::type::of(a)))
      return FieldValue<bool>{py::reinterpret_borrow<py::object>(Py_NotImplemented)};
    const bool same =
        source(a).equal(source(b)) &&
        py::cast(a.cast<const Arm&>().config()).equal(py::cast(b.cast<const Arm&>().config()));
    return FieldValue<bool>{py::bool_(same == equal)};
  };
  cls.def("__copy__", [what](const py::object& self) { return copy<Arm>(self, what); })
      .def(
          "__deepcopy__",
          [what](const py::object& self, const py::dict&) { return copy<Arm>(self, what); },
          py::arg("memo"))
      .def(
          "__eq__", [same](const py::object& a, const py::object& b) { return same(a, b, true); },
          py::is_operator())
      .def(
          "__ne__", [same](const py::object& a, const py::object& b) { return same(a, b, false); },
          py::is_operator());
}

}  // namespace neurocore::bind::arm
