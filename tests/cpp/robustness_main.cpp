// Randomized robustness test: random arms, controllers, gains, references, torque limits,
// fault timeouts, and injected measurement faults (single ticks and sustained episodes of
// hundreds of ticks), each run as a short closed loop by hand. Three plant families: the
// paper's two-link arm (fixed-size core), n decoupled joints (the Dynamic core, 1 to 7 joints)
// and, when built with Pinocchio, a RobotArm from a random serial-chain URDF, and with MuJoCo a
// MujocoArm from one (random MuJoCo integrator and options); the controllers are PD and the
// hybrid for every plant, and PD + gravity, computed torque and Slotine-Li on a nominal model
// with random errors wherever a model exists (two-link arm, URDF robot). Oracles,
// every tick: a finite torque within the limits; only known status bits; a measurement fault
// flagged exactly when the inputs were bad (no missed fault, no false alarm); the fault timeout
// exactly when SafetyConfig's documented rule says, with the safe torque; a finite plant state;
// no heap use in the loop. Cases of a known-stable class (the paper's arm and hybrid controller
// on a slow sinusoid, started on it) must also track it within a bound.
//
//   neurocore_robustness [--cases N] [--seed S] [--case-seed S]
//
// Each case has its own seed (printed with every failure; --case-seed reruns that one case),
// derived from --seed and the case number, so a run reproduces; prints what it ran and how
// often each flag fired; exits non-zero on any failure.
#define NEUROCORE_ALLOC_COUNTER_DEFINE
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "decoupled_joints.hpp"  // examples/: the n-joint plant without a URDF
#include "neurocore/neurocore.hpp"
#ifdef NEUROCORE_ROBUSTNESS_ROBOTS
#include "neurocore/robot_arm.hpp"
#include "neurocore/robot_nominal_model.hpp"
#endif
#ifdef NEUROCORE_ROBUSTNESS_MUJOCO
#include "neurocore/mujoco_arm.hpp"
#endif

namespace {

using namespace neurocore;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBadValues[] = {kNaN, kInf, -kInf, 1e300};
constexpr unsigned kKnownBits = (1u << kStatusFlagCount) - 1;

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(Rng& rng, double p) {
  return uniform(rng, 0.0, 1.0) < p;
}
template <int N>
Vector<N> uniform_n(Rng& rng, Eigen::Index n, double lo, double hi) {
  Vector<N> v = Vector<N>::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = uniform(rng, lo, hi);
  return v;
}
Vector2 uniform2(Rng& rng, double lo, double hi) {
  return uniform_n<2>(rng, 2, lo, hi);
}

ArmParams random_arm(Rng& rng) {
  ArmParams p;
  p.m1 = uniform(rng, 0.2, 5.0);
  p.m2 = uniform(rng, 0.2, 5.0);
  p.l1 = uniform(rng, 0.3, 1.5);
  p.l2 = uniform(rng, 0.3, 1.5);
  p.r1 = uniform(rng, 0.05, 0.5);
  p.r2 = uniform(rng, 0.05, 0.5);
  p.m_load = chance(rng, 0.5) ? 0.0 : uniform(rng, 0.0, 3.0);
  p.nu = chance(rng, 0.2) ? Vector2::Zero() : uniform2(rng, 0.0, 1.0);
  p.kappa = chance(rng, 0.2) ? Vector2::Zero() : uniform2(rng, 0.0, 2.0);
  p.friction_model = chance(rng, 0.5) ? FrictionModel::sign : FrictionModel::smooth;
  p.friction_epsilon = uniform(rng, 1e-3, 1e-1);
  return p;
}

ModelErrors random_errors(Rng& rng) {
  ModelErrors e;
  if (chance(rng, 0.7)) e.mass_scale = uniform(rng, 0.5, 1.5);
  e.payload_known = chance(rng, 0.5);
  if (chance(rng, 0.5)) e.friction_scale = chance(rng, 0.3) ? 0.0 : uniform(rng, 0.0, 2.0);
  return e;
}

// A serial chain of n revolute joints: random link masses, inertias (diagonal, physical),
// lengths and joint axes (each about x, y or z), effort limits and friction.
std::string random_chain_urdf(Rng& rng, int n) {
  std::string u = "<robot name='random_chain'><link name='base'/>";
  const char* const axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int i = 1; i <= n; ++i) {
    const std::string link = "l" + std::to_string(i);
    const double m = uniform(rng, 0.1, 5.0), len = uniform(rng, 0.05, 0.6);
    // principal moments of a real body: each at most the sum of the other two (MuJoCo's
    // compiler refuses any other; Pinocchio takes them)
    const double ixx = uniform(rng, 1e-3, 0.2), iyy = uniform(rng, 1e-3, 0.2);
    const double izz = uniform(rng, std::abs(ixx - iyy) + 1e-4, ixx + iyy);
    u += "<link name='" + link + "'><inertial><origin xyz='0 0 " + std::to_string(len / 2) +
         "'/><mass value='" + std::to_string(m) + "'/><inertia ixx='" + std::to_string(ixx) +
         "' ixy='0' ixz='0' iyy='" + std::to_string(iyy) + "' iyz='0' izz='" + std::to_string(izz) +
         "'/></inertial></link>";
    u += "<joint name='j" + std::to_string(i) + "' type='revolute'><parent link='" +
         (i == 1 ? std::string("base") : "l" + std::to_string(i - 1)) + "'/><child link='" + link +
         "'/><origin xyz='0 0 " + std::to_string(i == 1 ? 0.1 : len) + "'/><axis xyz='" +
         axes[rng() % 3] + "'/><limit lower='-3' upper='3' effort='" +
         std::to_string(uniform(rng, 5.0, 200.0)) + "' velocity='3'/></joint>";
  }
  return u + "</robot>";
}

template <int N>
SafetyConfigT<N> random_safety(Rng& rng, Eigen::Index n) {
  SafetyConfigT<N> s(n);
  if (chance(rng, 0.6)) {
    s.torque_limit = uniform_n<N>(rng, n, 1.0, 100.0);
    if (chance(rng, 0.2)) s.torque_limit[Eigen::Index(rng() % n)] = kInf;  // one joint unlimited
  }
  if (chance(rng, 0.3)) s.measurement_bound = uniform(rng, 10.0, 1e3);
  s.fault_torque = chance(rng, 0.5) ? FaultTorque::hold_last : FaultTorque::zero;
  s.max_hold_ticks = std::array<std::int64_t, 5>{0, 1, 10, 100, 1000}[rng() % 5];
  s.recovery_ticks = std::array<std::int64_t, 3>{1, 10, 100}[rng() % 3];
  if (chance(rng, 0.5))
    for (Eigen::Index i = 0; i < n; ++i)
      s.safe_torque[i] = std::isfinite(s.torque_limit[i])
                             ? uniform(rng, -s.torque_limit[i], s.torque_limit[i])
                             : uniform(rng, -5.0, 5.0);
  return s;
}

// SafetyConfig's fault timeout restated from its documentation: after max_hold_ticks
// consecutive fault ticks, the safe torque and fault_timeout, latched until recovery_ticks
// consecutive valid ticks, the last of which is normal again. tick() says whether this tick
// must carry fault_timeout.
struct TimeoutModel {
  std::int64_t hold, recovery, faults = 0, valid = 0;
  bool latched = false;
  bool tick(bool fault) {
    if (fault) {
      valid = 0;
      if (!latched && faults < hold) return ++faults, false;
      return latched = true;
    }
    faults = 0;
    if (latched && ++valid < recovery) return true;
    valid = 0;
    return latched = false;
  }
};

template <int N>
bool within(double bound, std::initializer_list<const Vector<N>*> values) {
  for (const Vector<N>* v : values)
    if (!(v->array().abs() <= bound).all()) return false;  // NaN compares false: not within
  return true;
}

enum ControllerKind { kPD, kHybrid, kPDGravity, kComputedTorque, kSlotineLi, kControllerKinds };
const char* const kControllerNames[kControllerKinds] = {"PD", "hybrid", "PD + gravity",
                                                        "computed torque", "Slotine-Li"};

template <int N>
std::unique_ptr<ControllerT<N>> random_controller(Rng& rng, const SafetyConfigT<N>& safety,
                                                  const NominalModelT<N>* model,
                                                  ControllerKind& kind) {
  const Eigen::Index n = safety.joints();
  const double pick = uniform(rng, 0.0, 1.0);
  if (model != nullptr && pick < 0.45) {  // the baselines, on a model with random errors
    if (pick < 0.15) {
      kind = kPDGravity;
      PDGravityConfigT<N> c(n);
      c.kp = uniform_n<N>(rng, n, 0.0, 300.0);
      c.kd = uniform_n<N>(rng, n, 0.0, 50.0);
      c.safety = safety;
      return std::make_unique<PDGravityControllerT<N>>(c, *model);
    }
    if (pick < 0.3) {
      kind = kComputedTorque;
      ComputedTorqueConfigT<N> c(n);
      c.kp = uniform_n<N>(rng, n, 0.0, 400.0);
      c.kd = uniform_n<N>(rng, n, 0.0, 40.0);
      c.safety = safety;
      return std::make_unique<ComputedTorqueControllerT<N>>(c, *model);
    }
    kind = kSlotineLi;
    SlotineLiConfigT<N> c(n);
    c.Lambda = uniform_n<N>(rng, n, 0.5, 20.0);
    c.k = uniform_n<N>(rng, n, 0.0, 50.0);
    const Eigen::Index p = model->parameter_count();
    c.Gamma = chance(rng, 0.2)
                  ? Eigen::MatrixXd::Zero(p, p)
                  : Eigen::MatrixXd(uniform(rng, 0.0, 5.0) * Eigen::MatrixXd::Identity(p, p));
    if (chance(rng, 0.5)) {  // a projection box around the model's parameters
      const Eigen::VectorXd margin = model->parameters().cwiseAbs().array() + 0.1;
      c.theta_min = model->parameters() - uniform(rng, 0.0, 2.0) * margin;
      c.theta_max = model->parameters() + uniform(rng, 0.0, 2.0) * margin;
    }
    c.safety = safety;
    return std::make_unique<SlotineLiControllerT<N>>(c, *model);
  }
  if (pick < 0.7) {
    kind = kPD;
    PDConfigT<N> c(n);
    c.kp = uniform(rng, 0.0, 200.0);
    c.kd = uniform(rng, 0.0, 50.0);
    c.safety = safety;
    return std::make_unique<PDControllerT<N>>(c);
  }
  kind = kHybrid;
  HybridConfigT<N> c(n);
  IdentifierConfigT<N>& id = c.identifier;
  id.structure =
      chance(rng, 0.5) ? IdentifierStructure::parallel : IdentifierStructure::series_parallel;
  // |a| >= 1.5 keeps A3 solvable for the default R = I, Q = 1.5 I when the gain is solved
  id.A = (-uniform_n<N>(rng, n, 1.5, 5.0)).asDiagonal();
  id.Lambda = uniform_n<N>(rng, n, 0.5, 2.0);
  id.gain_source = chance(rng, 0.3) ? GainSource::solved : GainSource::direct;
  id.K_bar = uniform_n<N>(rng, n, 0.0, 20.0).asDiagonal();
  id.eta_bar = chance(rng, 0.2) ? 0.0 : uniform(rng, 0.01, 2.0);
  id.xhat0 = uniform_n<N>(rng, n, -1.0, 1.0);
  if (chance(rng, 0.3)) id.leakage = uniform(rng, 0.0, 0.1);
  // ‖W0‖_F = n (all ones): the projection radius must hold it
  if (chance(rng, 0.3)) id.w_max = uniform(rng, double(n), 50.0);
  if (chance(rng, 0.2)) id.xhat_bound = uniform(rng, 5.0, 100.0);
  c.k = uniform(rng, 0.0, 60.0);
  c.delta = uniform(rng, 0.01, 0.5);
  c.switching = chance(rng, 0.7) ? SwitchingLaw::boundary_layer : SwitchingLaw::sign;
  c.learning = chance(rng, 0.8);
  c.neural_term = chance(rng, 0.8);
  c.u1_regressor = chance(rng, 0.5) ? U1Regressor::identifier : U1Regressor::xhat;
  c.safety = safety;
  return std::make_unique<HybridControllerT<N>>(c);
}

template <int N>
std::unique_ptr<ReferenceT<N>> random_reference(Rng& rng, Eigen::Index n) {
  const double kind = uniform(rng, 0.0, 1.0);
  if (kind < 0.6)
    return std::make_unique<SinusoidReferenceT<N>>(
        uniform_n<N>(rng, n, 0.0, 2.0), uniform_n<N>(rng, n, 0.0, 5.0),
        uniform_n<N>(rng, n, -3.2, 3.2), uniform_n<N>(rng, n, -1.0, 1.0));
  if (kind < 0.7) return std::make_unique<ConstantReferenceT<N>>(uniform_n<N>(rng, n, -2.0, 2.0));
  if (kind < 0.8)
    return std::make_unique<PointToPointReferenceT<N>>(
        uniform_n<N>(rng, n, -1.5, 1.5), uniform_n<N>(rng, n, -1.5, 1.5), uniform(rng, 0.2, 3.0),
        uniform(rng, 0.0, 1.0));
  std::vector<double> t{0.0};
  std::vector<Vector<N>> q{uniform_n<N>(rng, n, -1.0, 1.0)};
  while (t.back() < 5.0) {
    t.push_back(t.back() + uniform(rng, 0.05, 1.0));
    q.push_back(uniform_n<N>(rng, n, -1.5, 1.5));
  }
  return std::make_unique<SampledReferenceT<N>>(t, q);
}

enum PlantKind { kTwoLink, kDecoupled, kRobot, kMujoco, kPlantKinds };
const char* const kPlantNames[kPlantKinds] = {"two-link arm", "decoupled joints",
                                              "URDF chain (RobotArm)", "URDF chain (MujocoArm)"};

struct Tally {
  std::int64_t cases = 0, ticks = 0, injected = 0, limited_cases = 0;
  std::int64_t episodes = 0, timeout_cases = 0, modelled_cases = 0, stable_cases = 0;
  std::array<std::int64_t, kPlantKinds> plant_cases{};
  std::array<std::int64_t, kControllerKinds> controller_cases{};
  double worst_stable_error = 0;  // largest tracking error seen in a stable-class case [rad]
  std::array<std::int64_t, kStatusFlagCount> flag_cases{}, flag_ticks{};
  std::int64_t failures = 0;
  std::vector<std::string> messages;  // the first few failures, for the report
};

// Failure kinds counted inside the loop (no strings there: formatting allocates).
enum Failure {
  kNonFiniteTorque,
  kOverLimit,
  kUnknownBits,
  kUnflaggedFault,
  kFalseAlarm,
  kTimeout,
  kNotSafeTorque,
  kNonFiniteState,
  kN
};
const char* const kFailureNames[kN] = {"non-finite torque",
                                       "torque beyond its limit",
                                       "unknown status bits",
                                       "bad input not flagged",
                                       "fault flagged on good input",
                                       "fault_timeout not as the documented rule says",
                                       "timed-out tick without the safe torque",
                                       "non-finite plant state"};

// The stable class: the paper's arm (random payload) and hybrid controller with k = 40, a slow
// sinusoid of at most 1 rad at 1 rad/s, no faults or limits, started on the reference.
constexpr double kStableBound = 0.05;  // [rad], max |q_i - q*_i| over the run

// One case's objects, drawn before the loop (configuration time: may allocate and throw).
template <int N>
struct Case {
  explicit Case(Eigen::Index n) : safety(n) {}
  PlantKind plant_kind = kTwoLink;
  ControllerKind controller_kind = kPD;
  bool stable = false;
  std::unique_ptr<PlantT<N>> plant;
  std::unique_ptr<NominalModelT<N>> model;  // of the plant, with random errors; may be null
  SafetyConfigT<N> safety;
  std::unique_ptr<ControllerT<N>> controller;
  std::unique_ptr<ReferenceT<N>> reference;
  ArmStateT<N> x;
  double dt = 1e-4;
  int ticks = 2000;
  double p_fault = 0.0;
  Integrator method = Integrator::rk4;
};

const double kDts[] = {1e-4, 2e-4, 5e-4, 1e-3};

// The paper's arm on the fixed-size core, with the stable class.
Case<2> two_link_case(Rng& rng) {
  Case<2> c(2);
  c.stable = chance(rng, 0.1);
  ArmParams arm_params = random_arm(rng);
  c.safety = random_safety<2>(rng, 2);
  const TwoLinkNominalModel model =
      TwoLinkNominalModel::with_errors(arm_params, random_errors(rng));
  c.controller = random_controller<2>(rng, c.safety, &model, c.controller_kind);
  c.reference = random_reference<2>(rng, 2);
  c.dt = kDts[rng() % 4];
  c.ticks = 2000 + int(rng() % 3001);
  c.p_fault = std::array<double, 4>{0.0, 1e-3, 1e-2, 0.1}[rng() % 4];
  c.x = ArmState{uniform2(rng, -M_PI, M_PI), uniform2(rng, -5.0, 5.0)};
  if (c.stable) {
    arm_params = ArmParams{};
    arm_params.m_load = uniform(rng, 0.0, 1.0);
    c.safety = SafetyConfig{};
    HybridConfig hc;
    hc.k = 40.0;
    c.controller = std::make_unique<HybridController>(hc);
    c.controller_kind = kHybrid;
    c.reference =
        std::make_unique<SinusoidReference>(uniform2(rng, 0.0, 1.0), uniform2(rng, 0.0, 1.0),
                                            uniform2(rng, -3.2, 3.2), uniform2(rng, -0.5, 0.5));
    const ReferenceSample r0 = c.reference->sample(0.0);
    c.x = ArmState{r0.q, r0.qd};
    c.dt = 1e-4;
    c.ticks = 5000;
    c.p_fault = 0.0;
  }
  c.plant = std::make_unique<TwoLinkArm>(arm_params);
  return c;
}

// The Dynamic core: n decoupled joints, or (with Pinocchio) a random URDF chain with a nominal
// model of its own, or (with MuJoCo) a random URDF chain MuJoCo simulates, without a nominal
// model. Shorter runs: a URDF tick costs several microseconds.
Case<Dynamic> dynamic_case(Rng& rng, PlantKind kind) {
  const Eigen::Index n = 1 + Eigen::Index(rng() % 7);
  Case<Dynamic> c(n);
  c.safety = random_safety<Dynamic>(rng, n);
  if (kind == kMujoco) {
#ifdef NEUROCORE_ROBUSTNESS_MUJOCO
    c.plant_kind = kMujoco;
    MujocoArmConfig config;
    config.integrator = std::array<MujocoIntegrator, 4>{
        MujocoIntegrator::rk4, MujocoIntegrator::euler, MujocoIntegrator::implicit,
        MujocoIntegrator::implicitfast}[rng() % 4];
    config.joint_limits = chance(rng, 0.5);
    config.friction_loss = chance(rng, 0.5);
    c.plant =
        std::make_unique<MujocoArm>(MujocoArm::from_string(random_chain_urdf(rng, int(n)), config));
#endif
  }
  if (kind == kRobot) {
#ifdef NEUROCORE_ROBUSTNESS_ROBOTS
    c.plant_kind = kRobot;
    const std::string urdf = random_chain_urdf(rng, int(n));
    RobotArmConfig truth;
    truth.nu = uniform_n<Dynamic>(rng, n, 0.0, 1.0);
    truth.kappa = uniform_n<Dynamic>(rng, n, 0.0, 2.0);
    truth.friction_model = chance(rng, 0.5) ? FrictionModel::sign : FrictionModel::smooth;
    if (chance(rng, 0.5)) truth.payload_mass = uniform(rng, 0.0, 3.0);
    c.plant = std::make_unique<RobotArm>(RobotArm::from_urdf_string(urdf, truth));
    c.model = std::make_unique<RobotNominalModel>(
        RobotNominalModel::from_urdf_string(urdf, truth, random_errors(rng)));
#endif
  }
  if (!c.plant) {
    c.plant_kind = kDecoupled;
    c.plant = std::make_unique<DecoupledJoints<Dynamic>>(uniform_n<Dynamic>(rng, n, 0.05, 5.0),
                                                         uniform_n<Dynamic>(rng, n, 0.0, 1.0));
  }
  c.controller = random_controller<Dynamic>(rng, c.safety, c.model.get(), c.controller_kind);
  c.reference = random_reference<Dynamic>(rng, n);
  c.dt = kDts[rng() % 4];
  c.ticks = c.plant_kind == kRobot || c.plant_kind == kMujoco ? 500 + int(rng() % 1001)
                                                              : 1000 + int(rng() % 2001);
  c.p_fault = std::array<double, 4>{0.0, 1e-3, 1e-2, 0.1}[rng() % 4];
  c.method = chance(rng, 0.5) ? Integrator::rk4 : Integrator::semi_implicit_euler;
#ifdef NEUROCORE_ROBUSTNESS_MUJOCO
  // MuJoCo's integrator is the arm's, fixed when it is built: its steps name it
  if (c.plant_kind == kMujoco) c.method = static_cast<MujocoArm&>(*c.plant).integrator();
#endif
  c.x.q = uniform_n<Dynamic>(rng, n, -M_PI, M_PI);
  c.x.qd = uniform_n<Dynamic>(rng, n, -5.0, 5.0);
  return c;
}

template <int N>
void run_case(Case<N>& c, std::uint64_t case_seed, std::int64_t index, Rng& rng, Tally& tally) {
  const Eigen::Index n = c.safety.joints();
  ControllerT<N>& controller = *c.controller;
  const SafetyConfigT<N>& safety = c.safety;
  // a sustained fault episode: every tick of [episode_start, episode_end) is bad
  std::int64_t episode_start = -1, episode_end = -1;
  if (!c.stable && chance(rng, 0.3)) {
    episode_start = rng() % (c.ticks / 2);
    episode_end = episode_start + 50 + rng() % 1451;
    ++tally.episodes;
  }
  Rng tick_rng(rng());
  TimeoutModel model{safety.max_hold_ticks, safety.recovery_ticks};
  bool modelled = true;  // the timeout model holds while no identifier_fault muddies it
  bool timed_out = false;
  double worst_error = 0;

  // every buffer of the loop sized here, before the allocations are counted
  ReferenceSampleT<N> ref(n);
  ControlOutputT<N> out(n);
  Vector<N> q = c.x.q, qd = c.x.qd;
  std::array<std::int64_t, kN> failures{};
  std::int64_t first_failure_tick = -1;
  std::array<bool, kStatusFlagCount> hit{};
  std::int64_t injected = 0;
  nc_test::CountAllocations counter;
  for (int k = 0; k < c.ticks; ++k) {
    const double t = k * c.dt;
    c.reference->sample_into(t, ref);
    q = c.x.q;
    qd = c.x.qd;
    double tick_dt = c.dt;
    const bool inject = chance(tick_rng, c.p_fault) || (k >= episode_start && k < episode_end);
    if (inject) {
      ++injected;
      const double bad = kBadValues[tick_rng() % 4];
      const Eigen::Index joint = Eigen::Index(tick_rng() % n);
      switch (tick_rng() % 6) {
        case 0:
          q[joint] = bad;
          break;
        case 1:
          qd[joint] = bad;
          break;
        case 2:
          ref.q[joint] = bad;
          break;
        case 3:
          ref.qd[joint] = bad;
          break;
        case 4:
          ref.qdd[joint] = bad;
          break;
        // a control period must be finite and positive; a huge finite one (1e300) is not a
        // measurement fault (the identifier rejects its update instead)
        default:
          tick_dt = std::isfinite(bad) ? (tick_rng() % 2 ? 0.0 : -c.dt) : bad;
          break;
      }
    }
    controller.step_into(q, qd, ref, tick_dt, out);
    Status status = out.status;
    std::array<bool, kN> failed{};
    failed[kNonFiniteTorque] = !out.tau.allFinite();
    failed[kOverLimit] = !(out.tau.cwiseAbs().array() <= safety.torque_limit.array()).all();
    // what the controller saw was bad exactly when a value was non-finite or past the bound,
    // or the period was not a positive finite number
    const bool bad_input =
        !(std::isfinite(tick_dt) && tick_dt > 0) ||
        !within<N>(safety.measurement_bound, {&q, &qd, &ref.q, &ref.qd, &ref.qdd});
    const bool flagged = has(status, Status::measurement_fault);
    failed[kUnflaggedFault] = (inject || bad_input) && !flagged;
    failed[kFalseAlarm] = flagged && !bad_input;
    if (has(status, Status::identifier_fault) && !flagged) modelled = false;
    if (modelled) {
      const bool expect_timeout = model.tick(flagged);
      failed[kTimeout] = expect_timeout != has(status, Status::fault_timeout);
    }
    if (has(status, Status::fault_timeout)) {
      timed_out = true;
      failed[kNotSafeTorque] = out.tau != safety.safe_torque;
    }
    if (c.stable) worst_error = std::max(worst_error, (c.x.q - ref.q).cwiseAbs().maxCoeff());
    status |= c.plant->step(c.x, out.tau, c.dt, c.method);
    failed[kUnknownBits] = (static_cast<unsigned>(status) & ~kKnownBits) != 0;
    failed[kNonFiniteState] = !(c.x.q.allFinite() && c.x.qd.allFinite());
    for (int f = 0; f < kN; ++f) {
      if (!failed[f]) continue;
      ++failures[f];
      if (first_failure_tick < 0) first_failure_tick = k;
    }
    for (int b = 0; b < kStatusFlagCount; ++b) {
      const bool on = has(status, static_cast<Status>(1u << b));
      tally.flag_ticks[b] += on;
      hit[b] = hit[b] || on;
    }
  }
  const nc_test::AllocCounts allocs = counter.stop();

  ++tally.cases;
  tally.ticks += c.ticks;
  tally.injected += injected;
  tally.timeout_cases += timed_out;
  tally.modelled_cases += modelled;
  if (c.stable) {
    ++tally.stable_cases;
    tally.worst_stable_error = std::max(tally.worst_stable_error, worst_error);
  }
  ++tally.plant_cases[c.plant_kind];
  ++tally.controller_cases[c.controller_kind];
  tally.limited_cases += std::isfinite(safety.torque_limit.minCoeff());
  for (int b = 0; b < kStatusFlagCount; ++b) tally.flag_cases[b] += hit[b];
  auto report = [&](const std::string& what) {
    ++tally.failures;
    if (tally.messages.size() < 20)
      tally.messages.push_back("case " + std::to_string(index) + " (--case-seed " +
                               std::to_string(case_seed) + ", " + kPlantNames[c.plant_kind] + ", " +
                               std::to_string(n) + " joints, " +
                               kControllerNames[c.controller_kind] + "): " + what);
  };
  if (c.stable && !(worst_error <= kStableBound))
    report("stable-class case tracked to " + std::to_string(worst_error) + " rad (bound " +
           std::to_string(kStableBound) + ")");
  for (int f = 0; f < kN; ++f)
    if (failures[f])
      report(std::string(kFailureNames[f]) + " on " + std::to_string(failures[f]) +
             " ticks (first failing tick " + std::to_string(first_failure_tick) + ")");
  if (allocs.total() != 0)
    report(std::to_string(allocs.operator_new) + " operator new and " +
           std::to_string(allocs.c_alloc) + " C allocations in the loop");
}

// Which plant family a case draws: 60 % the paper's arm, 25 % decoupled joints, 10 % a URDF
// chain in RobotArm, 5 % one in MujocoArm (decoupled joints instead when built without
// Pinocchio or MuJoCo: dynamic_case falls back to them).
void run_case(std::uint64_t case_seed, std::int64_t index, Tally& tally) {
  Rng rng(case_seed);
  const double family = uniform(rng, 0.0, 1.0);
  if (family < 0.6) {
    Case<2> c = two_link_case(rng);
    run_case(c, case_seed, index, rng, tally);
  } else {
    const PlantKind kind = family >= 0.95 ? kMujoco : family >= 0.85 ? kRobot : kDecoupled;
    Case<Dynamic> c = dynamic_case(rng, kind);
    run_case(c, case_seed, index, rng, tally);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // about 2.5 ms per case on average in Release on the 2-core reference machine (a URDF
  // chain's tick costs microseconds, a two-link tick well under one): ~40 s by default
  std::int64_t cases = 15000;
  std::uint64_t seed = 20240601;
  bool one_case = false;
  std::uint64_t case_seed = 0;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--cases") == 0 && has_value) {
      cases = std::atoll(argv[++i]);
    } else if (std::strcmp(argv[i], "--seed") == 0 && has_value) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--case-seed") == 0 && has_value) {
      one_case = true;
      case_seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: %s [--cases N] [--seed S] [--case-seed S]\n", argv[0]);
      return 2;
    }
  }
  if (one_case) cases = 1;
  if (cases < 1) {
    std::fprintf(stderr, "--cases must be at least 1\n");
    return 2;
  }

  {  // the allocation check below means nothing unless the counter sees allocations
    nc_test::CountAllocations probe;
    std::vector<int> v(16);
    v[0] = 1;
    if (probe.stop().operator_new < 1) {
      std::fprintf(stderr, "the allocation counter does not count: test harness broken\n");
      return 1;
    }
  }

  Rng seeds(seed);  // case c's seed is the c-th draw, so any case reruns alone
  Tally tally;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t c = 0; c < cases; ++c) {
    const std::uint64_t s = one_case ? case_seed : seeds();
    try {
      run_case(s, c, tally);
    } catch (const std::exception& e) {  // only configuration can throw; it must not here
      ++tally.failures;
      if (tally.messages.size() < 20)
        tally.messages.push_back("case " + std::to_string(c) + " (--case-seed " +
                                 std::to_string(s) + "): threw " + e.what());
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf(
      "neurocore_robustness: seed %llu, %lld cases (%lld with torque limits), %lld ticks, "
      "%lld injected faults, %.1f s\n",
      static_cast<unsigned long long>(seed), static_cast<long long>(tally.cases),
      static_cast<long long>(tally.limited_cases), static_cast<long long>(tally.ticks),
      static_cast<long long>(tally.injected), seconds);
  std::printf("  plants:");
  for (int p = 0; p < kPlantKinds; ++p)
    std::printf(" %lld %s%s", static_cast<long long>(tally.plant_cases[p]), kPlantNames[p],
                p + 1 < kPlantKinds ? "," : "\n");
  std::printf("  controllers:");
  for (int k = 0; k < kControllerKinds; ++k)
    std::printf(" %lld %s%s", static_cast<long long>(tally.controller_cases[k]),
                kControllerNames[k], k + 1 < kControllerKinds ? "," : "\n");
  std::printf(
      "  %lld sustained fault episodes, %lld cases timed out, timeout rule checked on "
      "%lld cases; %lld stable-class cases, worst tracking error %.3g rad (bound %g)\n",
      static_cast<long long>(tally.episodes), static_cast<long long>(tally.timeout_cases),
      static_cast<long long>(tally.modelled_cases), static_cast<long long>(tally.stable_cases),
      tally.worst_stable_error, kStableBound);
  for (int b = 0; b < kStatusFlagCount; ++b)
    std::printf("  %-18s %8lld cases  %10lld ticks\n", status_name(static_cast<Status>(1u << b)),
                static_cast<long long>(tally.flag_cases[b]),
                static_cast<long long>(tally.flag_ticks[b]));
  for (const std::string& m : tally.messages) std::printf("FAIL %s\n", m.c_str());
  if (tally.failures) {
    std::printf("%lld failures\n", static_cast<long long>(tally.failures));
    return 1;
  }
  std::printf("all passed\n");
  return 0;
}
