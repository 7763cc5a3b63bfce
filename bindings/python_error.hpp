// What Python code called from a noexcept per-tick function (a Python Plant's step, a
// PythonController's law) raised: kept, with the GIL, where it was caught, and raised again by
// the Python call that ran the loop once it is back (simulate, step, ...). The per-tick caller
// reports the failure through its status value meanwhile.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <utility>

namespace neurocore::bind {

namespace py = pybind11;

class PythonError {
 public:
  // Runs f() (with the GIL held by the caller); true when it returned, false when it threw,
  // which is kept: a Python exception as it is, a pybind11 builtin one (TypeError,
  // ValueError, ...) as that type, any other as RuntimeError.
  template <class F>
  bool capture(F&& f) noexcept {
    try {
      f();
      return true;
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
    } catch (const py::builtin_exception& e) {
      e.set_error();
      error_ = std::make_unique<py::error_already_set>();
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
      error_ = std::make_unique<py::error_already_set>();
    }
    return false;
  }
  bool failed() const noexcept { return error_ != nullptr; }
  // With the GIL: raises what was kept, once.
  void raise() {
    if (!error_) return;
    const auto error = std::move(error_);
    error->restore();
    throw py::error_already_set();
  }

 private:
  std::unique_ptr<py::error_already_set> error_;
};

}  // namespace neurocore::bind
