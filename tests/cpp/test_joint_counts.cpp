// The core for n joints (N = 6, 7 and Dynamic): the defaults scale with n, fields of the wrong
// size are refused by name with both sizes, the identifier and hybrid steps match a hand
// computation, Dynamic(n) gives the bits of fixed N = n over long runs, a Dynamic input of the
// wrong size is a fault (never a crash), and the hybrid controller tracks a sinusoid on a
// six-joint plant written here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "neurocore/neurocore.hpp"

namespace {

using namespace neurocore;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A joint-count case: the template argument N and the run-time n (equal unless N is Dynamic).
template <int Nt, int nt>
struct Joints {
  static constexpr int N = Nt;
  static constexpr int n = nt;
};
using JointCases = ::testing::Types<Joints<6, 6>, Joints<7, 7>, Joints<Dynamic, 6>,
                                    Joints<Dynamic, 7>, Joints<Dynamic, 3>>;

template <int N>
IdentifierConfigT<N> identifier_config(Index n) {
  if constexpr (N == Dynamic)
    return IdentifierConfigT<N>(n);
  else
    return IdentifierConfigT<N>();
}
template <int N>
HybridConfigT<N> hybrid_config(Index n) {
  if constexpr (N == Dynamic)
    return HybridConfigT<N>(n);
  else
    return HybridConfigT<N>();
}
template <int N>
PDConfigT<N> pd_config(Index n) {
  if constexpr (N == Dynamic)
    return PDConfigT<N>(n);
  else
    return PDConfigT<N>();
}
template <int N>
ReferenceSampleT<N> sample_of(Index n) {
  return ReferenceSampleT<N>(n);
}

// Deterministic, joint-dependent test vectors.
template <int N>
Vector<N> ramp(Index n, double a, double b) {
  Vector<N> v(n);
  for (Index i = 0; i < n; ++i) v[i] = a + b * std::sin(1.3 * static_cast<double>(i) + a);
  return v;
}

// σ_i(z) = a_i / (1 + exp(-b_i z_i)) - c_i, eq. (6), written out again
VectorXd sigma_ref(const VectorXd& a, const VectorXd& b, const VectorXd& c, const VectorXd& z) {
  VectorXd s(z.size());
  for (Index i = 0; i < z.size(); ++i) s[i] = a[i] / (1.0 + std::exp(-b[i] * z[i])) - c[i];
  return s;
}

// A coupled, Hurwitz A and other unusual values, so that no term hides behind a diagonal.
template <int N>
IdentifierConfigT<N> unusual_identifier(Index n, IdentifierStructure structure) {
  IdentifierConfigT<N> c = identifier_config<N>(n);
  c.structure = structure;
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) {
      c.A(i, j) = i == j ? -3.0 - 0.1 * static_cast<double>(i) : 0.2 * std::cos(double(i + 2 * j));
      c.K_bar(i, j) = i == j ? 4.0 + static_cast<double>(i) : 0.3 * std::sin(double(2 * i + j));
      c.W0(i, j) = 0.5 * std::sin(double(3 * i + j + 1));
    }
  }
  c.sigma_a = ramp<N>(n, 1.5, 0.4);
  c.sigma_b = ramp<N>(n, 2.0, 0.8);
  c.sigma_c = ramp<N>(n, 0.3, 0.2);
  c.Lambda = ramp<N>(n, 1.2, 0.5);
  c.xhat0 = ramp<N>(n, 0.1, 0.3);
  c.eta_bar = 0.01;  // threshold 0.1: learning on in the test steps
  return c;
}

template <class J>
class NJoint : public ::testing::Test {};
TYPED_TEST_SUITE(NJoint, JointCases);

// --- defaults scale with n -------------------------------------------------------------------

TYPED_TEST(NJoint, DefaultsAreThePapersScaledToNJoints) {
  constexpr int N = TypeParam::N;
  const Index n = TypeParam::n;
  const MatrixXd I = MatrixXd::Identity(n, n);
  const IdentifierConfigT<N> c = identifier_config<N>(n);
  EXPECT_EQ(c.joints(), n);
  EXPECT_EQ(MatrixXd(c.A), -2.0 * I);
  EXPECT_EQ(VectorXd(c.sigma_a), VectorXd::Constant(n, 2.0));
  EXPECT_EQ(VectorXd(c.sigma_b), VectorXd::Constant(n, 2.0));
  EXPECT_EQ(VectorXd(c.sigma_c), VectorXd::Constant(n, 0.5));
  EXPECT_EQ(VectorXd(c.Lambda), VectorXd::Ones(n));
  EXPECT_EQ(MatrixXd(c.K_bar), 10.0 * I);
  EXPECT_EQ(MatrixXd(c.K), I);
  EXPECT_EQ(MatrixXd(c.W_bar), 0.5 * I);
  EXPECT_EQ(MatrixXd(c.Lambda_f), 2.0 * I);
  EXPECT_EQ(MatrixXd(c.D_sigma), 0.5 * I);
  EXPECT_EQ(MatrixXd(c.Q0), I);
  EXPECT_EQ(VectorXd(c.xhat0), VectorXd::Zero(n));
  EXPECT_EQ(MatrixXd(c.W0), MatrixXd::Ones(n, n));
  EXPECT_EQ(c.eta_bar, 1.0);
  const HybridConfigT<N> h = hybrid_config<N>(n);
  EXPECT_EQ(h.joints(), n);
  EXPECT_EQ(MatrixXd(h.Qc), I);
  EXPECT_EQ(h.k, 10.0);
  EXPECT_EQ(h.delta, 0.1);
  EXPECT_EQ(VectorXd(h.safety.torque_limit), VectorXd::Constant(n, kInf));
  EXPECT_EQ(VectorXd(h.safety.safe_torque), VectorXd::Zero(n));
  const PDConfigT<N> pd = pd_config<N>(n);
  EXPECT_EQ(pd.joints(), n);
  EXPECT_EQ(pd.kp, 10.0);
  EXPECT_EQ(pd.kd, 5.0);
  const ControlOutputT<N> out(n);
  EXPECT_EQ(VectorXd(out.tau), VectorXd::Zero(n));
  EXPECT_EQ(VectorXd(out.delta_star), VectorXd::Zero(n));

  // and the controllers built from them: Pc = I/4 (Aᵀ Pc + Pc A = -4 Pc = -I), threshold 1,
  // the solved gain is (2 - sqrt(2.5)) I as for two joints (docs/theory.md 3.4)
  const HybridControllerT<N> hybrid(h);
  EXPECT_LT((MatrixXd(hybrid.Pc()) - 0.25 * I).norm(), 1e-15);
  EXPECT_EQ(hybrid.identifier().dead_zone_threshold(), 1.0);
  IdentifierConfigT<N> solved = c;
  solved.gain_source = GainSource::solved;
  const DnnIdentifierT<N> id(solved);
  EXPECT_LT((MatrixXd(id.P()) - (2.0 - std::sqrt(2.5)) * I).norm(), 1e-13);
}

TEST(NJointConfig, DynamicConfigsWithoutAJointCountAreRefused) {
  try {
    DnnIdentifierT<Dynamic> id{IdentifierConfigT<Dynamic>{}};
    ADD_FAILURE() << "a 0-joint identifier was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("IdentifierConfig: expected at least 1 joint, got 0"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(PDControllerT<Dynamic>{PDConfigT<Dynamic>{}}, ConfigError);
  EXPECT_THROW(HybridControllerT<Dynamic>{HybridConfigT<Dynamic>{}}, ConfigError);
  // a fixed-size config cannot be built for another joint count
  try {
    IdentifierConfigT<6> c(5);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 6 joints, got 5"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(HybridConfigT<7>(6), ConfigError);
  EXPECT_THROW(SafetyConfigT<2>(3), ConfigError);
}

// --- wrong sizes are refused, naming the field and both sizes --------------------------------

void expect_message(const std::function<void()>& build, const std::string& message) {
  try {
    build();
    ADD_FAILURE() << "accepted; expected \"" << message << "\"";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "got \"" << e.what() << "\", expected \"" << message << "\"";
  }
}

TEST(NJointConfig, WrongSizesAreRefusedNamingTheFieldAndTheSizes) {
  using C = IdentifierConfigT<Dynamic>;
  const auto identifier = [](const std::function<void(C&)>& mutate) {
    return [mutate] {
      C c(6);
      mutate(c);
      DnnIdentifierT<Dynamic> id(c);
    };
  };
  const MatrixXd M5 = MatrixXd::Identity(5, 5);
  const VectorXd v5 = VectorXd::Ones(5);
  expect_message(identifier([&](C& c) { c.A = -M5; }), "IdentifierConfig.A: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.A = -MatrixXd::Identity(6, 5); }),
                 "IdentifierConfig.A: expected 6x6, got 6x5");
  expect_message(identifier([&](C& c) { c.sigma_a = v5; }),
                 "IdentifierConfig.sigma_a: expected 6, got 5");
  expect_message(identifier([&](C& c) { c.sigma_b = v5; }),
                 "IdentifierConfig.sigma_b: expected 6, got 5");
  expect_message(identifier([&](C& c) { c.sigma_c = v5; }),
                 "IdentifierConfig.sigma_c: expected 6, got 5");
  expect_message(identifier([&](C& c) { c.Lambda = VectorXd::Ones(7); }),
                 "IdentifierConfig.Lambda: expected 6, got 7");
  expect_message(identifier([&](C& c) { c.K_bar = M5; }),
                 "IdentifierConfig.K_bar: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.K = M5; }), "IdentifierConfig.K: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.W_bar = M5; }),
                 "IdentifierConfig.W_bar: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.Lambda_f = M5; }),
                 "IdentifierConfig.Lambda_f: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.D_sigma = M5; }),
                 "IdentifierConfig.D_sigma: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.Q0 = M5; }),
                 "IdentifierConfig.Q0: expected 6x6, got 5x5");
  expect_message(identifier([&](C& c) { c.xhat0 = v5; }),
                 "IdentifierConfig.xhat0: expected 6, got 5");
  expect_message(identifier([&](C& c) { c.W0 = MatrixXd::Ones(0, 0); }),
                 "IdentifierConfig.W0: expected 6x6, got 0x0");

  using H = HybridConfigT<Dynamic>;
  const auto hybrid = [](const std::function<void(H&)>& mutate) {
    return [mutate] {
      H c(6);
      mutate(c);
      HybridControllerT<Dynamic> h(c);
    };
  };
  expect_message(hybrid([&](H& c) { c.Qc = M5; }), "HybridConfig.Qc: expected 6x6, got 5x5");
  expect_message(hybrid([&](H& c) { c.identifier.A = -M5; }),
                 "IdentifierConfig.A: expected 6x6, got 5x5");
  expect_message(hybrid([&](H& c) { c.safety.torque_limit = v5; }),
                 "HybridConfig.safety.torque_limit: expected 6, got 5");
  expect_message(hybrid([&](H& c) { c.safety.safe_torque = VectorXd::Zero(7); }),
                 "HybridConfig.safety.safe_torque: expected 6, got 7");
  // sub-configs built for another joint count
  expect_message(
      hybrid([&](H& c) { c.safety = SafetyConfigT<Dynamic>(5); }),
      "HybridConfig.safety: expected 6 joints (those of HybridConfig.identifier), got 5");
  expect_message(
      hybrid([&](H& c) { c.identifier = IdentifierConfigT<Dynamic>(5); }),
      "HybridConfig.safety: expected 5 joints (those of HybridConfig.identifier), got 6");
  expect_message(
      [&] {
        PDConfigT<Dynamic> c(6);
        c.safety.torque_limit = v5;
        PDControllerT<Dynamic> pd(c);
      },
      "PDConfig.safety.torque_limit: expected 6, got 5");

  // references: every vector as long as the first
  const VectorXd v6 = VectorXd::Ones(6);
  expect_message([&] { SinusoidReferenceT<Dynamic>(v6, v5, v6, v6); },
                 "SinusoidReference.frequency: expected 6, got 5");
  expect_message([&] { SinusoidReferenceT<Dynamic>(v6, v6, v5, v6); },
                 "SinusoidReference.phase: expected 6, got 5");
  expect_message([&] { SinusoidReferenceT<Dynamic>(v6, v6, v6, v5); },
                 "SinusoidReference.offset: expected 6, got 5");
  expect_message([&] { SinusoidReferenceT<Dynamic>(VectorXd(), v6, v6, v6); },
                 "SinusoidReference.amplitude: expected at least 1 joint, got 0");
  expect_message([&] { ConstantReferenceT<Dynamic>{VectorXd()}; },
                 "ConstantReference.q: expected at least 1 joint, got 0");
  expect_message(
      [&] {
        SampledReferenceT<Dynamic>({0.0, 1.0, 2.0}, {v6, v6, v5});
      },
      "SampledReference.q[2]: expected 6, got 5");
}

// --- one step against a hand computation ------------------------------------------------------

TYPED_TEST(NJoint, IdentifierStepIsTheExplicitEulerUpdate) {
  constexpr int N = TypeParam::N;
  const Index n = TypeParam::n;
  using Vec = Vector<N>;
  for (IdentifierStructure structure :
       {IdentifierStructure::parallel, IdentifierStructure::series_parallel}) {
    const IdentifierConfigT<N> cfg = unusual_identifier<N>(n, structure);
    DnnIdentifierT<N> id(cfg);
    VectorXd xhat = cfg.xhat0;
    MatrixXd W = cfg.W0;
    const MatrixXd A = cfg.A, K_bar = cfg.K_bar;
    const VectorXd Lambda = cfg.Lambda;
    const double dt = 1e-3;
    for (int k = 0; k < 3; ++k) {
      const Vec q = ramp<N>(n, 0.3 - 0.1 * k, 0.4), qd = ramp<N>(n, 1.2 - 0.1 * k, -0.7);
      const Vec u = ramp<N>(n, -0.5 + k, 2.0);
      const VectorXd qbar = VectorXd(qd) + Lambda.cwiseProduct(VectorXd(q));
      const VectorXd delta = xhat - qbar;
      const VectorXd s = sigma_ref(cfg.sigma_a, cfg.sigma_b, cfg.sigma_c,
                                   structure == IdentifierStructure::parallel ? xhat : qbar);
      ASSERT_GT(delta.norm(), 0.1);  // learning on
      ASSERT_EQ(id.measure(q, qd), Status::ok);
      EXPECT_LT((VectorXd(id.qbar()) - qbar).norm(), 1e-15);
      EXPECT_LT((VectorXd(id.neural_term()) - W * s).norm(), 1e-14);
      Vec xhat_term(n);  // W σ(x̂) whatever the structure, into the caller's buffer
      id.neural_term_xhat_into(xhat_term);
      EXPECT_LT(
          (VectorXd(xhat_term) - W * sigma_ref(cfg.sigma_a, cfg.sigma_b, cfg.sigma_c, xhat)).norm(),
          1e-14);
      Vec sigma_out(n);
      id.sigma_into(q, sigma_out);
      EXPECT_LT(
          (VectorXd(sigma_out) - sigma_ref(cfg.sigma_a, cfg.sigma_b, cfg.sigma_c, VectorXd(q)))
              .norm(),
          1e-15);
      const VectorXd xhat_next = xhat + dt * (A * xhat + W * s + VectorXd(u));
      const MatrixXd W_next = W - dt * K_bar * delta * s.transpose();
      ASSERT_EQ(id.update(u, dt), Status::ok);
      EXPECT_TRUE(id.learning_active());
      EXPECT_LT((VectorXd(id.error()) - delta).norm(), 1e-15);
      EXPECT_LT((VectorXd(id.xhat()) - xhat_next).norm(), 1e-14);
      EXPECT_LT((MatrixXd(id.W()) - W_next).norm(), 1e-13);
      xhat = xhat_next;
      W = W_next;
    }
    id.reset();
    EXPECT_EQ(VectorXd(id.xhat()), VectorXd(cfg.xhat0));
    EXPECT_EQ(MatrixXd(id.W()), MatrixXd(cfg.W0));
  }
}

TYPED_TEST(NJoint, HybridStepTermsMatchAHandComputation) {
  constexpr int N = TypeParam::N;
  const Index n = TypeParam::n;
  for (SwitchingLaw law : {SwitchingLaw::boundary_layer, SwitchingLaw::sign}) {
    for (auto [structure, regressor] :
         {std::pair{IdentifierStructure::parallel, U1Regressor::identifier},
          std::pair{IdentifierStructure::parallel, U1Regressor::xhat},
          std::pair{IdentifierStructure::series_parallel, U1Regressor::identifier},
          std::pair{IdentifierStructure::series_parallel, U1Regressor::xhat}}) {
      HybridConfigT<N> cfg = hybrid_config<N>(n);
      cfg.identifier = unusual_identifier<N>(n, structure);
      cfg.switching = law;
      cfg.u1_regressor = regressor;
      cfg.k = 7.0;
      cfg.delta = 0.1;
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j < n; ++j)
          cfg.Qc(i, j) = i == j ? 2.0 + 0.1 * static_cast<double>(i) : (i + j == 3 ? 0.2 : 0.0);
      HybridControllerT<N> hybrid(cfg);
      ReferenceSampleT<N> ref = sample_of<N>(n);
      ref.q = ramp<N>(n, 0.35, 0.3);
      ref.qd = ramp<N>(n, 1.0, 0.5);
      ref.qdd = ramp<N>(n, -0.5, 2.0);
      // q̄ - x* alternates inside and outside the boundary layer δ = 0.1
      const VectorXd L = cfg.identifier.Lambda;
      const VectorXd x_star = VectorXd(ref.qd) + L.cwiseProduct(VectorXd(ref.q));
      VectorXd want_delta(n);
      for (Index i = 0; i < n; ++i) want_delta[i] = i % 2 ? -0.3 - 0.01 * i : 0.045 - 0.01 * i;
      const Vector<N> q = ramp<N>(n, 0.3, -0.4);
      const Vector<N> qd = x_star + want_delta - L.cwiseProduct(VectorXd(q));
      const ControlOutputT<N> out = hybrid.step(q, qd, ref, 1e-4);
      ASSERT_EQ(out.status, Status::ok);

      const MatrixXd A = cfg.identifier.A;
      const VectorXd qbar = VectorXd(qd) + L.cwiseProduct(VectorXd(q));
      const VectorXd phi = VectorXd(ref.qdd) + L.cwiseProduct(VectorXd(ref.qd));
      const IdentifierConfigT<N>& ic = cfg.identifier;
      // σ of the identifier (σ(x̂) parallel, σ(q̄) series-parallel) and σ of u1 (the same, or
      // σ(x̂) when u1_regressor = xhat)
      const VectorXd sig =
          sigma_ref(ic.sigma_a, ic.sigma_b, ic.sigma_c,
                    structure == IdentifierStructure::parallel ? VectorXd(ic.xhat0) : qbar);
      const VectorXd sig_u1 =
          regressor == U1Regressor::xhat
              ? sigma_ref(ic.sigma_a, ic.sigma_b, ic.sigma_c, VectorXd(ic.xhat0))
              : sig;
      const VectorXd u1 = phi - A * x_star - MatrixXd(ic.W0) * sig_u1;
      const VectorXd delta_star = qbar - x_star;
      VectorXd sw(n);
      for (Index i = 0; i < n; ++i) {
        const double z = delta_star[i];
        if (law == SwitchingLaw::boundary_layer)
          sw[i] = std::abs(z) < 0.1 ? z / 0.1 : (z > 0 ? 1.0 : -1.0);
        else
          sw[i] = z > 0 ? 1.0 : (z < 0 ? -1.0 : 0.0);
      }
      const MatrixXd Pc = hybrid.Pc();
      const VectorXd u2 = -cfg.k * Pc.inverse() * sw;
      EXPECT_LT((delta_star - want_delta).norm(), 1e-13);
      EXPECT_LT((VectorXd(out.delta_star) - delta_star).norm(), 1e-15);
      EXPECT_LT((VectorXd(out.u1) - u1).norm(), 1e-13);
      EXPECT_LT((VectorXd(out.u2) - u2).norm(), 1e-12);
      EXPECT_LT((VectorXd(out.tau) - (u1 + u2)).norm(), 1e-12);
      // Pc solves Aᵀ Pc + Pc A = -Qc
      EXPECT_LT((A.transpose() * Pc + Pc * A + MatrixXd(cfg.Qc)).norm(), 1e-13);
      // the identifier stepped with the torque applied
      const VectorXd xhat1 =
          VectorXd(ic.xhat0) + 1e-4 * (A * VectorXd(ic.xhat0) + MatrixXd(ic.W0) * sig + u1 + u2);
      EXPECT_LT((VectorXd(hybrid.identifier().xhat()) - xhat1).norm(), 1e-14);
    }
  }
}

TYPED_TEST(NJoint, PDIsMinusKpEMinusKdEdot) {
  constexpr int N = TypeParam::N;
  const Index n = TypeParam::n;
  PDConfigT<N> cfg = pd_config<N>(n);
  cfg.kp = 7.0;
  cfg.kd = 3.0;
  PDControllerT<N> pd(cfg);
  ReferenceSampleT<N> ref = sample_of<N>(n);
  ref.q = ramp<N>(n, 0.2, 1.0);
  ref.qd = ramp<N>(n, -0.3, 0.5);
  const Vector<N> q = ramp<N>(n, 0.5, -1.0), qd = ramp<N>(n, 0.1, 2.0);
  const ControlOutputT<N> out = pd.step(q, qd, ref, 1e-4);
  EXPECT_EQ(out.status, Status::ok);
  EXPECT_EQ(VectorXd(out.tau), VectorXd(-7.0 * (q - ref.q) - 3.0 * (qd - ref.qd)));
}

// --- Dynamic(n) gives the bits of fixed N = n -------------------------------------------------

bool same_bits(const MatrixXd& a, const MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Runs fixed N and Dynamic(N) side by side through the same closed loop (a crude plant so
// that the states move: q'' = τ / 10 - q'), comparing every output and identifier state.
template <int N>
void expect_dynamic_equals_fixed(IdentifierStructure structure, SwitchingLaw law, bool solved_gain,
                                 bool robust, int ticks) {
  SCOPED_TRACE("N = " + std::to_string(N));
  HybridConfigT<N> fixed_cfg;
  fixed_cfg.identifier = unusual_identifier<N>(N, structure);
  fixed_cfg.identifier.eta_bar = 0.3;  // the dead zone switches on and off along the run
  fixed_cfg.switching = law;
  fixed_cfg.safety.torque_limit = Vector<N>::Constant(25.0);
  if (solved_gain) fixed_cfg.identifier.gain_source = GainSource::solved;
  if (robust) {
    fixed_cfg.identifier.leakage = 0.05;
    fixed_cfg.identifier.w_max = 3.0;
  }
  // the same configuration, field by field, in dynamic storage
  HybridConfigT<Dynamic> dyn_cfg(N);
  {
    const IdentifierConfigT<N>& f = fixed_cfg.identifier;
    IdentifierConfigT<Dynamic>& d = dyn_cfg.identifier;
    d.structure = f.structure;
    d.A = f.A;
    d.sigma_a = f.sigma_a;
    d.sigma_b = f.sigma_b;
    d.sigma_c = f.sigma_c;
    d.Lambda = f.Lambda;
    d.gain_source = f.gain_source;
    d.K_bar = f.K_bar;
    d.K = f.K;
    d.W_bar = f.W_bar;
    d.Lambda_f = f.Lambda_f;
    d.D_sigma = f.D_sigma;
    d.Q0 = f.Q0;
    d.eta_bar = f.eta_bar;
    d.xhat0 = f.xhat0;
    d.W0 = f.W0;
    d.leakage = f.leakage;
    d.w_max = f.w_max;
    dyn_cfg.switching = fixed_cfg.switching;
    dyn_cfg.Qc = fixed_cfg.Qc;
    dyn_cfg.safety.torque_limit = fixed_cfg.safety.torque_limit;
  }
  HybridControllerT<N> fixed(fixed_cfg);
  HybridControllerT<Dynamic> dyn(dyn_cfg);
  ASSERT_TRUE(same_bits(fixed.Pc(), dyn.Pc()));
  ASSERT_TRUE(same_bits(fixed.identifier().gain(), dyn.identifier().gain()));
  ASSERT_EQ(fixed.identifier().dead_zone_threshold(), dyn.identifier().dead_zone_threshold());

  PDConfigT<N> pd_fixed_cfg;
  pd_fixed_cfg.safety.torque_limit = Vector<N>::Constant(8.0);
  PDConfigT<Dynamic> pd_dyn_cfg(N);
  pd_dyn_cfg.safety.torque_limit = pd_fixed_cfg.safety.torque_limit;
  PDControllerT<N> pd_fixed(pd_fixed_cfg);
  PDControllerT<Dynamic> pd_dyn(pd_dyn_cfg);
  DnnIdentifierT<N> obs_fixed(fixed_cfg.identifier);
  DnnIdentifierT<Dynamic> obs_dyn(dyn_cfg.identifier);

  const Vector<N> amp = ramp<N>(N, 0.8, 0.3), freq = ramp<N>(N, 1.0, 0.5);
  Vector<N> freq_shared = freq;
  freq_shared[N - 1] = freq[0];  // two joints of one frequency share a sincos
  const Vector<N> phase = ramp<N>(N, 0.2, 1.0), offset = ramp<N>(N, -0.1, 0.2);
  const SinusoidReferenceT<N> sin_fixed(amp, freq_shared, phase, offset);
  const SinusoidReferenceT<Dynamic> sin_dyn(amp, freq_shared, phase, offset);
  std::vector<double> knots;
  std::vector<Vector<N>> q_fixed;
  std::vector<VectorXd> q_dyn;
  for (int k = 0; k <= 40; ++k) {
    knots.push_back(0.05 * k);
    q_fixed.push_back(ramp<N>(N, 0.1 * std::sin(0.3 * k), 0.5 * std::cos(0.2 * k)));
    q_dyn.push_back(q_fixed.back());
  }
  const SampledReferenceT<N> spl_fixed(knots, q_fixed);
  const SampledReferenceT<Dynamic> spl_dyn(knots, q_dyn);

  ReferenceSampleT<N> r_fixed;
  ReferenceSampleT<Dynamic> r_dyn(N);
  ControlOutputT<N> out_fixed;
  ControlOutputT<Dynamic> out_dyn(N);
  Vector<N> q = ramp<N>(N, 0.2, 0.5), qd = ramp<N>(N, 1.0, 1.0);
  const double dt = 1e-3;
  for (int k = 0; k < ticks; ++k) {
    const double t = dt * k;
    const bool sampled = (k / 500) % 2 == 1;
    (sampled ? static_cast<const ReferenceT<N>&>(spl_fixed) : sin_fixed).sample_into(t, r_fixed);
    (sampled ? static_cast<const ReferenceT<Dynamic>&>(spl_dyn) : sin_dyn).sample_into(t, r_dyn);
    ASSERT_TRUE(same_bits(r_fixed.q, r_dyn.q) && same_bits(r_fixed.qd, r_dyn.qd) &&
                same_bits(r_fixed.qdd, r_dyn.qdd))
        << "reference, tick " << k;
    Vector<N> q_meas = q;
    if (k % 211 == 0) q_meas[k % N] = kNaN;  // the fault path too
    fixed.step_into(q_meas, qd, r_fixed, dt, out_fixed);
    dyn.step_into(VectorXd(q_meas), VectorXd(qd), r_dyn, dt, out_dyn);
    ASSERT_EQ(out_fixed.status, out_dyn.status) << "tick " << k;
    ASSERT_TRUE(same_bits(out_fixed.tau, out_dyn.tau) && same_bits(out_fixed.u1, out_dyn.u1) &&
                same_bits(out_fixed.u2, out_dyn.u2) &&
                same_bits(out_fixed.delta_star, out_dyn.delta_star))
        << "hybrid, tick " << k;
    ASSERT_TRUE(same_bits(fixed.identifier().W(), dyn.identifier().W()) &&
                same_bits(fixed.identifier().xhat(), dyn.identifier().xhat()))
        << "identifier, tick " << k;
    const ControlOutputT<N> pf = pd_fixed.step(q_meas, qd, r_fixed, dt);
    const ControlOutputT<Dynamic> pdn = pd_dyn.step(VectorXd(q_meas), VectorXd(qd), r_dyn, dt);
    ASSERT_EQ(pf.status, pdn.status);
    ASSERT_TRUE(same_bits(pf.tau, pdn.tau)) << "PD, tick " << k;
    ASSERT_EQ(obs_fixed.step(q_meas, qd, out_fixed.tau, dt),
              obs_dyn.step(VectorXd(q_meas), VectorXd(qd), VectorXd(out_fixed.tau), dt));
    ASSERT_TRUE(same_bits(obs_fixed.W(), obs_dyn.W()) &&
                same_bits(obs_fixed.xhat(), obs_dyn.xhat()))
        << "observer, tick " << k;
    // a crude plant, so that the inputs move with the torque
    const Vector<N> qdd = out_fixed.tau / 10.0 - qd;
    qd += dt * qdd;
    q += dt * qd;
  }
}

TEST(NJointBits, DynamicEqualsFixedBitForBitOverManyTicks) {
  for (IdentifierStructure s :
       {IdentifierStructure::parallel, IdentifierStructure::series_parallel}) {
    for (SwitchingLaw law : {SwitchingLaw::boundary_layer, SwitchingLaw::sign}) {
      const bool solved = law == SwitchingLaw::sign, robust = s == IdentifierStructure::parallel;
      expect_dynamic_equals_fixed<2>(s, law, solved, robust, 3000);
      expect_dynamic_equals_fixed<6>(s, law, solved, robust, 3000);
      expect_dynamic_equals_fixed<7>(s, law, solved, robust, 3000);
    }
  }
}

// --- Dynamic inputs of the wrong size are faults, never a crash or an allocation ---------------

TEST(NJointSizes, WrongSizedDynamicInputsAreFaults) {
  HybridConfigT<Dynamic> cfg(6);
  HybridControllerT<Dynamic> hybrid(cfg);
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(6)};
  ReferenceSampleT<Dynamic> ref(6);
  ControlOutputT<Dynamic> out(6);
  const VectorXd q = VectorXd::Constant(6, 0.1), qd = VectorXd::Constant(6, 0.2);
  hybrid.step_into(q, qd, ref, 1e-4, out);
  ASSERT_EQ(out.status, Status::ok);
  const VectorXd tau = out.tau;
  const MatrixXd W = hybrid.identifier().W();
  const VectorXd q5 = VectorXd::Constant(5, 0.1);
  ReferenceSampleT<Dynamic> ref7(7);
  for (int c = 0; c < 3; ++c) {
    hybrid.step_into(c == 0 ? q5 : q, c == 1 ? q5 : qd, c == 2 ? ref7 : ref, 1e-4, out);
    EXPECT_EQ(out.status, Status::measurement_fault) << c;
    EXPECT_EQ(out.tau, tau) << c;  // hold_last
    EXPECT_EQ(hybrid.identifier().W(), W) << c;
    EXPECT_EQ(out.tau.size(), 6);
  }
  // an output of the wrong size: only its status is written, the controller is not stepped
  ControlOutputT<Dynamic> small(5);
  hybrid.step_into(q, qd, ref, 1e-4, small);
  EXPECT_EQ(small.status, Status::measurement_fault);
  EXPECT_EQ(small.tau, VectorXd::Zero(5));
  pd.step_into(q, qd, ref, 1e-4, small);
  EXPECT_EQ(small.status, Status::measurement_fault);
  EXPECT_EQ(pd.step(q5, qd, ref, 1e-4).status, Status::measurement_fault);
  // the identifier: a measurement of the wrong size, then an input of the wrong size
  DnnIdentifierT<Dynamic> id(cfg.identifier);
  EXPECT_EQ(id.measure(q5, qd), Status::measurement_fault);
  EXPECT_FALSE(id.qbar().allFinite());
  EXPECT_EQ(id.step(q, qd, VectorXd::Zero(5), 1e-4), Status::measurement_fault);
  EXPECT_EQ(id.xhat(), VectorXd(cfg.identifier.xhat0));
  // the safety guard: a torque of the wrong size is flagged and left alone; an invalid config
  // is refused when the guard is built
  SafetyGuardT<Dynamic> guard(cfg.safety);
  VectorXd tau5 = VectorXd::Constant(5, 3.0);
  Status st = Status::ok;
  guard.on_valid_into(tau5, st);
  EXPECT_EQ(st, Status::measurement_fault);
  st = Status::ok;
  guard.on_fault_into(st, tau5);
  EXPECT_EQ(st, Status::measurement_fault);
  EXPECT_EQ(tau5, VectorXd::Constant(5, 3.0));
  SafetyConfigT<Dynamic> bad_safety(6);
  bad_safety.safe_torque = VectorXd::Zero(5);
  EXPECT_THROW(SafetyGuardT<Dynamic>{bad_safety}, ConfigError);
  // references leave a sample of the wrong size untouched
  const SinusoidReferenceT<Dynamic> sinusoid(VectorXd::Ones(6), VectorXd::Ones(6),
                                             VectorXd::Zero(6), VectorXd::Zero(6));
  ReferenceSampleT<Dynamic> wrong(5);
  sinusoid.sample_into(1.0, wrong);
  EXPECT_EQ(wrong.q, VectorXd::Zero(5));
  EXPECT_EQ(sinusoid.sample(1.0).q.size(), 6);
}

// --- closed loop: six joints tracking a sinusoid -----------------------------------------------

// Six decoupled unit-inertia joints with viscous and Coulomb friction, q_i'' = τ_i - ν q_i' -
// κ sgn(q_i'), integrated by RK4 with the torque held over the step. The identifier's model
// (x̂' = A x̂ + W σ + u) is far from this plant, so the sliding-mode term must absorb the
// mismatch, as on the paper's arm.
struct DecoupledPlant {
  double nu = 0.4, kappa = 0.8;
  VectorXd accel(const VectorXd& qd, const VectorXd& tau) const {
    VectorXd a(qd.size());
    for (Index i = 0; i < qd.size(); ++i)
      a[i] = tau[i] - nu * qd[i] - kappa * (qd[i] > 0 ? 1.0 : (qd[i] < 0 ? -1.0 : 0.0));
    return a;
  }
  void step(VectorXd& q, VectorXd& qd, const VectorXd& tau, double dt) const {
    const VectorXd k1q = qd, k1v = accel(qd, tau);
    const VectorXd k2q = qd + 0.5 * dt * k1v, k2v = accel(k2q, tau);
    const VectorXd k3q = qd + 0.5 * dt * k2v, k3v = accel(k3q, tau);
    const VectorXd k4q = qd + dt * k3v, k4v = accel(k4q, tau);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
};

template <int N>
double closed_loop_error(const HybridConfigT<N>& cfg, double* pd_error) {
  const Index n = 6;
  HybridControllerT<N> hybrid(cfg);
  PDControllerT<N> pd(pd_config<N>(n));
  Vector<N> amp(n), freq(n), phase(n), offset(n);
  for (Index i = 0; i < n; ++i) {
    amp[i] = 0.5 + 0.1 * static_cast<double>(i);
    freq[i] = 0.5 + 0.3 * static_cast<double>(i);
    phase[i] = 0.7 * static_cast<double>(i);
    offset[i] = 0.1 * static_cast<double>(i) - 0.2;
  }
  const SinusoidReferenceT<N> reference(amp, freq, phase, offset);
  const DecoupledPlant plant;
  const double dt = 1e-4, settle = 5.0, horizon = 10.0;
  double worst[2] = {0, 0};
  for (int c = 0; c < 2; ++c) {
    ControllerT<N>& ctrl = c == 0 ? static_cast<ControllerT<N>&>(hybrid) : pd;
    VectorXd q = VectorXd::Zero(n), qd = VectorXd::Constant(n, 1.0);
    ReferenceSampleT<N> ref(n);
    ControlOutputT<N> out(n);
    const auto steps = static_cast<int>(std::llround(horizon / dt));
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt;
      reference.sample_into(t, ref);
      ctrl.step_into(q, qd, ref, dt, out);
      if (is_fault(out.status)) return kInf;
      if (t >= settle)
        worst[c] = std::max(worst[c], (VectorXd(q - VectorXd(ref.q))).cwiseAbs().maxCoeff());
      plant.step(q, qd, VectorXd(out.tau), dt);
    }
  }
  if (pd_error) *pd_error = worst[1];
  return worst[0];
}

TEST(NJointClosedLoop, HybridTracksASinusoidOnSixDecoupledJoints) {
  double pd_fixed = 0, pd_dyn = 0;
  const double fixed = closed_loop_error<6>(HybridConfigT<6>{}, &pd_fixed);
  const double dyn = closed_loop_error<Dynamic>(HybridConfigT<Dynamic>(6), &pd_dyn);
  // once Δ* stays inside the boundary layer, |e_i| is at most δ / λ_i = 0.1 (docs/theory.md 4)
  EXPECT_LT(fixed, 0.1);
  EXPECT_EQ(fixed, dyn);  // and Dynamic(6) is the same controller
  EXPECT_EQ(pd_fixed, pd_dyn);
  EXPECT_GT(pd_fixed, 3 * fixed);  // far better than PD on the same plant
  std::printf("max |e_i| for t >= 5 s: hybrid %.4g rad, PD %.4g rad\n", fixed, pd_fixed);
}

}  // namespace

// --- bounds: the joint-count cap, enum fields, and the same checks for every size -------------

// The one list of joint counts (types.hpp) is the paper's 2, then 6, 7 and Dynamic, and every
// header's list of templates (NEUROCORE_DECLARE_TEMPLATES) gives each its two-joint alias: a
// count dropped from the list, or an alias from a header's list, fails to compile here.
#define NEUROCORE_TEST_COUNT_(N) N,
constexpr int kListedJointCounts[] = {NEUROCORE_FOR_EACH_JOINT_COUNT(NEUROCORE_TEST_COUNT_)};
#undef NEUROCORE_TEST_COUNT_
static_assert(sizeof(kListedJointCounts) == 4 * sizeof(int) && kListedJointCounts[0] == 2 &&
              kListedJointCounts[1] == 6 && kListedJointCounts[2] == 7 &&
              kListedJointCounts[3] == Dynamic);
static_assert(detail::is_instantiated_joint_count<7>() &&
              !detail::is_instantiated_joint_count<3>());
#define NEUROCORE_TEST_ALIAS_(KIND, TEMPLATE, ALIAS) +std::is_same_v<ALIAS, TEMPLATE<2>>
constexpr int kTwoJointAliases = 0                          //
    NEUROCORE_CONTROLLERS_TEMPLATES(NEUROCORE_TEST_ALIAS_)  //
    NEUROCORE_IDENTIFIER_TEMPLATES(NEUROCORE_TEST_ALIAS_)   //
    NEUROCORE_REFERENCE_TEMPLATES(NEUROCORE_TEST_ALIAS_)    //
    NEUROCORE_SIMULATOR_TEMPLATES(NEUROCORE_TEST_ALIAS_)    //
    NEUROCORE_BASELINES_TEMPLATES(NEUROCORE_TEST_ALIAS_)    //
    NEUROCORE_PID_GRAVITY_TEMPLATES(NEUROCORE_TEST_ALIAS_)  //
    NEUROCORE_PLANT_TEMPLATES(NEUROCORE_TEST_ALIAS_)        //
    NEUROCORE_NOMINAL_MODEL_TEMPLATES(NEUROCORE_TEST_ALIAS_);
#undef NEUROCORE_TEST_ALIAS_
static_assert(kTwoJointAliases == 29, "the two-joint aliases of the headers' lists");
static_assert(std::is_same_v<PDGravityController, PDGravityControllerT<2>> &&
              std::is_same_v<SimConfig, SimConfigT<2>> && std::is_same_v<ArmState, ArmStateT<2>>);

TEST(NJointBounds, EveryConstructorRefusesMoreThanKMaxJointsBeforeAllocating) {
  // 2^31 joints would ask for gigabytes per vector and terabytes per matrix: the refusal has to
  // come first (an allocation of that size would throw bad_alloc or get the process killed)
  const Index huge = Index{1} << 31;
  const std::string at_most = "expected at most 64 joints (neurocore::kMaxJoints), got ";
  expect_message([&] { SafetyConfigT<Dynamic> c(huge); }, "SafetyConfig: " + at_most);
  expect_message([&] { PDConfigT<Dynamic> c(huge); }, "SafetyConfig: " + at_most);
  expect_message([&] { HybridConfigT<Dynamic> c(huge); }, "IdentifierConfig: " + at_most);
  expect_message([&] { IdentifierConfigT<Dynamic> c(huge); }, "IdentifierConfig: " + at_most);
  expect_message([&] { SimConfigT<Dynamic> c(huge); }, "SimConfig: " + at_most);
  expect_message([&] { DisturbanceT<Dynamic> c(huge); }, "Disturbance: " + at_most);
  expect_message([&] { ControlOutputT<Dynamic> c(huge); }, "ControlOutput: " + at_most);
  expect_message([&] { ReferenceSampleT<Dynamic> c(huge); }, "ReferenceSample: " + at_most);
  expect_message([&] { IdentifierConfigT<Dynamic> c(kMaxJoints + 1); },
                 at_most + std::to_string(kMaxJoints + 1));
  // the cap itself is a valid count: a 64-joint PD controller builds and steps
  PDControllerT<Dynamic> pd{PDConfigT<Dynamic>(kMaxJoints)};
  const ReferenceSampleT<Dynamic> ref(kMaxJoints);
  const ControlOutputT<Dynamic> out =
      pd.step(VectorXd::Ones(kMaxJoints), VectorXd::Zero(kMaxJoints), ref, 1e-4);
  EXPECT_EQ(out.status, Status::ok);
  EXPECT_EQ(out.tau, VectorXd::Constant(kMaxJoints, -10.0));  // -kp (q - q*)
}

template <class Config, class Enum>
void expect_enum_refused(Config c, Enum Config::*field, const std::string& message) {
  c.*field = static_cast<Enum>(7);
  expect_message([&] { c.validate(); }, message);
}

TEST(NJointBounds, ValidateRefusesEnumValuesOutsideTheirRange) {
  expect_enum_refused(SafetyConfigT<Dynamic>(3), &SafetyConfigT<Dynamic>::fault_torque,
                      "SafetyConfig.fault_torque must be one of hold_last, zero, got 7");
  expect_enum_refused(HybridConfigT<Dynamic>(3), &HybridConfigT<Dynamic>::switching,
                      "HybridConfig.switching must be one of boundary_layer, sign, got 7");
  expect_enum_refused(HybridConfig{}, &HybridConfig::u1_regressor,
                      "HybridConfig.u1_regressor must be one of identifier, xhat, got 7");
  expect_enum_refused(IdentifierConfigT<6>{}, &IdentifierConfigT<6>::structure,
                      "IdentifierConfig.structure must be one of parallel, series_parallel");
  expect_enum_refused(IdentifierConfig{}, &IdentifierConfig::gain_source,
                      "IdentifierConfig.gain_source must be one of direct, solved, got 7");
  expect_enum_refused(SimConfig{}, &SimConfig::integrator,
                      "SimConfig.integrator must be one of rk4, semi_implicit_euler, got 7");
  expect_enum_refused(ArmParams{}, &ArmParams::friction_model,
                      "ArmParams.friction_model must be one of sign, smooth, got 7");
  // nested: the owner's validate() reaches the safety config's enum
  PDConfigT<7> pd;
  pd.safety.fault_torque = static_cast<FaultTorque>(2);
  expect_message([&] { PDControllerT<7> c(pd); },
                 "PDConfig.safety.fault_torque must be one of hold_last, zero, got 2");
}

// Qc = 1e-300 I is positive definite, but k Pc⁻¹ ~ 4e301 saturates every torque: the two-joint
// config used to be refused only because the 2x2 closed-form inverse overflowed, while the LU
// of three joints stayed finite and the controller was built. Every size gets the same check.
TEST(NJointBounds, AnUnusablySmallQcIsRefusedForEveryJointCount) {
  const auto refused = [](auto config) {
    using Config = decltype(config);
    const Index n = config.joints();
    config.Qc = 1e-300 * Config::Mat::Identity(n, n);
    expect_message([&] { config.validate(); }, "HybridConfig.Qc must be a scale for which");
    config.Qc = 1e-6 * Config::Mat::Identity(n, n);  // small but usable: k Pc⁻¹ = 4e7 I
    config.validate();
  };
  refused(HybridConfig{});
  refused(HybridConfigT<6>{});
  refused(HybridConfigT<7>{});
  refused(HybridConfigT<Dynamic>(2));
  refused(HybridConfigT<Dynamic>(3));
  refused(HybridConfigT<Dynamic>(kMaxJoints));
}
