// Google Benchmark programs for every per-tick call and the configuration-time Riccati and
// Lyapunov solves.
// Per-call benchmarks feed recorded closed-loop inputs, so the branches (dead zone, boundary
// layer, friction sign) take the paths they take in the paper's run.
#include <benchmark/benchmark.h>

#include <vector>

#include "closed_loop.hpp"
#include "decoupled_joints.hpp"  // examples/: the n-joint stand-in plant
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

// --- n joints ---------------------------------------------------------------------------------

// Inputs for n-joint ticks: one second of a closed loop of the hybrid controller on n decoupled
// unit-inertia joints with friction (q_i'' = τ_i - 0.4 q_i' - 0.8 sgn q_i'), tracking
// sinusoids of different frequencies, so the branches take the paths of a real run.
struct RecordedN {
  std::vector<Eigen::VectorXd> q, qd;
  std::vector<double> t;
};

nc::SinusoidReferenceT<nc::Dynamic> reference_n(int n) {
  Eigen::VectorXd amp(n), freq(n), phase(n), offset = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    amp[i] = 0.5 + 0.1 * i;
    freq[i] = 0.5 + 0.3 * i;
    phase[i] = 0.7 * i;
  }
  return {amp, freq, phase, offset};
}

const RecordedN& recorded_n(int n) {
  static std::vector<RecordedN> cache(8);
  RecordedN& r = cache[static_cast<std::size_t>(n)];
  if (!r.t.empty()) return r;
  nc::HybridControllerT<nc::Dynamic> ctrl{nc::HybridConfigT<nc::Dynamic>(n)};
  const nc::SinusoidReferenceT<nc::Dynamic> ref = reference_n(n);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = Eigen::VectorXd::Ones(n);
  nc::ReferenceSampleT<nc::Dynamic> sample(n);
  nc::ControlOutputT<nc::Dynamic> out(n);
  for (int k = 0; k < 10000; ++k) {
    const double t = k * kDt;
    r.q.push_back(q);
    r.qd.push_back(qd);
    r.t.push_back(t);
    ref.sample_into(t, sample);
    ctrl.step_into(q, qd, sample, kDt, out);
    for (int i = 0; i < n; ++i) {
      const double friction = 0.4 * qd[i] + 0.8 * (qd[i] > 0 ? 1.0 : (qd[i] < 0 ? -1.0 : 0.0));
      qd[i] += kDt * (out.tau[i] - friction);
      q[i] += kDt * qd[i];
    }
  }
  return r;
}

// The control tick for n joints: reference sample and hybrid law with its identifier, through
// the Reference and Controller interfaces, writing into preallocated outputs (step_into).
template <int N, int n>
void BM_ControlTickN(benchmark::State& state) {
  const RecordedN& r = recorded_n(n);
  std::vector<nc::Vector<N>> q(r.q.begin(), r.q.end()), qd(r.qd.begin(), r.qd.end());
  nc::HybridControllerT<N> hybrid{nc::HybridConfigT<N>(n)};
  const nc::SinusoidReferenceT<nc::Dynamic> dyn = reference_n(n);
  const nc::SinusoidReferenceT<N> paper(dyn.amplitude(), dyn.frequency(), dyn.phase(),
                                        dyn.offset());
  nc::ControllerT<N>& ctrl = hybrid;
  const nc::ReferenceT<N>& ref = paper;
  nc::ReferenceSampleT<N> sample(n);
  nc::ControlOutputT<N> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    ref.sample_into(r.t[i], sample);
    ctrl.step_into(q[i], qd[i], sample, kDt, out);
    benchmark::DoNotOptimize(out);
    if (++i == r.t.size()) {
      i = 0;
      ctrl.reset();
    }
  }
}
BENCHMARK_TEMPLATE2(BM_ControlTickN, 2, 2)->Name("BM_ControlTickN/2");
BENCHMARK_TEMPLATE2(BM_ControlTickN, 6, 6)->Name("BM_ControlTickN/6");
BENCHMARK_TEMPLATE2(BM_ControlTickN, 7, 7)->Name("BM_ControlTickN/7");
BENCHMARK_TEMPLATE2(BM_ControlTickN, nc::Dynamic, 6)->Name("BM_ControlTickN/Dynamic/6");
BENCHMARK_TEMPLATE2(BM_ControlTickN, nc::Dynamic, 7)->Name("BM_ControlTickN/Dynamic/7");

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
  time_closed_loop(state, c, arm, ctrl, ref);
  state.counters["ticks"] = static_cast<double>(c.steps());
}
BENCHMARK(BM_ClosedLoop)->Unit(benchmark::kMillisecond);

// The same closed loop through the PlantT<2> interface (simulate<2>): the plant step becomes a
// virtual call, the only difference from BM_ClosedLoop.
void BM_ClosedLoopPlantT(benchmark::State& state) {
  nc::SimConfig c;
  c.duration = 10.0;
  c.log_every = 10;
  nc::TwoLinkArm arm;
  nc::PlantT<2>& plant = arm;
  const nc::SinusoidReference ref = nc::SinusoidReference::paper();
  nc::HybridController ctrl;
  time_closed_loop(state, c, plant, ctrl, ref);
}
BENCHMARK(BM_ClosedLoopPlantT)->Unit(benchmark::kMillisecond);

// simulate() for n joints: the hybrid controller on n decoupled joints (m_i q_i'' + ν_i q_i' =
// τ_i, examples/decoupled_joints.hpp, RK4) tracking sinusoids, 1 s at 10 kHz, every 10th tick
// logged; ns_per_tick is the loop's own time (SimLog::wall_seconds).
template <int N, int n>
void BM_ClosedLoopN(benchmark::State& state) {
  using Vec = nc::Vector<N>;
  DecoupledJoints<N> plant(Vec::LinSpaced(n, 0.5, 1.5), Vec::Constant(n, 0.4));
  nc::HybridControllerT<N> ctrl{nc::HybridConfigT<N>(n)};
  const nc::SinusoidReferenceT<nc::Dynamic> dyn = reference_n(n);
  const nc::SinusoidReferenceT<N> ref(dyn.amplitude(), dyn.frequency(), dyn.phase(), dyn.offset());
  nc::SimConfigT<N> c(n);
  c.duration = 1.0;
  c.log_every = 10;
  c.qd0.setOnes();
  time_closed_loop(state, c, plant, ctrl, ref);
}
BENCHMARK_TEMPLATE2(BM_ClosedLoopN, 2, 2)->Name("BM_ClosedLoopN/2")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE2(BM_ClosedLoopN, 6, 6)->Name("BM_ClosedLoopN/6")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE2(BM_ClosedLoopN, 7, 7)->Name("BM_ClosedLoopN/7")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE2(BM_ClosedLoopN, nc::Dynamic, 6)
    ->Name("BM_ClosedLoopN/Dynamic/6")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE2(BM_ClosedLoopN, nc::Dynamic, 7)
    ->Name("BM_ClosedLoopN/Dynamic/7")
    ->Unit(benchmark::kMillisecond);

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
