// Checks that an installed neurocore works: the paper's hybrid loop tracks q* = (sin t, cos t)
// after its transient, far better than the PD baseline, the n-joint simulator runs a plant of
// the consumer's own (plant.hpp), and the real-time loop runs.
#include <cmath>
#include <cstdio>

#include "neurocore/neurocore.hpp"
#include "neurocore/plant.hpp"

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

// Six unit-inertia joints q'' = τ, semi-implicit Euler: a plant written against the installed
// headers.
class UnitJoints final : public nc::PlantT<6> {
 public:
  Eigen::Index joints() const noexcept override { return 6; }
  nc::Status step(nc::ArmStateT<6>& x, const nc::Vector<6>& tau, double dt,
                  nc::Integrator) noexcept override {
    x.qd += dt * tau;
    x.q += dt * x.qd;
    return nc::Status::ok;
  }
};

// PD to a set point on q'' = τ is q'' + kd q' + kp q = kp q*, poles -2.5 ± 1.9i at the default
// gains: after 10 s the error is below 1e-9 of its start.
double six_joint_set_point_error() {
  UnitJoints plant;
  nc::PDControllerT<6> pd;
  const nc::ConstantReferenceT<6> reference(nc::Vector<6>::LinSpaced(6, -0.5, 0.5));
  nc::SimConfigT<6> config;
  config.duration = 10.0;
  config.log_every = 1000;
  const nc::SimLog log = nc::simulate(config, plant, pd, reference);
  if (log.joints != 6 || log.samples != 100) return INFINITY;
  double worst = 0;
  for (int j = 0; j < 6; ++j)
    worst = std::max(worst, std::abs(log.q[6 * 99 + j] - log.q_ref[6 * 99 + j]));
  return worst;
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

  const double e_six = six_joint_set_point_error();
  std::printf("six joints under PD, max |q - q*| at 9.9 s: %.3e rad\n", e_six);
  if (!(e_six < 1e-6)) {
    std::printf("FAIL: six-joint set-point error %.3e rad, expected < 1e-6\n", e_six);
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
