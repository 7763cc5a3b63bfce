// RobotArm's serial-chain articulated-body algorithm (cpp/src/serial_aba.hpp) against
// pinocchio::aba, the reference (RobotArmConfig::dynamics = pinocchio): forward dynamics equal
// to 1e-9 relative on random states of the UR5, the Panda and random serial chains (random
// axes, placements and inertias, revolute and prismatic joints, fixed and locked joints, a
// payload); a closed loop on both paths; no allocation in step(); a tree falls back to Pinocchio.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/robot_arm.hpp"
#include "neurocore/simulator.hpp"
#include "robot_urdfs.hpp"

namespace {

using namespace neurocore;
using Eigen::VectorXd;
using nc_test::AllocCounts;
using nc_test::CountAllocations;

using nc_test::kPanda;
using nc_test::kUr5;
using nc_test::robot_urdf;
const std::vector<std::string> kPandaFingers = {"panda_finger_joint1", "panda_finger_joint2"};

std::string sci(double v) {  // for RecordProperty: std::to_string prints 1e-14 as 0.000000
  std::ostringstream s;
  s << v;
  return s.str();
}

RobotArmConfig with_pinocchio(RobotArmConfig c) {
  c.dynamics = RobotDynamics::pinocchio;
  return c;
}

// The largest |fast - reference| over `states` random states, relative to max(1, |reference|)
// (q'' in rad/s² or m/s²: the floor keeps a near-zero reference from inflating rounding).
// Positions span several turns (the sines and cosines of large angles), speeds and torques
// what an arm sees and more.
double worst_relative_error(RobotArm& fast, RobotArm& reference, int states, unsigned seed,
                            double torque_scale) {
  const int n = fast.n_joints();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-7, 7), speed(-4, 4), torque(-1, 1);
  double worst = 0;
  for (int k = 0; k < states; ++k) {
    VectorXd q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = speed(rng);
      tau[i] = torque_scale * torque(rng);
    }
    const VectorXd a = fast.forward_dynamics(q, qd, tau);
    const VectorXd b = reference.forward_dynamics(q, qd, tau);
    EXPECT_TRUE(b.allFinite());
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff()));
  }
  return worst;
}

// A robot built twice from the same URDF and config: automatic (the serial path) and
// pinocchio.
struct Pair {
  RobotArm fast, reference;
};
Pair both(const std::string& urdf, const RobotArmConfig& c) {
  return {RobotArm::from_urdf_file(urdf, c), RobotArm::from_urdf_file(urdf, with_pinocchio(c))};
}

TEST(SerialAba, UR5WithPayloadEqualsPinocchioAba) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig c;
  c.nu = VectorXd::LinSpaced(6, 0.1, 0.6);
  c.kappa = VectorXd::LinSpaced(6, 0.3, 0.05);
  c.payload_mass = 2.5;
  c.payload_offset = Eigen::Vector3d(0.02, -0.01, 0.08);
  Pair p = both(urdf, c);
  EXPECT_STREQ(p.fast.dynamics(), "serial_aba");
  EXPECT_EQ(p.fast.dynamics_reason(), "a serial chain of 6 revolute and prismatic joints");
  EXPECT_STREQ(p.reference.dynamics(), "pinocchio");
  EXPECT_EQ(p.reference.dynamics_reason(), "RobotArmConfig.dynamics is pinocchio");
  const double worst = worst_relative_error(p.fast, p.reference, 500, 1, 150.0);
  RecordProperty("worst_relative_error", sci(worst));  // in --gtest_output=xml
  EXPECT_LE(worst, 1e-9);
}

TEST(SerialAba, PandaWithPayloadEqualsPinocchioAba) {
  const std::string urdf = robot_urdf(kPanda);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig c;
  c.locked_joints = kPandaFingers;
  c.payload_mass = 1.5;
  c.payload_frame = "panda_hand";
  c.payload_offset = Eigen::Vector3d(0.0, 0.01, 0.1);
  c.friction_model = FrictionModel::smooth;
  c.nu = VectorXd::Constant(7, 0.2);
  c.kappa = VectorXd::Constant(7, 0.4);
  Pair p = both(urdf, c);
  EXPECT_STREQ(p.fast.dynamics(), "serial_aba");
  EXPECT_EQ(p.fast.dynamics_reason(), "a serial chain of 7 revolute and prismatic joints");
  const double worst = worst_relative_error(p.fast, p.reference, 500, 2, 80.0);
  RecordProperty("worst_relative_error", sci(worst));
  EXPECT_LE(worst, 1e-9);
}

// Kinova's Jaco 2, a real URDF with continuous arm joints (1, 4 and 6): one angle each, no
// position limits, the serial path equal to pinocchio::aba as on the UR5.
TEST(SerialAba, KinovaWithContinuousJointsEqualsPinocchioAba) {
  const std::string urdf = robot_urdf(nc_test::kKinova);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig c;
  c.payload_mass = 0.5;
  Pair p = both(urdf, c);
  ASSERT_EQ(p.fast.n_joints(), 6);
  EXPECT_STREQ(p.fast.dynamics(), "serial_aba");
  const double inf = std::numeric_limits<double>::infinity();
  for (int j : {0, 3, 5}) {
    EXPECT_EQ(p.fast.position_lower_limit()[j], -inf) << p.fast.joint_names()[j];
    EXPECT_EQ(p.fast.position_upper_limit()[j], inf) << p.fast.joint_names()[j];
  }
  EXPECT_NEAR(p.fast.position_lower_limit()[1], 0.820304748437, 1e-12);  // a revolute one's
  EXPECT_EQ(p.fast.effort_limit(), (VectorXd(6) << 40, 80, 40, 20, 20, 20).finished());
  const double worst = worst_relative_error(p.fast, p.reference, 500, 3, 30.0);
  RecordProperty("worst_relative_error", sci(worst));
  EXPECT_LE(worst, 1e-9);
}

// With its fingers the Panda is a tree (both fingers hang from the hand): Pinocchio runs, and
// says why.
TEST(SerialAba, ATreeFallsBackToPinocchioAndSaysWhy) {
  const std::string urdf = robot_urdf(kPanda);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArm tree = RobotArm::from_urdf_file(urdf);
  ASSERT_EQ(tree.n_joints(), 9);
  EXPECT_STREQ(tree.dynamics(), "pinocchio");
  EXPECT_EQ(tree.dynamics_reason(),
            "joint 'panda_finger_joint2' hangs from joint 'panda_joint7', not from the joint "
            "before it ('panda_finger_joint1'): the model is a tree, not a serial chain");
  RobotArm reference = RobotArm::from_urdf_file(urdf, with_pinocchio({}));
  EXPECT_EQ(worst_relative_error(tree, reference, 20, 3, 50.0), 0.0);  // the same code
}

// A two-branch tree written as URDF text: the second branch hangs from the base.
TEST(SerialAba, ATreeFromTheBaseFallsBackToo) {
  const std::string body =
      "<inertial><mass value='1'/><origin xyz='0.1 0 0'/>"
      "<inertia ixx='0.01' ixy='0' ixz='0' iyy='0.02' iyz='0' izz='0.02'/></inertial>";
  const std::string urdf =
      "<robot name='fork'><link name='base'/>"
      "<link name='a'>" +
      body + "</link><link name='b'>" + body +
      "</link>"
      "<joint name='ja' type='revolute'><parent link='base'/><child link='a'/>"
      "<axis xyz='0 0 1'/><limit effort='10' velocity='1' lower='-1' upper='1'/></joint>"
      "<joint name='jb' type='revolute'><parent link='base'/><child link='b'/>"
      "<origin xyz='0 0.5 0'/><axis xyz='0 1 0'/>"
      "<limit effort='10' velocity='1' lower='-1' upper='1'/></joint></robot>";
  RobotArm tree = RobotArm::from_urdf_string(urdf, {});
  EXPECT_STREQ(tree.dynamics(), "pinocchio");
  EXPECT_NE(tree.dynamics_reason().find("hangs from the base"), std::string::npos)
      << tree.dynamics_reason();
}

TEST(SerialAba, TheDynamicsFieldIsValidated) {
  RobotArmConfig c;
  c.dynamics = static_cast<RobotDynamics>(7);
  try {
    c.validate();
    ADD_FAILURE() << "dynamics 7 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "RobotArmConfig.dynamics must be one of automatic, pinocchio, got 7");
  }
  try {
    RobotArm::from_urdf_file(NEUROCORE_TWO_LINK_URDF, c);
    ADD_FAILURE() << "dynamics 7 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("RobotArmConfig.dynamics"), std::string::npos);
  }
}

// A random serial chain as URDF text: n movable joints (revolute or prismatic, random axes,
// a few along ±x, ±y, ±z), random origins (xyz and rpy), random bodies (mass, centre of mass,
// rotated principal inertias that satisfy the triangle inequality), a fixed joint now and then
// (its child's body merged by Pinocchio into the joint before it) and one extra joint `locked`
// (held at 0 by RobotArmConfig::locked_joints, its body merged too).
struct RandomChain {
  std::string urdf;
  std::string locked;
  int movable = 0;
};

RandomChain random_chain(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 1);
  std::uniform_int_distribution<int> pick(0, 9);
  const auto num = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  const auto vec = [&](double a, double b, double c) {
    return num(a) + " " + num(b) + " " + num(c);
  };
  const auto body = [&](const std::string& name) {
    // principal moments a, b, c with each <= the sum of the others, then rotated
    const double a = pos(rng), b = pos(rng), c = 0.5 * (a + b) * (0.2 + 0.8 * pos(rng));
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const Eigen::Matrix3d I = R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose() * 0.1;
    return "<link name='" + name + "'><inertial><mass value='" + num(0.2 + 4 * pos(rng)) +
           "'/><origin xyz='" + vec(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)) + "' rpy='" +
           vec(u(rng), u(rng), u(rng)) + "'/><inertia ixx='" + num(I(0, 0)) + "' ixy='" +
           num(I(0, 1)) + "' ixz='" + num(I(0, 2)) + "' iyy='" + num(I(1, 1)) + "' iyz='" +
           num(I(1, 2)) + "' izz='" + num(I(2, 2)) + "'/></inertial></link>";
  };
  RandomChain out;
  std::string xml = "<robot name='random_chain'><link name='l0'/>";
  const int locked_at = std::uniform_int_distribution<int>(1, n + 1)(rng);
  int link = 0;
  for (int j = 1; j <= n + 1; ++j) {
    const std::string parent = "l" + std::to_string(link), child = "l" + std::to_string(++link);
    const std::string name = "j" + std::to_string(j);
    if (j == locked_at) out.locked = name;
    const bool prismatic = pick(rng) < 3;
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    const int aligned = pick(rng);
    if (aligned < 6) axis = (aligned % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(aligned / 2);
    axis.normalize();
    xml += body(child) + "<joint name='" + name + "' type='" +
           (prismatic ? "prismatic" : "revolute") + "'><parent link='" + parent +
           "'/><child link='" + child + "'/><origin xyz='" +
           vec(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)) + "' rpy='" +
           vec(3 * u(rng), 3 * u(rng), 3 * u(rng)) + "'/><axis xyz='" +
           vec(axis.x(), axis.y(), axis.z()) +
           "'/><limit effort='100' velocity='10' lower='-10' upper='10'/></joint>";
    if (pick(rng) < 3) {  // a fixed joint and its link after this one
      const std::string fixed_parent = child, fixed_child = "l" + std::to_string(++link);
      xml += body(fixed_child) + "<joint name='f" + std::to_string(j) +
             "' type='fixed'><parent link='" + fixed_parent + "'/><child link='" + fixed_child +
             "'/><origin xyz='" + vec(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)) + "' rpy='" +
             vec(u(rng), u(rng), u(rng)) + "'/></joint>";
    }
  }
  out.urdf = xml + "</robot>";
  out.movable = n;
  return out;
}

TEST(SerialAba, RandomSerialChainsEqualPinocchioAba) {
  std::mt19937 rng(2024);
  int chains = 0;
  double worst_of_all = 0;
  for (int n = 1; n <= 12; ++n) {
    for (int repeat = 0; repeat < 4; ++repeat) {
      const RandomChain chain = random_chain(rng, n);
      RobotArmConfig c;
      c.locked_joints = {chain.locked};
      c.payload_mass = 0.5 + repeat;  // on the last link
      c.payload_offset = Eigen::Vector3d(0.1, -0.2, 0.05 * repeat);
      c.nu = VectorXd::Constant(n, 0.1);
      c.kappa = VectorXd::Constant(n, 0.2);
      RobotArm fast = RobotArm::from_urdf_string(chain.urdf, c);
      RobotArm reference = RobotArm::from_urdf_string(chain.urdf, with_pinocchio(c));
      ASSERT_EQ(fast.n_joints(), n);
      ASSERT_STREQ(fast.dynamics(), "serial_aba") << fast.dynamics_reason();
      const double worst = worst_relative_error(fast, reference, 100, 17 * n + repeat, 20.0);
      EXPECT_LE(worst, 1e-9) << "n = " << n << ", chain " << repeat << ":\n" << chain.urdf;
      worst_of_all = std::max(worst_of_all, worst);
      ++chains;
    }
  }
  EXPECT_EQ(chains, 48);
  RecordProperty("worst_relative_error", sci(worst_of_all));
}

double worst_difference(const std::vector<double>& x, const std::vector<double>& y) {
  double w = 0;
  for (std::size_t i = 0; i < x.size(); ++i) w = std::max(w, std::abs(x[i] - y[i]));
  return w;
}

struct LoopSetup {
  RobotArmConfig robot;
  SimConfigT<Dynamic> sim{6};
  SinusoidReferenceT<Dynamic> ref{VectorXd::Constant(6, 0.3), VectorXd::LinSpaced(6, 0.5, 1.5),
                                  VectorXd::Zero(6), VectorXd::Zero(6)};
  LoopSetup() {
    robot.nu = VectorXd::Constant(6, 0.4);
    robot.kappa = VectorXd::Constant(6, 0.8);
    robot.friction_model = FrictionModel::smooth;
    robot.payload_mass = 1.0;
    sim.duration = 1.0;
    sim.log_every = 1;
  }
};

// A PD loop on the UR5 for 1 s at 10 kHz (a continuous, damped loop: rounding differences stay
// rounding), once on each path: the trajectories agree to 1e-12 rad.
TEST(SerialAba, UR5PDClosedLoopEqualsThePinocchioRun) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  const LoopSetup s;
  Pair p = both(urdf, s.robot);
  PDConfigT<Dynamic> pd(6);
  pd.kp = 400;
  pd.kd = 40;
  PDControllerT<Dynamic> c1{pd}, c2{pd};
  const SimLog a = simulate(s.sim, p.fast, c1, s.ref);
  const SimLog b = simulate(s.sim, p.reference, c2, s.ref);
  ASSERT_FALSE(a.diverged || b.diverged);
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_GT(worst_difference(b.q, std::vector<double>(b.q.size(), 0.0)), 0.1);  // it moved
  EXPECT_LE(worst_difference(a.q, b.q), 1e-12) << worst_difference(a.q, b.q);
  EXPECT_LE(worst_difference(a.qd, b.qd), 1e-11) << worst_difference(a.qd, b.qd);
  EXPECT_LE(worst_difference(a.tau, b.tau), 1e-9) << worst_difference(a.tau, b.tau);
}

// The hybrid controller on the UR5 (the benchmark's loop) amplifies any last-bit difference
// about tenfold every 15 ticks at first (its sliding-mode term at 10 kHz), so the two paths
// cannot agree to rounding over a second: the bound is what the Pinocchio run itself does when
// its start moves by 1e-15 rad. Over the first 5 ms they agree to 1e-12.
TEST(SerialAba, UR5HybridClosedLoopDiffersNoMoreThanALastBitChange) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  LoopSetup s;
  Pair p = both(urdf, s.robot);
  const auto run = [&](RobotArm& arm, const SimConfigT<Dynamic>& sim) {
    HybridControllerT<Dynamic> hybrid{HybridConfigT<Dynamic>(6)};
    return simulate(sim, arm, hybrid, s.ref);
  };
  const SimLog a = run(p.fast, s.sim), b = run(p.reference, s.sim);
  SimConfigT<Dynamic> moved = s.sim;
  moved.q0[0] += 1e-15;
  const SimLog c = run(p.reference, moved);
  ASSERT_FALSE(a.diverged || b.diverged || c.diverged);
  const double paths = worst_difference(a.q, b.q), last_bit = worst_difference(c.q, b.q);
  RecordProperty("paths", sci(paths));
  RecordProperty("last_bit", sci(last_bit));
  EXPECT_GT(last_bit, 1e-9);  // the loop's own sensitivity, which the next bound rests on
  EXPECT_LE(paths, 30 * last_bit) << paths << " vs " << last_bit;
  EXPECT_LE(paths, 1e-3);
  const std::size_t first = 6 * 50;  // 5 ms
  EXPECT_LE(
      worst_difference({a.q.begin(), a.q.begin() + first}, {b.q.begin(), b.q.begin() + first}),
      1e-12);
}

// step() on the serial path, for each storage it picks (2, 6, 7 joints fixed-size, others
// Dynamic), allocates nothing: 10^4 steps of each integrator, faults injected.
void expect_serial_steps_allocate_nothing(RobotArm& robot) {
  ASSERT_STREQ(robot.dynamics(), "serial_aba");
  const int n = robot.n_joints();
  ArmStateT<Dynamic> x{VectorXd::Constant(n, 0.1), VectorXd::Constant(n, 0.5)}, y = x;
  VectorXd tau = VectorXd::Zero(n);
  const VectorXd nan_tau = VectorXd::Constant(n, std::nan("")), short_tau = VectorXd::Zero(n + 1);
  int faults = 0;
  CountAllocations counting;
  for (int k = 0; k < 10000; ++k) {
    tau.setConstant(std::sin(1e-3 * k));
    faults += is_fault(robot.step(x, tau, 1e-4));
    faults += is_fault(robot.step(y, tau, 1e-4, Integrator::semi_implicit_euler));
    if (k % 1000 == 0) {
      faults += is_fault(robot.step(x, nan_tau, 1e-4));
      faults += is_fault(robot.step(x, short_tau, 1e-4));
    }
  }
  const AllocCounts counts = counting.stop();
  EXPECT_EQ(counts.total(), 0) << counts.operator_new << " operator new, " << counts.c_alloc
                               << " C allocs";
  EXPECT_EQ(faults, 2 * 10);
  EXPECT_TRUE(x.q.allFinite() && y.q.allFinite());
}

TEST(SerialAbaRealTime, StepAllocatesNothing) {
  RobotArm two_link = RobotArm::from_urdf_file(NEUROCORE_TWO_LINK_URDF);
  expect_serial_steps_allocate_nothing(two_link);
  std::mt19937 rng(5);
  for (int n : {3, 9}) {
    const RandomChain chain = random_chain(rng, n);
    RobotArmConfig c;
    c.locked_joints = {chain.locked};
    RobotArm robot = RobotArm::from_urdf_string(chain.urdf, c);
    expect_serial_steps_allocate_nothing(robot);
  }
  const std::string ur5 = robot_urdf(kUr5), panda = robot_urdf(kPanda);
  if (ur5.empty() || panda.empty()) GTEST_SKIP() << "example-robot-data not found";
  RobotArm u = RobotArm::from_urdf_file(ur5);
  expect_serial_steps_allocate_nothing(u);
  RobotArmConfig c;
  c.locked_joints = kPandaFingers;
  RobotArm p = RobotArm::from_urdf_file(panda, c);
  expect_serial_steps_allocate_nothing(p);
}

// A copy has its own workspace: stepping it leaves the original's results unchanged.
TEST(SerialAba, CopiesKeepThePathAndStepIndependently) {
  RobotArm a = RobotArm::from_urdf_file(NEUROCORE_TWO_LINK_URDF);
  RobotArm b = a;
  EXPECT_STREQ(b.dynamics(), "serial_aba");
  EXPECT_EQ(b.dynamics_reason(), a.dynamics_reason());
  const VectorXd q = VectorXd::Constant(2, 0.3), qd = VectorXd::Constant(2, -0.2),
                 tau = VectorXd::Constant(2, 1.5);
  const VectorXd before = a.forward_dynamics(q, qd, tau);
  b.forward_dynamics(-q, 3 * qd, -tau);
  EXPECT_EQ(a.forward_dynamics(q, qd, tau), before);
  RobotArm r = RobotArm::from_urdf_file(NEUROCORE_TWO_LINK_URDF, with_pinocchio({}));
  RobotArm r2 = r;
  EXPECT_STREQ(r2.dynamics(), "pinocchio");
}

}  // namespace
