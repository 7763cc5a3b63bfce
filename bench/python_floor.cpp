// The floor of a per-tick call from Python: pybind11 methods that do nothing, one without
// arguments and one with step_buffer's two arrays (the same caster types, the same checks on
// ndim), so that bench/compare.py can time step_buffer against the bare cost of calling it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace {

// step_buffer's argument types (bindings/bind_controllers.cpp)
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Floor {};

}  // namespace

PYBIND11_MODULE(_bench_floor, m) {
  py::class_<Floor>(m, "Floor")
      .def(py::init<>())
      .def("nothing", [](Floor&) { return 0; })
      .def("two_arrays", [](Floor&, const Array& inputs, py::array& tau) {
        return static_cast<int>(inputs.ndim() + tau.ndim());
      });
}
