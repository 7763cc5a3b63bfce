// The closed-loop simulator for n joints over PlantT<N>: the paper's two-joint runs are the bits
// they were before the loop became generic, the generic loop equals a hand-written loop of the
// per-tick calls, Dynamic equals fixed N, and joint counts that disagree are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "neurocore/neurocore.hpp"
#include "test_plants.hpp"
#include "test_util.hpp"

namespace {

using namespace neurocore;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using nc_test::DecoupledJoints;
using nc_test::DynamicTwoLinkArm;

// --- test plants ------------------------------------------------------------------------------

// A plant that reports a joint count other than its type's (a user's bug the loop must catch).
class MiscountedPlant final : public PlantT<6> {
 public:
  Eigen::Index joints() const noexcept override { return 5; }
  Status step(ArmStateT<6>&, const Vector<6>&, double, Integrator) noexcept override {
    return Status::ok;
  }
};

// --- the loop written out -------------------------------------------------------------------

// The closed loop as the simulator's comment describes it, in the plainest form: the value
// forms of the per-tick calls, k % log_every for the log, no noise and no disturbance.
template <int N, class Plant>
SimLog hand_loop(const SimConfigT<N>& c, Plant& plant, ControllerT<N>& ctrl,
                 const ReferenceT<N>& reference, DnnIdentifierT<N>* observer = nullptr) {
  const Eigen::Index n = c.joints();
  const auto* owner = dynamic_cast<const HasIdentifierT<N>*>(&ctrl);
  const DnnIdentifierT<N>* logged = owner ? &owner->identifier() : observer;
  SimLog log;
  log.joints = n;
  log.sign_changes.assign(n, 0);
  ArmStateT<N> x{c.q0, c.qd0};
  Vector<N> last_tau = Vector<N>::Zero(n);
  std::vector<int> last_sign(n, 0);
  const auto push = [](std::vector<double>& v, const auto& m) {
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));  // row-major
  };
  const auto push_nan = [](std::vector<double>& v, Eigen::Index count) {
    v.insert(v.end(), count, kNaN);
  };
  for (std::int64_t k = 0; k < c.steps(); ++k) {
    const double t = static_cast<double>(k) * c.dt;
    const ReferenceSampleT<N> ref = reference.sample(t);
    const bool record = k % c.log_every == 0;
    if (record) {
      log.t.push_back(t);
      push(log.q, x.q);
      push(log.qd, x.qd);
      if (logged) {
        push(log.xhat, logged->xhat());
        push(log.W, logged->W());
      } else {
        push_nan(log.xhat, n);
        push_nan(log.W, n * n);
      }
    }
    ControlOutputT<N> out = ctrl.step(x.q, x.qd, ref, c.dt);
    if (observer) out.status |= observer->step(x.q, x.qd, out.tau, c.dt);
    const Status s = plant.step(x, out.tau, c.dt, c.integrator);
    out.status |= s;
    if (k > 0) {
      double change = 0;  // this tick's Σ_i abs(τ_i - τ_i,last), then added to the total
      for (Eigen::Index i = 0; i < n; ++i) change += std::abs(out.tau[i] - last_tau[i]);
      log.torque_variation += change;
    }
    last_tau = out.tau;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int sign = out.tau[i] > 0 ? 1 : (out.tau[i] < 0 ? -1 : 0);
      if (sign != 0 && sign == -last_sign[i]) ++log.sign_changes[i];
      if (sign != 0) last_sign[i] = sign;
    }
    for (int b = 0; b < kStatusFlagCount; ++b)
      log.flag_ticks[b] += has(out.status, static_cast<Status>(1u << b));
    if (record) {
      push(log.q_ref, ref.q);
      push(log.qd_ref, ref.qd);
      push(log.tau, out.tau);
      push(log.u1, out.u1);
      push(log.u2, out.u2);
      if (logged)
        push(log.qbar, logged->qbar());
      else
        push_nan(log.qbar, n);
      log.s.push_back(logged && logged->learning_active() ? 1.0 : 0.0);
      log.status.push_back(static_cast<std::uint8_t>(out.status));
      ++log.samples;
    }
    log.ticks = k + 1;
    if (has(s, Status::plant_fault)) {
      log.diverged = true;
      break;
    }
  }
  return log;
}

// Largest difference between two buffers; NaN against NaN counts as equal, NaN against a
// number as infinitely far.
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) {
      if (std::isnan(a[i]) != std::isnan(b[i])) return std::numeric_limits<double>::infinity();
      continue;
    }
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

// Every buffer and counter of two logs, within tol (tol = 0: the same doubles); the loop's
// wall time is the only field not compared.
void expect_same_log(const SimLog& a, const SimLog& b, double tol) {
  ASSERT_EQ(a.joints, b.joints);
  ASSERT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.diverged, b.diverged);
  EXPECT_EQ(a.stopped, b.stopped);
  EXPECT_EQ(a.flag_ticks, b.flag_ticks);
  EXPECT_EQ(a.sign_changes, b.sign_changes);
  EXPECT_EQ(a.status, b.status);
  // a sum over joints and ticks: its rounding depends on the order of the joints' terms
  EXPECT_LE(std::abs(a.torque_variation - b.torque_variation),
            std::max(tol, 1e-14) * std::max(1.0, std::abs(a.torque_variation)));
  const std::size_t n = static_cast<std::size_t>(a.joints),
                    rows = static_cast<std::size_t>(a.samples);
  const struct {
    const char* name;
    std::vector<double> SimLog::*member;
    std::size_t width;  // doubles per sample
  } buffers[] = {
      {"t", &SimLog::t, 1},       {"s", &SimLog::s, 1},         {"q", &SimLog::q, n},
      {"qd", &SimLog::qd, n},     {"q_ref", &SimLog::q_ref, n}, {"qd_ref", &SimLog::qd_ref, n},
      {"tau", &SimLog::tau, n},   {"u1", &SimLog::u1, n},       {"u2", &SimLog::u2, n},
      {"xhat", &SimLog::xhat, n}, {"qbar", &SimLog::qbar, n},   {"W", &SimLog::W, n * n}};
  for (const auto& b_ : buffers) {
    EXPECT_EQ((a.*b_.member).size(), rows * b_.width) << b_.name;
    EXPECT_LE(max_diff(a.*b_.member, b.*b_.member), tol) << b_.name;
  }
}

// FNV-1a over every logged byte, in a fixed buffer order: a fingerprint of a whole log.
std::uint64_t fingerprint(const SimLog& l) {
  std::uint64_t h = 1469598103934665603ull;
  const auto add = [&](const void* p, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const std::vector<double>* v :
       {&l.t, &l.q, &l.qd, &l.q_ref, &l.qd_ref, &l.tau, &l.u1, &l.u2, &l.xhat, &l.qbar, &l.W, &l.s})
    add(v->data(), v->size() * sizeof(double));
  add(l.status.data(), l.status.size());
  return h;
}

// The three two-joint runs whose logs were fingerprinted on the build before the loop became
// generic: the hybrid law, the sign law under noise and every disturbance, PD with an observer.
SimConfig hybrid_run() {
  SimConfig c;
  c.duration = 2.0;
  c.log_every = 7;
  return c;
}

SimConfig noisy_run() {
  SimConfig c;
  c.duration = 2.0;
  c.log_every = 3;
  c.seed = 11;
  c.noise_std_q = Vector2(1e-3, 2e-3);
  c.noise_std_qd = Vector2(3e-3, 0);
  c.disturbance.constant = Vector2(0.5, -0.2);
  c.disturbance.sine_amplitude = Vector2(1.0, 0.5);
  c.disturbance.sine_frequency = Vector2(3.0, 5.0);
  c.disturbance.step = Vector2(0.0, 2.0);
  c.disturbance.step_time = 1.0;
  c.disturbance.random_std = Vector2(0.3, 0.1);
  c.disturbance.random_bandwidth = 20;
  return c;
}

HybridConfig sign_law() {
  HybridConfig h;
  h.switching = SwitchingLaw::sign;
  return h;
}

SimConfig pd_observer_run() {
  SimConfig c;
  c.duration = 2.0;
  c.integrator = Integrator::semi_implicit_euler;
  return c;
}

// --- two joints: the same bits as before ------------------------------------------------------

TEST(SimulatorTwoJoints, LogsAreTheBitsOfTheBuildBeforeTheGenericLoop) {
  // Recorded with glibc's libm and libstdc++'s normal_distribution on x86-64 (the noisy run
  // draws from it), from the simulator as it was before it took a PlantT.
  const SinusoidReference ref = SinusoidReference::paper();
  {
    HybridController h;
    const SimLog log = simulate(hybrid_run(), TwoLinkArm{}, h, ref);
    EXPECT_EQ(fingerprint(log), 0x6094a445711ad64eull);
    EXPECT_EQ(log.torque_variation, 0x1.8cb351b39444fp+7);
    EXPECT_EQ(log.sign_changes, (std::vector<std::int64_t>{1, 2}));
    EXPECT_EQ(log.q[2 * (log.samples - 1)], 0x1.dcf6a2eddf828p-1);
  }
  {
    HybridController h(sign_law());
    const SimLog log = simulate(noisy_run(), TwoLinkArm{}, h, ref);
    EXPECT_EQ(fingerprint(log), 0x26fde6d13f1c3e0bull);
    EXPECT_EQ(log.sign_changes, (std::vector<std::int64_t>{13684, 17958}));
  }
  {
    PDController pd;
    DnnIdentifier observer;
    const SimLog log = simulate(pd_observer_run(), TwoLinkArm{}, pd, ref, &observer);
    EXPECT_EQ(fingerprint(log), 0xd25ed01b138a4512ull);
  }
}

TEST(SimulatorTwoJoints, TheLoopIsTheHandWrittenLoopOfThePerTickCalls) {
  const SinusoidReference ref = SinusoidReference::paper();
  {
    HybridController a, b;
    const TwoLinkArm arm;
    const SimLog log = simulate(hybrid_run(), arm, a, ref);
    const SimLog hand = hand_loop(hybrid_run(), arm, b, ref);
    expect_same_log(log, hand, 0.0);
    EXPECT_GT(log.samples, 2800);  // not vacuous: 20000 ticks, every 7th logged
  }
  {
    PDController a, b;
    DnnIdentifier obs_a, obs_b;
    const TwoLinkArm arm;
    const SimLog log = simulate(pd_observer_run(), arm, a, ref, &obs_a);
    const SimLog hand = hand_loop(pd_observer_run(), arm, b, ref, &obs_b);
    expect_same_log(log, hand, 0.0);
    EXPECT_TRUE(std::isfinite(log.W[4 * 100 + 1]));  // W came from the observer
  }
}

TEST(SimulatorTwoJoints, ThroughPlantTEqualsThePapersOverload) {
  const SinusoidReference ref = SinusoidReference::paper();
  for (const bool noisy : {false, true}) {
    const SimConfig c = noisy ? noisy_run() : hybrid_run();
    HybridController a(noisy ? sign_law() : HybridConfig{}), b(noisy ? sign_law() : HybridConfig{});
    TwoLinkArm arm;
    PlantT<2>& plant = arm;
    const SimLog direct = simulate(c, static_cast<const TwoLinkArm&>(arm), a, ref);
    const SimLog generic = simulate(c, plant, b, ref);
    expect_same_log(direct, generic, 0.0);
  }
}

// --- Dynamic equals fixed -------------------------------------------------------------------

template <int N>
SimConfigT<N> as_config(const SimConfig& c) {
  SimConfigT<N> out(2);
  out.dt = c.dt;
  out.duration = c.duration;
  out.log_every = c.log_every;
  out.integrator = c.integrator;
  out.q0 = c.q0;
  out.qd0 = c.qd0;
  out.noise_std_q = c.noise_std_q;
  out.noise_std_qd = c.noise_std_qd;
  out.seed = c.seed;
  out.disturbance.constant = c.disturbance.constant;
  out.disturbance.sine_amplitude = c.disturbance.sine_amplitude;
  out.disturbance.sine_frequency = c.disturbance.sine_frequency;
  out.disturbance.step = c.disturbance.step;
  out.disturbance.step_time = c.disturbance.step_time;
  out.disturbance.random_std = c.disturbance.random_std;
  out.disturbance.random_bandwidth = c.disturbance.random_bandwidth;
  return out;
}

TEST(SimulatorDynamic, ADynamicTwoJointPlantRunsThePapersLoop) {
  const SinusoidReference ref = SinusoidReference::paper();
  const SinusoidReferenceT<Dynamic> ref_dyn = SinusoidReferenceT<Dynamic>::paper();
  for (const bool noisy : {false, true}) {
    SCOPED_TRACE(noisy ? "noise and disturbance" : "clean");
    const SimConfig c = noisy ? noisy_run() : hybrid_run();
    HybridConfigT<Dynamic> hc(2);
    if (noisy) hc.switching = SwitchingLaw::sign;
    HybridController fixed(noisy ? sign_law() : HybridConfig{});
    HybridControllerT<Dynamic> dynamic(hc);
    DynamicTwoLinkArm plant;
    const SimLog a = simulate(c, TwoLinkArm{}, fixed, ref);
    const SimLog b = simulate(as_config<Dynamic>(c), plant, dynamic, ref_dyn);
    expect_same_log(a, b, 1e-12);
  }
  // PD with an observer, semi-implicit Euler
  PDController pd;
  PDControllerT<Dynamic> pd_dyn{PDConfigT<Dynamic>(2)};
  DnnIdentifier obs;
  DnnIdentifierT<Dynamic> obs_dyn{IdentifierConfigT<Dynamic>(2)};
  DynamicTwoLinkArm plant;
  const SimLog a = simulate(pd_observer_run(), TwoLinkArm{}, pd, ref, &obs);
  const SimLog b =
      simulate(as_config<Dynamic>(pd_observer_run()), plant, pd_dyn, ref_dyn, &obs_dyn);
  expect_same_log(a, b, 1e-12);
}

// --- six joints -------------------------------------------------------------------------------

template <int N>
SinusoidReferenceT<N> six_joint_reference() {
  Vector<N> amp(6), freq(6), phase(6), offset(6);
  for (int i = 0; i < 6; ++i) {
    amp[i] = 0.5 + 0.1 * i;
    freq[i] = 0.5 + 0.3 * i;
    phase[i] = 0.7 * i;
    offset[i] = 0.05 * i - 0.1;
  }
  return {amp, freq, phase, offset};
}

template <int N>
DecoupledJoints<N> six_joints() {
  Vector<N> m(6), nu(6);
  for (int i = 0; i < 6; ++i) {
    m[i] = 0.5 + 0.25 * i;
    nu[i] = 0.3 + 0.1 * i;
  }
  return {m, nu};
}

template <int N>
SimConfigT<N> six_joint_config() {
  SimConfigT<N> c(6);
  c.duration = 1.0;
  c.log_every = 5;
  for (int i = 0; i < 6; ++i) {
    c.q0[i] = 0.2 * i - 0.3;
    c.qd0[i] = 1.0 - 0.3 * i;
  }
  return c;
}

// PlantT's contract (plant.hpp): a non-finite result, a bad dt or wrong sizes keep the state
// and return plant_fault, for both schemes and both kinds of sizes.
template <int N>
void expect_decoupled_joints_keep_the_state_on_faults() {
  DecoupledJoints<N> plant = six_joints<N>();
  ArmStateT<N> x, before;
  x.q = Vector<N>::LinSpaced(6, -0.3, 0.4);
  x.qd = Vector<N>::LinSpaced(6, 1.0, -0.5);
  const Vector<N> tau = Vector<N>::Constant(6, 0.5);
  Vector<N> nan_tau = tau, huge_tau = tau;
  nan_tau[2] = kNaN;
  huge_tau[0] = 1e308;  // finite, but q'' = τ/m (m = 0.5) overflows to inf
  const double inf = std::numeric_limits<double>::infinity();
  for (Integrator method : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    before = x;
    for (const Vector<N>* t : {&nan_tau, &huge_tau}) {
      EXPECT_EQ(plant.step(x, *t, 1e-3, method), Status::plant_fault);
      EXPECT_EQ(x.q, before.q);
      EXPECT_EQ(x.qd, before.qd);
    }
    for (double dt : {0.0, -1e-3, kNaN, inf}) {
      EXPECT_EQ(plant.step(x, tau, dt, method), Status::plant_fault) << dt;
      EXPECT_EQ(x.q, before.q);
      EXPECT_EQ(x.qd, before.qd);
    }
    ASSERT_EQ(plant.step(x, tau, 1e-3, method), Status::ok);  // a good step still moves it
    EXPECT_NE(x.q, before.q);
  }
  if constexpr (N == Dynamic) {
    before = x;
    EXPECT_EQ(plant.step(x, Vector<N>::Zero(5), 1e-3, Integrator::rk4), Status::plant_fault);
    EXPECT_EQ(x.q, before.q);
    EXPECT_EQ(x.qd, before.qd);
  }
}

TEST(DecoupledJointsPlant, KeepsTheStateAndFaultsOnNonFiniteResultsAndBadDt) {
  expect_decoupled_joints_keep_the_state_on_faults<6>();
  expect_decoupled_joints_keep_the_state_on_faults<Dynamic>();
}

TEST(SimulatorSixJoints, HybridAndPDWithObserverAreTheHandWrittenLoop) {
  const SinusoidReferenceT<6> ref = six_joint_reference<6>();
  DecoupledJoints<6> plant = six_joints<6>(), plant2 = six_joints<6>();
  {
    HybridControllerT<6> a, b;
    const SimLog log = simulate(six_joint_config<6>(), plant, a, ref);
    const SimLog hand = hand_loop(six_joint_config<6>(), plant2, b, ref);
    expect_same_log(log, hand, 0.0);
    EXPECT_EQ(log.joints, 6);
    ASSERT_EQ(log.sign_changes.size(), 6u);
    // W is row-major per sample: W(1, 4) of the last sample is the identifier's own
    EXPECT_EQ(log.W[36 * (log.samples - 1) + 6 * 1 + 4],
              hand.W[36 * (hand.samples - 1) + 6 * 1 + 4]);
    EXPECT_NE(log.W[36 * (log.samples - 1) + 6 * 1 + 4], log.W[36 * (log.samples - 1) + 6 * 4 + 1]);
  }
  {
    SimConfigT<6> c = six_joint_config<6>();
    c.integrator = Integrator::semi_implicit_euler;
    PDControllerT<6> a, b;
    DnnIdentifierT<6> obs_a, obs_b;
    const SimLog log = simulate(c, plant, a, ref, &obs_a);
    const SimLog hand = hand_loop(c, plant2, b, ref, &obs_b);
    expect_same_log(log, hand, 0.0);
  }
}

// PD on decoupled joints is n independent scalar loops: each joint of the six-joint log is a
// one-joint RK4 loop written out here.
TEST(SimulatorSixJoints, PDOnDecoupledJointsIsSixScalarLoops) {
  const SinusoidReferenceT<6> ref = six_joint_reference<6>();
  DecoupledJoints<6> plant = six_joints<6>();
  PDControllerT<6> pd;
  const SimConfigT<6> c = six_joint_config<6>();
  const SimLog log = simulate(c, plant, pd, ref);
  ASSERT_EQ(log.samples, 2000);
  double worst = 0;
  for (int j = 0; j < 6; ++j) {
    const double m = 0.5 + 0.25 * j, nu = 0.3 + 0.1 * j, amp = 0.5 + 0.1 * j, w = 0.5 + 0.3 * j,
                 ph = 0.7 * j, off = 0.05 * j - 0.1;
    double q = c.q0[j], v = c.qd0[j];
    for (std::int64_t k = 0; k < c.steps(); ++k) {
      const double t = static_cast<double>(k) * c.dt;
      if (k % c.log_every == 0) {
        worst = std::max(worst, std::abs(log.q[6 * (k / c.log_every) + j] - q));
        worst = std::max(worst, std::abs(log.qd[6 * (k / c.log_every) + j] - v));
      }
      const double tau = -10.0 * (q - (off + amp * std::sin(w * t + ph))) -
                         5.0 * (v - amp * w * std::cos(w * t + ph));
      const auto a = [&](double vel) { return (tau - nu * vel) / m; };
      const double k1 = a(v), v2 = v + 0.5 * c.dt * k1, k2 = a(v2), v3 = v + 0.5 * c.dt * k2,
                   k3 = a(v3), v4 = v + c.dt * k3, k4 = a(v4);
      q += c.dt / 6 * (v + 2 * v2 + 2 * v3 + v4);
      v += c.dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_TRUE(std::isnan(log.W[0]));  // PD has no identifier, none was given
}

TEST(SimulatorSixJoints, DynamicEqualsFixed) {
  DecoupledJoints<6> fixed_plant = six_joints<6>();
  DecoupledJoints<Dynamic> dyn_plant = six_joints<Dynamic>();
  SimConfigT<6> c = six_joint_config<6>();
  c.seed = 3;
  c.noise_std_q = Vector<6>::Constant(1e-3);
  c.disturbance.random_std = Vector<6>::Constant(0.2);
  c.disturbance.sine_amplitude = Vector<6>::Constant(0.5);
  SimConfigT<Dynamic> d = six_joint_config<Dynamic>();
  d.seed = 3;
  d.noise_std_q = VectorX::Constant(6, 1e-3);
  d.disturbance.random_std = VectorX::Constant(6, 0.2);
  d.disturbance.sine_amplitude = VectorX::Constant(6, 0.5);
  HybridControllerT<6> a;
  HybridControllerT<Dynamic> b{HybridConfigT<Dynamic>(6)};
  const SimLog x = simulate(c, fixed_plant, a, six_joint_reference<6>());
  const SimLog y = simulate(d, dyn_plant, b, six_joint_reference<Dynamic>());
  expect_same_log(x, y, 1e-12);
  EXPECT_GT(x.torque_variation, 0.0);
}

// --- a Dynamic plant through FixedSizePlant<N> --------------------------------------------------

// n decoupled joints of distinct masses and dampings, the Dynamic plant a RobotArm stands for.
DecoupledJoints<Dynamic> decoupled(Eigen::Index n) {
  return {VectorX::LinSpaced(n, 0.5, 2.0), VectorX::LinSpaced(n, 0.3, 0.9)};
}

// A run of n joints with noise, a disturbance and a stop to the arithmetic's shortcuts.
SimConfigT<Dynamic> noisy_n_joint_run(Eigen::Index n) {
  SimConfigT<Dynamic> c(n);
  c.duration = 1.0;
  c.log_every = 3;
  c.seed = 5;
  c.q0 = VectorX::LinSpaced(n, -0.3, 0.4);
  c.qd0 = VectorX::LinSpaced(n, 1.0, -0.5);
  c.noise_std_q.setConstant(1e-3);
  c.noise_std_qd.setConstant(2e-3);
  c.disturbance.sine_amplitude.setConstant(0.5);
  c.disturbance.sine_frequency = VectorX::LinSpaced(n, 2.0, 5.0);
  c.disturbance.random_std.setConstant(0.2);
  return c;
}

template <int N>
SinusoidReferenceT<N> n_joint_sinusoid(Eigen::Index n) {
  return {Vector<N>::Constant(n, 0.4), Vector<N>::LinSpaced(n, 0.5, 2.0),
          Vector<N>::LinSpaced(n, 0.0, 1.5), Vector<N>::LinSpaced(n, -0.1, 0.1)};
}

// What neurocore.simulate runs for a Dynamic plant (a RobotArm, a MujocoArm, a Python plant) of
// a fixed joint count N: simulate<N> over FixedSizePlant<N> with the fixed-size controller and
// observer. Its log is simulate<Dynamic>'s over the plant itself with the Dynamic controller,
// bit for bit: the view steps the very same plant, and the controllers' fixed and Dynamic forms
// are bit-identical (NJointBits.DynamicEqualsFixedBitForBitOverManyTicks). Only the loop taken
// differs, which SimLog::fixed_size records.
template <int N>
void expect_the_fixed_view_is_the_dynamic_run() {
  SCOPED_TRACE(N);
  const SimConfigT<Dynamic> d = noisy_n_joint_run(N);
  SimConfigT<N> c;
  copy_fields(c, d);
  HybridConfigT<Dynamic> hd(N);
  HybridConfigT<N> hf;
  copy_fields(hf, hd);
  {
    DecoupledJoints<Dynamic> plant = decoupled(N), plant2 = decoupled(N);
    FixedSizePlant<N> view(plant2);
    HybridControllerT<Dynamic> a(hd);
    HybridControllerT<N> b(hf);
    const SimLog dyn = simulate(d, plant, a, n_joint_sinusoid<Dynamic>(N));
    const SimLog fixed = simulate(c, view, b, n_joint_sinusoid<N>(N));
    expect_same_log(dyn, fixed, 0.0);
    EXPECT_FALSE(dyn.fixed_size);
    EXPECT_TRUE(fixed.fixed_size);
    EXPECT_GT(fixed.torque_variation, 0.0);
  }
  {  // PD with an observer, semi-implicit Euler
    SimConfigT<Dynamic> de = d;
    de.integrator = Integrator::semi_implicit_euler;
    SimConfigT<N> ce = c;
    ce.integrator = Integrator::semi_implicit_euler;
    DecoupledJoints<Dynamic> plant = decoupled(N), plant2 = decoupled(N);
    FixedSizePlant<N> view(plant2);
    PDControllerT<Dynamic> a{PDConfigT<Dynamic>(N)};
    PDControllerT<N> b;
    DnnIdentifierT<Dynamic> obs_a{IdentifierConfigT<Dynamic>(N)};
    DnnIdentifierT<N> obs_b;
    const SimLog dyn = simulate(de, plant, a, n_joint_sinusoid<Dynamic>(N), &obs_a);
    const SimLog fixed = simulate(ce, view, b, n_joint_sinusoid<N>(N), &obs_b);
    expect_same_log(dyn, fixed, 0.0);
    EXPECT_TRUE(std::isfinite(fixed.W.back()));  // W came from the observer
  }
}

TEST(SimulatorFixedSizePlant, SixAndSevenJointsRunTheDynamicRunsBits) {
  expect_the_fixed_view_is_the_dynamic_run<6>();
  expect_the_fixed_view_is_the_dynamic_run<7>();
}

// Two joints: a Dynamic two-joint plant seen through FixedSizePlant<2> runs the paper's loop to
// the bit, as the bindings' two-joint runs of a two-link URDF or a Python plant do.
TEST(SimulatorFixedSizePlant, TwoJointsRunThePapersBits) {
  const SinusoidReference ref = SinusoidReference::paper();
  for (const bool noisy : {false, true}) {
    SCOPED_TRACE(noisy ? "noise and disturbance" : "clean");
    const SimConfig c = noisy ? noisy_run() : hybrid_run();
    HybridController a(noisy ? sign_law() : HybridConfig{}), b(noisy ? sign_law() : HybridConfig{});
    DynamicTwoLinkArm arm;
    FixedSizePlant<2> view(arm);
    const SimLog direct = simulate(c, TwoLinkArm{}, a, ref);
    const SimLog through = simulate(c, view, b, ref);
    expect_same_log(direct, through, 0.0);
    EXPECT_TRUE(direct.fixed_size && through.fixed_size);
  }
}

// The view's step is the wrapped plant's step, whose faults keep the state; every tick of a
// run through it allocates nothing (its workspace is sized at construction).
template <int N>
void expect_the_fixed_view_allocates_nothing_and_keeps_faults() {
  SCOPED_TRACE(N);
  DecoupledJoints<Dynamic> plant = decoupled(N);
  FixedSizePlant<N> view(plant);
  EXPECT_EQ(view.joints(), N);
  EXPECT_EQ(&view.wrapped(), &plant);
  ArmStateT<N> x;
  x.q = Vector<N>::LinSpaced(N, -0.3, 0.4);
  x.qd = Vector<N>::LinSpaced(N, 1.0, -0.5);
  ArmStateT<Dynamic> y{x.q, x.qd};
  const Vector<N> tau = Vector<N>::LinSpaced(N, -1.0, 2.0);
  DecoupledJoints<Dynamic> same = decoupled(N);
  ASSERT_EQ(view.step(x, tau, 1e-3, Integrator::rk4), Status::ok);
  ASSERT_EQ(same.step(y, VectorX(tau), 1e-3, Integrator::rk4), Status::ok);
  EXPECT_EQ(VectorX(x.q), y.q);  // the wrapped plant's step, bit for bit
  EXPECT_EQ(VectorX(x.qd), y.qd);
  const ArmStateT<N> before = x;
  Vector<N> nan_tau = tau;
  nan_tau[N - 1] = kNaN;
  EXPECT_EQ(view.step(x, nan_tau, 1e-3, Integrator::rk4), Status::plant_fault);
  EXPECT_EQ(x.q, before.q);
  EXPECT_EQ(x.qd, before.qd);

  SimConfigT<N> c;
  copy_fields(c, noisy_n_joint_run(N));
  HybridControllerT<N> hybrid;
  nc_test::CountingPlant<N> counted(view, c.steps());
  const SimLog log = simulate(c, counted, hybrid, n_joint_sinusoid<N>(N));
  EXPECT_EQ(counted.calls(), c.steps());
  EXPECT_FALSE(log.diverged);
  EXPECT_EQ(counted.counts().total(), 0) << counted.counts().operator_new << " operator new, "
                                         << counted.counts().c_alloc << " C allocs";
}

TEST(SimulatorFixedSizePlant, TicksAllocateNothingAndFaultsKeepTheState) {
  expect_the_fixed_view_allocates_nothing_and_keeps_faults<2>();
  expect_the_fixed_view_allocates_nothing_and_keeps_faults<6>();
  expect_the_fixed_view_allocates_nothing_and_keeps_faults<7>();
}

// A plant that takes semi-implicit Euler steps only and steps of 1e-3 s or more, as a MujocoArm
// takes its own integrator and whole timesteps only.
class Picky final : public PlantT<Dynamic> {
 public:
  explicit Picky(PlantT<Dynamic>& inner) : inner_(inner) {}
  Eigen::Index joints() const noexcept override { return inner_.joints(); }
  Status step(ArmStateT<Dynamic>& x, const VectorX& tau, double dt,
              Integrator method) noexcept override {
    return inner_.step(x, tau, dt, method);
  }
  void check_step(double dt) const override {
    if (dt < 1e-3) throw ConfigError("SimConfig.dt: Picky takes 1e-3 s or more");
  }
  void check_integrator(Integrator method) const override {
    if (method != Integrator::semi_implicit_euler)
      throw ConfigError("SimConfig.integrator: Picky steps by semi-implicit Euler");
  }

 private:
  PlantT<Dynamic>& inner_;
};

TEST(SimulatorFixedSizePlant, AsksTheWrappedPlantAndRefusesAnotherJointCount) {
  DecoupledJoints<Dynamic> inner = decoupled(6);
  Picky picky(inner);
  FixedSizePlant<6> view(picky);
  SimConfigT<6> c;
  c.duration = 0.01;
  c.dt = 1e-3;
  PDControllerT<6> pd;
  const SinusoidReferenceT<6> ref = n_joint_sinusoid<6>(6);
  nc_test::expect_config_error([&] { simulate(c, view, pd, ref); }, "SimConfig.integrator");
  c.integrator = Integrator::semi_implicit_euler;
  c.dt = 1e-4;
  nc_test::expect_config_error([&] { simulate(c, view, pd, ref); }, "SimConfig.dt");
  c.dt = 1e-3;
  EXPECT_EQ(simulate(c, view, pd, ref).ticks, 10);
  DecoupledJoints<Dynamic> five = decoupled(5);
  nc_test::expect_config_error([&] { FixedSizePlant<6>{five}; }, "FixedSizePlant");
}

// A plant that faults from its `last`-th step on: the run stops early and trims its log.
class FaultsAfter final : public PlantT<Dynamic> {
 public:
  FaultsAfter(PlantT<Dynamic>& inner, int last) : inner_(inner), last_(last) {}
  Eigen::Index joints() const noexcept override { return inner_.joints(); }
  Status step(ArmStateT<Dynamic>& x, const VectorX& tau, double dt,
              Integrator method) noexcept override {
    return ++calls_ >= last_ ? Status::plant_fault : inner_.step(x, tau, dt, method);
  }

 private:
  PlantT<Dynamic>& inner_;
  int last_, calls_ = 0;
};

TEST(SimulatorSixJoints, AnEarlyStopTrimsEveryBufferToTheSamplesWritten) {
  DecoupledJoints<Dynamic> inner = six_joints<Dynamic>();
  FaultsAfter plant(inner, 101);
  SimConfigT<Dynamic> c = six_joint_config<Dynamic>();  // log_every 5
  HybridControllerT<Dynamic> hybrid{HybridConfigT<Dynamic>(6)};
  const SimLog log = simulate(c, plant, hybrid, six_joint_reference<Dynamic>());
  EXPECT_TRUE(log.diverged);
  EXPECT_EQ(log.ticks, 101);
  ASSERT_EQ(log.samples, 21);  // ticks 0, 5, ..., 100
  const auto rows = static_cast<std::size_t>(log.samples);
  for (const std::vector<double>* v : {&log.t, &log.s}) EXPECT_EQ(v->size(), rows);
  for (const std::vector<double>* v :
       {&log.q, &log.qd, &log.q_ref, &log.qd_ref, &log.tau, &log.u1, &log.u2, &log.xhat, &log.qbar})
    EXPECT_EQ(v->size(), 6 * rows);
  EXPECT_EQ(log.W.size(), 36 * rows);
  EXPECT_EQ(log.status.size(), rows);
  EXPECT_TRUE(std::isfinite(log.q.back()) && std::isfinite(log.qbar.back()));  // written rows
}

// --- refusals -------------------------------------------------------------------------------

template <class F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError";
  return "";
}

TEST(SimulatorRefusals, JointCountsThatDisagreeNameEachPartAndItsCount) {
  const SinusoidReferenceT<Dynamic> ref2 = SinusoidReferenceT<Dynamic>::paper();
  DynamicTwoLinkArm plant2;
  HybridControllerT<Dynamic> ctrl2{HybridConfigT<Dynamic>(2)};
  const std::string config =
      config_error([&] { simulate(SimConfigT<Dynamic>(3), plant2, ctrl2, ref2); });
  EXPECT_NE(config.find("SimConfig 3, plant 2, controller 2, reference 2"), std::string::npos)
      << config;
  PDControllerT<Dynamic> pd3{PDConfigT<Dynamic>(3)};
  const std::string controller =
      config_error([&] { simulate(as_config<Dynamic>(hybrid_run()), plant2, pd3, ref2); });
  EXPECT_NE(controller.find("controller 3"), std::string::npos) << controller;
  const ConstantReferenceT<Dynamic> ref4(VectorX::Zero(4));
  const std::string reference =
      config_error([&] { simulate(as_config<Dynamic>(hybrid_run()), plant2, ctrl2, ref4); });
  EXPECT_NE(reference.find("reference 4"), std::string::npos) << reference;
  DnnIdentifierT<Dynamic> obs5{IdentifierConfigT<Dynamic>(5)};
  const std::string observer =
      config_error([&] { simulate(as_config<Dynamic>(hybrid_run()), plant2, ctrl2, ref2, &obs5); });
  EXPECT_NE(observer.find("observer 5"), std::string::npos) << observer;
  // a fixed-N plant that miscounts its joints
  MiscountedPlant liar;
  HybridControllerT<6> ctrl6;
  const std::string plant =
      config_error([&] { simulate(six_joint_config<6>(), liar, ctrl6, six_joint_reference<6>()); });
  EXPECT_NE(plant.find("plant 5"), std::string::npos) << plant;
}

TEST(SimulatorRefusals, SimConfigFieldsOfTheWrongSizeAreNamed) {
  DecoupledJoints<Dynamic> plant = six_joints<Dynamic>();
  HybridControllerT<Dynamic> ctrl{HybridConfigT<Dynamic>(6)};
  const SinusoidReferenceT<Dynamic> ref = six_joint_reference<Dynamic>();
  const auto error_of = [&](const SimConfigT<Dynamic>& c) {
    return config_error([&] { simulate(c, plant, ctrl, ref); });
  };
  SimConfigT<Dynamic> c = six_joint_config<Dynamic>();
  c.q0 = VectorX::Zero(5);
  EXPECT_EQ(error_of(c), "SimConfig.q0: expected 6, got 5");
  c = six_joint_config<Dynamic>();
  c.noise_std_qd = VectorX::Zero(7);
  EXPECT_EQ(error_of(c), "SimConfig.noise_std_qd: expected 6, got 7");
  c = six_joint_config<Dynamic>();
  c.disturbance = DisturbanceT<Dynamic>(5);
  EXPECT_EQ(error_of(c), "SimConfig.disturbance: expected 6 joints (those of SimConfig), got 5");
  c = six_joint_config<Dynamic>();
  c.disturbance.step = VectorX::Zero(2);
  EXPECT_EQ(error_of(c), "Disturbance.step: expected 6, got 2");
  EXPECT_NE(error_of(SimConfigT<Dynamic>()).find("SimConfig: expected at least 1 joint"),
            std::string::npos);
  EXPECT_EQ(config_error([] { (void)SimConfigT<6>(5); }), "SimConfig: expected 6 joints, got 5");
  EXPECT_EQ(config_error([] { (void)DisturbanceT<7>(6); }),
            "Disturbance: expected 7 joints, got 6");
}

TEST(SimulatorRefusals, TheLogCapCountsTheBytesOfNJoints) {
  static_assert(SimConfig::bytes_per_sample(2) == 193);  // the two-joint log as it always was
  static_assert(SimConfigT<6>::bytes_per_sample(6) == 8 * (2 + 9 * 6 + 36) + 1);
  SimConfigT<6> c = six_joint_config<6>();  // 10000 steps
  c.log_every = 1;
  EXPECT_EQ(c.log_bytes(), 10000 * 737);
  c.max_log_bytes = 737 * 100;  // 100 samples fit: log_every 100
  DecoupledJoints<6> plant = six_joints<6>();
  HybridControllerT<6> ctrl;
  const std::string e = config_error([&] { simulate(c, plant, ctrl, six_joint_reference<6>()); });
  EXPECT_NE(e.find("SimConfig.log_every"), std::string::npos) << e;
  EXPECT_NE(e.find("log_every >= 100 fits"), std::string::npos) << e;
  c.log_every = 100;
  EXPECT_EQ(simulate(c, plant, ctrl, six_joint_reference<6>()).samples, 100);
  // the largest log the caps allow (kMaxJoints joints, 1e11 steps) is counted exactly in 64
  // bits, so log_bytes() never wraps around (it saturates, were the caps ever raised)
  static_assert(SimConfigT<Dynamic>::bytes_per_sample(kMaxJoints) <=
                std::numeric_limits<std::int64_t>::max() / std::int64_t{100000000000});
  SimConfigT<Dynamic> huge(kMaxJoints);
  huge.duration = 1e7;
  huge.dt = 1e-4;
  EXPECT_EQ(huge.steps(), std::int64_t{100000000000});
  EXPECT_EQ(huge.log_bytes(),
            std::int64_t{100000000000} * SimConfigT<Dynamic>::bytes_per_sample(kMaxJoints));
  EXPECT_THROW(SimConfigT<Dynamic>(100000), ConfigError);  // before sizing anything
}

}  // namespace
