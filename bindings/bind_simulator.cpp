#include <pybind11/numpy.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/simulator.hpp"
#include "python_error.hpp"

namespace neurocore::bind {

namespace {
// Bumped by cancel_runs(): every simulate() under way, on any thread, sees it within 10 ms and
// stops its loop (a sweep on a thread pool cannot get Ctrl-C into its worker threads itself).
std::atomic<std::uint64_t> cancel_epoch{0};

// A NumPy view of one SimLog buffer, kept alive by the SimLog object.
template <class T>
py::array view(const py::object& owner, const std::vector<T>& v, std::int64_t rows,
               std::vector<py::ssize_t> inner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)};
  shape.insert(shape.end(), inner.begin(), inner.end());
  py::array a = py::array_t<T>(shape, v.data(), owner);
  a.attr("setflags")(py::arg("write") = false);  // the log is a record, not a workspace
  return a;
}

// Runs run(stop) on a worker thread while this one, which Python's signal handlers run on,
// polls for Ctrl-C every 10 ms: KeyboardInterrupt raises the loop's stop flag and the run ends
// before its next tick instead of at its end. Called with the GIL held; releases it meanwhile.
template <class Run>
SimLog run_interruptible(Run run) {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false, interrupted = false, cancelled = false;
  const std::uint64_t epoch = cancel_epoch.load();
  SimLog log;
  std::exception_ptr error;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        log = run(&stop);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    // a short run returns as soon as it ends; a long one is polled every 10 ms
    while (!finished.wait_for(lock, std::chrono::milliseconds(10), [&] { return done; })) {
      if (interrupted || cancelled) continue;
      if (cancel_epoch.load() != epoch) {
        cancelled = true;
        stop.store(true);
        continue;
      }
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {  // a handler raised: keep its exception
          interrupted = true;
          stop.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (cancelled) throw std::runtime_error("simulate() was cancelled by cancel_runs()");
  if (error) std::rethrow_exception(error);
  return log;
}

void bind_log(py::module_& m) {
  py::class_<SimLog>(m, "SimLog",
                     "Recorded samples of one run; arrays are read-only views, time-major, n = "
                     "joints: vectors (samples, n), W (samples, n, n).")
      .def_readonly("joints", &SimLog::joints, "the joint count n of the run")
      .def_readonly("samples", &SimLog::samples)
      .def_readonly("ticks", &SimLog::ticks)
      .def_readonly("diverged", &SimLog::diverged)
      .def_readonly("stopped", &SimLog::stopped, "the run was stopped (Ctrl-C) before its end")
      .def_readonly("wall_seconds", &SimLog::wall_seconds)
      .def_readonly("fixed_size", &SimLog::fixed_size,
                    "the run took the fixed-size C++ loop of its joint count (for 2, 6 and 7 "
                    "joints), not the Dynamic one (any other count)")
      .def_readonly("torque_variation", &SimLog::torque_variation,
                    "sum over every tick and joint of abs(tau_k - tau_k-1) [N m]")
      .def_property_readonly(
          "sign_changes",
          [](const SimLog& l) {
            py::tuple t(l.sign_changes.size());
            for (std::size_t j = 0; j < l.sign_changes.size(); ++j) t[j] = l.sign_changes[j];
            return t;
          },
          "per joint, sign changes of tau between consecutive ticks (zeros skipped), every tick")
      .def_property_readonly("flag_ticks",
                             [](const SimLog& l) {
                               py::dict d;
                               for (int b = 0; b < kStatusFlagCount; ++b)
                                 d[status_name(static_cast<Status>(1u << b))] = l.flag_ticks[b];
                               return d;
                             })
#define NC_VIEW(name, ...)                                   \
  .def_property_readonly(#name, [](const py::object& self) { \
    const SimLog& l = self.cast<const SimLog&>();            \
    const auto n = static_cast<py::ssize_t>(l.joints);       \
    (void)n;                                                 \
    return view(self, l.name, l.samples, {__VA_ARGS__});     \
  })
          NC_VIEW(t) NC_VIEW(s) NC_VIEW(status) NC_VIEW(q, n) NC_VIEW(qd, n) NC_VIEW(q_ref, n)
              NC_VIEW(qd_ref, n) NC_VIEW(tau, n) NC_VIEW(u1, n) NC_VIEW(u2, n) NC_VIEW(xhat, n)
                  NC_VIEW(qbar, n) NC_VIEW(W, n, n)
#undef NC_VIEW
      ;
}

// A plant written in Python: a subclass of neurocore.Plant that calls
// Plant.__init__(self, n_joints) and defines step(q, qd, tau, dt) -> (q, qd), the state after
// dt with tau held. simulate() calls it every tick from its worker thread, taking the GIL for
// the call (so it costs microseconds a tick, not nanoseconds, and allocates: a Python plant
// is for trying a model, not for the real-time path). A result of the wrong size or not
// finite is a plant fault, which ends the run as for any plant; an exception raised by step()
// ends it too and is raised again by simulate().
class PythonPlant : public PlantT<Dynamic> {
 public:
  explicit PythonPlant(Eigen::Index n) : n_(n) {}  // n: joint_count_argument's
  Eigen::Index joints() const noexcept override { return n_; }
  Status step(ArmStateT<Dynamic>& x, const VectorX& tau, double dt, Integrator) noexcept override {
    if (error_.failed()) return Status::plant_fault;  // the run is ending: no more calls
    py::gil_scoped_acquire gil;
    Status status = Status::plant_fault;
    error_.capture([&] {
      const py::function step = py::get_override(static_cast<const PlantT<Dynamic>*>(this), "step");
      if (!step) throw py::type_error("a Python Plant must define step(q, qd, tau, dt)");
      const py::object next = step(x.q, x.qd, tau, dt);
      // (q, qd) as a tuple or list of two; each converted as every other input is (a wrong
      // shape, complex, bool, masked or object values raise, naming what step returned)
      if (!(PyTuple_Check(next.ptr()) || PyList_Check(next.ptr())) || py::len(next) != 2)
        throw py::type_error("Plant.step must return (q, qd), got " + detail::describe(next));
      const py::sequence pair = py::reinterpret_borrow<py::sequence>(next);
      const auto q = detail::convert<VectorX>(pair[0], "Plant.step's returned q", n_);
      const auto qd = detail::convert<VectorX>(pair[1], "Plant.step's returned qd", n_);
      if (!q.allFinite() || !qd.allFinite()) return;  // a plant fault, x kept, as ever
      x.q = q;
      x.qd = qd;
      status = Status::ok;
    });
    return status;
  }
  // After a run, with the GIL held: raises what step() raised, once.
  void raise_error() { error_.raise(); }

 private:
  Eigen::Index n_;
  PythonError error_;
};

const char* kSimulateDoc =
    "Run the closed loop in C++ with the GIL released; returns SimLog. observer: a "
    "DnnIdentifier run beside the controller on the applied torque (identification under "
    "PD), never the controller's own identifier. The run reads a copy of config taken at the "
    "call. Ctrl-C (KeyboardInterrupt) stops the run within milliseconds. The controller and "
    "observer may not be used from another thread while the run lasts (RuntimeError).";
}  // namespace

// SimConfig(n_joints=2) starts where the paper does, q0 = (0, 0), qd0 = (3.14, 0.6): the
// defaults of the fixed-size SimConfigT<2>; other joint counts start at rest at zero.
template <>
struct Defaults<SimConfigT<Dynamic>> {
  static SimConfigT<Dynamic> make(Eigen::Index n) {
    SimConfigT<Dynamic> config(n);
    if (n == 2) {
      const SimConfigT<2> paper;
      config.q0 = paper.q0;
      config.qd0 = paper.qd0;
    }
    return config;
  }
};

// One closed-loop run of any joint count. A fixed joint count N (2, 6, 7: the list of
// neurocore/types.hpp) takes the fixed-size loop simulate<N> with the fixed-size controller,
// reference and observer the Any* objects hold for it, the plant seen through FixedSizePlant<N>
// (the two-link arm, the paper's fast path, stepped directly); any other count takes
// simulate<Dynamic>. SimLog.fixed_size says which loop ran.
SimLog simulate_any(const SimConfigT<Dynamic>& config, const TwoLinkArm* arm,
                    PlantT<Dynamic>* plant, AnyController& controller,
                    const AnyReference& reference, AnyIdentifier* observer) {
  config.validate();  // raise before the GIL is released
  const Eigen::Index n = config.joints();
  const Eigen::Index plant_n = arm ? 2 : plant->joints();
  if (plant_n != n || controller.joints() != n || reference.joints() != n ||
      (observer && observer->joints() != n)) {
    std::string message = "simulate: the joint counts disagree: SimConfig " + std::to_string(n) +
                          ", plant " + std::to_string(plant_n) + ", controller " +
                          std::to_string(controller.joints()) + ", reference " +
                          std::to_string(reference.joints());
    if (observer) message += ", observer " + std::to_string(observer->joints());
    throw ConfigError(message);
  }
  const AnyIdentifier* own = controller.identifier();
  if (own && observer && own == observer)
    throw py::value_error(
        "observer: this is the controller's own identifier (controller.identifier); an "
        "observer must be a DnnIdentifier of its own");
  // the plant too: a RobotArm steps in a workspace of its own
  const InUse in_use{{&controller, "the controller"},
                     {own, "the controller's identifier"},
                     {observer, "the observer"},
                     {plant, "the plant"}};
  SimLog log = for_joint_count(n, [&](auto count) {
    constexpr int N = count;
    // Every Any* object of n joints holds the form for_joint_count(n) chooses, which this loop
    // takes; one that did not would be dereferenced as null below: refuse it instead of
    // crashing.
    ControllerT<N>* c = controller.get<N>();
    const ReferenceT<N>* r = reference.get<N>();
    DnnIdentifierT<N>* o = observer ? observer->get<N>() : nullptr;
    if (!c || !r || (observer && !o))
      throw std::logic_error(
          "simulate: a " + std::to_string(n) +
          "-joint object without its instantiation for that count (a neurocore bug: please "
          "report it with the controller, reference and observer types)");
    const SimConfigT<N> fixed = to_fixed<SimConfigT, N>(config);
    if constexpr (N == 2) {
      if (arm)
        return run_interruptible(
            [&](const std::atomic<bool>* stop) { return simulate(fixed, *arm, *c, *r, o, stop); });
    }
    if constexpr (N == Dynamic) {
      return run_interruptible([&](const std::atomic<bool>* stop) {
        return simulate<Dynamic>(fixed, *plant, *c, *r, o, stop);
      });
    } else {
      FixedSizePlant<N> sized(*plant);  // its workspace sized here: the loop allocates nothing
      return run_interruptible([&](const std::atomic<bool>* stop) {
        return simulate<N>(fixed, sized, *c, *r, o, stop);
      });
    }
  });
  if (auto* python = dynamic_cast<PythonPlant*>(plant)) python->raise_error();
  controller.raise_pending();  // a Python controller's law may have raised
  return log;
}

void bind_simulator(py::module_& m) {
  using Dist = DisturbanceT<Dynamic>;
  using Sim = SimConfigT<Dynamic>;
  value_type<Dist>(
      m, "Disturbance",
      "External joint torque, the sum of: constant (n,), sine_amplitude (n,) at "
      "sine_frequency (n,) [rad/s], step (n,) from step_time [s], band-limited Gaussian "
      "random_std (n,) with corner random_bandwidth [Hz]. All [N m]; zero is off.");
  value_type<Sim>(
      m, "SimConfig",
      "Closed-loop run: dt [s], duration [s], log_every, integrator, q0, qd0 (n,), measurement "
      "noise_std_q / noise_std_qd (n,), disturbance, seed, max_log_bytes (the log is allocated "
      "up front; a run whose log needs more is refused, see log_bytes); real actuators and "
      "sensors, each off by default: control_every, actuator_time_constant, torque_rate_limit "
      "(n,), encoder_resolution. q0 and qd0 default to the paper's (0, 0) and (3.14, 0.6) for "
      "two joints, to zeros for any other count.")
      .def_property_readonly("steps", &Sim::steps,
                             "ticks the run takes, round(duration / dt) [ticks]")
      .def_property_readonly("log_bytes", &Sim::log_bytes,
                             "what the run's log needs (refused above max_log_bytes) [bytes]")
      .def_property_readonly("log_samples", &Sim::log_samples,
                             "samples the log holds, ceil(steps / log_every) [count]");

  bind_log(m);
  using Plant = PlantT<Dynamic>;
  py::class_<Plant, PythonPlant>(
      m, "Plant",
      "A simulated arm of n joints that simulate() can drive: neurocore.TwoLinkArm, "
      "neurocore.RobotArm (URDF robots, optional), or a class of your own: subclass Plant, call "
      "Plant.__init__(self, n_joints) and define step(q, qd, tau, dt) returning (q, qd), the "
      "state after dt [s] with tau (n,) held. simulate() then calls it every tick (with the "
      "GIL: microseconds a tick); a non-finite result ends the run as diverged, an exception "
      "ends it and is raised again.")
      // the checked conversion: Plant(True) is a mistake, not a one-joint plant
      .def(py::init([](const FieldValue<std::int64_t>& n) {
             return std::make_unique<PythonPlant>(joint_count_argument(n, "Plant.n_joints"));
           }),
           py::arg("n_joints"))
      .def_property_readonly("n_joints",
                             [](const Plant& p) { return static_cast<std::int64_t>(p.joints()); });
  const std::string doc =
      std::string(kSimulateDoc) +
      " The joint counts of config, plant, controller, reference and observer must agree "
      "(ValueError naming each otherwise); the plant (a RobotArm) may not be used from "
      "another thread while the run lasts either.";
  // config by value: the run reads its own copy, which no other thread can change
  m.def(
      "simulate",
      [](const Sim config, Plant& plant, AnyController& controller, const AnyReference& reference,
         AnyIdentifier* observer) {
        if (const auto* two_link = dynamic_cast<const TwoLinkPlant*>(&plant))
          return simulate_any(config, &two_link->arm(), nullptr, controller, reference, observer);
        return simulate_any(config, nullptr, &plant, controller, reference, observer);
      },
      py::arg("config"), py::arg("plant"), py::arg("controller"), py::arg("reference"),
      py::arg("observer") = nullptr, doc.c_str());
  m.def(
      "cancel_runs", [] { cancel_epoch.fetch_add(1); },
      "Stop every simulate() under way in this process, on any thread, within about 10 ms "
      "(each raises RuntimeError). What sweep() calls on Ctrl-C.");
}

}  // namespace neurocore::bind
