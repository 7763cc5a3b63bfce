// The real-time rules of the developer guide: every per-tick call is noexcept (checked at
// compile time) and allocates nothing (checked at run time with counting allocators).
//
// This file holds the one definition of the counting allocators for the neurocore_tests
// binary; they are active only inside the counted regions below.
#define NEUROCORE_ALLOC_COUNTER_DEFINE
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/neurocore.hpp"
#include "test_plants.hpp"

// Arguments for the noexcept checks come from ref<T>() (declared, never defined, noexcept,
// only used unevaluated) rather than temporaries like Vector2(): Eigen's constructors are not
// declared noexcept and would spoil the check.
namespace unevaluated {
template <class T>
T& ref() noexcept;
const neurocore::Vector2& v() noexcept;
template <int N>
const neurocore::Vector<N>& vn() noexcept;
}  // namespace unevaluated

namespace {

using namespace neurocore;
using namespace unevaluated;
using nc_test::AllocCounts;
using nc_test::CountAllocations;

constexpr int kTicks = 1000000;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- static: one state type, fixed-size on the paper's path -----------------------------------

// every plant's state is ArmStateT<N>; the two-link arm's keeps Eigen's fixed 2-vectors (no
// heap, no size check), so the one type costs the paper's loop nothing
static_assert(std::is_same_v<ArmState, ArmStateT<2>>);
static_assert(std::is_same_v<PlantT<2>::State, ArmState>);
static_assert(std::is_same_v<PlantT<Dynamic>::State, ArmStateT<Dynamic>>);
static_assert(std::is_same_v<decltype(ArmState::q), Vector2> &&
              std::is_same_v<decltype(ArmState::qd), Vector2>);
static_assert(std::is_aggregate_v<ArmState> && std::is_aggregate_v<ArmStateT<Dynamic>>);

// --- static: every per-tick entry point is noexcept ------------------------------------------

static_assert(noexcept(ref<const TwoLinkArm>().step(ref<ArmState>(), v(), 0.0)));
static_assert(noexcept(ref<const TwoLinkArm>().step(ref<ArmState>(), v(), 0.0,
                                                    Integrator::semi_implicit_euler)));
static_assert(noexcept(ref<const TwoLinkArm>().mass_matrix(v())));
static_assert(noexcept(ref<const TwoLinkArm>().coriolis_matrix(v(), v())));
static_assert(noexcept(ref<const TwoLinkArm>().gravity(v())));
static_assert(noexcept(ref<const TwoLinkArm>().friction(v())));
static_assert(noexcept(ref<const TwoLinkArm>().forward_dynamics(v(), v(), v())));
static_assert(noexcept(ref<const TwoLinkArm>().inverse_dynamics(v(), v(), v())));
static_assert(noexcept(ref<const TwoLinkArm>().kinetic_energy(v(), v())));
static_assert(noexcept(ref<const TwoLinkArm>().potential_energy(v())));
static_assert(noexcept(ref<const TwoLinkArm>().energy(v(), v())));
static_assert(noexcept(ref<TwoLinkArm>().step(ref<ArmState>(), v(), 0.0)));  // PlantT's override
static_assert(noexcept(ref<PlantT<2>>().step(ref<ArmStateT<2>>(), v(), 0.0)));
static_assert(noexcept(ref<PlantT<6>>().step(ref<ArmStateT<6>>(), vn<6>(), 0.0)));
static_assert(noexcept(ref<PlantT<Dynamic>>().step(ref<ArmStateT<Dynamic>>(), vn<Dynamic>(), 0.0)));
static_assert(noexcept(ref<DnnIdentifier>().step(v(), v(), v(), 0.0)));
static_assert(noexcept(ref<DnnIdentifier>().step(v(), v(), v(), 0.0, false)));
static_assert(noexcept(ref<DnnIdentifier>().measure(v(), v())));
static_assert(noexcept(ref<DnnIdentifier>().update(v(), 0.0, false)));
static_assert(noexcept(ref<const DnnIdentifier>().neural_term()));
static_assert(noexcept(ref<const DnnIdentifier>().neural_term_xhat()));
static_assert(noexcept(ref<DnnIdentifier>().reset()));
static_assert(noexcept(ref<const DnnIdentifier>().sigma(v())));
static_assert(noexcept(ref<PDController>().step(v(), v(), ref<const ReferenceSample>(), 0.0)));
static_assert(noexcept(ref<HybridController>().step(v(), v(), ref<const ReferenceSample>(), 0.0)));
static_assert(noexcept(ref<Controller>().step(v(), v(), ref<const ReferenceSample>(), 0.0)));
static_assert(noexcept(ref<Controller>().reset()));
static_assert(noexcept(ref<const Reference>().sample(0.0)));
static_assert(noexcept(ref<const SinusoidReference>().sample(0.0)));
static_assert(noexcept(ref<const ConstantReference>().sample(0.0)));
static_assert(noexcept(ref<const SampledReference>().sample(0.0)));
static_assert(noexcept(ref<const PointToPointReference>().sample(0.0)));

// ... and for n joints: the per-tick calls of every instantiated joint count
template <int N>
constexpr bool per_tick_calls_are_noexcept() {
  using Sample = ReferenceSampleT<N>;
  using Output = ControlOutputT<N>;
  static_assert(noexcept(ref<DnnIdentifierT<N>>().step(vn<N>(), vn<N>(), vn<N>(), 0.0)));
  static_assert(noexcept(ref<DnnIdentifierT<N>>().measure(vn<N>(), vn<N>())));
  static_assert(noexcept(ref<DnnIdentifierT<N>>().update(vn<N>(), 0.0, false)));
  static_assert(noexcept(ref<const DnnIdentifierT<N>>().neural_term_into(ref<Vector<N>>())));
  static_assert(noexcept(ref<const DnnIdentifierT<N>>().neural_term_xhat_into(ref<Vector<N>>())));
  static_assert(noexcept(ref<const DnnIdentifierT<N>>().sigma_into(vn<N>(), ref<Vector<N>>())));
  static_assert(noexcept(ref<DnnIdentifierT<N>>().reset()));
  static_assert(noexcept(
      ref<ControllerT<N>>().step_into(vn<N>(), vn<N>(), ref<const Sample>(), 0.0, ref<Output>())));
  static_assert(noexcept(ref<ControllerT<N>>().step(vn<N>(), vn<N>(), ref<const Sample>(), 0.0)));
  static_assert(noexcept(ref<HybridControllerT<N>>().step_into(
      vn<N>(), vn<N>(), ref<const Sample>(), 0.0, ref<Output>())));
  static_assert(noexcept(ref<PDControllerT<N>>().step_into(vn<N>(), vn<N>(), ref<const Sample>(),
                                                           0.0, ref<Output>())));
  static_assert(noexcept(ref<ControllerT<N>>().reset()));
  static_assert(noexcept(ref<const ReferenceT<N>>().sample_into(0.0, ref<Sample>())));
  static_assert(noexcept(ref<const SinusoidReferenceT<N>>().sample_into(0.0, ref<Sample>())));
  static_assert(noexcept(ref<const ConstantReferenceT<N>>().sample_into(0.0, ref<Sample>())));
  static_assert(noexcept(ref<const SampledReferenceT<N>>().sample_into(0.0, ref<Sample>())));
  static_assert(noexcept(ref<const PointToPointReferenceT<N>>().sample_into(0.0, ref<Sample>())));
  static_assert(noexcept(ref<SafetyGuardT<N>>().on_fault_into(ref<Status>(), ref<Vector<N>>())));
  static_assert(noexcept(ref<SafetyGuardT<N>>().on_valid_into(ref<Vector<N>>(), ref<Status>())));
  return true;
}
static_assert(per_tick_calls_are_noexcept<2>() && per_tick_calls_are_noexcept<6>() &&
              per_tick_calls_are_noexcept<7>() && per_tick_calls_are_noexcept<Dynamic>());

// --- the counter itself works -----------------------------------------------------------------

struct alignas(64) Overaligned {
  double v[8];
};

TEST(AllocCounter, CountsEveryKindOfAllocation) {
  {
    CountAllocations c;
    std::vector<int> v(10);
    v[3] = 1;
    const AllocCounts n = c.stop();
    EXPECT_GE(n.operator_new, 1) << "std::vector's allocation must be counted";
  }
  {
    CountAllocations c;
    auto p = std::make_unique<Overaligned>();  // aligned operator new
    p->v[0] = 1;
    EXPECT_GE(c.stop().operator_new, 1);
  }
  {
    CountAllocations c;
    int* p = new (std::nothrow) int[4];
    delete[] p;
    EXPECT_GE(c.stop().operator_new, 1);
  }
  if (nc_test::c_allocators_counted()) {
    CountAllocations c;
    Eigen::VectorXd v = Eigen::VectorXd::Ones(100);  // Eigen allocates with std::malloc
    const double sum = v.sum();
    EXPECT_GE(c.stop().c_alloc, 1);
    EXPECT_EQ(sum, 100.0);
  }
  // and nothing is counted when nothing allocates
  CountAllocations c;
  volatile double x = 1.0;
  x = x + 1.0;
  EXPECT_EQ(c.stop().total(), 0);
}

// --- run time: 10^6 ticks of every per-tick call allocate nothing ----------------------------

// Each loop folds its results into a checksum that is checked afterwards, so the optimizer
// cannot drop the calls, and so that "zero allocations" is not a vacuous pass.

TEST(RealTimeRules, PlantStepAllocatesNothing) {
  TwoLinkArm arm;
  ArmState x{Vector2(0.1, -0.2), Vector2(3.14, 0.6)};
  ArmState y = x;
  int faults = 0;
  CountAllocations c;
  for (int k = 0; k < kTicks; ++k) {
    const Vector2 tau(std::sin(1e-4 * k), 0.5);
    faults += is_fault(arm.step(x, tau, 1e-4));
    faults += is_fault(arm.step(y, tau, 1e-4, Integrator::semi_implicit_euler));
    if (k % 1000 == 0) faults += is_fault(arm.step(y, Vector2(kNaN, 0.0), 1e-4));  // fault path
  }
  const AllocCounts n = c.stop();
  EXPECT_EQ(n.total(), 0) << n.operator_new << " operator new, " << n.c_alloc << " C allocs";
  EXPECT_EQ(faults, kTicks / 1000);  // only the injected NaN torques fail
  EXPECT_TRUE(x.q.allFinite() && y.q.allFinite());
}

TEST(RealTimeRules, IdentifierStepAllocatesNothing) {
  for (IdentifierStructure structure :
       {IdentifierStructure::parallel, IdentifierStructure::series_parallel}) {
    IdentifierConfig cfg;
    cfg.structure = structure;
    cfg.gain_source = GainSource::solved;
    cfg.leakage = 0.01;
    cfg.w_max = 50.0;  // exercise the projection branch too
    DnnIdentifier id(cfg);
    int faults = 0;
    CountAllocations c;
    for (int k = 0; k < kTicks; ++k) {
      const double t = 1e-4 * k;
      Vector2 qbar(std::sin(t) + 3.0 * std::cos(7 * t), std::cos(2 * t));
      if (k % 97 == 0) qbar[k % 2] = kNaN;  // measurement fault path
      faults += has(id.step(Vector2::Zero(), qbar, Vector2(std::sin(3 * t), 1.0), 1e-4),
                    Status::measurement_fault);
    }
    const AllocCounts n = c.stop();
    EXPECT_EQ(n.total(), 0) << n.operator_new << " operator new, " << n.c_alloc << " C allocs";
    EXPECT_EQ(faults, (kTicks + 96) / 97);
    EXPECT_TRUE(id.W().allFinite());
  }
}

// Drives a controller against a moving measurement, with a NaN in some input every 13 ticks.
// The reference is built by the caller: its constructor validates and allocates.
template <class C>
void run_controller(C& controller, const Reference& reference, int& faults,
                    double& checksum) noexcept {
  for (int k = 0; k < kTicks; ++k) {
    const double t = 1e-4 * k;
    ReferenceSample ref = reference.sample(t);
    Vector2 q(std::sin(t) + 0.1, std::cos(t) - 0.1), qd(std::cos(t), -std::sin(t));
    if (k % 13 == 0) {
      switch ((k / 13) % 4) {
        case 0:
          q[0] = kNaN;
          break;
        case 1:
          qd[1] = std::numeric_limits<double>::infinity();
          break;
        case 2:
          ref.qdd[0] = kNaN;
          break;
        default:
          q[1] = 1e300;
          break;
      }
    }
    const ControlOutput out = controller.step(q, qd, ref, 1e-4);
    faults += has(out.status, Status::measurement_fault);
    checksum += out.tau.sum();
  }
}

// kTicks controller ticks with a NaN measurement every 13th: no allocation, every fault seen.
void expect_no_allocation_over_the_run(Controller& controller) {
  int faults = 0;
  double checksum = 0;
  const SinusoidReference reference = SinusoidReference::paper();
  CountAllocations c;
  run_controller(controller, reference, faults, checksum);
  const AllocCounts n = c.stop();
  EXPECT_EQ(n.total(), 0) << n.operator_new << " operator new, " << n.c_alloc << " C allocs";
  EXPECT_EQ(faults, (kTicks + 12) / 13);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(RealTimeRules, PDStepAllocatesNothing) {
  PDConfig cfg;
  cfg.safety.torque_limit = Vector2(5.0, 5.0);
  PDController pd(cfg);
  expect_no_allocation_over_the_run(pd);
}

TEST(RealTimeRules, HybridStepAllocatesNothing) {
  for (SwitchingLaw law : {SwitchingLaw::boundary_layer, SwitchingLaw::sign}) {
    HybridConfig cfg;
    cfg.switching = law;
    cfg.safety.torque_limit = Vector2(30.0, 30.0);
    cfg.identifier.gain_source = GainSource::solved;
    HybridController hybrid(cfg);
    expect_no_allocation_over_the_run(hybrid);
  }
}

TEST(RealTimeRules, ReferenceSampleAllocatesNothing) {
  std::vector<double> t;
  std::vector<Vector2> q;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.1 * i);
    q.emplace_back(std::sin(0.1 * i), std::cos(0.3 * i));
  }
  const SampledReference sampled(t, q);
  const SinusoidReference sinusoid = SinusoidReference::paper();
  const ConstantReference constant(Vector2(0.5, -0.5));
  const PointToPointReference move(Vector2(0.5, -0.5), Vector2(-1.0, 1.0), 0.7, 0.2);
  const Reference* refs[] = {&sampled, &sinusoid, &constant, &move};
  double checksum = 0;
  CountAllocations c;
  for (int k = 0; k < kTicks; ++k) {
    // sweeps past both ends of the sampled range (t in [-1, 21]); the sampled reference also
    // gets a NaN time once in a while (it holds its first value; a sinusoid would give NaN)
    const double time = -1.0 + 22.0 * k / kTicks;
    for (const Reference* r : refs) checksum += r->sample(time).qdd.sum();
    if (k % 1009 == 0) checksum += sampled.sample(kNaN).q.sum();
  }
  const AllocCounts n = c.stop();
  EXPECT_EQ(n.total(), 0) << n.operator_new << " operator new, " << n.c_alloc << " C allocs";
  EXPECT_TRUE(std::isfinite(checksum));
}

// --- n joints: reference + hybrid + identifier + PD, for N = 2, 6, 7 and Dynamic(6) ----------

// Everything that allocates (configs, controllers, references, the samples and outputs the
// loop writes into, and for Dynamic the wrong-sized inputs) is built before the counted loop;
// the loop is what a real-time tick of an n-joint arm does, with faults injected.
template <int N>
void expect_n_joint_ticks_allocate_nothing(Eigen::Index n) {
  SCOPED_TRACE("N = " + std::to_string(N) + ", n = " + std::to_string(n));
  using Vec = Vector<N>;
  HybridConfigT<N> hcfg(n);
  hcfg.identifier.gain_source = GainSource::solved;
  hcfg.safety.torque_limit = Vec::Constant(n, 30.0);
  HybridControllerT<N> hybrid(hcfg);
  HybridConfigT<N> scfg(n);  // the sign law, series-parallel, with the robust options
  scfg.switching = SwitchingLaw::sign;
  scfg.identifier.structure = IdentifierStructure::series_parallel;
  scfg.identifier.leakage = 0.01;
  scfg.identifier.w_max = 50.0;
  HybridControllerT<N> sliding(scfg);
  HybridConfigT<N> xcfg(n);  // series-parallel with the printed u1, W σ(x̂)
  xcfg.identifier.structure = IdentifierStructure::series_parallel;
  xcfg.u1_regressor = U1Regressor::xhat;
  HybridControllerT<N> printed(xcfg);
  PDConfigT<N> pcfg(n);
  pcfg.safety.torque_limit = Vec::Constant(n, 5.0);
  PDControllerT<N> pd(pcfg);
  IdentifierConfigT<N> icfg(n);
  icfg.structure = IdentifierStructure::series_parallel;
  icfg.leakage = 0.01;
  icfg.w_max = 50.0;
  DnnIdentifierT<N> observer(icfg);

  Vec amp(n), freq(n), phase(n), zero = Vec::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    amp[i] = 1.0 + 0.1 * static_cast<double>(i);
    freq[i] = i % 3 == 2 ? 1.0 : 0.5 + 0.2 * static_cast<double>(i);  // some share a frequency
    phase[i] = 0.3 * static_cast<double>(i);
  }
  const SinusoidReferenceT<N> sinusoid(amp, freq, phase, zero);
  std::vector<double> t;
  std::vector<Vec> knots;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.1 * i);
    knots.push_back(amp * std::sin(0.1 * i) + freq * std::cos(0.3 * i));
  }
  const SampledReferenceT<N> sampled(t, knots);
  const ConstantReferenceT<N> constant(amp);
  const PointToPointReferenceT<N> move(zero, amp, 0.7, 0.2);
  const ReferenceT<N>* refs[] = {&sinusoid, &sampled, &constant, &move};
  ControllerT<N>* controllers[] = {&hybrid, &sliding, &printed, &pd};
  constexpr int kControllers = sizeof(controllers) / sizeof(controllers[0]);

  ReferenceSampleT<N> ref(n);
  ControlOutputT<N> out(n);
  Vec q(n), qd(n);
  const VectorX wrong = VectorX::Zero(n + 1);  // Dynamic only: an input of the wrong size
  constexpr int kNTicks = 200000;
  int faults = 0;
  double checksum = 0;
  CountAllocations c;
  for (int k = 0; k < kNTicks; ++k) {
    const double time = 1e-4 * k;
    refs[k % 4]->sample_into(time, ref);
    for (Eigen::Index i = 0; i < n; ++i) {
      q[i] = std::sin(time + 0.1 * static_cast<double>(i)) + 0.1;
      qd[i] = std::cos(time + 0.2 * static_cast<double>(i));
    }
    if (k % 13 == 0) q[k % n] = kNaN;  // measurement fault path
    for (ControllerT<N>* ctrl : controllers) {
      if constexpr (N == Dynamic) {
        if (k % 17 == 0) {  // a wrong-sized measurement: a fault, not a crash or allocation
          ctrl->step_into(wrong, qd, ref, 1e-4, out);
          faults += has(out.status, Status::measurement_fault);
          continue;
        }
      }
      ctrl->step_into(q, qd, ref, 1e-4, out);
      faults += has(out.status, Status::measurement_fault);
      checksum += out.tau.sum();
    }
    faults += has(observer.step(q, qd, out.tau, 1e-4), Status::measurement_fault);
  }
  const AllocCounts counts = c.stop();
  EXPECT_EQ(counts.total(), 0) << counts.operator_new << " operator new, " << counts.c_alloc
                               << " C allocs";
  // every controller and the observer on each NaN tick
  int expected = (kControllers + 1) * ((kNTicks + 12) / 13);
  if constexpr (N == Dynamic) {
    // ticks k % 17 == 0 but not k % 13 == 0 add one fault per controller
    int extra = 0;
    for (int k = 0; k < kNTicks; ++k) extra += k % 17 == 0 && k % 13 != 0;
    expected += kControllers * extra;
  }
  EXPECT_EQ(faults, expected);
  EXPECT_TRUE(std::isfinite(checksum));
  EXPECT_TRUE(observer.W().allFinite() && hybrid.identifier().W().allFinite() &&
              printed.identifier().W().allFinite());
}

TEST(RealTimeRules, NJointTicksAllocateNothing) {
  expect_n_joint_ticks_allocate_nothing<2>(2);
  expect_n_joint_ticks_allocate_nothing<6>(6);
  expect_n_joint_ticks_allocate_nothing<7>(7);
  expect_n_joint_ticks_allocate_nothing<Dynamic>(6);
}

// --- the simulator's loop: every tick of simulate() allocates nothing, for any N ---------------

// One run with every per-tick part switched on (measurement noise, every disturbance, an
// observer, a log every third tick, a stop flag that is polled but never raised), the plant
// wrapped so that the allocations of every tick after the first are counted; then the same run
// with the actuator and sensor options on too (a control period of 4 ticks, the torque lag and
// rate limit, the encoder, which takes the place of the velocity noise).
template <int N>
void expect_simulate_ticks_allocate_nothing(PlantT<N>& plant, ControllerT<N>& controller,
                                            const ReferenceT<N>& reference, bool actuators = false);
template <int N>
void expect_simulate_ticks_allocate_nothing_both(PlantT<N>& plant, ControllerT<N>& controller,
                                                 const ReferenceT<N>& reference) {
  expect_simulate_ticks_allocate_nothing<N>(plant, controller, reference, false);
  expect_simulate_ticks_allocate_nothing<N>(plant, controller, reference, true);
}
template <int N>
void expect_simulate_ticks_allocate_nothing(PlantT<N>& plant, ControllerT<N>& controller,
                                            const ReferenceT<N>& reference, bool actuators) {
  const Eigen::Index n = plant.joints();
  SCOPED_TRACE("N = " + std::to_string(N) + ", n = " + std::to_string(n) +
               (actuators ? ", actuators on" : ""));
  SimConfigT<N> c(n);
  c.duration = 1.0;  // 10^4 ticks, the stop flag polled three times
  c.log_every = 3;
  c.seed = 5;
  c.qd0.setConstant(0.5);
  c.noise_std_q.setConstant(1e-3);
  c.noise_std_qd.setConstant(1e-3);
  c.disturbance.constant.setConstant(0.1);
  c.disturbance.sine_amplitude.setConstant(0.2);
  c.disturbance.step.setConstant(0.3);
  c.disturbance.step_time = 0.5;
  c.disturbance.random_std.setConstant(0.1);
  if (actuators) {
    c.control_every = 4;
    c.actuator_time_constant = 1 / (2 * M_PI * 200.0);
    c.torque_rate_limit.setConstant(2e3);
    c.encoder_resolution = 2 * M_PI / 4096;
    c.noise_std_qd.setZero();  // the encoder's difference quotient is the velocity
  }
  DnnIdentifierT<N> observer{IdentifierConfigT<N>(n)};
  const std::atomic<bool> stop{false};
  nc_test::CountingPlant<N> counted(plant, c.steps());
  const SimLog log = simulate(c, counted, controller, reference, &observer, &stop);
  EXPECT_EQ(counted.calls(), c.steps());  // the counted window spans the whole run
  EXPECT_EQ(log.ticks, c.steps());
  EXPECT_EQ(counted.counts().total(), 0) << counted.counts().operator_new << " operator new, "
                                         << counted.counts().c_alloc << " C allocs";
  EXPECT_TRUE(std::isfinite(log.torque_variation) && log.torque_variation > 0);
  EXPECT_TRUE(std::isfinite(log.W.back()));
}

template <int N>
SinusoidReferenceT<N> reference_of(Eigen::Index n) {
  const Vector<N> amp = Vector<N>::Constant(n, 0.5), freq = Vector<N>::LinSpaced(n, 0.5, 2.0),
                  zero = Vector<N>::Zero(n);
  return {amp, freq, zero, zero};
}

template <int N>
nc_test::DecoupledJoints<N> decoupled(Eigen::Index n) {
  return {Vector<N>::LinSpaced(n, 0.5, 1.5), Vector<N>::Constant(n, 0.4)};
}

TEST(RealTimeRules, SimulateTicksAllocateNothing) {
  {
    TwoLinkArm arm;
    HybridController hybrid;
    expect_simulate_ticks_allocate_nothing_both<2>(arm, hybrid, SinusoidReference::paper());
  }
  {
    nc_test::DecoupledJoints<6> plant = decoupled<6>(6);
    HybridControllerT<6> hybrid;
    expect_simulate_ticks_allocate_nothing_both<6>(plant, hybrid, reference_of<6>(6));
    PDControllerT<6> pd;
    expect_simulate_ticks_allocate_nothing_both<6>(plant, pd, reference_of<6>(6));
  }
  {
    nc_test::DecoupledJoints<7> plant = decoupled<7>(7);
    HybridControllerT<7> hybrid;
    expect_simulate_ticks_allocate_nothing_both<7>(plant, hybrid, reference_of<7>(7));
  }
  {
    nc_test::DecoupledJoints<Dynamic> plant = decoupled<Dynamic>(6);
    HybridControllerT<Dynamic> hybrid{HybridConfigT<Dynamic>(6)};
    expect_simulate_ticks_allocate_nothing_both<Dynamic>(plant, hybrid, reference_of<Dynamic>(6));
    nc_test::DynamicTwoLinkArm arm;
    PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(2)};
    expect_simulate_ticks_allocate_nothing_both<Dynamic>(arm, pd, reference_of<Dynamic>(2));
  }
}

// The counted window above is not vacuous: a plant that allocates on a tick is caught.
TEST(RealTimeRules, TheSimulateWindowSeesATickThatAllocates) {
  class Allocating final : public PlantT<Dynamic> {
   public:
    Eigen::Index joints() const noexcept override { return 2; }
    Status step(ArmStateT<Dynamic>& x, const VectorX& tau, double dt,
                Integrator method) noexcept override {
      const VectorX copy = tau;  // the bug: a heap vector per tick
      return inner_.step(x, copy, dt, method);
    }

   private:
    nc_test::DynamicTwoLinkArm inner_;
  } plant;
  SimConfigT<Dynamic> c(2);
  c.duration = 0.01;  // 100 ticks
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(2)};
  nc_test::CountingPlant<Dynamic> counted(plant, c.steps());
  simulate(c, counted, pd, reference_of<Dynamic>(2));
  if (nc_test::c_allocators_counted()) EXPECT_EQ(counted.counts().c_alloc, 99);
}

}  // namespace
