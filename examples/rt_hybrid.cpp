// The paper's hybrid closed loop (DNN identifier + sliding-mode compensation, docs/theory.md
// section 4) in a 10 kHz real-time loop, with the plant simulated in the same cycle standing in for
// the robot. Prints cyclictest-style statistics and the tracking error.
//
//   neurocore_rt_hybrid [seconds=10] [--priority N (0: no SCHED_FIFO)] [--cpu N] [--period-us N]
//
// Simulated time advances one control period per executed cycle, so the trajectory does not
// depend on timing: skipped periods (after overruns) only make the run take longer.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;

namespace {

int usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [seconds=10] [--priority N] [--cpu N] [--period-us N]\n"
               "  runs the paper's hybrid controller on the simulated two-link arm in a\n"
               "  real-time loop and prints wake-up latency, compute time and tracking error\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  double seconds = 10.0;
  nc::RtConfig rt;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--priority") && has_value) {
      rt.priority = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--cpu") && has_value) {
      rt.cpu = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--period-us") && has_value) {
      rt.period_ns = std::llround(1e3 * std::atof(argv[++i]));
    } else if (argv[i][0] != '-') {
      seconds = std::atof(argv[i]);
    } else {
      return usage(argv[0]);
    }
  }
  if (!(seconds > 0 && seconds < 1e6)) return usage(argv[0]);

  // everything that allocates or validates happens here, before the loop
  const double dt = 1e-9 * static_cast<double>(rt.period_ns);
  const nc::TwoLinkArm arm;
  nc::HybridController controller;
  const nc::SinusoidReference reference = nc::SinusoidReference::paper();
  nc::ArmState x{{0.0, 0.0}, {3.14, 0.6}};  // the paper's q(0), q'(0)
  nc::RtLoop loop(rt);
  const auto cycles = static_cast<std::int64_t>(std::llround(seconds / dt));
  const double window = std::min(1.0, 0.5 * seconds);  // tracking error over the final window
  double max_error = 0, sum_sq = 0;
  std::int64_t window_ticks = 0;
  std::array<std::int64_t, nc::kStatusFlagCount> flag_ticks{};  // ticks that carried each flag

  const nc::RtStats stats = loop.run(cycles, [&](const nc::RtCycle& c) {
    const double t = static_cast<double>(c.index) * dt;
    const nc::ReferenceSample r = reference.sample(t);
    if (t >= seconds - window) {
      const double e = (x.q - r.q).cwiseAbs().maxCoeff();
      max_error = std::max(max_error, e);
      sum_sq += (x.q - r.q).squaredNorm();
      ++window_ticks;
    }
    const nc::ControlOutput u = controller.step(x.q, x.qd, r, dt);
    // the robot: here a real system writes u.tau to the drives and reads q, q' back
    const nc::Status status = u.status | arm.step(x, u.tau, dt);
    for (int b = 0; b < nc::kStatusFlagCount; ++b)
      flag_ticks[b] += nc::has(status, static_cast<nc::Status>(1u << b));
  });

  std::printf("neurocore %s: hybrid controller + simulated arm, %g s at %.0f Hz (%lld cycles)\n",
              NEUROCORE_VERSION, seconds, 1.0 / dt, static_cast<long long>(cycles));
  std::printf("%s", stats.describe().c_str());
  const nc::Vector2 e = x.q - reference.sample(static_cast<double>(stats.cycles) * dt).q;
  std::printf("tracking error over the last %g s: max |q - q*| %.3e rad, rms %.3e rad\n", window,
              max_error,
              std::sqrt(sum_sq / static_cast<double>(std::max<std::int64_t>(1, window_ticks)) / 2));
  std::printf("final tracking error |q(T) - q*(T)|: %.3e rad\n", e.norm());
  // every flag, fault_timeout included: a fault that outlasts SafetyConfig::max_hold_ticks
  // switches the drives to the safe torque
  std::printf("status flags (ticks):");
  for (int b = 0; b < nc::kStatusFlagCount; ++b)
    std::printf(" %s %lld", nc::status_name(static_cast<nc::Status>(1u << b)),
                static_cast<long long>(flag_ticks[b]));
  std::printf("\n");
  if (!stats.setup.sched_fifo && rt.priority > 0)
    std::printf("note: without SCHED_FIFO (needs root or CAP_SYS_NICE) latency is best effort\n");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return 1;
}
