// RobotNominalModel (robot_nominal_model.hpp): the polarized Pinocchio regressor against
// Pinocchio's own M, Coriolis matrix and gravity, the closed-form two-link regressor against it,
// the stated errors, and the baselines over it under the real-time rules.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "neurocore/baseline_controllers.hpp"
#include "neurocore/pid_gravity.hpp"
#include "neurocore/robot_arm.hpp"
#include "neurocore/robot_nominal_model.hpp"
#include "neurocore/simulator.hpp"

namespace unevaluated_robot_baselines {
template <class T>
T& ref() noexcept;
}  // namespace unevaluated_robot_baselines

namespace {

using namespace neurocore;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using unevaluated_robot_baselines::ref;

static_assert(noexcept(ref<RobotNominalModel>().regressor_into(
    ref<const VectorXd>(), ref<const VectorXd>(), ref<const VectorXd>(), ref<const VectorXd>(),
    ref<MatrixXd>())));
static_assert(noexcept(ref<RobotNominalModel>().gravity_into(ref<const VectorXd>(),
                                                             ref<VectorXd>())));
static_assert(noexcept(ref<RobotNominalModel>().inverse_dynamics_into(
    ref<const VectorXd>(), ref<const VectorXd>(), ref<const VectorXd>(), ref<const VectorXd>(),
    ref<VectorXd>())));

const std::string kTwoLinkUrdf = NEUROCORE_TWO_LINK_URDF;

std::string robot_urdf(const std::string& relative) {
  const std::string dir = NEUROCORE_EXAMPLE_ROBOT_DATA_DIR;
  if (dir.empty()) return "";
  const std::string path = dir + "/" + relative;
  return std::ifstream(path) ? path : "";
}

RobotArmConfig with_friction_and_payload(Eigen::Index n, double payload) {
  RobotArmConfig c;
  c.nu = VectorXd::LinSpaced(n, 0.2, 0.6);
  c.kappa = VectorXd::LinSpaced(n, 0.5, 0.9);
  c.payload_mass = payload;
  c.payload_offset = Eigen::Vector3d(0.02, 0.0, 0.05);
  return c;
}

struct State {
  VectorXd q, qd, qr_d, qr_dd;
};

std::vector<State> random_states(Eigen::Index n, int count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  const auto vec = [&] {
    VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
    return v;
  };
  std::vector<State> states;
  for (int k = 0; k < count; ++k) states.push_back({vec(), vec(), vec(), vec()});
  return states;
}

// Y θ = M q''r + C(q, q') q'r + g + F(q'r), with C Pinocchio's computeCoriolisMatrix, to 1e-10
// (relative to the torque's size), and the exact model's inverse dynamics equal to RobotArm's
// (friction at v = q'), or RobotArm's rigid part plus F(v) at another v.
void expect_polarized_regressor_is_exact(const std::string& urdf, const RobotArmConfig& config,
                                         const std::vector<std::string>& locked = {}) {
  RobotArmConfig c = config;
  c.locked_joints = locked;
  RobotNominalModel model = RobotNominalModel::from_urdf_file(urdf, c);
  RobotArm arm = RobotArm::from_urdf_file(urdf, c);
  const Eigen::Index n = model.joints();
  ASSERT_EQ(model.parameter_count(), 12 * n);
  MatrixXd Y(n, model.parameter_count());
  for (const State& x : random_states(n, 30)) {
    model.regressor_into(x.q, x.qd, x.qr_d, x.qr_dd, Y);
    const VectorXd expected = model.mass_matrix(x.q) * x.qr_dd +
                              model.coriolis_matrix(x.q, x.qd) * x.qr_d + arm.gravity(x.q) +
                              arm.friction(x.qr_d);
    const double scale = 1 + expected.cwiseAbs().maxCoeff();
    EXPECT_LT((Y * model.parameters() - expected).cwiseAbs().maxCoeff(), 1e-10 * scale);
    VectorXd tau(n);
    model.inverse_dynamics_into(x.q, x.qd, x.qr_dd, x.qd, tau);
    const VectorXd truth = arm.inverse_dynamics(x.q, x.qd, x.qr_dd);
    EXPECT_LT((tau - truth).cwiseAbs().maxCoeff(), 1e-10 * (1 + truth.cwiseAbs().maxCoeff()));
    model.inverse_dynamics_into(x.q, x.qd, x.qr_dd, x.qr_d, tau);
    const VectorXd at_v = truth - arm.friction(x.qd) + arm.friction(x.qr_d);
    EXPECT_LT((tau - at_v).cwiseAbs().maxCoeff(), 1e-10 * (1 + at_v.cwiseAbs().maxCoeff()));
    VectorXd g(n);
    model.gravity_into(x.q, g);
    EXPECT_LT((g - arm.gravity(x.q)).cwiseAbs().maxCoeff(), 1e-10 * scale);
  }
}

TEST(RobotNominalModel, PolarizedRegressorMatchesPinocchiosCoriolisTwoLink) {
  expect_polarized_regressor_is_exact(kTwoLinkUrdf, with_friction_and_payload(2, 0.5));
}

TEST(RobotNominalModel, PolarizedRegressorMatchesPinocchiosCoriolisUr5AndPanda) {
  const std::string ur5 = robot_urdf("ur_description/urdf/ur5_robot.urdf");
  const std::string panda = robot_urdf("panda_description/urdf/panda.urdf");
  if (ur5.empty() || panda.empty()) GTEST_SKIP() << "example-robot-data not found";
  expect_polarized_regressor_is_exact(ur5, with_friction_and_payload(6, 1.0));
  expect_polarized_regressor_is_exact(panda, with_friction_and_payload(7, 1.0),
                                      {"panda_finger_joint1", "panda_finger_joint2"});
}

// The closed-form two-link regressor (nominal_model.hpp) against Pinocchio's on the shipped
// URDF of the same arm: the same torque for every θ-weighted combination, Y θ.
TEST(RobotNominalModel, TwoLinkClosedFormAgreesWithPinocchio) {
  RobotArmConfig c;
  c.nu = VectorXd::Constant(2, 0.4);
  c.kappa = VectorXd::Constant(2, 0.8);
  RobotNominalModel robot = RobotNominalModel::from_urdf_file(kTwoLinkUrdf, c);
  TwoLinkNominalModel closed{ArmParams{}};
  MatrixXd Yr(2, robot.parameter_count());
  NominalModel::Regressor Yc(2, closed.parameter_count());
  for (const State& x : random_states(2, 50)) {
    robot.regressor_into(x.q, x.qd, x.qr_d, x.qr_dd, Yr);
    closed.regressor_into(Vector2(x.q), Vector2(x.qd), Vector2(x.qr_d), Vector2(x.qr_dd), Yc);
    const VectorXd a = Yr * robot.parameters(), b = Yc * closed.parameters();
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * (1 + b.cwiseAbs().maxCoeff()));
  }
}

TEST(RobotNominalModel, ErrorsAreApplied) {
  const RobotArmConfig truth = with_friction_and_payload(2, 0.5);
  RobotArmConfig bare = truth;
  bare.payload_mass = 0;
  RobotArm bare_arm = RobotArm::from_urdf_file(kTwoLinkUrdf, bare);
  ModelErrors e;
  e.mass_scale = 1.2;
  e.payload_known = false;
  e.friction_scale = 0.5;
  RobotNominalModel model = RobotNominalModel::from_urdf_file(kTwoLinkUrdf, truth, e);
  EXPECT_EQ(model.config().payload_mass, 0.0);
  EXPECT_EQ(model.config().nu, 0.5 * truth.nu);
  EXPECT_EQ(model.config().kappa, 0.5 * truth.kappa);
  for (const State& x : random_states(2, 20)) {
    VectorXd g(2), tau(2);
    model.gravity_into(x.q, g);
    const VectorXd expected = 1.2 * bare_arm.gravity(x.q);  // links 20 % heavier, no payload
    EXPECT_LT((g - expected).cwiseAbs().maxCoeff(), 1e-10 * (1 + expected.norm()));
    // M scales too; friction halves
    model.inverse_dynamics_into(x.q, x.qd, x.qr_dd, x.qd, tau);
    const VectorXd rigid = bare_arm.inverse_dynamics(x.q, x.qd, x.qr_dd) - bare_arm.friction(x.qd);
    const VectorXd want = 1.2 * rigid + 0.5 * bare_arm.friction(x.qd);
    EXPECT_LT((tau - want).cwiseAbs().maxCoeff(), 1e-10 * (1 + want.norm()));
  }
  ModelErrors bad;
  bad.mass_scale = -1;
  EXPECT_THROW(RobotNominalModel::from_urdf_file(kTwoLinkUrdf, truth, bad), ConfigError);
  RobotArmConfig bad_config = truth;
  bad_config.nu = VectorXd::Constant(3, 0.1);
  EXPECT_THROW(RobotNominalModel::from_urdf_file(kTwoLinkUrdf, bad_config), ConfigError);
}

TEST(RobotNominalModel, BaselinesAllocateNothingPerTick) {
  const RobotArmConfig c = with_friction_and_payload(2, 0.5);
  const RobotNominalModel model = RobotNominalModel::from_urdf_file(kTwoLinkUrdf, c);
  const Eigen::Index n = model.joints();
  SlotineLiConfigT<Dynamic> sl(n);
  sl.Gamma = MatrixXd::Identity(model.parameter_count(), model.parameter_count());
  PDGravityControllerT<Dynamic> pg(PDGravityConfigT<Dynamic>(n), model);
  ComputedTorqueControllerT<Dynamic> ct(ComputedTorqueConfigT<Dynamic>(n), model);
  SlotineLiControllerT<Dynamic> sli(sl, model);
  for (ControllerT<Dynamic>* controller :
       std::initializer_list<ControllerT<Dynamic>*>{&pg, &ct, &sli}) {
    ControlOutputT<Dynamic> out(n);
    ReferenceSampleT<Dynamic> r(n);
    VectorXd q = VectorXd::Zero(n), qd = VectorXd::Zero(n);
    controller->step_into(q, qd, r, 1e-3, out);
    std::int64_t allocations;
    {
      nc_test::CountAllocations count;
      for (int k = 0; k < 500; ++k) {
        q.setConstant(std::sin(1e-3 * k));
        qd.setConstant(std::cos(1e-3 * k));
        r.q = 0.5 * q;
        controller->step_into(q, qd, r, 1e-3, out);
      }
      allocations = count.stop().total();
    }
    EXPECT_EQ(allocations, 0);
    EXPECT_FALSE(is_fault(out.status));
  }
}

// What Python's simulate() runs for a model-based controller on a 6- or 7-joint URDF robot
// (issue 27): the fixed-size C<N> on FixedSizeModel<N> of the robot's model, in simulate<N>
// over FixedSizePlant<N> of the RobotArm. Against the Dynamic run (C<Dynamic> on the model
// itself, simulate<Dynamic> over the robot), which every such run took before: the model, the
// plant and the loop are the same code, and the controllers' fixed and Dynamic forms compute
// the same bits (as NJointBits checks for the hybrid and PD), so the logs are equal to the bit
// over 0.2 s at 10 kHz (2000 ticks, with noise and a disturbance). (A fixed-size and a Dynamic
// Eigen product may associate differently; if one ever does here, the difference is rounding,
// of the order of 1e-16 relative per tick.) The step of the view, the model's calls and the
// loop allocate nothing.

template <int N, template <int> class C>
void expect_the_fixed_run_is_the_dynamic_run(RobotArm& robot, const RobotNominalModel& model,
                                             const typename C<Dynamic>::Config& dynamic_config,
                                             const char* name) {
  SCOPED_TRACE(name);
  typename C<N>::Config fixed_config;
  copy_fields(fixed_config, dynamic_config);
  C<Dynamic> dynamic(dynamic_config, model);
  C<N> fixed(fixed_config, FixedSizeModel<N>(model));
  SimConfigT<Dynamic> sd(N);
  sd.duration = 0.2;
  sd.q0 = VectorXd::LinSpaced(N, -0.4, 0.4);
  sd.noise_std_q.setConstant(1e-4);
  sd.disturbance.random_std.setConstant(0.5);
  SimConfigT<N> sf;
  copy_fields(sf, sd);
  const SinusoidReferenceT<Dynamic> rd(VectorXd::Constant(N, 0.2), VectorXd::LinSpaced(N, 1, 3),
                                       VectorXd::Zero(N), sd.q0);
  const SinusoidReferenceT<N> rf(rd.amplitude(), rd.frequency(), rd.phase(), rd.offset());
  RobotArm other = robot;  // a workspace of its own
  FixedSizePlant<N> view(other);
  const SimLog a = simulate(sd, robot, dynamic, rd);
  const SimLog b = simulate(sf, view, fixed, rf);
  EXPECT_FALSE(a.fixed_size);
  EXPECT_TRUE(b.fixed_size);
  ASSERT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.ticks, 2000);
  EXPECT_FALSE(a.diverged || b.diverged);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.sign_changes, b.sign_changes);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qd, b.qd);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.torque_variation, b.torque_variation);
  EXPECT_GT(a.torque_variation, 0.0);
  // a tick of the fixed-size controller on the view of the model allocates nothing
  ControlOutputT<N> out;
  ReferenceSampleT<N> r;
  Vector<N> q = Vector<N>::Zero(), qd = Vector<N>::Zero();
  fixed.step_into(q, qd, r, 1e-4, out);
  std::int64_t allocations;
  {
    nc_test::CountAllocations count;
    for (int k = 0; k < 300; ++k) {
      q.setConstant(std::sin(1e-3 * k));
      qd.setConstant(std::cos(1e-3 * k));
      r.q = 0.5 * q;
      fixed.step_into(q, qd, r, 1e-4, out);
    }
    allocations = count.stop().total();
  }
  EXPECT_EQ(allocations, 0);
}

template <int N>
void expect_every_baseline_runs_fixed_as_dynamic(const std::string& urdf,
                                                 const std::vector<std::string>& locked) {
  SCOPED_TRACE(N);
  RobotArmConfig c = with_friction_and_payload(N, 1.0);
  c.locked_joints = locked;
  RobotArm robot = RobotArm::from_urdf_file(urdf, c);
  ModelErrors errors;
  errors.mass_scale = 1.1;
  const RobotNominalModel model = RobotNominalModel::from_urdf_file(urdf, c, errors);
  ASSERT_EQ(model.joints(), N);
  const Eigen::Index p = model.parameter_count();
  SlotineLiConfigT<Dynamic> sl(N);
  sl.Gamma = 1e-3 * MatrixXd::Identity(p, p);
  expect_the_fixed_run_is_the_dynamic_run<N, PDGravityControllerT>(
      robot, model, PDGravityConfigT<Dynamic>(N), "PD + gravity");
  expect_the_fixed_run_is_the_dynamic_run<N, ComputedTorqueControllerT>(
      robot, model, ComputedTorqueConfigT<Dynamic>(N), "computed torque");
  expect_the_fixed_run_is_the_dynamic_run<N, SlotineLiControllerT>(robot, model, sl, "Slotine-Li");
  expect_the_fixed_run_is_the_dynamic_run<N, PIDGravityControllerT>(
      robot, model, PIDGravityConfigT<Dynamic>(N), "PID + gravity");
  // the view refuses a model of another joint count
  EXPECT_THROW(FixedSizeModel < N == 6 ? 7 : 6 > {model}, ConfigError);
}

TEST(RobotNominalModel, FixedSizeBaselinesOnUr5AndPandaRunTheDynamicRuns) {
  const std::string ur5 = robot_urdf("ur_description/urdf/ur5_robot.urdf");
  const std::string panda = robot_urdf("panda_description/urdf/panda.urdf");
  if (ur5.empty() || panda.empty()) GTEST_SKIP() << "example-robot-data not found";
  expect_every_baseline_runs_fixed_as_dynamic<6>(ur5, {});
  expect_every_baseline_runs_fixed_as_dynamic<7>(panda,
                                                 {"panda_finger_joint1", "panda_finger_joint2"});
}

}  // namespace
