// The hybrid controller for six joints (HybridControllerT<6>: DNN identifier + sliding-mode
// compensation, docs/theory.md section 4) in a 10 kHz real-time loop, with the arm simulated in
// the same cycle standing in for the robot:
//   - with --urdf PATH (a build with Pinocchio): that URDF's arm through RobotArm, e.g. the UR5 of
//     example-robot-data, ur_description/urdf/ur5_robot.urdf;
//   - otherwise six decoupled joints m_i q_i'' + ν_i q_i' = τ_i (examples/decoupled_joints.hpp),
//     inertias 0.5 ... 1.5 kg m², ν_i = 0.4 N m s/rad, no gravity.
// Prints cyclictest-style statistics and the tracking error, like neurocore_rt_hybrid.
//
//   neurocore_rt_hybrid_6dof [seconds=10] [--urdf PATH] [--priority N] [--cpu N] [--period-us N]
//
// RobotArm speaks Eigen::VectorXd (its joint count comes from the URDF) and the controller
// Vector<6>: SixJointUrdfArm (examples/six_joint_urdf_arm.hpp) copies between them in storage
// sized before the loop, so the cycle allocates nothing. Simulated time advances one control
// period per executed cycle, so the trajectory does not depend on timing.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "decoupled_joints.hpp"
#include "neurocore/neurocore.hpp"
#ifdef NEUROCORE_EXAMPLE_WITH_ROBOT_ARM
#include "six_joint_urdf_arm.hpp"  // SixJointUrdfArm: RobotArm as a PlantT<6>
#endif

namespace nc = neurocore;

namespace {

constexpr int kJoints = 6;
using Vec6 = nc::Vector<kJoints>;

int usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [seconds=10] [--urdf PATH] [--priority N] [--cpu N] [--period-us N]\n"
               "  runs the hybrid controller for six joints on a simulated arm (the URDF's\n"
               "  through Pinocchio, or six decoupled joints) in a real-time loop and prints\n"
               "  wake-up latency, compute time and tracking error\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  double seconds = 10.0;
  std::string urdf;
  nc::RtConfig rt;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--priority") && has_value) {
      rt.priority = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--cpu") && has_value) {
      rt.cpu = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--period-us") && has_value) {
      rt.period_ns = std::llround(1e3 * std::atof(argv[++i]));
    } else if (!std::strcmp(argv[i], "--urdf") && has_value) {
      urdf = argv[++i];
    } else if (argv[i][0] != '-') {
      seconds = std::atof(argv[i]);
    } else {
      return usage(argv[0]);
    }
  }
  if (!(seconds > 0 && seconds < 1e6)) return usage(argv[0]);

  // everything that allocates or validates happens here, before the loop
  std::unique_ptr<nc::PlantT<kJoints>> plant;
  std::string plant_name = "six decoupled joints";
  if (urdf.empty()) {
    plant = std::make_unique<DecoupledJoints<kJoints>>(Vec6::LinSpaced(kJoints, 0.5, 1.5),
                                                       Vec6::Constant(0.4));
  } else {
#ifdef NEUROCORE_EXAMPLE_WITH_ROBOT_ARM
    auto arm = std::make_unique<SixJointUrdfArm>(urdf);
    plant_name = arm->name() + " from " + urdf + " (Pinocchio)";
    plant = std::move(arm);
#else
    std::fprintf(stderr, "error: --urdf needs a build with Pinocchio (RobotArm)\n");
    return 2;
#endif
  }
  const double dt = 1e-9 * static_cast<double>(rt.period_ns);
  nc::HybridControllerT<kJoints> controller;  // the paper's defaults, scaled to six joints
  // every joint swings by 0.3 rad about zero, each at its own frequency
  const nc::SinusoidReferenceT<kJoints> reference(
      Vec6::Constant(0.3), Vec6::LinSpaced(kJoints, 0.5, 1.5), Vec6::Zero(), Vec6::Zero());
  nc::ArmStateT<kJoints> x;  // at rest at q = 0
  nc::ReferenceSampleT<kJoints> r;
  nc::ControlOutputT<kJoints> u;
  nc::RtLoop loop(rt);
  const auto cycles = static_cast<std::int64_t>(std::llround(seconds / dt));
  const double window = std::min(1.0, 0.5 * seconds);  // tracking error over the final window
  double max_error = 0, sum_sq = 0;
  std::int64_t window_ticks = 0;
  std::array<std::int64_t, nc::kStatusFlagCount> flag_ticks{};  // ticks that carried each flag

  const nc::RtStats stats = loop.run(cycles, [&](const nc::RtCycle& c) {
    const double t = static_cast<double>(c.index) * dt;
    reference.sample_into(t, r);
    if (t >= seconds - window) {
      max_error = std::max(max_error, (x.q - r.q).cwiseAbs().maxCoeff());
      sum_sq += (x.q - r.q).squaredNorm();
      ++window_ticks;
    }
    controller.step_into(x.q, x.qd, r, dt, u);
    // the robot: here a real system writes u.tau to the drives and reads q, q' back
    const nc::Status status = u.status | plant->step(x, u.tau, dt);
    for (int b = 0; b < nc::kStatusFlagCount; ++b)
      flag_ticks[b] += nc::has(status, static_cast<nc::Status>(1u << b));
  });

  std::printf("neurocore %s: hybrid controller (6 joints) + %s, %g s at %.0f Hz (%lld cycles)\n",
              NEUROCORE_VERSION, plant_name.c_str(), seconds, 1.0 / dt,
              static_cast<long long>(cycles));
  std::printf("%s", stats.describe().c_str());
  reference.sample_into(static_cast<double>(stats.cycles) * dt, r);
  std::printf(
      "tracking error over the last %g s: max |q - q*| %.3e rad, rms %.3e rad\n", window, max_error,
      std::sqrt(sum_sq / static_cast<double>(std::max<std::int64_t>(1, window_ticks)) / kJoints));
  std::printf("final tracking error |q(T) - q*(T)|: %.3e rad\n", (x.q - r.q).norm());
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
