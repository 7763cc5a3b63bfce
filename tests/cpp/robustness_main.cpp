// Randomized robustness test: random arms, controllers, gains, references, torque limits,
// fault timeouts, and injected measurement faults (single ticks and sustained episodes of
// hundreds of ticks), each run as a short closed loop by hand. Oracles, every tick: a finite
// torque within the limits; only known status bits; a measurement fault flagged exactly when
// the inputs were bad (no missed fault, no false alarm); the fault timeout exactly when
// SafetyConfig's documented rule says, with the safe torque; no heap use in the loop. Cases of
// a known-stable class (the paper's arm and hybrid controller on a slow sinusoid, started on
// it) must also track it within a bound.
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
#include "neurocore/neurocore.hpp"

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
Vector2 uniform2(Rng& rng, double lo, double hi) {
  return {uniform(rng, lo, hi), uniform(rng, lo, hi)};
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

SafetyConfig random_safety(Rng& rng) {
  SafetyConfig s;
  if (chance(rng, 0.6)) {
    s.torque_limit = uniform2(rng, 1.0, 100.0);
    if (chance(rng, 0.2)) s.torque_limit[int(chance(rng, 0.5))] = kInf;  // one joint unlimited
  }
  if (chance(rng, 0.3)) s.measurement_bound = uniform(rng, 10.0, 1e3);
  s.fault_torque = chance(rng, 0.5) ? FaultTorque::hold_last : FaultTorque::zero;
  s.max_hold_ticks = std::array<std::int64_t, 5>{0, 1, 10, 100, 1000}[rng() % 5];
  s.recovery_ticks = std::array<std::int64_t, 3>{1, 10, 100}[rng() % 3];
  if (chance(rng, 0.5))
    for (int i = 0; i < 2; ++i)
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

bool within(double bound, std::initializer_list<const Vector2*> values) {
  for (const Vector2* v : values)
    if (!(std::abs((*v)[0]) <= bound && std::abs((*v)[1]) <= bound)) return false;
  return true;
}

std::unique_ptr<Controller> random_controller(Rng& rng, const SafetyConfig& safety) {
  if (chance(rng, 0.3)) {
    PDConfig c;
    c.kp = uniform(rng, 0.0, 200.0);
    c.kd = uniform(rng, 0.0, 50.0);
    c.safety = safety;
    return std::make_unique<PDController>(c);
  }
  HybridConfig c;
  IdentifierConfig& id = c.identifier;
  id.structure =
      chance(rng, 0.5) ? IdentifierStructure::parallel : IdentifierStructure::series_parallel;
  // |a| >= 1.5 keeps A3 solvable for the default R = I, Q = 1.5 I when the gain is solved
  id.A = (-uniform2(rng, 1.5, 5.0)).asDiagonal();
  id.Lambda = uniform2(rng, 0.5, 2.0);
  id.gain_source = chance(rng, 0.3) ? GainSource::solved : GainSource::direct;
  id.K_bar = uniform2(rng, 0.0, 20.0).asDiagonal();
  id.eta_bar = chance(rng, 0.2) ? 0.0 : uniform(rng, 0.01, 2.0);
  id.xhat0 = uniform2(rng, -1.0, 1.0);
  if (chance(rng, 0.3)) id.leakage = uniform(rng, 0.0, 0.1);
  if (chance(rng, 0.3)) id.w_max = uniform(rng, 2.0, 50.0);  // ‖W0‖_F = 2
  if (chance(rng, 0.2)) id.xhat_bound = uniform(rng, 5.0, 100.0);
  c.k = uniform(rng, 0.0, 60.0);
  c.delta = uniform(rng, 0.01, 0.5);
  c.switching = chance(rng, 0.7) ? SwitchingLaw::boundary_layer : SwitchingLaw::sign;
  c.learning = chance(rng, 0.8);
  c.neural_term = chance(rng, 0.8);
  c.u1_regressor = chance(rng, 0.5) ? U1Regressor::identifier : U1Regressor::xhat;
  c.safety = safety;
  return std::make_unique<HybridController>(c);
}

std::unique_ptr<Reference> random_reference(Rng& rng) {
  const double kind = uniform(rng, 0.0, 1.0);
  if (kind < 0.6)
    return std::make_unique<SinusoidReference>(uniform2(rng, 0.0, 2.0), uniform2(rng, 0.0, 5.0),
                                               uniform2(rng, -3.2, 3.2), uniform2(rng, -1.0, 1.0));
  if (kind < 0.8) return std::make_unique<ConstantReference>(uniform2(rng, -2.0, 2.0));
  std::vector<double> t{0.0};
  std::vector<Vector2> q{uniform2(rng, -1.0, 1.0)};
  while (t.back() < 5.0) {
    t.push_back(t.back() + uniform(rng, 0.05, 1.0));
    q.push_back(uniform2(rng, -1.5, 1.5));
  }
  return std::make_unique<SampledReference>(t, q);
}

struct Tally {
  std::int64_t cases = 0, ticks = 0, injected = 0, pd_cases = 0, limited_cases = 0;
  std::int64_t episodes = 0, timeout_cases = 0, modelled_cases = 0, stable_cases = 0;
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

void run_case(std::uint64_t case_seed, std::int64_t index, Tally& tally) {
  Rng rng(case_seed);
  const bool stable = chance(rng, 0.1);
  ArmParams arm_params = random_arm(rng);
  SafetyConfig safety = random_safety(rng);
  std::unique_ptr<Controller> controller = random_controller(rng, safety);
  std::unique_ptr<Reference> reference = random_reference(rng);
  const double dts[] = {1e-4, 2e-4, 5e-4, 1e-3};
  double dt = dts[rng() % 4];
  int ticks = 2000 + int(rng() % 3001);
  double p_fault = std::array<double, 4>{0.0, 1e-3, 1e-2, 0.1}[rng() % 4];
  ArmState x{uniform2(rng, -M_PI, M_PI), uniform2(rng, -5.0, 5.0)};
  if (stable) {
    arm_params = ArmParams{};
    arm_params.m_load = uniform(rng, 0.0, 1.0);
    safety = SafetyConfig{};
    HybridConfig c;
    c.k = 40.0;
    controller = std::make_unique<HybridController>(c);
    reference =
        std::make_unique<SinusoidReference>(uniform2(rng, 0.0, 1.0), uniform2(rng, 0.0, 1.0),
                                            uniform2(rng, -3.2, 3.2), uniform2(rng, -0.5, 0.5));
    const ReferenceSample r0 = reference->sample(0.0);
    x = ArmState{r0.q, r0.qd};
    dt = 1e-4;
    ticks = 5000;
    p_fault = 0.0;
  }
  const TwoLinkArm arm(arm_params);
  // a sustained fault episode: every tick of [episode_start, episode_end) is bad
  std::int64_t episode_start = -1, episode_end = -1;
  if (!stable && chance(rng, 0.3)) {
    episode_start = rng() % (ticks / 2);
    episode_end = episode_start + 50 + rng() % 1451;
    ++tally.episodes;
  }
  Rng tick_rng(rng());
  TimeoutModel model{safety.max_hold_ticks, safety.recovery_ticks};
  bool modelled = true;  // the timeout model holds while no identifier_fault muddies it
  bool timed_out = false;
  double worst_error = 0;

  std::array<std::int64_t, kN> failures{};
  std::int64_t first_failure_tick = -1;
  std::array<bool, kStatusFlagCount> hit{};
  std::int64_t injected = 0;
  nc_test::CountAllocations counter;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * dt;
    ReferenceSample ref = reference->sample(t);
    Vector2 q = x.q, qd = x.qd;
    double tick_dt = dt;
    const bool inject = chance(tick_rng, p_fault) || (k >= episode_start && k < episode_end);
    if (inject) {
      ++injected;
      const double bad = kBadValues[tick_rng() % 4];
      const int joint = int(tick_rng() % 2);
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
          tick_dt = std::isfinite(bad) ? (tick_rng() % 2 ? 0.0 : -dt) : bad;
          break;
      }
    }
    const ControlOutput out = controller->step(q, qd, ref, tick_dt);
    Status status = out.status;
    std::array<bool, kN> failed{};
    failed[kNonFiniteTorque] = !out.tau.allFinite();
    failed[kOverLimit] = !(out.tau.cwiseAbs().array() <= safety.torque_limit.array()).all();
    // what the controller saw was bad exactly when a value was non-finite or past the bound,
    // or the period was not a positive finite number
    const bool bad_input = !(std::isfinite(tick_dt) && tick_dt > 0) ||
                           !within(safety.measurement_bound, {&q, &qd, &ref.q, &ref.qd, &ref.qdd});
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
    if (stable) worst_error = std::max(worst_error, (x.q - ref.q).cwiseAbs().maxCoeff());
    status |= arm.step(x, out.tau, dt);
    failed[kUnknownBits] = (static_cast<unsigned>(status) & ~kKnownBits) != 0;
    failed[kNonFiniteState] = !(x.q.allFinite() && x.qd.allFinite());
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
  tally.ticks += ticks;
  tally.injected += injected;
  tally.timeout_cases += timed_out;
  tally.modelled_cases += modelled;
  if (stable) {
    ++tally.stable_cases;
    tally.worst_stable_error = std::max(tally.worst_stable_error, worst_error);
  }
  tally.pd_cases += dynamic_cast<PDController*>(controller.get()) != nullptr;
  tally.limited_cases += std::isfinite(safety.torque_limit.minCoeff());
  for (int b = 0; b < kStatusFlagCount; ++b) tally.flag_cases[b] += hit[b];
  auto report = [&](const std::string& what) {
    ++tally.failures;
    if (tally.messages.size() < 20)
      tally.messages.push_back("case " + std::to_string(index) + " (--case-seed " +
                               std::to_string(case_seed) + "): " + what);
  };
  if (stable && !(worst_error <= kStableBound))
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

}  // namespace

int main(int argc, char** argv) {
  // about 1.5 ms per case (3500 ticks on average) in Release on the 2-core reference
  // machine: ~40 s by default
  std::int64_t cases = 25000;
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
      "neurocore_robustness: seed %llu, %lld cases (%lld PD, %lld hybrid; %lld with "
      "torque limits), %lld ticks, %lld injected faults, %.1f s\n",
      static_cast<unsigned long long>(seed), static_cast<long long>(tally.cases),
      static_cast<long long>(tally.pd_cases), static_cast<long long>(tally.cases - tally.pd_cases),
      static_cast<long long>(tally.limited_cases), static_cast<long long>(tally.ticks),
      static_cast<long long>(tally.injected), seconds);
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
