// Checks that an installed neurocore works: the paper's hybrid loop tracks q* = (sin t, cos t)
// after its transient, far better than the PD baseline, and the real-time loop runs.
#include <cmath>
#include <cstdio>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;

namespace {

// max |q - q*| over the last second of a 10 s run from the paper's initial state
double tracking_error(nc::Controller& controller) {
  nc::SimConfig config;
  config.duration = 10.0;
  const nc::SinusoidReference reference = nc::SinusoidReference::paper();
  const nc::SimLog log = nc::simulate(config, nc::TwoLinkArm{}, controller, reference);
  double worst = 0;
  for (std::int64_t i = 0; i < log.samples; ++i) {
    if (log.t[i] < 9.0) continue;
    for (int j = 0; j < 2; ++j)
      worst = std::max(worst, std::abs(log.q[2 * i + j] - log.q_ref[2 * i + j]));
  }
  return log.diverged ? INFINITY : worst;
}

}  // namespace

int main() {
  nc::HybridController hybrid;
  nc::PDController pd;
  const double e_hybrid = tracking_error(hybrid), e_pd = tracking_error(pd);
  std::printf("neurocore %s: max |q - q*| over t in [9, 10] s: hybrid %.3e rad, PD %.3e rad\n",
              NEUROCORE_VERSION, e_hybrid, e_pd);
  int failures = 0;
  if (!(e_hybrid < 0.02)) {
    std::printf("FAIL: hybrid tracking error %.3e rad, expected < 0.02\n", e_hybrid);
    ++failures;
  }
  if (!(e_pd > 5 * e_hybrid)) {
    std::printf("FAIL: PD (%.3e) not clearly worse than hybrid (%.3e)\n", e_pd, e_hybrid);
    ++failures;
  }

  // the real-time loop, without privileges: no SCHED_FIFO, no mlockall, 1 kHz
  nc::RtConfig rt;
  rt.period_ns = 1000000;
  rt.priority = 0;
  rt.lock_memory = false;
  nc::RtLoop loop(rt);
  std::int64_t seen = 0;
  const nc::RtStats stats = loop.run(20, [&](const nc::RtCycle& c) { seen += c.index == seen; });
  if (stats.cycles != 20 || seen != 20 || loop.latency_histogram().count() != 20) {
    std::printf("FAIL: RtLoop ran %lld cycles, callback saw %lld in order, expected 20\n",
                static_cast<long long>(stats.cycles), static_cast<long long>(seen));
    ++failures;
  }
  std::printf("%s\n", failures ? "consumer: FAILED" : "consumer: ok");
  return failures ? 1 : 0;
}
