// neurocore._core: one bind file per concept, gathered here.
#include "fields.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/status.hpp"
#include "neurocore/version.hpp"

namespace neurocore::bind {
void bind_arm(py::module_& m);
void bind_two_link_arm(py::module_& m);  // after bind_simulator: its base is neurocore.Plant
void bind_riccati(py::module_& m);
// one family for every joint count: the fixed-size two-joint core underneath (either.hpp)
void bind_identifier(py::module_& m);
void bind_reference(py::module_& m);
void bind_controllers(py::module_& m);
void bind_simulator(py::module_& m);
void bind_baselines(py::module_& m);
void bind_pid_gravity(py::module_& m);        // after bind_baselines: its models
void bind_python_controller(py::module_& m);  // after bind_controllers: its base is Controller
void bind_vector_env(py::module_& m);         // after bind_two_link_arm: the plants it steps
}  // namespace neurocore::bind

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace neurocore;
  m.doc() =
      "neurocore C++ core: two-link arm, DNN identifier, controllers, simulator, for any joint "
      "count.";
  m.attr("__version__") = NEUROCORE_VERSION;
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  // What a bare .cast<T>() still refuses (pybind11's "Unable to cast ...", a RuntimeError) is a
  // value of the wrong type given by the caller: TypeError, as the checked conversions raise,
  // for every neurocore module. (PYBIND11_DETAILED_ERROR_MESSAGES would name the C++ type, but
  // pybind11 3 then warns of its own deprecations on every import.)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::cast_error& e) {
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });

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
  bind::bind_identifier(m);
  bind::bind_reference(m);
  bind::bind_controllers(m);
  bind::bind_baselines(m);
  bind::bind_pid_gravity(m);
  bind::bind_python_controller(m);
  bind::bind_simulator(m);
  bind::bind_two_link_arm(m);
  bind::bind_vector_env(m);
  bind::reduce_as_protocol_2(m);  // pickle.dumps(x, protocol=0) must not abort the process
}
