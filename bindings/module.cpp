// neurocore._core: one bind file per concept, gathered here.
#include "fields.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/status.hpp"
#include "neurocore/version.hpp"

namespace neurocore::bind {
void bind_arm(py::module_& m);
void bind_riccati(py::module_& m);
// instantiated for 2 (neurocore._core) and Dynamic (neurocore._core.njoint)
template <int N>
void bind_identifier(py::module_& m);
template <int N>
void bind_reference(py::module_& m);
template <int N>
void bind_controllers(py::module_& m);
template <int N>
void bind_simulator(py::module_& m);
template <int N>
void bind_baselines(py::module_& m);
}  // namespace neurocore::bind

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace neurocore;
  m.doc() = "neurocore C++ core: two-link arm, DNN identifier, hybrid controller, simulator.";
  m.attr("__version__") = NEUROCORE_VERSION;
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::enum_<Status> status(
      m, "Status", py::arithmetic(),
      "Per-tick status flags, as the per-tick calls return them. neurocore.Status is the "
      "enum.IntFlag of the same bits (combine with ``|``, test with ``&``, prints its flags). A "
      "Status compares equal to the int of its bits (so to neurocore.Status), ``&`` and ``|`` "
      "with an int give an int, and it is false when no flag is set; every call that takes a "
      "Status also takes "
      "such an int.");
  status.value("ok", Status::ok)
      .value("torque_limited", Status::torque_limited)
      .value("measurement_fault", Status::measurement_fault)
      .value("identifier_fault", Status::identifier_fault)
      .value("plant_fault", Status::plant_fault)
      .value("fault_timeout", Status::fault_timeout);
  bind::refuse_unknown_values<Status>();           // Status(16) raises: no flag has that bit
  py::implicitly_convertible<py::int_, Status>();  // through the checked constructor
  // by value against ints: py::enum_ compares an enum class only with itself
  using Bits = long long;
  auto with_int = [&status](const char* name, Bits (*op)(Bits, Bits)) {
    status.attr(name) = py::cpp_function(
        [op](Status a, const py::object& b) -> py::object {
          const Bits x = static_cast<Bits>(a);
          if (py::isinstance<Status>(b))
            return py::int_(op(x, static_cast<Bits>(b.cast<Status>())));
          if (py::isinstance<py::int_>(b)) return py::int_(op(x, b.cast<Bits>()));
          return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        },
        py::name(name), py::is_method(status), py::arg("other"));
  };
  with_int("__and__", [](Bits a, Bits b) { return a & b; });
  with_int("__rand__", [](Bits a, Bits b) { return a & b; });
  with_int("__or__", [](Bits a, Bits b) { return a | b; });
  with_int("__ror__", [](Bits a, Bits b) { return a | b; });
  auto compare = [&status](const char* name, bool equal) {
    status.attr(name) = py::cpp_function(
        [equal](Status a, const py::object& b) -> py::object {
          if (!py::isinstance<Status>(b) && !py::isinstance<py::int_>(b))
            return py::reinterpret_borrow<py::object>(Py_NotImplemented);
          const bool same = py::int_(static_cast<Bits>(a)).equal(py::int_(b));
          return py::bool_(same == equal);
        },
        py::name(name), py::is_method(status), py::arg("other"));
  };
  compare("__eq__", true);
  compare("__ne__", false);  // __hash__ stays the int's, as equality now demands
  status.def("__bool__", [](Status s) { return s != Status::ok; });
  m.def("is_fault", &is_fault, py::arg("status"));

  bind::bind_arm(m);
  bind::bind_riccati(m);
  bind::bind_identifier<2>(m);
  bind::bind_reference<2>(m);
  bind::bind_controllers<2>(m);
  bind::bind_baselines<2>(m);
  bind::bind_simulator<2>(m);

  // The same classes for any joint count: the Dynamic instantiations, constructed with n.
  py::module_ nj = m.def_submodule(
      "njoint",
      "The classes of neurocore._core for any number of joints n (C++ N = Dynamic), with the "
      "same names, fields and methods: configs are constructed with the joint count, "
      "``HybridConfig(n_joints, **fields)``, and their defaults are the paper's sized n. The enums "
      "are those of neurocore._core.");
  // a module pickle and the import system find by name, like neurocore._core itself
  py::module_::import("sys").attr("modules")["neurocore._core.njoint"] = nj;
  bind::bind_identifier<Dynamic>(nj);
  bind::bind_reference<Dynamic>(nj);
  bind::bind_controllers<Dynamic>(nj);
  bind::bind_baselines<Dynamic>(nj);
  bind::bind_simulator<Dynamic>(nj);
}
