// RobotArm (URDF robots through Pinocchio): the shipped two-link URDF reproduces TwoLinkArm,
// step() is noexcept and allocation-free, and bad configs or inputs are refused cleanly.
//
// Its own program (built only with Pinocchio), so it holds its own definition of the counting
// allocators.
#define NEUROCORE_ALLOC_COUNTER_DEFINE
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "alloc_counter.hpp"
#include "neurocore/robot_arm.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/two_link_arm.hpp"
#include "robot_urdfs.hpp"
#include "six_joint_urdf_arm.hpp"  // examples/
#include "test_plants.hpp"

namespace unevaluated {
template <class T>
T& ref() noexcept;
}  // namespace unevaluated

namespace {

using namespace neurocore;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using nc_test::AllocCounts;
using nc_test::CountAllocations;
using unevaluated::ref;

static_assert(noexcept(ref<RobotArm>().step(ref<ArmStateT<Dynamic>>(), ref<const VectorXd>(),
                                            0.0)));
static_assert(noexcept(ref<RobotArm>().step(ref<ArmStateT<Dynamic>>(), ref<const VectorXd>(), 0.0,
                                            Integrator::semi_implicit_euler)));

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kTwoLink = NEUROCORE_TWO_LINK_URDF;

RobotArmConfig paper_friction() {
  RobotArmConfig c;
  c.nu = VectorXd::Constant(2, 0.4);
  c.kappa = VectorXd::Constant(2, 0.8);
  return c;
}

VectorXd dyn(const Vector2& v) {
  return VectorXd(v);
}

using nc_test::kPanda;
using nc_test::kUr5;
using nc_test::robot_urdf;

// M, V q', G, F, forward and inverse dynamics of the URDF arm against TwoLinkArm at random
// states.
void expect_matches_two_link_arm(RobotArm& robot, const TwoLinkArm& arm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-5, 5), torque(-30, 30);
  for (int k = 0; k < 200; ++k) {
    const Vector2 q(angle(rng), angle(rng)), qd(speed(rng), speed(rng)),
        tau(torque(rng), torque(rng)), qdd(speed(rng), speed(rng));
    const VectorXd Q = dyn(q), QD = dyn(qd);
    EXPECT_LE((robot.mass_matrix(Q) - MatrixXd(arm.mass_matrix(q))).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((robot.coriolis_times_qd(Q, QD) - dyn(arm.coriolis_matrix(q, qd) * qd))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
    EXPECT_LE((robot.gravity(Q) - dyn(arm.gravity(q))).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((robot.friction(QD) - dyn(arm.friction(qd))).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((robot.forward_dynamics(Q, QD, dyn(tau)) - dyn(arm.forward_dynamics(q, qd, tau)))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
    EXPECT_LE((robot.inverse_dynamics(Q, QD, dyn(qdd)) - dyn(arm.inverse_dynamics(q, qd, qdd)))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
  }
}

TEST(RobotArm, TwoLinkUrdfIsTwoLinkArm) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  EXPECT_EQ(robot.n_joints(), 2);
  EXPECT_EQ(robot.joint_names(), (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(robot.name(), "two_link_arm");
  expect_matches_two_link_arm(robot, TwoLinkArm{});
}

TEST(RobotArm, TwoLinkUrdfWithPayloadIsTwoLinkArmWithLoad) {
  ArmParams p;
  p.m_load = 0.7;
  const TwoLinkArm arm(p);
  RobotArmConfig at_tip = paper_friction();  // the tip frame of the URDF
  at_tip.payload_mass = 0.7;
  at_tip.payload_frame = "tip";
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, at_tip);
  expect_matches_two_link_arm(robot, arm);

  RobotArmConfig offset = paper_friction();  // the default frame, link2, at its far end
  offset.payload_mass = 0.7;
  offset.payload_offset = Eigen::Vector3d(1.0, 0.0, 0.0);
  RobotArm robot2 = RobotArm::from_urdf_file(kTwoLink, offset);
  expect_matches_two_link_arm(robot2, arm);
}

TEST(RobotArm, SmoothFrictionMatchesToo) {
  ArmParams p;
  p.friction_model = FrictionModel::smooth;
  p.friction_epsilon = 0.05;
  RobotArmConfig c = paper_friction();
  c.friction_model = FrictionModel::smooth;
  c.friction_epsilon = 0.05;
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, c);
  expect_matches_two_link_arm(robot, TwoLinkArm(p));
}

// The paper's PD loop for 20 s at 10 kHz through simulate(): the URDF arm in the generic loop
// (simulate<Dynamic> over PlantT) against TwoLinkArm in the paper's, every tick logged.
void expect_same_pd_run(RobotArm& robot, const TwoLinkArm& arm, Integrator method) {
  SimConfig c;  // the paper's: 20 s at 1e-4 s from q = (0, 0), q' = (3.14, 0.6)
  c.integrator = method;
  PDController pd;
  const SimLog a = simulate(c, arm, pd, SinusoidReference::paper());
  SimConfigT<Dynamic> d(2);
  d.integrator = method;
  d.q0 = dyn(c.q0);
  d.qd0 = dyn(c.qd0);
  PDControllerT<Dynamic> pd_dyn{PDConfigT<Dynamic>(2)};
  const SimLog b = simulate(d, robot, pd_dyn, SinusoidReferenceT<Dynamic>::paper());
  ASSERT_EQ(a.ticks, 200000);
  ASSERT_EQ(b.ticks, a.ticks);
  ASSERT_EQ(b.samples, a.samples);
  EXPECT_FALSE(a.diverged || b.diverged);
  double worst = 0, worst_qd = 0;
  for (std::size_t i = 0; i < a.q.size(); ++i) {
    worst = std::max(worst, std::abs(a.q[i] - b.q[i]));
    worst_qd = std::max(worst_qd, std::abs(a.qd[i] - b.qd[i]));
  }
  EXPECT_LE(worst, 1e-8);
  EXPECT_LE(worst_qd, 1e-8);
  EXPECT_GT(*std::max_element(a.q.begin(), a.q.end()), 0.5);  // the arm moved
  std::cout << "max |q_robot - q_two_link| over 20 s: " << worst << ", q': " << worst_qd << "\n";
}

TEST(RobotArm, PDRunMatchesTwoLinkArm) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  expect_same_pd_run(robot, TwoLinkArm{}, Integrator::rk4);
}

TEST(RobotArm, PDRunMatchesTwoLinkArmSemiImplicitEuler) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  expect_same_pd_run(robot, TwoLinkArm{}, Integrator::semi_implicit_euler);
}

TEST(RobotArm, PDRunWithPayloadMatchesTwoLinkArmWithLoad) {
  ArmParams p;
  p.m_load = 0.5;
  RobotArmConfig c = paper_friction();
  c.payload_mass = 0.5;
  c.payload_frame = "tip";
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, c);
  expect_same_pd_run(robot, TwoLinkArm(p), Integrator::rk4);
}

TEST(RobotArm, UrdfTextEqualsUrdfFile) {
  std::ifstream in(kTwoLink);
  std::stringstream text;
  text << in.rdbuf();
  RobotArm a = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  RobotArm b = RobotArm::from_urdf_string(text.str(), paper_friction());
  const VectorXd q = dyn(Vector2(0.3, -1.1)), qd = dyn(Vector2(0.5, 2.0));
  EXPECT_EQ(a.mass_matrix(q), b.mass_matrix(q));
  EXPECT_EQ(a.forward_dynamics(q, qd, qd), b.forward_dynamics(q, qd, qd));
}

TEST(RobotArm, LimitsComeFromTheUrdf) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink);
  EXPECT_EQ(robot.position_lower_limit(), VectorXd::Constant(2, -M_PI));
  EXPECT_EQ(robot.position_upper_limit(), VectorXd::Constant(2, M_PI));
  EXPECT_EQ(robot.velocity_limit(), VectorXd::Constant(2, 20.0));
  EXPECT_EQ(robot.effort_limit(), VectorXd::Constant(2, 100.0));
  // friction defaults to zero
  EXPECT_EQ(robot.config().nu, VectorXd::Zero(2));
  EXPECT_EQ(robot.config().kappa, VectorXd::Zero(2));
}

TEST(RobotArm, CopiesStepIndependently) {
  RobotArm a = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  RobotArm b = a;
  ArmStateT<Dynamic> x{dyn(Vector2(0.1, 0.2)), dyn(Vector2(1.0, -1.0))}, y = x;
  const VectorXd tau = dyn(Vector2(1.0, 2.0));
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(a.step(x, tau, 1e-3), Status::ok);
    ASSERT_EQ(b.step(y, tau, 1e-3), Status::ok);
  }
  EXPECT_EQ(x.q, y.q);
  RobotArm c = std::move(b);
  EXPECT_EQ(c.n_joints(), 2);
}

// Copies share the immutable Pinocchio model (no deep copy per run) and each has its own Data:
// interleaved steps of two copies from different states give each copy's own trajectory,
// bit for bit the one a lone arm computes.
TEST(RobotArm, CopiesShareTheModelAndStepIndependently) {
  const RobotArm original = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  RobotArm a = original, b = original, c = original;
  EXPECT_NE(original.shared_model(), nullptr);
  EXPECT_EQ(a.shared_model(), original.shared_model());
  EXPECT_EQ(b.shared_model(), original.shared_model());
  RobotArm assigned = RobotArm::from_urdf_string(
      std::string(std::istreambuf_iterator<char>(std::ifstream(kTwoLink).rdbuf()), {}));
  EXPECT_NE(assigned.shared_model(), original.shared_model());  // built from another parse
  assigned = a;
  EXPECT_EQ(assigned.shared_model(), original.shared_model());
  const ArmStateT<Dynamic> start_a{dyn(Vector2(0.1, 0.2)), dyn(Vector2(1.0, -1.0))};
  const ArmStateT<Dynamic> start_b{dyn(Vector2(-1.0, 2.0)), dyn(Vector2(0.0, 3.0))};
  ArmStateT<Dynamic> xa = start_a, xb = start_b, lone_a = start_a, lone_b = start_b;
  const VectorXd tau = dyn(Vector2(1.0, 2.0));
  for (int k = 0; k < 100; ++k) {  // a and b interleaved: a shared Data would mix them
    ASSERT_EQ(a.step(xa, tau, 1e-3), Status::ok);
    ASSERT_EQ(b.step(xb, tau, 1e-3), Status::ok);
  }
  for (int k = 0; k < 100; ++k) ASSERT_EQ(c.step(lone_a, tau, 1e-3), Status::ok);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(assigned.step(lone_b, tau, 1e-3), Status::ok);
  EXPECT_EQ(xa.q, lone_a.q);
  EXPECT_EQ(xa.qd, lone_a.qd);
  EXPECT_EQ(xb.q, lone_b.q);
  EXPECT_EQ(xb.qd, lone_b.qd);
  EXPECT_NE(xa.q, xb.q);
}

TEST(RobotArm, StepRefusesBadInputAndKeepsTheState) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  const ArmStateT<Dynamic> start{dyn(Vector2(0.1, 0.2)), dyn(Vector2(1.0, -1.0))};
  const VectorXd tau = dyn(Vector2(1.0, 2.0));
  ArmStateT<Dynamic> x = start;
  EXPECT_EQ(robot.step(x, VectorXd::Zero(3), 1e-3), Status::plant_fault);
  EXPECT_EQ(robot.step(x, VectorXd(), 1e-3), Status::plant_fault);
  EXPECT_EQ(robot.step(x, dyn(Vector2(kNaN, 0.0)), 1e-3), Status::plant_fault);
  EXPECT_EQ(robot.step(x, tau, 0.0), Status::plant_fault);
  EXPECT_EQ(robot.step(x, tau, -1e-3), Status::plant_fault);
  EXPECT_EQ(robot.step(x, tau, kNaN), Status::plant_fault);
  EXPECT_EQ(robot.step(x, tau, 1e-3, Integrator::semi_implicit_euler), Status::ok);
  x = start;
  ArmStateT<Dynamic> wrong{VectorXd::Zero(3), VectorXd::Zero(2)};
  EXPECT_EQ(robot.step(wrong, tau, 1e-3), Status::plant_fault);
  EXPECT_EQ(wrong.q.size(), 3);
  wrong = ArmStateT<Dynamic>{VectorXd::Zero(2), VectorXd::Zero(1)};
  EXPECT_EQ(robot.step(wrong, tau, 1e-3), Status::plant_fault);
  EXPECT_EQ(x.q, start.q);
  EXPECT_EQ(x.qd, start.qd);
  // the configuration-time calls throw instead
  EXPECT_THROW(robot.mass_matrix(VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(robot.forward_dynamics(start.q, start.qd, VectorXd::Zero(1)), std::invalid_argument);
  EXPECT_THROW(robot.gravity(VectorXd()), std::invalid_argument);
}

// ConfigError's message, or "" when nothing was thrown.
std::string config_error(const std::string& urdf, const RobotArmConfig& c) {
  try {
    RobotArm::from_urdf_file(urdf, c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotArm, BadConfigsNameTheFieldAndValue) {
  RobotArmConfig c;
  c.nu = VectorXd::Constant(3, 0.1);
  EXPECT_EQ(config_error(kTwoLink, c).rfind("RobotArmConfig.nu: expected 2 values", 0), 0u)
      << config_error(kTwoLink, c);
  EXPECT_NE(config_error(kTwoLink, c).find("got 3"), std::string::npos);
  c = {};
  c.kappa = VectorXd::Constant(2, -0.1);
  EXPECT_NE(config_error(kTwoLink, c).find("RobotArmConfig.kappa must be non-negative"),
            std::string::npos);
  c = {};
  c.friction_epsilon = 0;
  EXPECT_NE(config_error(kTwoLink, c).find("RobotArmConfig.friction_epsilon"), std::string::npos);
  c = {};
  c.payload_mass = -1;
  EXPECT_NE(config_error(kTwoLink, c).find("RobotArmConfig.payload_mass"), std::string::npos);
  c = {};
  c.payload_offset = Eigen::Vector3d(kNaN, 0, 0);
  EXPECT_NE(config_error(kTwoLink, c).find("RobotArmConfig.payload_offset"), std::string::npos);
  c = {};
  c.payload_mass = 1;
  c.payload_frame = "no_such_link";
  const std::string frame = config_error(kTwoLink, c);
  EXPECT_NE(frame.find("RobotArmConfig.payload_frame"), std::string::npos) << frame;
  EXPECT_NE(frame.find("'no_such_link'"), std::string::npos) << frame;
  EXPECT_NE(frame.find("tip"), std::string::npos) << frame;  // lists the frames there are
  c.payload_frame = "base_link";
  EXPECT_NE(config_error(kTwoLink, c).find("fixed to the base"), std::string::npos);
  c = {};
  c.locked_joints = {"joint3"};
  const std::string locked = config_error(kTwoLink, c);
  EXPECT_NE(locked.find("RobotArmConfig.locked_joints"), std::string::npos) << locked;
  EXPECT_NE(locked.find("'joint3'"), std::string::npos) << locked;
  c.locked_joints = {"joint1", "joint1"};
  EXPECT_NE(config_error(kTwoLink, c).find("twice"), std::string::npos);
  c.locked_joints = {"joint1", "joint2"};
  EXPECT_NE(config_error(kTwoLink, c).find("no movable joint"), std::string::npos);
  // locking one joint leaves a one-joint arm
  c.locked_joints = {"joint1"};
  EXPECT_EQ(RobotArm::from_urdf_file(kTwoLink, c).joint_names(),
            std::vector<std::string>{"joint2"});

  EXPECT_NE(config_error("/no/such/file.urdf", {}).find("cannot open"), std::string::npos);
  EXPECT_THROW(RobotArm::from_urdf_string("<robot name='x'><link name='a'/>", {}), ConfigError);
  // planar and floating joints have more than one coordinate: refused, naming the joint
  for (const char* type : {"planar", "floating"}) {
    const std::string xml =
        std::string(
            "<robot name='c'><link name='a'/><link name='b'><inertial><mass value='1'/>"
            "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
            "<joint name='slider' type='") +
        type + "'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint></robot>";
    try {
      RobotArm::from_urdf_string(xml, {});
      ADD_FAILURE() << "a " << type << " joint was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("joint 'slider'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("lock it with RobotArmConfig.locked_joints"),
                std::string::npos)
          << e.what();
    }
  }
}

// A chain of three links: `first` and `second` are the types of its first two joints (about z
// and about an unaligned axis), the third is revolute about y with limits ±1. `limit` is the
// first joint's <limit>, "" for none.
std::string three_joints(const std::string& first, const std::string& second,
                         const std::string& limit) {
  const std::string body =
      "<inertial><origin xyz='0.1 0.02 -0.2' rpy='0.1 0.2 0.3'/><mass value='1.5'/>"
      "<inertia ixx='0.03' ixy='0.001' ixz='0' iyy='0.025' iyz='0.002' izz='0.012'/></inertial>";
  return "<robot name='wrist'><link name='base'/><link name='l1'>" + body +
         "</link><link name='l2'>" + body + "</link><link name='l3'>" + body +
         "</link><joint name='j1' type='" + first +
         "'><parent link='base'/><child link='l1'/><origin xyz='0 0 0.3'/><axis xyz='0 0 1'/>" +
         limit + "</joint><joint name='j2' type='" + second +
         "'><parent link='l1'/><child link='l2'/><origin xyz='0 0.1 0.4' rpy='0.3 0 0'/>"
         "<axis xyz='0.6 0.8 0'/><limit lower='-2' upper='2' effort='7' velocity='3'/></joint>"
         "<joint name='j3' type='revolute'><parent link='l2'/><child link='l3'/>"
         "<origin xyz='0.2 0 0.1'/><axis xyz='0 1 0'/>"
         "<limit lower='-1' upper='1' effort='5' velocity='4'/></joint></robot>";
}

// A continuous joint is a revolute joint without position limits: one angle per joint, ±inf
// limits, the <limit>'s velocity and effort (inf without one), and the dynamics of the same
// chain with revolute joints (the same rotation about the same axis, so the same operations:
// equal to the last bit), on both forward-dynamics paths, at angles of several turns.
TEST(RobotArm, ContinuousJointsAreRevoluteJointsWithoutPositionLimits) {
  const double inf = std::numeric_limits<double>::infinity();
  RobotArm arm = RobotArm::from_urdf_string(
      three_joints("continuous", "continuous", "<limit effort='9' velocity='2'/>"));
  ASSERT_EQ(arm.n_joints(), 3);
  EXPECT_EQ(arm.joint_names(), (std::vector<std::string>{"j1", "j2", "j3"}));
  EXPECT_EQ(arm.position_lower_limit(), Eigen::Vector3d(-inf, -inf, -1));
  EXPECT_EQ(arm.position_upper_limit(), Eigen::Vector3d(inf, inf, 1));
  EXPECT_EQ(arm.velocity_limit(), Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(arm.effort_limit(), Eigen::Vector3d(9, 7, 5));
  RobotArm no_limit = RobotArm::from_urdf_string(three_joints("continuous", "revolute", ""));
  EXPECT_EQ(no_limit.velocity_limit()[0], inf);  // Pinocchio's default, as for its own
  EXPECT_EQ(no_limit.effort_limit()[0], inf);
  EXPECT_STREQ(arm.dynamics(), "serial_aba");

  RobotArm revolute = RobotArm::from_urdf_string(three_joints(
      "revolute", "revolute", "<limit lower='-3' upper='3' effort='9' velocity='2'/>"));
  RobotArmConfig reference;
  reference.dynamics = RobotDynamics::pinocchio;
  RobotArm continuous_pinocchio = RobotArm::from_urdf_string(
      three_joints("continuous", "continuous", "<limit effort='9' velocity='2'/>"), reference);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-20, 20), speed(-5, 5), torque(-10, 10);
  for (int k = 0; k < 100; ++k) {
    const VectorXd q = Eigen::Vector3d(angle(rng), angle(rng), angle(rng)),
                   qd = Eigen::Vector3d(speed(rng), speed(rng), speed(rng)),
                   tau = Eigen::Vector3d(torque(rng), torque(rng), torque(rng));
    const VectorXd qdd = arm.forward_dynamics(q, qd, tau);
    EXPECT_EQ(qdd, revolute.forward_dynamics(q, qd, tau)) << "at q = " << q.transpose();
    EXPECT_EQ(arm.mass_matrix(q), revolute.mass_matrix(q));
    EXPECT_EQ(arm.inverse_dynamics(q, qd, qdd), revolute.inverse_dynamics(q, qd, qdd));
    // the serial path against pinocchio::aba, to rounding (test_robot_arm_serial_aba.cpp's bound)
    const VectorXd ref_qdd = continuous_pinocchio.forward_dynamics(q, qd, tau);
    EXPECT_LE((qdd - ref_qdd).cwiseAbs().maxCoeff(),
              1e-9 * std::max(1.0, ref_qdd.cwiseAbs().maxCoeff()));
  }
  // a continuous joint locked is held at 0 like any other
  RobotArmConfig locked;
  locked.locked_joints = {"j1"};
  EXPECT_EQ(
      RobotArm::from_urdf_string(three_joints("continuous", "revolute", ""), locked).joint_names(),
      (std::vector<std::string>{"j2", "j3"}));
}

// 10^4 steps of each integrator, with a fault injected now and then, allocate nothing.
void expect_steps_allocate_nothing(RobotArm& robot) {
  const int n = robot.n_joints();
  ArmStateT<Dynamic> x{VectorXd::Constant(n, 0.1), VectorXd::Constant(n, 0.5)}, y = x;
  VectorXd tau = VectorXd::Zero(n);
  const VectorXd nan_tau = VectorXd::Constant(n, kNaN), short_tau = VectorXd::Zero(n - 1);
  int faults = 0;
  CountAllocations c;
  for (int k = 0; k < 10000; ++k) {
    tau.setConstant(std::sin(1e-3 * k));
    faults += is_fault(robot.step(x, tau, 1e-4));
    faults += is_fault(robot.step(y, tau, 1e-4, Integrator::semi_implicit_euler));
    if (k % 1000 == 0) {
      faults += is_fault(robot.step(x, nan_tau, 1e-4));
      faults += is_fault(robot.step(x, short_tau, 1e-4));
      faults += is_fault(robot.step(x, tau, kNaN));
    }
  }
  const AllocCounts counts = c.stop();
  EXPECT_EQ(counts.total(), 0) << counts.operator_new << " operator new, " << counts.c_alloc
                               << " C allocs";
  EXPECT_EQ(faults, 3 * 10);  // only the injected faults
  EXPECT_TRUE(x.q.allFinite() && y.q.allFinite());
}

TEST(RobotArmRealTime, TwoLinkStepAllocatesNothing) {
  RobotArm robot = RobotArm::from_urdf_file(kTwoLink, paper_friction());
  expect_steps_allocate_nothing(robot);
}

TEST(RobotArmRealTime, UR5StepAllocatesNothing) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig c;
  c.nu = VectorXd::Constant(6, 0.5);
  c.kappa = VectorXd::Constant(6, 0.2);
  c.payload_mass = 1.0;
  RobotArm robot = RobotArm::from_urdf_file(urdf, c);
  EXPECT_EQ(robot.n_joints(), 6);
  expect_steps_allocate_nothing(robot);
}

// The closed loop of simulate() on the UR5: the hybrid controller for six Dynamic joints,
// every tick after the first counted, none allocates (RobotArm's workspace, the loop's).
TEST(RobotArmRealTime, UR5ClosedLoopTicksAllocateNothing) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig rc;
  rc.nu = VectorXd::Constant(6, 0.5);
  rc.kappa = VectorXd::Constant(6, 0.2);
  RobotArm robot = RobotArm::from_urdf_file(urdf, rc);
  SimConfigT<Dynamic> c(6);
  c.duration = 0.2;
  c.log_every = 2;
  c.noise_std_q.setConstant(1e-4);
  c.disturbance.random_std.setConstant(0.1);
  HybridControllerT<Dynamic> hybrid{HybridConfigT<Dynamic>(6)};
  const SinusoidReferenceT<Dynamic> ref(VectorXd::Constant(6, 0.3), VectorXd::Constant(6, 1.0),
                                        VectorXd::Zero(6), VectorXd::Zero(6));
  nc_test::CountingPlant<Dynamic> counted(robot, c.steps());
  const SimLog log = simulate(c, counted, hybrid, ref);
  EXPECT_EQ(counted.calls(), c.steps());
  EXPECT_FALSE(log.diverged);
  EXPECT_EQ(counted.counts().total(), 0) << counted.counts().operator_new << " operator new, "
                                         << counted.counts().c_alloc << " C allocs";
}

// examples/rt_hybrid_6dof.cpp's cycle: the fixed-size HybridControllerT<6> on the UR5 through
// the example's SixJointUrdfArm adapter, whose steps are RobotArm::step's to the bit and, with
// the controller's, allocate nothing.
TEST(RobotArmRealTime, SixJointUrdfArmIsRobotArmStepAndAllocatesNothing) {
  const std::string urdf = robot_urdf(kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  SixJointUrdfArm plant(urdf);
  RobotArm robot = RobotArm::from_urdf_file(urdf, SixJointUrdfArm::config());
  EXPECT_EQ(plant.joints(), 6);
  EXPECT_EQ(plant.name(), robot.name());
  HybridControllerT<6> controller;
  const SinusoidReferenceT<6> reference(Vector<6>::Constant(0.3), Vector<6>::LinSpaced(6, 0.5, 1.5),
                                        Vector<6>::Zero(), Vector<6>::Zero());
  ArmStateT<6> x;
  ReferenceSampleT<6> r;
  ControlOutputT<6> u;
  ArmStateT<Dynamic> y{VectorXd::Zero(6), VectorXd::Zero(6)};
  VectorXd tau = VectorXd::Zero(6);
  int faults = 0, mismatches = 0;
  CountAllocations c;
  for (int k = 0; k < 5000; ++k) {
    reference.sample_into(1e-4 * k, r);
    controller.step_into(x.q, x.qd, r, 1e-4, u);
    const Integrator method = k % 2 ? Integrator::rk4 : Integrator::semi_implicit_euler;
    tau = u.tau;
    const Status expected = robot.step(y, tau, 1e-4, method);  // the same step on RobotArm
    const Status got = plant.step(x, u.tau, 1e-4, method);
    faults += is_fault(got);
    for (int i = 0; i < 6; ++i) mismatches += x.q[i] != y.q[i] || x.qd[i] != y.qd[i];
    mismatches += got != expected;
  }
  const AllocCounts counts = c.stop();
  EXPECT_EQ(counts.total(), 0) << counts.operator_new << " operator new, " << counts.c_alloc
                               << " C allocs";
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(mismatches, 0);
  EXPECT_TRUE(x.q.allFinite() && x.q.cwiseAbs().maxCoeff() > 0);  // the arm moved
  // a fault keeps the state, as RobotArm's step does
  const ArmStateT<6> before = x;
  EXPECT_EQ(plant.step(x, Vector<6>::Constant(kNaN), 1e-4, Integrator::rk4), Status::plant_fault);
  EXPECT_EQ(x.q, before.q);
  EXPECT_EQ(x.qd, before.qd);
  // a URDF of another joint count is refused at construction
  EXPECT_THROW(SixJointUrdfArm{kTwoLink}, ConfigError);
}

TEST(RobotArm, PandaWithLockedFingersHasSevenJoints) {
  const std::string urdf = robot_urdf(kPanda);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  RobotArmConfig c;
  c.locked_joints = {"panda_finger_joint1", "panda_finger_joint2"};
  RobotArm robot = RobotArm::from_urdf_file(urdf, c);
  ASSERT_EQ(robot.n_joints(), 7);
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(robot.joint_names()[i], "panda_joint" + std::to_string(i + 1));
  EXPECT_DOUBLE_EQ(robot.position_lower_limit()[3], -3.0718);
  EXPECT_DOUBLE_EQ(robot.effort_limit()[0], 87.0);
  // without locking, the fingers are two more (prismatic) joints
  EXPECT_EQ(RobotArm::from_urdf_file(urdf).n_joints(), 9);
  expect_steps_allocate_nothing(robot);
  // inverse of forward dynamics at a random state
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  VectorXd q(7), qd(7), tau(7);
  for (int i = 0; i < 7; ++i) q[i] = u(rng), qd[i] = u(rng), tau[i] = 10 * u(rng);
  const VectorXd qdd = robot.forward_dynamics(q, qd, tau);
  EXPECT_LE((robot.inverse_dynamics(q, qd, qdd) - tau).cwiseAbs().maxCoeff(), 1e-9);
}

// --- URDF input bounds and physics -------------------------------------------------------------

std::string urdf_error(const std::string& xml) {
  try {
    RobotArm::from_urdf_string(xml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A serial chain of `links` links joined by revolute joints about z, each link a unit mass
// with the given inertia and mass text, joints with the given axis.
std::string chain_urdf(
    int links, const std::string& mass = "1",
    const std::string& inertia = "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'",
    const std::string& axis = "0 0 1") {
  std::ostringstream u;
  u << "<robot name='chain'><link name='l0'/>";
  for (int i = 1; i < links; ++i) {
    u << "<link name='l" << i << "'><inertial><mass value='" << mass << "'/><inertia " << inertia
      << "/></inertial></link><joint name='j" << i << "' type='revolute'><parent link='l" << i - 1
      << "'/><child link='l" << i << "'/><origin xyz='0 0 0.1'/><axis xyz='" << axis
      << "'/><limit lower='-1' upper='1' effort='10' velocity='1'/></joint>";
  }
  u << "</robot>";
  return u.str();
}

// The arm keeps the text it parsed (what the Python binding pickles and compares): the file as
// read once at construction, whatever becomes of the file afterwards; copies share it.
TEST(RobotArm, KeepsTheUrdfTextItWasBuiltFrom) {
  std::ifstream in(kTwoLink);
  std::stringstream text;
  text << in.rdbuf();
  const std::string path = testing::TempDir() + "neurocore_kept.urdf";
  std::ofstream(path) << text.str();
  const RobotArm arm = RobotArm::from_urdf_file(path, paper_friction());
  std::ofstream(path) << chain_urdf(4);  // the file changes after the build
  EXPECT_EQ(arm.urdf_xml(), text.str());
  const RobotArm copy(arm);  // NOLINT(performance-unnecessary-copy-initialization)
  EXPECT_EQ(copy.urdf_xml().data(), arm.urdf_xml().data());
  EXPECT_EQ(RobotArm::from_urdf_string(arm.urdf_xml(), arm.config()).n_joints(), 2);
  EXPECT_EQ(RobotArm::from_urdf_file(path).n_joints(), 3);  // the new file is another robot
  EXPECT_EQ(RobotArm::from_urdf_string(chain_urdf(4)).urdf_xml(), chain_urdf(4));
  std::remove(path.c_str());
}

TEST(RobotArmUrdfBounds, AFileThatIsNotARegularFileIsRefusedBeforeReading) {
  for (const char* path : {"/dev/zero", "/dev/null", "/tmp"}) {
    const std::string e = config_error(path, {});
    EXPECT_NE(e.find("is not a regular file"), std::string::npos) << path << ": " << e;
  }
  const std::string fifo = testing::TempDir() + "neurocore_urdf_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // read, the FIFO would block forever (no writer): refused from its type alone
  EXPECT_NE(config_error(fifo, {}).find("is not a regular file"), std::string::npos);
  std::remove(fifo.c_str());
}

TEST(RobotArmUrdfBounds, TextsAndFilesOverTheByteCapAreRefused) {
  // a valid URDF padded with a comment to one byte over the cap
  std::string big = chain_urdf(3);
  big.insert(big.find("</robot>"),
             "<!--" + std::string(RobotArm::kMaxUrdfBytes - big.size() - 6, 'x') + "-->");
  ASSERT_EQ(static_cast<std::int64_t>(big.size()), RobotArm::kMaxUrdfBytes + 1);
  EXPECT_NE(urdf_error(big).find("bytes, expected at most 16777216"), std::string::npos)
      << urdf_error(big).substr(0, 200);
  const std::string path = testing::TempDir() + "neurocore_big.urdf";
  std::ofstream(path) << big;
  EXPECT_NE(config_error(path, {}).find("is larger than 16777216 bytes"), std::string::npos);
  // one byte less is read and parsed (a byte of the comment: find("xx") took one of "ixx",
  // whose link urdfdom then left massless without a word)
  big.erase(big.find("<!--") + 4, 1);
  std::ofstream(path) << big;
  EXPECT_EQ(RobotArm::from_urdf_file(path).n_joints(), 2);
  std::remove(path.c_str());
}

TEST(RobotArmUrdfBounds, ALongChainIsRefusedBeforeParsingAndTheCapItselfParses) {
  // 5000 links overflowed the stack in the recursive tree walks (a segfault)
  const std::string e = urdf_error(chain_urdf(5000));
  EXPECT_NE(e.find("5000 <link> elements, expected at most 1000"), std::string::npos) << e;
  // a chain at the link cap parses without crashing, and its 999 joints exceed kMaxJoints
  const std::string at_cap = urdf_error(chain_urdf(RobotArm::kMaxUrdfLinks));
  EXPECT_NE(at_cap.find("999 movable joints, expected at most 64"), std::string::npos) << at_cap;
  EXPECT_EQ(RobotArm::from_urdf_string(chain_urdf(kMaxJoints + 1)).n_joints(), kMaxJoints);
  EXPECT_NE(urdf_error(chain_urdf(kMaxJoints + 2)).find("65 movable joints"), std::string::npos);
}

TEST(RobotArmUrdfBounds, BadPhysicsIsRefusedNamingTheLinkOrJoint) {
  ASSERT_EQ(urdf_error(chain_urdf(3)), "");
  const auto expect = [](const std::string& xml, const std::string& what) {
    const std::string e = urdf_error(xml);
    EXPECT_NE(e.find(what), std::string::npos)
        << "expected \"" << what << "\", got \"" << e << "\"";
  };
  // urdfdom does not read "nan" or "inf" as numbers and leaves them zero (a massless link)
  expect(chain_urdf(3, "nan"), "link 'l1' <inertial> mass must be finite and >= 0, got nan");
  expect(chain_urdf(3, "-inf"), "link 'l1' <inertial> mass must be finite and >= 0, got -inf");
  expect(chain_urdf(3, "-1"), "link 'l1' <inertial> mass must be finite and >= 0, got -1");
  expect(chain_urdf(3, "1", "ixx='inf' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'"),
         "link 'l1' <inertial> inertia ixx must be finite, got inf");
  // negative definite: simulated before with Status::ok and a mass-matrix eigenvalue < 0
  expect(chain_urdf(3, "1", "ixx='-1' ixy='0' ixz='0' iyy='-1' iyz='0' izz='-1'"),
         "link 'l1' <inertial> inertia must be positive semidefinite (smallest eigenvalue -1)");
  expect(chain_urdf(3, "1", "ixx='1' ixy='2' ixz='0' iyy='1' iyz='0' izz='1'"),
         "positive semidefinite (smallest eigenvalue -0.99999");
  expect(chain_urdf(3, "1", "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'", "0 0 0"),
         "joint 'j1' <axis> must be finite and non-zero");
  // a point mass (zero rotational inertia) is physical and accepted
  EXPECT_EQ(urdf_error(chain_urdf(3, "1", "ixx='0' ixy='0' ixz='0' iyy='0' iyz='0' izz='0'")), "");
}

// Every value of an <inertial> that urdfdom cannot read, which it would leave zero (a massless
// link, silently), is refused naming the link and the value, read from the parsed XML document
// as urdfdom reads it: however the element is written, and never from a comment.
TEST(RobotArmUrdfBounds, InertialValuesUrdfdomCannotReadAreRefused) {
  const auto expect = [](const std::string& xml, const std::string& what) {
    const std::string e = urdf_error(xml);
    EXPECT_NE(e.find(what), std::string::npos)
        << "expected \"" << what << "\", got \"" << e << "\"";
  };
  const std::string ok = chain_urdf(3);
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string xml = ok;
    const std::size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return xml.replace(at, from.size(), to);
  };
  // not a number to urdfdom (the text search before took "abc" and "1 " for numbers)
  expect(replaced("<mass value='1'/>", "<mass value='abc'/>"),
         "link 'l1' <inertial> mass must be finite and >= 0, got abc");
  expect(replaced("<mass value='1'/>", "<mass value='1 '/>"),
         "link 'l1' <inertial> mass must be finite and >= 0, got 1 ");
  expect(replaced("<mass value='1'/>", "<mass/>"),
         "link 'l1' <inertial> mass must be finite and >= 0, got nothing");
  expect(replaced("ixx='1' ", ""), "link 'l1' <inertial> inertia ixx must be finite, got nothing");
  expect(replaced("iyz='0'", "iyz='0,5'"),
         "link 'l1' <inertial> inertia iyz must be finite, got 0,5");
  expect(replaced("<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>", ""),
         "link 'l1' <inertial> <inertia> must be given, got nothing");
  expect(replaced("<mass value='1'/>", "<origin xyz='0 nan 0'/><mass value='1'/>"),
         "link 'l1' <inertial> <origin xyz> must be three finite numbers, got '0 nan 0'");
  expect(replaced("<mass value='1'/>", "<origin rpy='0 0'/><mass value='1'/>"),
         "link 'l1' <inertial> <origin rpy> must be three finite numbers, got '0 0'");
  // the link written with spaces around '=' and double quotes: still found (the text search
  // looked for name='l1' and let this NaN through as a massless link)
  expect(replaced("<link name='l1'><inertial><mass value='1'/>",
                  "<link name = \"l1\"><inertial><mass value = \"nan\"/>"),
         "link 'l1' <inertial> mass must be finite and >= 0, got nan");
  // a comment is not the link's mass (the text search read it and refused a good URDF)
  const std::string commented =
      replaced("<mass value='1'/>", "<!-- <mass value='nan'/> --><mass value='1'/>");
  EXPECT_EQ(urdf_error(commented), "");
  EXPECT_EQ(RobotArm::from_urdf_string(commented).n_joints(), 2);
  // a good origin is read
  EXPECT_EQ(urdf_error(replaced("<mass value='1'/>",
                                "<origin xyz='0  0.1 -2e-1' rpy='0 0 1'/><mass value='1'/>")),
            "");
}

}  // namespace
