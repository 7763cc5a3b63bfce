// neurocore._core: one bind file per concept, gathered here.
#include "fields.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/status.hpp"
#include "neurocore/version.hpp"

namespace neurocore::bind {
void bind_arm(py::module_& m);
void bind_riccati(py::module_& m);
void bind_identifier(py::module_& m);
void bind_reference(py::module_& m);
void bind_controllers(py::module_& m);
void bind_simulator(py::module_& m);
}  // namespace neurocore::bind

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace neurocore;
  m.doc() = "neurocore C++ core: two-link arm, DNN identifier, hybrid controller, simulator.";
  m.attr("__version__") = NEUROCORE_VERSION;
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::enum_<Status>(m, "Status", py::arithmetic(),
                    "Per-tick status flags: they combine with ``|``; test one with `status & Status.flag`.")
      .value("ok", Status::ok)
      .value("torque_limited", Status::torque_limited)
      .value("measurement_fault", Status::measurement_fault)
      .value("identifier_fault", Status::identifier_fault)
      .value("plant_fault", Status::plant_fault)
      .value("fault_timeout", Status::fault_timeout);
  m.def("is_fault", &is_fault, py::arg("status"));

  bind::bind_arm(m);
  bind::bind_riccati(m);
  bind::bind_identifier(m);
  bind::bind_reference(m);
  bind::bind_controllers(m);
  bind::bind_simulator(m);
}
