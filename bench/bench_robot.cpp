// RobotArm::step (URDF robots, Pinocchio's model): the UR5 and Panda of example-robot-data and
// the paper's two-link URDF, against TwoLinkArm::step for scale, on RobotArm's default forward
// dynamics (its serial-chain ABA on these serial arms) and, in the same run so that the ratio
// is read off one table, on pinocchio::aba (RobotDynamics::pinocchio, the *Pinocchio rows);
// with MuJoCo too, MujocoArm's step on the same UR5 URDF (MuJoCo's RK4 and Euler, contact and
// limits off as RobotArm has neither). Built only with Pinocchio (bench/robot.cmake); `make
// bench` runs it (bench/run_all.py).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "closed_loop.hpp"
#include "neurocore/robot_arm.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/two_link_arm.hpp"
#ifdef NEUROCORE_BENCH_MUJOCO
#include "neurocore/mujoco_arm.hpp"
#endif

namespace nc = neurocore;

namespace {

nc::RobotArm robot(const std::string& urdf, const std::vector<std::string>& locked = {},
                   nc::RobotDynamics dynamics = nc::RobotDynamics::automatic) {
  nc::RobotArmConfig c;
  c.locked_joints = locked;
  c.dynamics = dynamics;
  nc::RobotArm probe = nc::RobotArm::from_urdf_file(urdf, c);
  c.nu = Eigen::VectorXd::Constant(probe.n_joints(), 0.4);
  c.kappa = Eigen::VectorXd::Constant(probe.n_joints(), 0.8);
  return nc::RobotArm::from_urdf_file(urdf, c);
}

template <class Arm>
void run(benchmark::State& state, Arm arm, nc::Integrator method) {
  const int n = static_cast<int>(arm.joints());
  nc::ArmStateT<nc::Dynamic> x{Eigen::VectorXd::Constant(n, 0.3),
                               Eigen::VectorXd::Constant(n, 0.5)};
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  for (auto _ : state) {
    const nc::Status s = arm.step(x, tau, 1e-4, method);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(x.q.data());
  }
}

const std::string kRobots = NEUROCORE_EXAMPLE_ROBOT_DATA_DIR;
// NEUROCORE_UR5_URDF in the environment overrides the configure-time path
const std::string kUr5 = std::getenv("NEUROCORE_UR5_URDF")
                             ? std::getenv("NEUROCORE_UR5_URDF")
                             : kRobots + "/ur_description/urdf/ur5_robot.urdf";

bool readable(const std::string& path) {
  return static_cast<bool>(std::ifstream(path));
}
const std::string kPanda = kRobots + "/panda_description/urdf/panda.urdf";

void BM_RobotUR5Rk4(benchmark::State& s) {
  if (!readable(kUr5)) return s.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  run(s, robot(kUr5), nc::Integrator::rk4);
}
void BM_RobotUR5Rk4Pinocchio(benchmark::State& s) {
  if (!readable(kUr5)) return s.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  run(s, robot(kUr5, {}, nc::RobotDynamics::pinocchio), nc::Integrator::rk4);
}
void BM_RobotUR5Euler(benchmark::State& s) {
  if (!readable(kUr5)) return s.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  run(s, robot(kUr5), nc::Integrator::semi_implicit_euler);
}
const std::vector<std::string> kPandaFingers = {"panda_finger_joint1", "panda_finger_joint2"};
void BM_RobotPandaRk4(benchmark::State& s) {
  run(s, robot(kPanda, kPandaFingers), nc::Integrator::rk4);
}
void BM_RobotPandaRk4Pinocchio(benchmark::State& s) {
  run(s, robot(kPanda, kPandaFingers, nc::RobotDynamics::pinocchio), nc::Integrator::rk4);
}
void BM_RobotTwoLinkUrdfRk4(benchmark::State& s) {
  run(s, robot(NEUROCORE_TWO_LINK_URDF), nc::Integrator::rk4);
}
void BM_TwoLinkArmRk4(benchmark::State& state) {
  const nc::TwoLinkArm arm;
  nc::ArmState x{nc::Vector2(0.3, 0.3), nc::Vector2(0.5, 0.5)};
  for (auto _ : state) {
    const nc::Status s = arm.step(x, nc::Vector2::Zero(), 1e-4);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(x.q.data());
  }
}

#ifdef NEUROCORE_BENCH_MUJOCO
// The same UR5 URDF through MuJoCo: one mj_step per 1e-4 s step, its RK4 or its Euler.
nc::MujocoArm mujoco_ur5(nc::MujocoIntegrator integrator) {
  nc::MujocoArmConfig c;
  c.integrator = integrator;
  c.contact = false;
  c.joint_limits = false;
  return nc::MujocoArm::from_file(kUr5, c);
}
void BM_MujocoUR5Rk4(benchmark::State& s) {
  if (!readable(kUr5)) return s.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  run(s, mujoco_ur5(nc::MujocoIntegrator::rk4), nc::Integrator::rk4);
}
void BM_MujocoUR5Euler(benchmark::State& s) {
  if (!readable(kUr5)) return s.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  run(s, mujoco_ur5(nc::MujocoIntegrator::euler), nc::Integrator::rk4);
}
#endif

// One closed-loop tick of simulate() on a URDF robot as neurocore.simulate() runs it:
// RobotArm::step by RK4 (its serial ABA, or pinocchio::aba for the *Pinocchio rows) seen
// through FixedSizePlant<N>, the fixed-size hybrid controller for the robot's N joints (6 for
// the UR5, 7 for the Panda) with its identifier, the reference, the log (every 10th tick), 1 s
// at 10 kHz; ns_per_tick is the loop's own time (SimLog::wall_seconds). The *Dynamic rows run
// the same loop at Dynamic size (simulate<Dynamic> on the RobotArm itself, the Dynamic
// controller and reference), which every 6- and 7-joint run took before issue 27.
template <int N>
void closed_loop(benchmark::State& state, nc::RobotArm arm) {
  const Eigen::Index n = arm.n_joints();
  if (N != nc::Dynamic && n != N) return state.SkipWithError("the robot has another joint count");
  using Vec = nc::Vector<N>;
  nc::HybridControllerT<N> ctrl{nc::HybridConfigT<N>(n)};
  const nc::SinusoidReferenceT<N> ref(Vec::Constant(n, 0.3), Vec::LinSpaced(n, 0.5, 1.5),
                                      Vec::Zero(n), Vec::Zero(n));
  nc::SimConfigT<N> c(n);
  c.duration = 1.0;
  c.log_every = 10;
  if constexpr (N == nc::Dynamic) {
    time_closed_loop(state, c, arm, ctrl, ref);
  } else {
    nc::FixedSizePlant<N> plant(arm);
    time_closed_loop(state, c, plant, ctrl, ref);
  }
}
void BM_ClosedLoopUR5Rk4(benchmark::State& state) {
  if (!readable(kUr5)) return state.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  closed_loop<6>(state, robot(kUr5));
}
void BM_ClosedLoopUR5Rk4Dynamic(benchmark::State& state) {
  if (!readable(kUr5)) return state.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  closed_loop<nc::Dynamic>(state, robot(kUr5));
}
void BM_ClosedLoopUR5Rk4Pinocchio(benchmark::State& state) {
  if (!readable(kUr5)) return state.SkipWithError(("no UR5 URDF at " + kUr5).c_str());
  closed_loop<6>(state, robot(kUr5, {}, nc::RobotDynamics::pinocchio));
}
void BM_ClosedLoopPandaRk4(benchmark::State& state) {
  if (!readable(kPanda)) return state.SkipWithError(("no Panda URDF at " + kPanda).c_str());
  closed_loop<7>(state, robot(kPanda, kPandaFingers));
}
void BM_ClosedLoopPandaRk4Dynamic(benchmark::State& state) {
  if (!readable(kPanda)) return state.SkipWithError(("no Panda URDF at " + kPanda).c_str());
  closed_loop<nc::Dynamic>(state, robot(kPanda, kPandaFingers));
}
void BM_ClosedLoopPandaRk4Pinocchio(benchmark::State& state) {
  if (!readable(kPanda)) return state.SkipWithError(("no Panda URDF at " + kPanda).c_str());
  closed_loop<7>(state, robot(kPanda, kPandaFingers, nc::RobotDynamics::pinocchio));
}

}  // namespace

BENCHMARK(BM_ClosedLoopUR5Rk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopUR5Rk4Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopUR5Rk4Pinocchio)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopPandaRk4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopPandaRk4Dynamic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedLoopPandaRk4Pinocchio)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobotUR5Rk4);
BENCHMARK(BM_RobotUR5Rk4Pinocchio);
BENCHMARK(BM_RobotUR5Euler);
#ifdef NEUROCORE_BENCH_MUJOCO
BENCHMARK(BM_MujocoUR5Rk4);
BENCHMARK(BM_MujocoUR5Euler);
#endif
BENCHMARK(BM_RobotPandaRk4);
BENCHMARK(BM_RobotPandaRk4Pinocchio);
BENCHMARK(BM_RobotTwoLinkUrdfRk4);
BENCHMARK(BM_TwoLinkArmRk4);
BENCHMARK_MAIN();
