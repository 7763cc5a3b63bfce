#include <pybind11/numpy.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "fields.hpp"
#include "in_use.hpp"
#include "neurocore/simulator.hpp"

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
}  // namespace

void bind_simulator(py::module_& m) {
  value_type<Disturbance>(
      m, "Disturbance",
      "External joint torque, the sum of: constant (2,), sine_amplitude (2,) at sine_frequency "
      "(2,) [rad/s], step (2,) from step_time [s], band-limited Gaussian random_std (2,) with "
      "corner random_bandwidth [Hz]. All [N m]; zero is off.",
      field("constant", &Disturbance::constant),
      field("sine_amplitude", &Disturbance::sine_amplitude),
      field("sine_frequency", &Disturbance::sine_frequency), field("step", &Disturbance::step),
      field("step_time", &Disturbance::step_time), field("random_std", &Disturbance::random_std),
      field("random_bandwidth", &Disturbance::random_bandwidth));
  value_type<SimConfig>(
      m, "SimConfig",
      "Closed-loop run: dt [s], duration [s], log_every, integrator, q0, qd0 (2,), measurement "
      "noise_std_q / noise_std_qd (2,), disturbance, seed, max_log_bytes (the log is allocated up "
      "front; a run whose log needs more is refused, see log_bytes).",
      field("dt", &SimConfig::dt), field("duration", &SimConfig::duration),
      field("log_every", &SimConfig::log_every), field("integrator", &SimConfig::integrator),
      field("q0", &SimConfig::q0), field("qd0", &SimConfig::qd0),
      field("noise_std_q", &SimConfig::noise_std_q),
      field("noise_std_qd", &SimConfig::noise_std_qd),
      field("disturbance", &SimConfig::disturbance), field("seed", &SimConfig::seed),
      field("max_log_bytes", &SimConfig::max_log_bytes))
      .def_property_readonly("steps", &SimConfig::steps,
                             "ticks the run takes, round(duration / dt) [ticks]")
      .def_property_readonly("log_bytes", &SimConfig::log_bytes,
                             "what the run's log needs (refused above max_log_bytes) [bytes]")
      .def_property_readonly("log_samples", &SimConfig::log_samples,
                             "samples the log holds, ceil(steps / log_every) [count]");

  py::class_<SimLog>(m, "SimLog",
                     "Recorded samples of one run; arrays are read-only views, time-major.")
      .def_readonly("samples", &SimLog::samples)
      .def_readonly("ticks", &SimLog::ticks)
      .def_readonly("diverged", &SimLog::diverged)
      .def_readonly("stopped", &SimLog::stopped, "the run was stopped (Ctrl-C) before its end")
      .def_readonly("wall_seconds", &SimLog::wall_seconds)
      .def_readonly("torque_variation", &SimLog::torque_variation,
                    "sum over every tick and joint of abs(tau_k - tau_k-1) [N m]")
      .def_property_readonly(
          "sign_changes",
          [](const SimLog& l) { return py::make_tuple(l.sign_changes[0], l.sign_changes[1]); },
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
    return view(self, l.name, l.samples, {__VA_ARGS__});     \
  })
          NC_VIEW(t) NC_VIEW(s) NC_VIEW(status) NC_VIEW(q, 2) NC_VIEW(qd, 2) NC_VIEW(q_ref, 2)
              NC_VIEW(qd_ref, 2) NC_VIEW(tau, 2) NC_VIEW(u1, 2) NC_VIEW(u2, 2) NC_VIEW(xhat, 2)
                  NC_VIEW(qbar, 2) NC_VIEW(W, 2, 2)
#undef NC_VIEW
      ;

  m.def(
      "simulate",
      [](const SimConfig& config, const TwoLinkArm& arm, Controller& controller,
         const Reference& reference, DnnIdentifier* observer) {
        config.validate();  // raise before the GIL is released
        const auto* owner = dynamic_cast<const HasIdentifier*>(&controller);
        const InUse in_use{{&controller, "the controller"},
                           {owner ? &owner->identifier() : nullptr, "the controller's identifier"},
                           {observer, "the observer"}};
        // The loop runs on a worker thread while this one, which Python's signal handlers
        // run on, polls for Ctrl-C: KeyboardInterrupt raises the loop's stop flag and the run
        // ends within a few thousand ticks instead of at its end.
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
              log = simulate(config, arm, controller, reference, observer, &stop);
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
      },
      py::arg("config"), py::arg("arm"), py::arg("controller"), py::arg("reference"),
      py::arg("observer") = nullptr,
      "Run the closed loop in C++ with the GIL released; returns SimLog. observer: a "
      "DnnIdentifier run beside the controller on the applied torque (identification under "
      "PD). Ctrl-C (KeyboardInterrupt) stops the run within milliseconds. The controller and "
      "observer may not be used from another thread while the run lasts (RuntimeError).");
  m.def(
      "cancel_runs", [] { cancel_epoch.fetch_add(1); },
      "Stop every simulate() under way in this process, on any thread, within about 10 ms "
      "(each raises RuntimeError). What sweep() calls on Ctrl-C.");
}

}  // namespace neurocore::bind
