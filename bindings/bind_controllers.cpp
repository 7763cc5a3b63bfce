#include <pybind11/numpy.h>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/controllers.hpp"

namespace neurocore::bind {

namespace {
// step_into reads its vectors straight from the NumPy buffer: the Eigen type caster costs
// about a microsecond per argument, the whole budget of a per-tick call.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <int N>
void read_vector(const Array& a, Eigen::Index n, const char* name, Vector<N>& out) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::type_error(std::string(name) + " must have shape (" + std::to_string(n) + ",)");
  if constexpr (N == Dynamic) out.resize(n);  // the workspace's size: no allocation once sized
  const double* p = a.data();
  for (Eigen::Index i = 0; i < n; ++i) out[i] = p[i];
}

// The per-call vectors of step_into and step_buffer: on the stack for fixed N, one workspace
// per thread for Dynamic (resized only when the joint count changes), so that a Python loop
// allocates nothing per tick either way.
template <int N>
struct Workspace {
  Vector<N> q, qd;
  ReferenceSampleT<N> ref;
  ControlOutputT<N> out;
  void size(Eigen::Index n) {
    if constexpr (N == Dynamic) {
      if (ref.q.size() == n) return;
      q.resize(n), qd.resize(n), ref = ReferenceSampleT<N>(n), out = ControlOutputT<N>(n);
    }
  }
};

// The workspace of one call: `local` (on the caller's stack) for fixed N, this thread's for
// Dynamic, sized n.
template <int N>
Workspace<N>& workspace(Workspace<N>& local, Eigen::Index n) {
  if constexpr (N == Dynamic) {
    thread_local Workspace<N> w;
    w.size(n);
    return w;
  } else {
    return local;
  }
}

// A ReferenceSample's fields always have its joint count (its setters check), so q says it.
template <class Sample>
void expect_sample(const Sample& ref, Eigen::Index n) {
  expect_size(ref.q, n, "ref.q");
}
}  // namespace

// One tick of step_buffer on a controller of either instantiation: the flat inputs
// [q, qd, q*, q*', q*'', dt] of n joints each and the torque written into tau.
template <int N>
int step_buffer_of(ControllerT<N>& c, Eigen::Index n, const double* x, double* t) {
  Workspace<N> local;
  Workspace<N>& w = workspace(local, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    w.q[i] = x[i];
    w.qd[i] = x[n + i];
    w.ref.q[i] = x[2 * n + i];
    w.ref.qd[i] = x[3 * n + i];
    w.ref.qdd[i] = x[4 * n + i];
  }
  c.step_into(w.q, w.qd, w.ref, x[5 * n], w.out);
  for (Eigen::Index i = 0; i < n; ++i) t[i] = w.out.tau[i];
  return static_cast<int>(w.out.status);
}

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
  constexpr int N = Dynamic;
  using Safety = SafetyConfigT<N>;
  using Output = ControlOutputT<N>;
  using PD = PDConfigT<N>;
  using Hybrid = HybridConfigT<N>;
  using Controller = AnyController;
  using Sample = ReferenceSampleT<N>;
  using Vec = Vector<N>;

  value_type<Safety>(
      m, "SafetyConfig",
      "Torque limits torque_limit (n,) [N m] (inf = off), measurement_bound (abs(q), abs(q') "
      "above it count as faults), the fault torque policy, and the fault timeout: after "
      "max_hold_ticks consecutive fault ticks the controller commands safe_torque (n,) [N m] "
      "and latches Status.fault_timeout until recovery_ticks consecutive valid ticks or reset().");
  value_type<Output>(m, "ControlOutput",
                     "One tick's output: tau, u1, u2, delta_star (n,) and status.");
  value_type<PD>(m, "PDConfig", "PD baseline of eq. (36): kp, kd, safety.");
  value_type<Hybrid>(
      m, "HybridConfig",
      "Hybrid neuro / sliding-mode controller (theory §4): identifier, k, delta, Qc (n, n), "
      "switching, learning (False: K_bar = 0), neural_term (False: sliding mode alone), "
      "u1_regressor (the sigma of u1's W sigma: U1Regressor), safety.");

  // the fixed-size controller for a fixed joint count (2, 6, 7), the Dynamic one otherwise
  // (either.hpp)
  py::class_<Controller>(m, "Controller", "A per-tick controller of n joints.")
      .def(
          "step",
          [](Controller& c, const Vec& q, const Vec& qd, const Sample& ref, double dt) {
            ensure_not_in_use(&c, "this controller");
            expect_size(q, c.joints(), "q");
            expect_size(qd, c.joints(), "qd");
            expect_sample(ref, c.joints());
            Output out(c.joints());
            c.visit([&](auto& x) {
              constexpr int M = count_of<decltype(x)>;
              if constexpr (M == Dynamic) {
                out = x.step(q, qd, ref, dt);
              } else {
                ReferenceSampleT<M> fixed;
                copy_fields(fixed, ref);
                copy_fields(out, x.step(q, qd, fixed, dt));
              }
            });
            c.raise_pending();
            return out;
          },
          py::arg("q"), py::arg("qd"), py::arg("ref"), py::arg("dt"),
          "One tick: measured q, qd (n,), ReferenceSample ref, period dt [s] -> ControlOutput.")
      .def(
          "step_into",
          [](Controller& c, const Array& q, const Array& qd, const Sample& ref, double dt,
             Output& out) {
            ensure_not_in_use(&c, "this controller");
            const Eigen::Index n = c.joints();
            expect_sample(ref, n);
            expect_size(out.tau, n, "out.tau");
            c.visit([&](auto& x) {
              constexpr int M = count_of<decltype(x)>;
              Workspace<M> local;
              Workspace<M>& w = workspace(local, n);
              read_vector(q, n, "q", w.q);
              read_vector(qd, n, "qd", w.qd);
              if constexpr (M == Dynamic) {
                x.step_into(w.q, w.qd, ref, dt, out);
              } else {
                copy_fields(w.ref, ref);
                x.step_into(w.q, w.qd, w.ref, dt, w.out);
                copy_fields(out, w.out);  // out is sized M already: no allocation
              }
            });
            c.raise_pending();
            return out.status;
          },
          py::arg("q"), py::arg("qd"), py::arg("ref"), py::arg("dt"), py::arg("out"),
          "Like step(), but writes into out (a ControlOutput you keep) and returns its status: "
          "out.tau and the other fields are views, so a Python loop creates no array per tick.")
      .def(
          "step_buffer",
          [](Controller& c, const Array& inputs, py::array& tau) {
            ensure_not_in_use(&c, "this controller");
            const Eigen::Index n = c.joints();
            // one tick from one flat buffer: the cheapest call pybind11 can make per tick
            if (inputs.ndim() != 1 || inputs.shape(0) != 5 * n + 1)
              throw py::type_error("inputs must have shape (" + std::to_string(5 * n + 1) + ",)");
            // the caller's own array, never a converted copy, or the torque would be lost
            if (!tau.dtype().is(py::dtype::of<double>()) || tau.ndim() != 1 || tau.shape(0) != n ||
                !tau.writeable() || !(tau.flags() & py::array::c_style))
              throw py::type_error("tau must be a writeable contiguous float64 array, shape (" +
                                   std::to_string(n) + ",)");
            double* t = static_cast<double*>(tau.mutable_data());
            const int status = c.visit([&](auto& x) {
              return step_buffer_of<count_of<decltype(x)>>(x, n, inputs.data(), t);
            });
            c.raise_pending();
            return status;
          },
          py::arg("inputs"), py::arg("tau"),
          "Fastest per-tick call: inputs (5n+1,) = [q (n values), qd, q*, q*', q*'', dt]; writes "
          "the torque into tau (n,) and returns the Status bits as int.")
      .def(
          "reset",
          [](Controller& c) {
            ensure_not_in_use(&c, "this controller");
            c.visit([](auto& x) { x.reset(); });
          },
          "Back to the initial state (identifier included); not while a simulate() runs it.")
      .def_property_readonly(
          "n_joints", [](const Controller& c) { return static_cast<std::int64_t>(c.joints()); });

  py::class_<AnyPD, Controller> pd(m, "PDController", "tau = -kp (q - q*) - kd (q' - q*').");
  py::class_<AnyHybrid, Controller> hybrid(
      m, "HybridController",
      "u = u1 + u2: direct linearization on the DNN identifier plus a sliding-mode compensator.");
  pd.def(py::init<const PD&>(), py::arg_v("config", PD(2), "PDConfig()"));
  hybrid.def(py::init<const Hybrid&>(), py::arg_v("config", Hybrid(2), "HybridConfig()"));
  // copies: a write to a built controller's config would skip its validation (issue 20)
  pd.def_property_readonly(
      "config",
      [](const AnyPD& c) {
        return FieldValue<PD>{read_only_copy(
            c.config(),
            "build a new PDController from a changed copy: c = copy.copy(controller.config); "
            "c.kp = ...; PDController(c)")};
      },
      "A read-only copy of the configuration the controller was built with (a write raises "
      "AttributeError: build a new controller from copy.copy(controller.config)).");
  hybrid
      .def_property_readonly(
          "config",
          [](const AnyHybrid& c) {
            return FieldValue<Hybrid>{
                read_only_copy(c.config(),
                               "build a new HybridController from a changed copy: c = "
                               "copy.copy(controller.config); c.k = ...; HybridController(c)")};
          },
          "A read-only copy of the configuration the controller was built with (a write raises "
          "AttributeError: build a new controller from copy.copy(controller.config)).")
      .def_property_readonly(
          "identifier", [](const AnyHybrid& c) { return c.identifier(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("Pc", &AnyHybrid::Pc, "Pc (n, n) of A^T Pc + Pc A = -Qc");
}

}  // namespace neurocore::bind
