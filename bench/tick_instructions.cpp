// A fixed number of control ticks or closed-loop runs, for counting instructions under
// valgrind --tool=callgrind (bench/instructions.py): seconds vary with the machine's load,
// instruction counts do not. The loops are those of bench_core.cpp's BM_ControlTick and
// BM_ClosedLoop, without Google Benchmark, whose iteration count follows the clock; run at two
// counts, the difference divided by the count difference is the cost of one tick, start-up
// (the recorded inputs, the log's allocation for the loop) cancelled.
//
// Only API that the commit before the one-family change (8377d5f) has too: the script builds
// this file against that tree as well.
//
//   neurocore_tick_instructions control_tick <ticks>
//   neurocore_tick_instructions closed_loop <runs>    (10 s of simulated time, 1e5 ticks each)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;

namespace {

constexpr double kDt = 1e-4;

// The inputs of the paper's hybrid run over its first second, as bench_core.cpp records them,
// so that the branches (dead zone, boundary layer, friction sign) take the paper's paths.
struct Recorded {
  std::vector<nc::Vector2> q, qd;
  std::vector<double> t;
};

Recorded record() {
  nc::SimConfig c;
  c.duration = 1.0;
  nc::HybridController ctrl;
  const nc::SinusoidReference ref = nc::SinusoidReference::paper();
  const nc::SimLog log = nc::simulate(c, nc::TwoLinkArm{}, ctrl, ref);
  Recorded out;
  for (std::int64_t i = 0; i < log.samples; ++i) {
    out.q.emplace_back(log.q[2 * i], log.q[2 * i + 1]);
    out.qd.emplace_back(log.qd[2 * i], log.qd[2 * i + 1]);
    out.t.push_back(log.t[i]);
  }
  return out;
}

// BM_ControlTick: the reference sample and the hybrid law through the Reference and
// Controller interfaces, what a real-time loop calls each tick.
double control_ticks(long ticks) {
  const Recorded r = record();
  nc::HybridController hybrid;
  const nc::SinusoidReference paper = nc::SinusoidReference::paper();
  nc::Controller& ctrl = hybrid;
  const nc::Reference& ref = paper;
  double sum = 0;
  std::size_t i = 0;
  for (long k = 0; k < ticks; ++k) {
    const nc::ControlOutput out = ctrl.step(r.q[i], r.qd[i], ref.sample(r.t[i]), kDt);
    sum += out.tau[0];
    if (++i == r.t.size()) {
      i = 0;
      ctrl.reset();
    }
  }
  return sum;
}

// BM_ClosedLoop: the paper's hybrid closed loop over 10 s, every 10th tick logged.
double closed_loops(long runs) {
  nc::SimConfig c;
  c.duration = 10.0;
  c.log_every = 10;
  const nc::TwoLinkArm arm;
  const nc::SinusoidReference ref = nc::SinusoidReference::paper();
  nc::HybridController ctrl;
  double sum = 0;
  for (long k = 0; k < runs; ++k) {
    ctrl.reset();
    const nc::SimLog log = nc::simulate(c, arm, ctrl, ref);
    sum += log.q.back();
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::atol(argv[2]) < 1) {
    std::fprintf(stderr, "usage: %s control_tick|closed_loop <count>\n", argv[0]);
    return 2;
  }
  const long count = std::atol(argv[2]);
  double sum;
  if (std::strcmp(argv[1], "control_tick") == 0) {
    sum = control_ticks(count);
  } else if (std::strcmp(argv[1], "closed_loop") == 0) {
    sum = closed_loops(count);
  } else {
    std::fprintf(stderr, "unknown loop %s\n", argv[1]);
    return 2;
  }
  std::printf("%.17g\n", sum);  // the result is used: nothing is optimized away
  return 0;
}
