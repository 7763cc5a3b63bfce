// A controller written in Python: neurocore.PythonController runs a law of the user's,
// tau = law(q, qd, ref, dt), inside the C++ controller contract, so that every other part
// (simulate, step, step_into, step_buffer) drives it like a built-in controller and its torque
// goes through the same SafetyGuard: torque limits, a non-finite torque replaced (identifier_fault
// on the tick, the fault rule's held or zero torque, the timeout's safe torque), bad inputs
// refused before the law sees them (measurement_fault). For a fixed joint count (2, 6, 7) it is the
// fixed-size ControllerT<N>, which simulate's fixed-size loop takes, else ControllerT<Dynamic>.
//
// The law is called with the GIL, once per valid tick: it costs microseconds and allocates (a
// Python controller is for trying a law, not for the real-time path). What it raises, or a
// result that is not n real numbers, ends its use: the tick's torque is the fault rule's, the
// law is not called again, and the call that ran it (simulate, step, ...) raises the error.
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/controllers.hpp"
#include "python_error.hpp"

namespace neurocore::bind {

// (a named namespace, not an anonymous one: AnyControllerHolding<PythonLawT>, a template of
// either.hpp, holds them)
namespace python_controller {

class AnyPythonController;

template <int N>
class PythonLawT final : public ControllerT<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  using Output = ControlOutputT<N>;
  // law: the function given (None: the owner's Python object's method `law`, a subclass's)
  PythonLawT(const SafetyConfigT<N>& safety, const AnyPythonController* owner, py::object law)
      : ControllerT<N>(ControllerT<N>::validated(safety)), owner_(owner), law_(std::move(law)) {}

  // With the GIL, after a call that ran the law: raises what the law raised, once.
  void raise_error() { error_.raise(); }

 protected:
  void law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                Output& out) noexcept override;

 private:
  const AnyPythonController* owner_;
  py::object law_;
  PythonError error_;
};

// neurocore.PythonController: holds the fixed-size PythonLawT<N> for a fixed joint count (2, 6,
// 7), else the Dynamic one (either.hpp).
class AnyPythonController final : public AnyControllerHolding<PythonLawT> {
 public:
  AnyPythonController(const SafetyConfigT<Dynamic>& safety, const py::object& law)
      : safety_(safety), law_(law) {
    for_joint_count(safety.joints(), [&](auto count) {
      constexpr int N = count;
      own<N>(std::make_unique<PythonLawT<N>>(to_fixed<SafetyConfigT, N>(safety), this, law));
    });
  }
  void raise_pending() override {
    visit_of([](auto& c) { c.raise_error(); });
  }
  const SafetyConfigT<Dynamic>& safety() const noexcept { return safety_; }
  const py::object& law() const noexcept { return law_; }

 private:
  SafetyConfigT<Dynamic> safety_;
  py::object law_;  // the function given (None: a subclass's method)
};

template <int N>
void PythonLawT<N>::law_into(const Vec& q, const Vec& qd, const Sample& ref, double dt,
                             Output& out) noexcept {
  out.tau.setConstant(std::numeric_limits<double>::quiet_NaN());  // unless the law gives one
  if (error_.failed()) return;  // its use is over: the guard holds the fault torque to the end
  const Eigen::Index n = this->joints();
  py::gil_scoped_acquire gil;
  error_.capture([&] {
    // the function given, or the Python object's own law (how a trampoline finds it)
    py::function law = law_.is_none() ? py::get_override(owner_, "law")
                                      : py::reinterpret_borrow<py::function>(law_);
    if (!law)
      throw py::type_error(
          "PythonController: give law=a function law(q, qd, ref, dt) -> tau, or subclass "
          "PythonController and define law(self, q, qd, ref, dt)");
    ReferenceSampleT<Dynamic> r(n);
    r.q = ref.q, r.qd = ref.qd, r.qdd = ref.qdd;
    const py::object tau = law(VectorX(q), VectorX(qd), r, dt);
    out.tau = detail::convert<VectorX>(tau, "PythonController.law's returned tau", n);
  });
}

}  // namespace python_controller

using python_controller::AnyPythonController;

void bind_python_controller(py::module_& m) {
  using Safety = SafetyConfigT<Dynamic>;
  py::class_<AnyPythonController, AnyController>(
      m, "PythonController",
      "A controller written in Python: tau = law(q, qd, ref, dt) every valid tick (q, qd (n,) "
      "arrays, ref a ReferenceSample, dt [s]; return n torques [N m]). Give law= a function, or "
      "subclass PythonController (call PythonController.__init__(self, n_joints, ...)) and "
      "define law(self, q, qd, ref, dt). simulate(), step(), step_into() and step_buffer() "
      "drive it like a built-in controller, through the same safety guard (SafetyConfig): its "
      "torque is limited, a non-finite one is replaced by the fault rule's (identifier_fault), "
      "bad measurements never reach it. An exception from law, or a result that is not n real "
      "numbers, stops calling it (the fault rule's torque until the run ends) and is raised "
      "again by the call that ran it. With the GIL, microseconds a tick: for trying a law, not "
      "for the real-time path.")
      .def(py::init([](const FieldValue<std::int64_t>& n_joints, const py::object& safety,
                       const py::object& law) {
             const auto n = joint_count_argument(n_joints, "PythonController.n_joints");
             Safety s = safety.is_none()
                            ? Safety(n)
                            : detail::convert<Safety>(safety, "PythonController.safety", n);
             s.validate("PythonController");
             if (!law.is_none() && !PyCallable_Check(law.ptr()))
               throw py::type_error("PythonController.law: expected a callable, got " +
                                    detail::describe(law));
             return std::make_unique<AnyPythonController>(s, law);
           }),
           py::arg("n_joints") = 2, py::kw_only(), py::arg("safety") = py::none(),
           py::arg("law") = py::none())
      .def_property_readonly(
          "safety",
          [](const AnyPythonController& c) {
            return FieldValue<Safety>{read_only_copy(
                c.safety(), "build a new PythonController with safety=a changed copy")};
          },
          "A read-only copy of the SafetyConfig the controller runs under.")
      // not named `law`: the name a subclass's method has, which the controller looks up
      .def_property_readonly(
          "function", [](const AnyPythonController& c) { return c.law(); },
          "The function given as law=, or None when the law is a subclass's method.");
}

}  // namespace neurocore::bind
