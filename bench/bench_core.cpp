// Google Benchmark programs for every per-tick call and the configuration-time Riccati and
// Lyapunov solves.
// Per-call benchmarks feed recorded closed-loop inputs, so the branches (dead zone, boundary
// layer, friction sign) take the paths they take in the paper's run.
#include <benchmark/benchmark.h>

#include <vector>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;

namespace {

constexpr double kDt = 1e-4;

// Measurements, references and torques of the first second of the paper's hybrid run.
struct Recorded {
  std::vector<nc::Vector2> q, qd, tau;
  std::vector<nc::ReferenceSample> ref;
  std::vector<double> t;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    nc::SimConfig c;
    c.duration = 1.0;
    nc::HybridController ctrl;
    const nc::SinusoidReference ref = nc::SinusoidReference::paper();
    const nc::SimLog log = nc::simulate(c, nc::TwoLinkArm{}, ctrl, ref);
    Recorded out;
    for (std::int64_t i = 0; i < log.samples; ++i) {
      out.q.emplace_back(log.q[2 * i], log.q[2 * i + 1]);
      out.qd.emplace_back(log.qd[2 * i], log.qd[2 * i + 1]);
      out.tau.emplace_back(log.tau[2 * i], log.tau[2 * i + 1]);
      out.t.push_back(log.t[i]);
      out.ref.push_back(ref.sample(log.t[i]));
    }
    return out;
  }();
  return r;
}

void BM_PlantRk4Step(benchmark::State& state) {
  const Recorded& r = recorded();
  const nc::TwoLinkArm arm;
  std::size_t i = 0;
  for (auto _ : state) {
    nc::ArmState x{r.q[i], r.qd[i]};
    benchmark::DoNotOptimize(arm.step(x, r.tau[i], kDt));
    benchmark::DoNotOptimize(x);
    if (++i == r.t.size()) i = 0;
  }
}
BENCHMARK(BM_PlantRk4Step);

void BM_IdentifierStep(benchmark::State& state) {
  const Recorded& r = recorded();
  nc::DnnIdentifier id;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(id.step(r.q[i], r.qd[i], r.tau[i], kDt));
    if (++i == r.t.size()) {
      i = 0;
      id.reset();
    }
  }
}
BENCHMARK(BM_IdentifierStep);

template <class Ctrl>
void BM_ControllerStep(benchmark::State& state) {
  const Recorded& r = recorded();
  Ctrl ctrl;
  std::size_t i = 0;
  for (auto _ : state) {
    const nc::ControlOutput out = ctrl.step(r.q[i], r.qd[i], r.ref[i], kDt);
    benchmark::DoNotOptimize(out);
    if (++i == r.t.size()) {
      i = 0;
      ctrl.reset();
    }
  }
}
BENCHMARK_TEMPLATE(BM_ControllerStep, nc::HybridController)->Name("BM_HybridStep");
BENCHMARK_TEMPLATE(BM_ControllerStep, nc::PDController)->Name("BM_PDStep");

// What a real-time loop calls each tick: the reference sample and the hybrid law (with its
// identifier step), through the Reference and Controller interfaces.
void BM_ControlTick(benchmark::State& state) {
  const Recorded& r = recorded();
  nc::HybridController hybrid;
  const nc::SinusoidReference paper = nc::SinusoidReference::paper();
  nc::Controller& ctrl = hybrid;
  const nc::Reference& ref = paper;
  std::size_t i = 0;
  for (auto _ : state) {
    const nc::ControlOutput out = ctrl.step(r.q[i], r.qd[i], ref.sample(r.t[i]), kDt);
    benchmark::DoNotOptimize(out);
    if (++i == r.t.size()) {
      i = 0;
      ctrl.reset();
    }
  }
}
BENCHMARK(BM_ControlTick);

void BM_ReferenceSample(benchmark::State& state) {
  const nc::SinusoidReference paper = nc::SinusoidReference::paper();
  const nc::Reference& ref = paper;
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ref.sample(t));
    t += kDt;
  }
}
BENCHMARK(BM_ReferenceSample);

// The paper's hybrid closed loop over 10 s of simulated time (1e5 ticks, every 10th logged):
// plant RK4, identifier, hybrid law, reference, logging. Reports the loop's own time per tick
// (ns_per_tick, SimLog::wall_seconds) beside the whole call (including the log allocation).
void BM_ClosedLoop(benchmark::State& state) {
  nc::SimConfig c;
  c.duration = 10.0;
  c.log_every = 10;
  const nc::TwoLinkArm arm;
  const nc::SinusoidReference ref = nc::SinusoidReference::paper();
  nc::HybridController ctrl;
  double loop_seconds = 0;
  for (auto _ : state) {
    ctrl.reset();
    const nc::SimLog log = nc::simulate(c, arm, ctrl, ref);
    loop_seconds += log.wall_seconds;
    benchmark::DoNotOptimize(log.q.data());
  }
  const double ticks = static_cast<double>(c.steps()) * static_cast<double>(state.iterations());
  state.counters["ns_per_tick"] = 1e9 * loop_seconds / ticks;
  state.counters["ticks"] = static_cast<double>(c.steps());
}
BENCHMARK(BM_ClosedLoop)->Unit(benchmark::kMillisecond);

// A stable, coupled (one Jordan block); the identifier's defaults R = W̄ + Λf⁻¹ = I, Q = Q0 + Dσ =
// 1.5 I. n = 50 and 100 show the solvers' O(n³) cost beyond the arm's own sizes.
Eigen::MatrixXd bench_a(int n) {
  Eigen::MatrixXd A = -2.0 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 0.3;
  return A;
}

void BM_Riccati(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd A = bench_a(n);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd Q = 1.5 * Eigen::MatrixXd::Identity(n, n);
  for (auto _ : state) benchmark::DoNotOptimize(nc::solve_riccati(A, R, Q).data());
}
BENCHMARK(BM_Riccati)->Arg(2)->Arg(6)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_Lyapunov(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd A = bench_a(n);
  const Eigen::MatrixXd Q = 1.5 * Eigen::MatrixXd::Identity(n, n);
  for (auto _ : state) benchmark::DoNotOptimize(nc::solve_lyapunov(A, Q).data());
}
BENCHMARK(BM_Lyapunov)->Arg(2)->Arg(6)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
