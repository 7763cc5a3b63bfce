// MujocoArm (MJCF/URDF robots through MuJoCo): the shipped two-link MJCF reproduces TwoLinkArm,
// the UR5 and the Panda reproduce RobotArm (Pinocchio) where the physics is the same, step()
// is noexcept and allocation-free, faults leave the state alone, bad configs are refused, and a
// closed loop that meets a table keeps its torque limits and stays finite.
//
// Its own program (built only with MuJoCo), so it holds its own counting allocators.
#define NEUROCORE_ALLOC_COUNTER_DEFINE
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/controllers.hpp"
#include "neurocore/mujoco_arm.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/two_link_arm.hpp"
#include "robot_urdfs.hpp"
#include "test_plants.hpp"
#ifdef NEUROCORE_TEST_ROBOT_ARM
#include "neurocore/robot_arm.hpp"
#endif

namespace unevaluated {
template <class T>
T& ref() noexcept;
}  // namespace unevaluated

namespace {

using namespace neurocore;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using nc_test::CountAllocations;
using unevaluated::ref;
using State = MujocoArm::State;

static_assert(noexcept(ref<MujocoArm>().step(ref<State>(), ref<const VectorXd>(), 0.0)));

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kTwoLink = NEUROCORE_TWO_LINK_MJCF;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped two-link model with a table under it: a box whose top is at z = -1.2 m. The
// paper's reference (q1 = sin t, q2 = cos t) takes the tip down to z = 2 sin(-1) = -1.68 m at
// t = 3π/2, so the tip sphere (radius 0.05 m) lands on it partway through each period.
std::string two_link_on_table() {
  std::string xml = read(kTwoLink);
  const std::string table =
      "<geom name=\"table\" type=\"box\" pos=\"0 0 -1.45\" size=\"4 1 0.25\" contype=\"1\" "
      "conaffinity=\"1\"/>\n    ";
  xml.insert(xml.find("<body name=\"link1\">"), table);
  return xml;
}

// The paper's friction without its Coulomb part, which MuJoCo models as a constraint (soft)
// and TwoLinkArm as κ sign(q'): viscous ν = 0.4 is MuJoCo's joint damping in both.
MujocoArmConfig smooth_physics() {
  MujocoArmConfig c;
  c.friction_loss = false;
  c.contact = false;
  c.joint_limits = false;
  return c;
}
ArmParams viscous_only() {
  ArmParams p;
  p.kappa.setZero();
  return p;
}

// The rounding bound of forward dynamics computed two ways: q'' = M⁻¹ (τ − b) loses about
// κ(M) ε relative in the solve, on top of the model data each side rounded (MuJoCo stores
// body frames as quaternions and inertias in principal axes: a few ε each). 1e3 covers the
// operation counts (a few hundred flops per entry on 6-7 joints) with margin.
double forward_dynamics_tolerance(const MatrixXd& M, const VectorXd& qdd) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(M);
  const double kappa = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  return 1e3 * kappa * DBL_EPSILON * (1 + qdd.cwiseAbs().maxCoeff());
}

TEST(MujocoArm, TwoLinkModelIsThePapersArm) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink, smooth_physics());
  const TwoLinkArm paper(viscous_only());
  EXPECT_EQ(arm.n_joints(), 2);
  EXPECT_EQ(arm.joint_names(), (std::vector<std::string>{"joint1", "joint2"}));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-5, 5), torque(-30, 30);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector2 q(angle(rng), angle(rng)), qd(speed(rng), speed(rng)),
        tau(torque(rng), torque(rng));
    const VectorXd Q = q, QD = qd, T = tau;
    const MatrixXd M = arm.mass_matrix(Q);
    EXPECT_LE((M - MatrixXd(paper.mass_matrix(q))).cwiseAbs().maxCoeff(), 1e-12);
    // MuJoCo's bias C q' + G against V q' + G
    EXPECT_LE((arm.bias(Q, QD) - VectorXd(paper.coriolis_matrix(q, qd) * qd + paper.gravity(q)))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-11);
    const VectorXd expected = paper.forward_dynamics(q, qd, tau);
    const VectorXd got = arm.forward_dynamics(Q, QD, T);
    const double err = (got - expected).cwiseAbs().maxCoeff();
    EXPECT_LE(err, forward_dynamics_tolerance(M, expected)) << "at q = " << Q.transpose();
    worst = std::max(worst, err);
  }
  std::cout << "two-link MJCF: max |qdd_mujoco - qdd_TwoLinkArm| = " << worst << "\n";
}

// The paper's closed loop for 5 s at 10 kHz, both plants through simulate<Dynamic> with RK4:
// MuJoCo's RK4 (mjINT_RK4, τ held in qfrc_applied over the four stages) is the same method as
// TwoLinkArm's, so the runs differ by the dynamics' rounding (1e-15 relative per evaluation),
// grown by the closed loop's Lipschitz constant over 5 s (the boundary-layer law is
// continuous): 1e-9 rad leaves three orders of magnitude for that growth.
SimLog run(const SimConfigT<Dynamic>& c, PlantT<Dynamic>& plant, ControllerT<Dynamic>& control,
           const ReferenceT<Dynamic>& ref) {
  return simulate(c, plant, control, ref);
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

void expect_same_runs(const SimLog& a, const SimLog& b, double tol_q, double tol_qd,
                      const char* what) {
  ASSERT_EQ(a.ticks, b.ticks);
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_FALSE(a.diverged || b.diverged);
  const double worst = max_difference(a.q, b.q), worst_qd = max_difference(a.qd, b.qd);
  EXPECT_LE(worst, tol_q);
  EXPECT_LE(worst_qd, tol_qd);
  std::cout << what << ": max |q_mujoco - q_other| over the run = " << worst
            << " rad, q': " << worst_qd << " rad/s\n";
}

TEST(MujocoArm, TwoLinkHybridRunMatchesTwoLinkArm) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink, smooth_physics());
  nc_test::DynamicTwoLinkArm paper(viscous_only());
  SimConfigT<Dynamic> c(2);
  c.duration = 5.0;
  HybridControllerT<Dynamic> h1{HybridConfigT<Dynamic>(2)}, h2{HybridConfigT<Dynamic>(2)};
  const auto ref = SinusoidReferenceT<Dynamic>::paper();
  const SimLog a = run(c, arm, h1, ref);
  const SimLog b = run(c, paper, h2, ref);
  EXPECT_EQ(a.ticks, 50000);
  expect_same_runs(a, b, 1e-9, 1e-8, "two-link hybrid 5 s");
  EXPECT_GT(*std::max_element(a.q.begin(), a.q.end()), 0.5);  // the arm moved
}

// MuJoCo's default Euler against RK4 on the same model: first order in dt, so they differ by
// about the local error dt q''' summed over the run, far more than rounding, but stay close.
TEST(MujocoArm, EulerIntegratorIsFirstOrderCloseToRk4) {
  MujocoArmConfig e = smooth_physics();
  e.integrator = MujocoIntegrator::euler;
  MujocoArm rk4 = MujocoArm::from_file(kTwoLink, smooth_physics());
  MujocoArm euler = MujocoArm::from_file(kTwoLink, e);
  SimConfigT<Dynamic> c(2);
  c.duration = 2.0;
  SimConfigT<Dynamic> ce = c;  // the run names the arm's integrator (check_integrator)
  ce.integrator = Integrator::semi_implicit_euler;
  PDControllerT<Dynamic> p1{PDConfigT<Dynamic>(2)}, p2{PDConfigT<Dynamic>(2)};
  const auto ref = SinusoidReferenceT<Dynamic>::paper();
  const SimLog a = run(c, rk4, p1, ref), b = run(ce, euler, p2, ref);
  double worst = 0;
  for (std::size_t i = 0; i < a.q.size(); ++i) worst = std::max(worst, std::abs(a.q[i] - b.q[i]));
  EXPECT_GT(worst, 1e-7);  // a different integrator indeed
  EXPECT_LT(worst, 1e-2);
}

// SimConfig.integrator is honoured or refused, never ignored: an arm steps with the integrator
// it was built with (MuJoCo's is a model option), integrator() says which neurocore method that
// is, a run naming another is refused before it starts, and a step naming another faults.
TEST(MujocoArm, AnIntegratorOtherThanTheArmsIsRefusedNotIgnored) {
  const auto built = [](MujocoIntegrator i) {
    MujocoArmConfig c = smooth_physics();
    c.integrator = i;
    return MujocoArm::from_file(kTwoLink, c);
  };
  EXPECT_EQ(built(MujocoIntegrator::rk4).integrator(), Integrator::rk4);
  for (MujocoIntegrator i :
       {MujocoIntegrator::euler, MujocoIntegrator::implicit, MujocoIntegrator::implicitfast})
    EXPECT_EQ(built(i).integrator(), Integrator::semi_implicit_euler);
  // `model`: the shipped MJCF names none, so MuJoCo's default, Euler
  EXPECT_EQ(built(MujocoIntegrator::model).integrator(), Integrator::semi_implicit_euler);

  const auto ref = SinusoidReferenceT<Dynamic>::paper();
  for (auto [arm_integrator, sim] :
       {std::pair{MujocoIntegrator::rk4, Integrator::semi_implicit_euler},
        std::pair{MujocoIntegrator::euler, Integrator::rk4},
        std::pair{MujocoIntegrator::implicit, Integrator::rk4}}) {
    MujocoArm arm = built(arm_integrator);
    SimConfigT<Dynamic> c(2);
    c.duration = 0.01;
    c.integrator = sim;
    PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(2)};
    std::string e = "(no ConfigError)";
    try {
      run(c, arm, pd, ref);
    } catch (const ConfigError& error) {
      e = error.what();
    }
    EXPECT_EQ(e.rfind("SimConfig.integrator must be ", 0), 0u) << e;
    EXPECT_NE(e.find("MujocoArm"), std::string::npos) << e;
    EXPECT_NE(e.find(sim == Integrator::rk4 ? "got rk4" : "got semi_implicit_euler"),
              std::string::npos)
        << e;
    // the arm's own runs
    c.integrator = arm.integrator();
    EXPECT_FALSE(run(c, arm, pd, ref).diverged);
    // a step naming the other method faults and keeps the state
    State x{VectorXd::Constant(2, 0.2), VectorXd::Constant(2, 0.1)};
    const State x0 = x;
    EXPECT_EQ(arm.step(x, VectorXd::Zero(2), 1e-4, sim), Status::plant_fault);
    EXPECT_EQ(x.q, x0.q);
    EXPECT_EQ(x.qd, x0.qd);
    EXPECT_EQ(arm.step(x, VectorXd::Zero(2), 1e-4, arm.integrator()), Status::ok);
  }
}

// Each integrator is correct to its order: the swing of the two-link arm under a held torque
// for 0.4 s, against MuJoCo's RK4 at h = 1e-5 (its own error ~1e-20, far below), has an error
// that halves with h for Euler (first order, 2^1) and falls 16-fold for RK4 (fourth order,
// 2^4); measured ratios 2.000 and 16.1 at h = 4e-3, 2e-3, 1e-3 (errors 5e-3 and 6e-10 at 4e-3).
TEST(MujocoArm, EachIntegratorIsCorrectToItsOrder) {
  const auto swing = [](MujocoIntegrator i, double h) {
    MujocoArmConfig c = smooth_physics();
    c.integrator = i;
    c.timestep = h;
    MujocoArm arm = MujocoArm::from_file(kTwoLink, c);
    State x{Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(1.0, 0.5)};
    const VectorXd tau = Eigen::Vector2d(2.0, -1.0);
    const long steps = std::lround(0.4 / h);
    for (long k = 0; k < steps; ++k) EXPECT_EQ(arm.step(x, tau, h, arm.integrator()), Status::ok);
    VectorXd out(4);
    out << x.q, x.qd;
    return out;
  };
  const VectorXd exact = swing(MujocoIntegrator::rk4, 1e-5);
  for (auto [i, order] :
       {std::pair{MujocoIntegrator::euler, 1}, std::pair{MujocoIntegrator::rk4, 4}}) {
    std::vector<double> error;
    for (double h : {4e-3, 2e-3, 1e-3})
      error.push_back((swing(i, h) - exact).cwiseAbs().maxCoeff());
    const double expected = std::pow(2.0, order);
    for (int k = 0; k < 2; ++k) {
      const double ratio = error[k] / error[k + 1];
      EXPECT_GT(ratio, 0.95 * expected) << "order " << order << " at h = " << k;
      EXPECT_LT(ratio, 1.05 * expected) << "order " << order << " at h = " << k;
    }
    std::cout << "order " << order << ": errors " << error[0] << ", " << error[1] << ", "
              << error[2] << "\n";
  }
  // and the two differ by Euler's error, far more than rounding
  EXPECT_GT((swing(MujocoIntegrator::euler, 1e-3) - swing(MujocoIntegrator::rk4, 1e-3))
                .cwiseAbs()
                .maxCoeff(),
            1e-4);
}

TEST(MujocoArm, StepsAllocateNothingAndCopiesShareTheModel) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  MujocoArm copy = arm;
  EXPECT_EQ(copy.mj_model(), arm.mj_model());
  EXPECT_NE(copy.mj_data(), arm.mj_data());
  State x{VectorXd::Constant(2, 0.2), VectorXd::Constant(2, -0.5)}, y = x;
  const VectorXd tau = VectorXd::Constant(2, 3.0);
  int faults = 0;
  CountAllocations counting;
  for (int k = 0; k < 2000; ++k) faults += arm.step(x, tau, 1e-4) != Status::ok;
  const auto counts = counting.stop();
  EXPECT_EQ(counts.total(), 0) << counts.operator_new << " operator new, " << counts.c_alloc
                               << " C allocs";
  EXPECT_EQ(faults, 0);
  for (int k = 0; k < 2000; ++k) copy.step(y, tau, 1e-4);
  EXPECT_EQ(x.q, y.q);  // a copy is the same plant, bit for bit
  EXPECT_EQ(x.qd, y.qd);
  EXPECT_GT((x.q - VectorXd::Constant(2, 0.2)).norm(), 1e-3);  // it moved
}

// dt = k h runs k MuJoCo steps: one step of 1e-3 s is ten of 1e-4 s, exactly.
TEST(MujocoArm, StepOfSeveralTimestepsIsThatManyMujocoSteps) {
  MujocoArm a = MujocoArm::from_file(kTwoLink), b = a;
  State x{VectorXd::Constant(2, 0.3), VectorXd::Zero(2)}, y = x;
  const VectorXd tau = VectorXd::Constant(2, 1.0);
  ASSERT_EQ(a.step(x, tau, 1e-3), Status::ok);
  for (int k = 0; k < 10; ++k) ASSERT_EQ(b.step(y, tau, 1e-4), Status::ok);
  EXPECT_EQ(x.q, y.q);
  EXPECT_EQ(x.qd, y.qd);
}

TEST(MujocoArm, FaultsLeaveTheStateAsItWas) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  const State x0{VectorXd::Constant(2, 0.2), VectorXd::Constant(2, 0.1)};
  const VectorXd tau = VectorXd::Zero(2);
  const auto expect_fault = [&](State x, const VectorXd& t, double dt, const char* why) {
    EXPECT_EQ(arm.step(x, t, dt), Status::plant_fault) << why;
    if (x.q.size() == 2 && x0.q.allFinite() && x.q.allFinite()) {
      EXPECT_EQ(x.q, x0.q) << why;
    }
  };
  expect_fault(x0, VectorXd::Constant(2, kNaN), 1e-4, "NaN torque");
  expect_fault(State{VectorXd::Constant(2, kNaN), x0.qd}, tau, 1e-4, "NaN position");
  expect_fault(State{x0.q, VectorXd::Constant(2, INFINITY)}, tau, 1e-4, "infinite velocity");
  expect_fault(State{x0.q, VectorXd::Constant(2, 2e10)}, tau, 1e-4, "velocity above mjMAXVAL");
  expect_fault(x0, tau, 1.5e-4, "dt not a multiple of the timestep");
  expect_fault(x0, tau, 5e-5, "dt below the timestep");
  expect_fault(x0, tau, 0.0, "zero dt");
  expect_fault(x0, tau, kNaN, "NaN dt");
  expect_fault(x0, VectorXd::Zero(3), 1e-4, "torque of 3 joints");
  expect_fault(State{VectorXd::Zero(1), VectorXd::Zero(2)}, tau, 1e-4, "q of 1 joint");
  // A finite torque so large that MuJoCo's acceleration check (|q''| > 1e10) warns: MuJoCo
  // would reset its state; the plant reports the fault and keeps the caller's.
  State x = x0;
  EXPECT_EQ(arm.step(x, VectorXd::Constant(2, 1e14), 1e-4), Status::plant_fault);
  EXPECT_EQ(x.q, x0.q);
  EXPECT_EQ(x.qd, x0.qd);
  // and the plant steps again afterwards
  EXPECT_EQ(arm.step(x, tau, 1e-4), Status::ok);
}

TEST(MujocoArm, BadConfigsAndModelsAreRefusedNamingTheCause) {
  const auto refuses = [](const auto& build, const std::string& needle) {
    try {
      build();
      ADD_FAILURE() << "no ConfigError for " << needle;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  MujocoArmConfig c;
  c.timestep = -1e-4;
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "MujocoArmConfig.timestep");
  c.timestep = kNaN;
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "MujocoArmConfig.timestep");
  c.timestep = 0.1;
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "MujocoArmConfig.timestep");
  c = {};
  c.integrator = static_cast<MujocoIntegrator>(9);
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "MujocoArmConfig.integrator");
  c = {};
  c.locked_joints = {"elbow"};
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "'elbow'");
  c.locked_joints = {"joint1", "joint1"};
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "twice");
  c.locked_joints = {""};
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "empty name");
  c.locked_joints = {"joint1", "joint2"};
  refuses([&] { MujocoArm::from_file(kTwoLink, c); }, "no movable joint");
  refuses([] { MujocoArm::from_file("/nonexistent/arm.xml"); }, "cannot open");
  refuses([] { MujocoArm::from_string("<mujoco><worldbody><body>"); }, "cannot parse");
  refuses(
      [] {
        MujocoArm::from_string(
            "<mujoco><worldbody><body><joint type=\"ball\" name=\"shoulder\"/>"
            "<geom size=\"0.1\"/></body></worldbody></mujoco>");
      },
      "'shoulder'");
}

// Locking a joint welds its body: the two-link arm with joint2 locked is one rigid 2 m link.
TEST(MujocoArm, LockedJointWeldsItsBody) {
  MujocoArmConfig c = smooth_physics();
  c.locked_joints = {"joint2"};
  MujocoArm arm = MujocoArm::from_file(kTwoLink, c);
  ASSERT_EQ(arm.n_joints(), 1);
  const TwoLinkArm paper(viscous_only());
  // M11 of the paper's arm at q2 = 0 is the welded arm's inertia about joint 1
  EXPECT_NEAR(arm.mass_matrix(VectorXd::Zero(1))(0, 0), paper.mass_matrix(Vector2::Zero())(0, 0),
              1e-12);
}

// The table: the tip lands on it at t ≈ 4 s of each period of the paper's reference. Both the
// hybrid controller and PD run 10 s with a torque limit; nothing is NaN, the limit holds, the
// table holds the tip up (MuJoCo's soft contact lets it sink centimetres, not through), and
// without the table the same reference takes the tip well below it.
double tip_height(double q1, double q2) {
  return std::sin(q1) + std::sin(q1 + q2);
}

struct ContactRun {
  SimLog log;
  double lowest_tip = INFINITY, worst_tau = 0, rms_error = 0;
};

ContactRun contact_run(bool table, bool hybrid, double limit) {
  MujocoArm arm =
      table ? MujocoArm::from_string(two_link_on_table()) : MujocoArm::from_file(kTwoLink);
  SimConfigT<Dynamic> c(2);
  c.duration = 10.0;
  HybridConfigT<Dynamic> hc(2);
  hc.safety.torque_limit.setConstant(limit);
  PDConfigT<Dynamic> pc(2);
  pc.safety.torque_limit.setConstant(limit);
  HybridControllerT<Dynamic> h{hc};
  PDControllerT<Dynamic> pd{pc};
  ContactRun r;
  r.log = hybrid ? simulate(c, arm, h, SinusoidReferenceT<Dynamic>::paper())
                 : simulate(c, arm, pd, SinusoidReferenceT<Dynamic>::paper());
  double sq = 0;
  for (std::int64_t i = 0; i < r.log.samples; ++i) {
    r.lowest_tip = std::min(r.lowest_tip, tip_height(r.log.q[2 * i], r.log.q[2 * i + 1]));
    for (int j = 0; j < 2; ++j) {
      r.worst_tau = std::max(r.worst_tau, std::abs(r.log.tau[2 * i + j]));
      const double e = r.log.q[2 * i + j] - r.log.q_ref[2 * i + j];
      sq += e * e;
    }
  }
  r.rms_error = std::sqrt(sq / (2.0 * r.log.samples));
  return r;
}

TEST(MujocoArmContact, TipOnTableKeepsLimitsAndStaysFinite) {
  const double limit = 60.0;
  for (bool hybrid : {true, false}) {
    const ContactRun on = contact_run(true, hybrid, limit);
    const ContactRun free = contact_run(false, hybrid, limit);
    const char* who = hybrid ? "hybrid" : "PD";
    for (const SimLog* log : {&on.log, &free.log}) {
      EXPECT_EQ(log->ticks, 100000) << who;
      EXPECT_FALSE(log->diverged) << who;
      for (double v : log->q) ASSERT_TRUE(std::isfinite(v)) << who;
      for (double v : log->tau) ASSERT_TRUE(std::isfinite(v)) << who;
    }
    EXPECT_LE(on.worst_tau, limit) << who;
    EXPECT_LT(free.lowest_tip, -1.3) << who << ": without the table the tip goes below it";
    // the table's top is at -1.2 and the tip sphere's radius 0.05: the tip centre rests near
    // -1.15, sinking no more than 3 cm into MuJoCo's soft contact (a spring-damper of time
    // constant 0.02 s by default: PD pushes it in 2.1 cm, the hybrid 0.9 cm)
    EXPECT_EQ(on.log.flag_ticks[3], 0) << who << ": no plant fault";  // bit 3: plant_fault
    EXPECT_GT(on.lowest_tip, -1.18) << who;
    EXPECT_LT(on.lowest_tip, -1.13) << who << ": the tip reached the table";
    std::cout << who << " on the table: lowest tip " << on.lowest_tip
              << " m (free: " << free.lowest_tip << "), max |tau| " << on.worst_tau
              << " N m, RMS error " << on.rms_error << " rad (free: " << free.rms_error
              << "), torque-limited ticks " << on.log.flag_ticks[0] << ", identifier-fault ticks "
              << on.log.flag_ticks[2] << "\n";
  }
}

TEST(MujocoArmContact, ClosedLoopTicksAllocateNothing) {
  MujocoArm arm = MujocoArm::from_string(two_link_on_table());
  SimConfigT<Dynamic> c(2);
  c.duration = 5.0;  // past the first landing at t ≈ 4 s
  c.log_every = 10;
  HybridControllerT<Dynamic> hybrid{HybridConfigT<Dynamic>(2)};
  nc_test::CountingPlant<Dynamic> counted(arm, c.steps());
  const SimLog log = simulate(c, counted, hybrid, SinusoidReferenceT<Dynamic>::paper());
  EXPECT_EQ(counted.calls(), c.steps());
  EXPECT_FALSE(log.diverged);
  EXPECT_EQ(counted.counts().total(), 0) << counted.counts().operator_new << " operator new, "
                                         << counted.counts().c_alloc << " C allocs";
}

#ifdef NEUROCORE_TEST_ROBOT_ARM
// An example-robot-data URDF, or "" when the package was not found at configure time.
using nc_test::robot_urdf;

// The URDF through MuJoCo (contact and limits off: RobotArm has neither; MuJoCo reads the
// URDF's <dynamics damping> as joint damping, so RobotArm gets the same as viscous ν; no
// armature in a URDF) against RobotArm through Pinocchio.
void expect_agrees_with_robot_arm(const std::string& urdf, const std::vector<std::string>& locked,
                                  const char* what) {
  MujocoArmConfig mc = smooth_physics();
  mc.locked_joints = locked;
  MujocoArm mj = MujocoArm::from_file(urdf, mc);
  RobotArmConfig rc;
  rc.locked_joints = locked;
  const int n = mj.n_joints();
  rc.nu = mj.damping();                         // MuJoCo's from the URDF's <dynamics damping>
  EXPECT_EQ(mj.armature(), VectorXd::Zero(n));  // a URDF has none
  RobotArm pin = RobotArm::from_urdf_file(urdf, rc);
  ASSERT_EQ(pin.n_joints(), n);
  EXPECT_EQ(pin.joint_names(), mj.joint_names());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-2, 2), torque(-20, 20);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    VectorXd q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = speed(rng);
      tau[i] = torque(rng);
    }
    const MatrixXd M = pin.mass_matrix(q);
    EXPECT_LE((mj.mass_matrix(q) - M).cwiseAbs().maxCoeff(), 1e3 * DBL_EPSILON * M.norm()) << what;
    const VectorXd expected = pin.forward_dynamics(q, qd, tau);
    const VectorXd got = mj.forward_dynamics(q, qd, tau);
    const double err = (got - expected).cwiseAbs().maxCoeff();
    EXPECT_LE(err, forward_dynamics_tolerance(M, expected)) << what << " at q = " << q.transpose();
    worst = std::max(worst, err);
  }
  std::cout << what << ": max |qdd_mujoco - qdd_pinocchio| over 200 random states = " << worst
            << "\n";

  // the hybrid controller for 5 s on both, RK4 at 10 kHz
  SimConfigT<Dynamic> c(n);
  c.duration = 5.0;
  c.log_every = 10;
  c.q0 = mj.home();
  c.qd0.setZero();
  HybridControllerT<Dynamic> h1{HybridConfigT<Dynamic>(n)}, h2{HybridConfigT<Dynamic>(n)};
  const SinusoidReferenceT<Dynamic> ref(VectorXd::Constant(n, 0.3),
                                        VectorXd::LinSpaced(n, 0.5, 1.5), VectorXd::Zero(n),
                                        VectorXd::Zero(n));
  const SimLog a = run(c, mj, h1, ref);
  const SimLog b = run(c, pin, h2, ref);
  EXPECT_EQ(a.ticks, 50000);
  // How much this closed loop amplifies a difference: RobotArm against itself, started 1e-12
  // rad/s apart. The engines differ by rounding in every step's q'' (about 1e-11 rad/s² at most
  // above, 1e-15 rad/s a step), which the loop amplifies as it amplifies that initial
  // difference: on these arms a lot (the wrists' small inertias make the loop stiff, and the
  // identifier's weights feed the difference back), so agreement means "no further apart than
  // RobotArm is from itself under a 1e-12 perturbation", within a factor 10.
  SimConfigT<Dynamic> perturbed = c;
  perturbed.qd0.setConstant(1e-12);
  HybridControllerT<Dynamic> h3{HybridConfigT<Dynamic>(n)};
  const SimLog b2 = run(perturbed, pin, h3, ref);
  const double drift = max_difference(b2.q, b.q), drift_qd = max_difference(b2.qd, b.qd);
  std::cout << what << ": RobotArm against itself from 1e-12 rad/s apart: " << drift
            << " rad, q': " << drift_qd << " rad/s\n";
  expect_same_runs(a, b, std::max(1e-8, 10 * drift), std::max(1e-7, 10 * drift_qd), what);
}

TEST(MujocoArmAgreement, UR5MatchesRobotArm) {
  const std::string urdf = robot_urdf(nc_test::kUr5);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  expect_agrees_with_robot_arm(urdf, {}, "UR5");
}

// A real URDF with continuous arm joints: MuJoCo imports them as unlimited hinges, RobotArm as
// revolute joints without limits, one angle each on both sides, and the dynamics agree.
TEST(MujocoArmAgreement, KinovaWithContinuousJointsMatchesRobotArm) {
  const std::string urdf = robot_urdf(nc_test::kKinova);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  MujocoArm mj = MujocoArm::from_file(urdf, smooth_physics());
  RobotArm pin = RobotArm::from_urdf_file(urdf);
  ASSERT_EQ(mj.n_joints(), 6);
  EXPECT_EQ(mj.position_lower_limit(), pin.position_lower_limit());
  EXPECT_EQ(mj.position_upper_limit(), pin.position_upper_limit());
  EXPECT_EQ(mj.effort_limit(), pin.effort_limit());
  expect_agrees_with_robot_arm(urdf, {}, "Kinova");
  // The hybrid loop above, ungained for this arm, is chaotic on it (RobotArm against itself
  // ends 0.1 rad apart): the passive swing under gravity for 0.5 s, RK4 at 1e-4 s on both, is
  // the sharper check. Both integrate the same ODE by the same method, so they differ by the
  // dynamics' rounding grown by the swing's sensitivity, measured as RobotArm's own from
  // 1e-12 rad/s apart; at most 10 times that (floor 1e-9 rad).
  const auto swing = [](PlantT<Dynamic>& plant, double qd0) {
    State x{VectorXd::LinSpaced(6, 0.2, 1.2), VectorXd::Constant(6, qd0)};
    for (int k = 0; k < 5000; ++k)
      EXPECT_EQ(plant.step(x, VectorXd::Zero(6), 1e-4, Integrator::rk4), Status::ok);
    return x.q;
  };
  RobotArmConfig rc;
  rc.nu = mj.damping();
  RobotArm pin_damped = RobotArm::from_urdf_file(urdf, rc);
  const VectorXd a = swing(mj, 0.0), b = swing(pin_damped, 0.0), b2 = swing(pin_damped, 1e-12);
  const double drift = (b2 - b).cwiseAbs().maxCoeff(), diff = (a - b).cwiseAbs().maxCoeff();
  std::cout << "Kinova passive swing 0.5 s: |q_mujoco - q_robot_arm| = " << diff
            << " rad, RobotArm against itself from 1e-12 rad/s apart: " << drift << " rad\n";
  EXPECT_GT((b - VectorXd::LinSpaced(6, 0.2, 1.2)).cwiseAbs().maxCoeff(), 1e-2);  // it swung
  EXPECT_LE(diff, std::max(1e-9, 10 * drift));
}

TEST(MujocoArmAgreement, PandaMatchesRobotArm) {
  const std::string urdf = robot_urdf(nc_test::kPanda);
  if (urdf.empty()) GTEST_SKIP() << "example-robot-data not found at configure time";
  expect_agrees_with_robot_arm(urdf, {"panda_finger_joint1", "panda_finger_joint2"}, "Panda");
}
#endif

}  // namespace

namespace {

std::string refusal(const std::function<void()>& build) {
  try {
    build();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

// A one-hinge model with `extra` inside <mujoco> and `body` inside its moving body.
std::string pendulum(const std::string& extra = "", const std::string& body = "") {
  return "<mujoco>" + extra +
         "<worldbody><body name=\"link\"><joint name=\"hinge\" axis=\"0 1 0\"/>"
         "<geom type=\"capsule\" fromto=\"0 0 0 0 0 -1\" size=\"0.05\" mass=\"1\"/>" +
         body + "</body></worldbody></mujoco>";
}

}  // namespace

// MuJoCo resets its data, warning counters included, when it finds an instability, and counts
// the warning again: a plant that compared the counters before and after a step saw "no new
// warning" from the second fault on and reported ok, with the state reset to home each tick.
TEST(MujocoArm, EveryFaultIsReportedNotOnlyTheFirst) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  const State x0{VectorXd::Constant(2, 0.2), VectorXd::Constant(2, 0.1)};
  for (int k = 1; k <= 3; ++k) {
    State x = x0;
    EXPECT_EQ(arm.step(x, VectorXd::Constant(2, 1e14), 1e-4), Status::plant_fault) << k;
    EXPECT_EQ(x.q, x0.q) << k;
    EXPECT_EQ(arm.warning_count(), k);
  }
  EXPECT_NE(arm.last_warning().find("QACC"), std::string::npos) << arm.last_warning();
  // and a closed loop on the same arm diverges each time it is run, not only the first
  for (int run = 0; run < 3; ++run) {
    SimConfigT<Dynamic> c(2);
    c.duration = 0.01;
    PDConfigT<Dynamic> pd(2);
    pd.kp = 1e13;
    PDControllerT<Dynamic> controller{pd};
    const SimLog log = simulate<Dynamic>(c, arm, controller, SinusoidReferenceT<Dynamic>::paper());
    EXPECT_TRUE(log.diverged) << "run " << run;
    EXPECT_LT(log.ticks, 10) << "run " << run;
  }
}

// The substep count dt / h is a double, bounded: dt = 1e6 overflowed an int, ran no mj_step and
// reported ok (the arm froze); a step of more than kMaxSubsteps is refused, not run for minutes.
TEST(MujocoArm, StepsOfTooManySubstepsAreFaultsAndRefusedAtConfiguration) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  const State x0{VectorXd::Constant(2, 0.2), VectorXd::Zero(2)};
  for (double dt : {1e6, 1e-4 * (MujocoArm::kMaxSubsteps + 1), 1e300}) {
    State x = x0;
    EXPECT_EQ(arm.step(x, VectorXd::Zero(2), dt), Status::plant_fault) << dt;
    EXPECT_EQ(x.q, x0.q) << dt;
    EXPECT_NE(refusal([&] { arm.check_step(dt); }).find("SimConfig.dt"), std::string::npos);
  }
  State x = x0;
  EXPECT_EQ(arm.step(x, VectorXd::Zero(2), 1e-4 * MujocoArm::kMaxSubsteps), Status::ok);
  EXPECT_NO_THROW(arm.check_step(1e-3));
  const std::string e = refusal([&] { arm.check_step(1.5e-4); });
  EXPECT_NE(e.find("SimConfig.dt must be a whole multiple k h of the MujocoArm's timestep h = "
                   "0.0001 s"),
            std::string::npos)
      << e;
  // simulate() asks before the loop: a dt the arm cannot take is refused, not "diverged at
  // tick 1"
  SimConfigT<Dynamic> c(2);
  c.dt = 1.5e-4;
  c.duration = 0.01;
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(2)};
  EXPECT_NE(refusal([&] {
              simulate<Dynamic>(c, arm, pd, SinusoidReferenceT<Dynamic>::paper());
            }).find("SimConfig.dt"),
            std::string::npos);
}

TEST(MujocoArm, TimestepsOutsideTheBoundsAreRefused) {
  MujocoArmConfig model_own;
  model_own.timestep = 0;  // the model's <option timestep>
  for (const char* t : {"1e-300", "1e-12", "0.5"}) {
    const std::string e = refusal([&] {
      MujocoArm::from_string(pendulum(std::string("<option timestep=\"") + t + "\"/>"), model_own);
    });
    EXPECT_NE(e.find("option timestep"), std::string::npos) << t << ": " << e;
  }
  EXPECT_NE(refusal([&] {
              MujocoArm::from_string(pendulum("<option timestep=\"nan\"/>"), model_own);
            }).find("timestep"),
            std::string::npos);
  EXPECT_EQ(MujocoArm::from_string(pendulum("<option timestep=\"0.002\"/>"), model_own).timestep(),
            0.002);
  for (double t : {1e-300, 1e-12, 1e-8}) {
    MujocoArmConfig c;
    c.timestep = t;
    EXPECT_NE(
        refusal([&] { MujocoArm::from_string(pendulum(), c); }).find("MujocoArmConfig.timestep"),
        std::string::npos)
        << t;
  }
}

// A few lines that would compile into gigabytes are refused before MuJoCo allocates them.
TEST(MujocoArm, ModelsThatAskForGigabytesAreRefusedBeforeCompiling) {
  const auto refused = [](const std::string& xml, const std::string& needle) {
    const std::string e = refusal([&] { MujocoArm::from_string(xml); });
    EXPECT_NE(e.find(needle), std::string::npos) << e;
  };
  refused(pendulum("<size memory=\"64G\"/>"), "kMaxDataBytes");
  refused(pendulum("<asset><hfield name=\"h\" nrow=\"20000\" ncol=\"20000\" "
                   "size=\"1 1 1 1\"/></asset>"),
          "kMaxSamples");
  refused(pendulum("<asset><texture name=\"t\" type=\"2d\" builtin=\"checker\" width=\"100000\" "
                   "height=\"100000\"/></asset>"),
          "kMaxSamples");
  refused(pendulum("",
                   "<replicate count=\"2000\" offset=\"0 0 0.01\"><body><geom size=\"0.01\" "
                   "mass=\"0.001\"/></body></replicate>"),
          "kMaxBodies");
}

// MuJoCo's parser takes "nan" for a number (with at most a warning): the model is refused.
TEST(MujocoArm, NonFiniteNumbersInTheModelAreRefused) {
  for (const auto& [xml, needle] : std::vector<std::pair<std::string, std::string>>{
           {pendulum("<option gravity=\"0 0 nan\"/>"), "gravity"},
           {"<mujoco><worldbody><body pos=\"nan 0 0\"><joint axis=\"0 1 0\"/><geom size=\"0.1\" "
            "mass=\"1\"/></body></worldbody></mujoco>",
            "non-finite"},
           {"<mujoco><worldbody><body><joint axis=\"0 1 0\" damping=\"inf\"/><geom size=\"0.1\" "
            "mass=\"1\"/></body></worldbody></mujoco>",
            "non-finite"}}) {
    const std::string e = refusal([&] { MujocoArm::from_string(xml); });
    EXPECT_NE(e.find(needle), std::string::npos) << xml << ": " << e;
  }
}

TEST(MujocoArm, ModelFilesAreRegularFilesNamedWithoutNul) {
  const std::string fifo = ::testing::TempDir() + "neurocore_mujoco_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal([&] { MujocoArm::from_file(fifo); }).find("is not a regular file"),
            std::string::npos);  // not blocked forever in open()
  std::remove(fifo.c_str());
  EXPECT_NE(refusal([] { MujocoArm::from_file("/dev/zero"); }).find("is not a regular file"),
            std::string::npos);
  const std::string with_nul = kTwoLink + std::string(1, '\0') + ".bak";
  EXPECT_NE(refusal([&] { MujocoArm::from_file(with_nul); }).find("NUL byte"), std::string::npos);
  EXPECT_NE(
      refusal([] { MujocoArm::from_string(std::string("<mujoco/>\0x", 11)); }).find("NUL byte"),
      std::string::npos);
}

TEST(MujocoArm, DynamicsQueriesRefuseNonFiniteArguments) {
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  const VectorXd ok = VectorXd::Zero(2), nan = VectorXd::Constant(2, kNaN);
  EXPECT_THROW(arm.forward_dynamics(nan, ok, ok), std::invalid_argument);
  EXPECT_THROW(arm.forward_dynamics(ok, ok, VectorXd::Constant(2, INFINITY)),
               std::invalid_argument);
  EXPECT_THROW(arm.mass_matrix(nan), std::invalid_argument);
  EXPECT_THROW(arm.bias(ok, nan), std::invalid_argument);
  EXPECT_TRUE(arm.forward_dynamics(ok, ok, ok).allFinite());
}

// model_xml() is self-contained: a model with an <include> rebuilds from it with the included
// file gone, to the same dynamics (a rebuild from the original text would resolve the include
// against the working folder and build another robot, or none).
TEST(MujocoArm, ModelXmlIsSelfContained) {
  const std::string dir = ::testing::TempDir() + "neurocore_mujoco_include/";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  {
    std::ofstream(dir + "forearm.xml")
        << "<mujoco><body name=\"forearm\" pos=\"0 0 -1\"><joint name=\"elbow\" axis=\"0 1 0\"/>"
           "<geom type=\"sphere\" size=\"0.1\" mass=\"2\"/></body></mujoco>";
    std::ofstream(dir + "arm.xml")
        << "<mujoco><worldbody><body name=\"upper\"><joint name=\"shoulder\" axis=\"0 1 0\"/>"
           "<geom type=\"sphere\" size=\"0.1\" mass=\"1\"/><include file=\"forearm.xml\"/>"
           "</body></worldbody></mujoco>";
  }
  MujocoArm arm = MujocoArm::from_file(dir + "arm.xml");
  ASSERT_EQ(arm.n_joints(), 2);
  std::remove((dir + "forearm.xml").c_str());
  std::remove((dir + "arm.xml").c_str());
  MujocoArm back = MujocoArm::from_string(arm.model_xml(), arm.config());
  ASSERT_EQ(back.n_joints(), 2);
  const VectorXd q = (VectorXd(2) << 0.3, -0.7).finished();
  EXPECT_EQ(back.mass_matrix(q), arm.mass_matrix(q));
  EXPECT_EQ(back.bias(q, VectorXd::Ones(2)), arm.bias(q, VectorXd::Ones(2)));
  EXPECT_EQ(back.model_xml(), arm.model_xml());
}

// MuJoCo's default warning handler appends to MUJOCO_LOG.TXT in the working folder: a fault
// in a step must leave no file behind (the warnings are kept on the arm instead).
TEST(MujocoArm, WarningsWriteNoLogFile) {
  const std::string dir = ::testing::TempDir() + "neurocore_mujoco_log/";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  char here[4096];
  ASSERT_NE(getcwd(here, sizeof here), nullptr);
  ASSERT_EQ(chdir(dir.c_str()), 0);
  MujocoArm arm = MujocoArm::from_file(kTwoLink);
  State x{VectorXd::Constant(2, 0.2), VectorXd::Zero(2)};
  EXPECT_EQ(arm.step(x, VectorXd::Constant(2, 1e14), 1e-4), Status::plant_fault);
  EXPECT_FALSE(std::ifstream("MUJOCO_LOG.TXT").good());
  ASSERT_EQ(chdir(here), 0);
  EXPECT_EQ(arm.warning_count(), 1);
}
