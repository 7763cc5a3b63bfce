#include <pybind11/numpy.h>

#include "fields.hpp"
#include "in_use.hpp"
#include "neurocore/controllers.hpp"

namespace neurocore::bind {

namespace {
// step_into reads its vectors straight from the NumPy buffer: the Eigen type caster costs
// about a microsecond per argument, the whole budget of a per-tick call.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
Vector2 vector2(const Array& a, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != 2)
    throw py::type_error(std::string(name) + " must have shape (2,)");
  const double* p = a.data();
  return {p[0], p[1]};
}
}  // namespace

void bind_controllers(py::module_& m) {
  py::enum_<FaultTorque>(m, "FaultTorque", "Torque output on a fault tick.")
      .value("hold_last", FaultTorque::hold_last, "repeat the last valid torque")
      .value("zero", FaultTorque::zero, "command zero torque");
  py::enum_<SwitchingLaw>(m, "SwitchingLaw", "Sliding-mode switching function of u2.")
      .value("boundary_layer", SwitchingLaw::boundary_layer, "sat(Delta*/delta), eq. (35)")
      .value("sign", SwitchingLaw::sign, "sign(Delta*), eq. (34)");
  py::enum_<U1Regressor>(m, "U1Regressor", "Which sigma the neural term W sigma of u1 uses.")
      .value("identifier", U1Regressor::identifier,
             "the identifier's own: sigma(xhat) parallel, sigma(qbar) series-parallel")
      .value("xhat", U1Regressor::xhat, "sigma(xhat) for either structure, as printed");

  value_type<SafetyConfig>(
      m, "SafetyConfig",
      "Torque limits torque_limit (2,) [N m] (inf = off), measurement_bound (abs(q), abs(q') "
      "above it count as faults), the fault torque policy, and the fault timeout: after "
      "max_hold_ticks "
      "consecutive fault ticks the controller commands safe_torque (2,) [N m] and latches "
      "Status.fault_timeout until recovery_ticks consecutive valid ticks or reset().",
      field("torque_limit", &SafetyConfig::torque_limit),
      field("measurement_bound", &SafetyConfig::measurement_bound),
      field("fault_torque", &SafetyConfig::fault_torque),
      field("max_hold_ticks", &SafetyConfig::max_hold_ticks),
      field("safe_torque", &SafetyConfig::safe_torque),
      field("recovery_ticks", &SafetyConfig::recovery_ticks));
  value_type<ControlOutput>(
      m, "ControlOutput", "One tick's output: tau, u1, u2, delta_star (2,) and status.",
      field("tau", &ControlOutput::tau), field("u1", &ControlOutput::u1),
      field("u2", &ControlOutput::u2), field("delta_star", &ControlOutput::delta_star),
      field("status", &ControlOutput::status));
  value_type<PDConfig>(m, "PDConfig", "PD baseline of eq. (36): kp, kd, safety.",
                       field("kp", &PDConfig::kp), field("kd", &PDConfig::kd),
                       field("safety", &PDConfig::safety));
  value_type<HybridConfig>(
      m, "HybridConfig",
      "Hybrid neuro / sliding-mode controller (theory §4): identifier, k, delta, Qc (2, 2), "
      "switching, learning (False: K_bar = 0), neural_term (False: sliding mode alone), safety.",
      field("identifier", &HybridConfig::identifier), field("k", &HybridConfig::k),
      field("delta", &HybridConfig::delta), field("Qc", &HybridConfig::Qc),
      field("switching", &HybridConfig::switching), field("learning", &HybridConfig::learning),
      field("neural_term", &HybridConfig::neural_term), field("safety", &HybridConfig::safety),
      field("u1_regressor", &HybridConfig::u1_regressor));

  py::class_<Controller>(m, "Controller", "A per-tick controller.")
      .def(
          "step",
          [](Controller& c, const Vector2& q, const Vector2& qd, const ReferenceSample& ref,
             double dt) {
            ensure_not_in_use(&c, "this controller");
            return c.step(q, qd, ref, dt);
          },
          py::arg("q"), py::arg("qd"), py::arg("ref"), py::arg("dt"),
          "One tick: measured q, qd (2,), ReferenceSample ref, period dt [s] -> ControlOutput.")
      .def(
          "step_into",
          [](Controller& c, const Array& q, const Array& qd, const ReferenceSample& ref, double dt,
             ControlOutput& out) {
            ensure_not_in_use(&c, "this controller");
            out = c.step(vector2(q, "q"), vector2(qd, "qd"), ref, dt);
            return out.status;
          },
          py::arg("q"), py::arg("qd"), py::arg("ref"), py::arg("dt"), py::arg("out"),
          "Like step(), but writes into out (a ControlOutput you keep) and returns its status: "
          "out.tau and the other fields are views, so a Python loop creates no array per tick.")
      .def(
          "step_buffer",
          [](Controller& c, const Array& inputs, py::array& tau) {
            ensure_not_in_use(&c, "this controller");
            // one tick from one flat buffer: the cheapest call pybind11 can make per tick
            if (inputs.ndim() != 1 || inputs.shape(0) != 11)
              throw py::type_error("inputs must have shape (11,)");
            // the caller's own array, never a converted copy, or the torque would be lost
            if (!tau.dtype().is(py::dtype::of<double>()) || tau.ndim() != 1 || tau.shape(0) != 2 ||
                !tau.writeable() || !(tau.flags() & py::array::c_style))
              throw py::type_error("tau must be a writeable contiguous float64 array, shape (2,)");
            const double* x = inputs.data();
            ReferenceSample ref;
            ref.q = {x[4], x[5]};
            ref.qd = {x[6], x[7]};
            ref.qdd = {x[8], x[9]};
            const ControlOutput out = c.step({x[0], x[1]}, {x[2], x[3]}, ref, x[10]);
            double* t = static_cast<double*>(tau.mutable_data());
            t[0] = out.tau[0];
            t[1] = out.tau[1];
            return static_cast<int>(out.status);
          },
          py::arg("inputs"), py::arg("tau"),
          "Fastest per-tick call: inputs (11,) = [q1, q2, qd1, qd2, q*1, q*2, q*'1, q*'2, "
          "q*''1, q*''2, dt]; writes the torque into tau (2,) and returns the Status bits as int.")
      .def(
          "reset",
          [](Controller& c) {
            ensure_not_in_use(&c, "this controller");
            c.reset();
          },
          "Back to the initial state (identifier included); not while a simulate() runs it.");
  py::class_<PDController, Controller>(m, "PDController", "tau = -kp (q - q*) - kd (q' - q*').")
      .def(py::init<const PDConfig&>(), py::arg_v("config", PDConfig{}, "PDConfig()"))
      .def_property_readonly("config", &PDController::config);
  py::class_<HybridController, Controller>(m, "HybridController",
                                           "u = u1 + u2: direct linearization on the DNN "
                                           "identifier plus a sliding-mode compensator.")
      .def(py::init<const HybridConfig&>(), py::arg_v("config", HybridConfig{}, "HybridConfig()"))
      .def_property_readonly("config", &HybridController::config)
      .def_property_readonly("identifier", &HybridController::identifier,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("Pc", &HybridController::Pc, "Pc (2, 2) of A^T Pc + Pc A = -Qc");
}

}  // namespace neurocore::bind
