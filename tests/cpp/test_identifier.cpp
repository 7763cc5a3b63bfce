// The dynamic neural network identifier of docs/theory.md section 3: configuration, one
// explicit-Euler step against a hand computation, the dead zone, the solved gains, the robust
// modifications, the fault paths, and its behaviour over long runs (Remark 4; the paper's Figs. 2,
// 3).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "neurocore/neurocore.hpp"
#include "test_util.hpp"

namespace {

using namespace neurocore;

using nc_test::kInf;
using nc_test::kNaN;
using nc_test::sigma_ref;

void expect_config_error(const std::function<void(IdentifierConfig&)>& mutate,
                         std::initializer_list<const char*> words) {
  IdentifierConfig cfg;
  mutate(cfg);
  try {
    DnnIdentifier id(cfg);
    ADD_FAILURE() << "accepted; expected an error mentioning " << *words.begin();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << what;
  }
}

// --- configuration ---------------------------------------------------------------------------

TEST(IdentifierConfig, RejectsEachBadFieldByName) {
  using C = IdentifierConfig;
  expect_config_error([](C& c) { c.A(1, 1) = 0.5; }, {"IdentifierConfig.A", "Hurwitz"});
  expect_config_error([](C& c) { c.A(0, 0) = kNaN; }, {"IdentifierConfig.A"});
  expect_config_error([](C& c) { c.sigma_a[0] = 0.0; }, {"IdentifierConfig.sigma_a"});
  expect_config_error([](C& c) { c.sigma_b[1] = -1.0; }, {"IdentifierConfig.sigma_b"});
  expect_config_error([](C& c) { c.sigma_c[0] = kInf; }, {"IdentifierConfig.sigma_c"});
  expect_config_error([](C& c) { c.Lambda[1] = 0.0; }, {"IdentifierConfig.Lambda"});
  expect_config_error([](C& c) { c.K_bar = -Matrix2::Identity(); }, {"IdentifierConfig.K_bar"});
  expect_config_error([](C& c) { c.K_bar(0, 1) = kNaN; }, {"IdentifierConfig.K_bar"});
  expect_config_error([](C& c) { c.Q0(0, 1) = 0.5; }, {"IdentifierConfig.Q0", "symmetric"});
  expect_config_error([](C& c) { c.Q0(1, 1) = -1.0; }, {"IdentifierConfig.Q0", "definite"});
  expect_config_error([](C& c) { c.Q0.setZero(); }, {"IdentifierConfig.Q0", "definite"});
  expect_config_error([](C& c) { c.eta_bar = -0.1; }, {"IdentifierConfig.eta_bar", "-0.1"});
  expect_config_error([](C& c) { c.eta_bar = kNaN; }, {"IdentifierConfig.eta_bar", "nan"});
  expect_config_error([](C& c) { c.xhat0[0] = kNaN; }, {"IdentifierConfig.xhat0"});
  expect_config_error([](C& c) { c.W0(1, 0) = kInf; }, {"IdentifierConfig.W0"});
  expect_config_error([](C& c) { c.leakage = -1.0; }, {"IdentifierConfig.leakage"});
  expect_config_error([](C& c) { c.w_max = 0.0; }, {"IdentifierConfig.w_max"});
  expect_config_error([](C& c) { c.w_max = kNaN; }, {"IdentifierConfig.w_max"});
  expect_config_error([](C& c) { c.xhat_bound = -1.0; }, {"IdentifierConfig.xhat_bound"});
  expect_config_error([](C& c) { c.w_bound = 0.0; }, {"IdentifierConfig.w_bound"});
  // W0 = all ones has ‖W0‖_F = 2
  expect_config_error([](C& c) { c.w_max = 1.5; }, {"IdentifierConfig.W0", "w_max"});
  expect_config_error([](C& c) { c.w_bound = 1.5; }, {"IdentifierConfig.W0", "w_bound"});
  expect_config_error([](C& c) { c.xhat0 = Vector2(3.0, 0.0), c.xhat_bound = 2.0; },
                      {"IdentifierConfig.xhat0", "xhat_bound"});
  // the solved gain's own inputs
  expect_config_error([](C& c) { c.gain_source = GainSource::solved, c.K(0, 0) = -1.0; },
                      {"IdentifierConfig.K"});
  expect_config_error([](C& c) { c.gain_source = GainSource::solved, c.Lambda_f.setZero(); },
                      {"IdentifierConfig.Lambda_f"});
  expect_config_error([](C& c) { c.gain_source = GainSource::solved, c.W_bar(0, 0) = -1.0; },
                      {"IdentifierConfig.W_bar"});
  expect_config_error([](C& c) { c.gain_source = GainSource::solved, c.D_sigma(1, 1) = -1.0; },
                      {"IdentifierConfig.D_sigma"});
  // A3 cannot hold: a² = 0.25 < r q = 3 (1 + 0.5)
  expect_config_error(
      [](C& c) {
        c.gain_source = GainSource::solved;
        c.A = -0.5 * Matrix2::Identity();
        c.W_bar = 2.5 * Matrix2::Identity();
      },
      {"no stabilizing solution"});
  // and the defaults, and the limits of what is allowed, are accepted
  IdentifierConfig ok;
  EXPECT_NO_THROW(DnnIdentifier{ok});
  ok.eta_bar = 0.0;    // no dead zone
  ok.K_bar.setZero();  // no learning
  ok.w_max = 2.0;      // exactly ‖W0‖_F
  EXPECT_NO_THROW(DnnIdentifier{ok});
}

TEST(DnnIdentifier, DeadZoneThresholdIsSqrtEtaOverLambdaMin) {
  IdentifierConfig cfg;
  EXPECT_DOUBLE_EQ(DnnIdentifier(cfg).dead_zone_threshold(), 1.0);  // the paper: η̄ = λmin = 1
  cfg.Q0 << 3.0, 1.0, 1.0, 2.0;
  cfg.eta_bar = 0.7;
  // eigenvalues of [[3, 1], [1, 2]]: (5 ± sqrt(5)) / 2 (Erratum 3: η̄ / λmin, not η̄ λmin)
  const double lambda_min = (5.0 - std::sqrt(5.0)) / 2.0;
  EXPECT_NEAR(DnnIdentifier(cfg).dead_zone_threshold(), std::sqrt(0.7 / lambda_min), 1e-15);
  cfg.eta_bar = 0.0;
  EXPECT_EQ(DnnIdentifier(cfg).dead_zone_threshold(), 0.0);
}

// --- one step --------------------------------------------------------------------------------

IdentifierConfig unusual_config(IdentifierStructure structure) {
  IdentifierConfig cfg;
  cfg.structure = structure;
  cfg.A << -3.0, 1.0, 0.5, -2.0;
  cfg.sigma_a = Vector2(1.5, 2.5);
  cfg.sigma_b = Vector2(1.0, 3.0);
  cfg.sigma_c = Vector2(0.2, 0.7);
  cfg.K_bar << 3.0, 1.0, 0.5, 2.0;
  cfg.Lambda = Vector2(1.5, 0.7);
  cfg.eta_bar = 0.01;  // threshold 0.1
  cfg.xhat0 = Vector2(0.3, -0.2);
  cfg.W0 << 0.5, -1.0, 2.0, 0.1;
  return cfg;
}

TEST(DnnIdentifier, StepIsTheExplicitEulerUpdate) {
  for (IdentifierStructure structure :
       {IdentifierStructure::parallel, IdentifierStructure::series_parallel}) {
    const IdentifierConfig cfg = unusual_config(structure);
    DnnIdentifier id(cfg);
    Vector2 xhat = cfg.xhat0;
    Matrix2 W = cfg.W0;
    const double dt = 1e-3;
    for (int k = 0; k < 3; ++k) {  // a few steps, so the updated W and x̂ are used as well
      const Vector2 q(0.3 - 0.1 * k, 0.5), qd(1.2 - 0.1 * k, -0.7 + 0.2 * k), u(0.4, -2.0 + k);
      // by hand: q̄ = q' + Λ q with the identifier's own Λ, Δ = x̂ - q̄, σ of x̂ (parallel) or
      // q̄ (series-parallel)
      const Vector2 qbar(qd[0] + 1.5 * q[0], qd[1] + 0.7 * q[1]);
      const Vector2 delta = xhat - qbar;
      const Vector2 s = sigma_ref(cfg, structure == IdentifierStructure::parallel ? xhat : qbar);
      ASSERT_EQ(id.measure(q, qd), Status::ok);
      EXPECT_EQ(id.qbar(), qbar);
      EXPECT_LT((id.neural_term() - W * s).norm(), 1e-15);
      // the printed u1's term W σ(x̂), whatever the structure
      EXPECT_LT((id.neural_term_xhat() - W * sigma_ref(cfg, xhat)).norm(), 1e-15);
      const Vector2 xhat_next = xhat + dt * (cfg.A * xhat + W * s + u);
      const Matrix2 W_next = W - dt * cfg.K_bar * delta * s.transpose();  // ‖Δ‖ > 0.1 here

      ASSERT_EQ(id.update(u, dt), Status::ok);
      EXPECT_TRUE(id.learning_active());
      EXPECT_LT((id.error() - delta).norm(), 1e-15);
      // same operations up to association: a few ulps of terms of size ~ 1
      EXPECT_LT((id.xhat() - xhat_next).norm(), 1e-14);
      EXPECT_LT((id.W() - W_next).norm(), 1e-14);
      xhat = xhat_next;
      W = W_next;
    }
    // reset restores x̂(0) and W(0)
    id.reset();
    EXPECT_EQ(id.xhat(), cfg.xhat0);
    EXPECT_EQ(id.W(), cfg.W0);
  }
}

TEST(DnnIdentifier, DeadZoneAndFrozenLearningLeaveWUnchanged) {
  IdentifierConfig cfg;  // threshold 1
  cfg.xhat0 = Vector2(0.3, 0.5);
  DnnIdentifier id(cfg);
  const Vector2 qbar(0.1, -0.2);  // ‖Δ‖ = ‖(0.2, 0.7)‖ < 1
  const Vector2 expected_xhat =
      cfg.xhat0 + 1e-3 * (cfg.A * cfg.xhat0 + cfg.W0 * sigma_ref(cfg, cfg.xhat0) + Vector2(1, 2));
  ASSERT_EQ(id.step(Vector2::Zero(), qbar, Vector2(1.0, 2.0), 1e-3), Status::ok);
  EXPECT_FALSE(id.learning_active());
  EXPECT_EQ(id.W(), cfg.W0);                             // exactly: s = 0
  EXPECT_LT((id.xhat() - expected_xhat).norm(), 1e-15);  // x̂ still integrates

  // outside the dead zone learn = false freezes W as well
  DnnIdentifier frozen(cfg);
  ASSERT_EQ(frozen.step(Vector2::Zero(), Vector2(5.0, -5.0), Vector2::Zero(), 1e-3, false),
            Status::ok);
  EXPECT_FALSE(frozen.learning_active());
  EXPECT_EQ(frozen.W(), cfg.W0);
  // while with learning on the same step does change W
  DnnIdentifier learning(cfg);
  ASSERT_EQ(learning.step(Vector2::Zero(), Vector2(5.0, -5.0), Vector2::Zero(), 1e-3), Status::ok);
  EXPECT_TRUE(learning.learning_active());
  EXPECT_GT((learning.W() - cfg.W0).norm(), 1e-3);
}

TEST(DnnIdentifier, SolvedGainIsKTimesRiccatiOrLyapunovSolution) {
  IdentifierConfig cfg;
  cfg.gain_source = GainSource::solved;
  cfg.K << 2.0, 0.5, 0.5, 1.0;
  // parallel: R = W̄ + Λf⁻¹ = 0.5 I + 0.5 I = I, Q = Q0 + Dσ = 1.5 I, A = -2 I, so per
  // diagonal entry p = (-a - sqrt(a² - r q)) / r = 2 - sqrt(2.5)
  const DnnIdentifier parallel(cfg);
  const Matrix2 P_riccati = (2.0 - std::sqrt(2.5)) * Matrix2::Identity();
  EXPECT_LT((parallel.P() - P_riccati).norm(), 1e-13);
  EXPECT_LT((parallel.gain() - cfg.K * P_riccati).norm(), 1e-13);
  // series-parallel: Aᵀ P + P A = -Q gives P = 1.5 / 4 I
  cfg.structure = IdentifierStructure::series_parallel;
  const DnnIdentifier series(cfg);
  EXPECT_LT((series.P() - 0.375 * Matrix2::Identity()).norm(), 1e-14);
  EXPECT_LT((series.gain() - cfg.K * 0.375).norm(), 1e-14);

  // a non-diagonal case: check the equation P solves, not a closed form
  cfg.structure = IdentifierStructure::parallel;
  cfg.A << -3.0, 1.0, -0.5, -2.5;
  cfg.W_bar << 0.6, 0.2, 0.2, 0.3;
  cfg.D_sigma << 0.4, 0.1, 0.1, 0.2;
  const DnnIdentifier general(cfg);
  const Matrix2 P = general.P();
  const Matrix2 R = cfg.W_bar + cfg.Lambda_f.inverse(), Q = cfg.Q0 + cfg.D_sigma;
  const Matrix2 F = cfg.A.transpose() * P + P * cfg.A + P * R * P + Q;
  EXPECT_LT(F.norm(), 1e-12 * Q.norm());
  EXPECT_LT((general.gain() - cfg.K * P).norm(), 1e-14);
  // the direct source ignores all this
  cfg.gain_source = GainSource::direct;
  EXPECT_EQ(DnnIdentifier(cfg).gain(), cfg.K_bar);
}

TEST(DnnIdentifier, LeakageShrinksWInsideTheDeadZone) {
  IdentifierConfig cfg;
  cfg.leakage = 0.5;
  cfg.xhat0 = Vector2(0.1, 0.1);
  DnnIdentifier id(cfg);
  const double dt = 1e-3;
  ASSERT_EQ(id.step(Vector2::Zero(), Vector2::Zero(), Vector2::Zero(), dt),
            Status::ok);  // ‖Δ‖ = 0.14 < 1
  EXPECT_FALSE(id.learning_active());
  // σ-modification only: W' = -σ_w K̄ W
  const Matrix2 expected = cfg.W0 - dt * cfg.leakage * cfg.K_bar * cfg.W0;
  EXPECT_LT((id.W() - expected).norm(), 1e-15);
  EXPECT_LT(id.W().norm(), cfg.W0.norm());
  // over many ticks W decays towards zero, monotonically in norm (K̄ = 10 I > 0)
  double last = id.W().norm();
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(id.step(Vector2::Zero(), id.xhat(), Vector2::Zero(), dt), Status::ok);  // Δ = 0
    EXPECT_LT(id.W().norm(), last);
    last = id.W().norm();
  }
  EXPECT_NEAR(last, cfg.W0.norm() * std::pow(1 - dt * 0.5 * 10, 2001), 1e-12);
}

TEST(DnnIdentifier, ProjectionKeepsWithinWMax) {
  auto run = [](double w_max) {
    IdentifierConfig cfg;
    cfg.w_max = w_max;
    DnnIdentifier id(cfg);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      // a large, persistent error drives W far from W0
      EXPECT_EQ(id.step(Vector2::Zero(), Vector2(20.0, -15.0), Vector2::Zero(), 1e-3), Status::ok);
      worst = std::max(worst, id.W().norm());
    }
    return worst;
  };
  EXPECT_LE(run(2.5), 2.5 * (1 + 1e-15));  // rescaling to w_max: one rounding
  EXPECT_GT(run(kInf), 10.0);              // without projection the same input goes far
}

// --- faults ----------------------------------------------------------------------------------

TEST(DnnIdentifier, NonFiniteInputIsAMeasurementFaultAndChangesNothing) {
  const IdentifierConfig cfg = unusual_config(IdentifierStructure::parallel);
  DnnIdentifier id(cfg);
  ASSERT_EQ(id.step(Vector2::Zero(), Vector2(1.0, 1.0), Vector2(0.5, 0.5), 1e-3),
            Status::ok);  // some history
  const Vector2 xhat = id.xhat(), error = id.error();
  const Matrix2 W = id.W();
  const Vector2 good(0.2, 0.1);
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int i = 0; i < 2; ++i) {
      Vector2 v = good;
      v[i] = bad;
      EXPECT_EQ(id.step(v, good, good, 1e-3), Status::measurement_fault);
      EXPECT_EQ(id.step(Vector2::Zero(), v, good, 1e-3), Status::measurement_fault);
      EXPECT_EQ(id.step(Vector2::Zero(), good, v, 1e-3), Status::measurement_fault);
    }
    EXPECT_EQ(id.step(Vector2::Zero(), good, good, bad), Status::measurement_fault);
  }
  EXPECT_EQ(id.step(Vector2::Zero(), good, good, 0.0), Status::measurement_fault);
  EXPECT_EQ(id.step(Vector2::Zero(), good, good, -1e-3), Status::measurement_fault);
  EXPECT_EQ(id.xhat(), xhat);
  EXPECT_EQ(id.W(), W);
  EXPECT_EQ(id.error(), error);
  EXPECT_EQ(id.step(Vector2::Zero(), good, good, 1e-3), Status::ok);  // and carries on
}

TEST(DnnIdentifier, UpdateBeyondBoundsIsRejected) {
  IdentifierConfig cfg;
  cfg.xhat_bound = 1.0;
  DnnIdentifier id(cfg);
  // x̂ + dt u = 1e-3 * 5e3 = 5 > 1
  EXPECT_EQ(id.step(Vector2::Zero(), Vector2::Zero(), Vector2(5e3, 0.0), 1e-3),
            Status::identifier_fault);
  EXPECT_EQ(id.xhat(), cfg.xhat0);
  EXPECT_EQ(id.W(), cfg.W0);
  EXPECT_EQ(id.step(Vector2::Zero(), Vector2::Zero(), Vector2(1.0, 0.0), 1e-3),
            Status::ok);  // a sane one passes

  IdentifierConfig wcfg;
  wcfg.w_bound = 2.1;  // ‖W0‖_F = 2
  DnnIdentifier wid(wcfg);
  // Δ = (0, 0) - (100, 100), σ(0) = 0.5: ΔW = dt K̄ Δ σᵀ has norm 1e-2 * 10 * 141 * 0.7 ~ 10
  EXPECT_EQ(wid.step(Vector2::Zero(), Vector2(100.0, 100.0), Vector2::Zero(), 1e-2),
            Status::identifier_fault);
  EXPECT_EQ(wid.W(), wcfg.W0);
  EXPECT_EQ(wid.xhat(), wcfg.xhat0);
}

// --- long runs -------------------------------------------------------------------------------

// Remark 4: a plant that is exactly a DNN, q̄' = A q̄ + W* σ(q̄) + u, and no dead zone (η̄ = 0).
// The plant is discretized by explicit Euler at the identifier's own step, so that in discrete
// time it is exactly the identifier's model with W = W*: no modelling error at all, not even
// a discretization one, and the error dynamics are e_{k+1} = (I + dt A) e_k + dt W̃_k σ_k
// (series-parallel; the parallel structure adds W*(σ(x̂) - σ(q̄)), which vanishes with e).
// Returns {‖Δ(0)‖, RMS ‖Δ‖ over the last 10 s, ‖W - W*‖ at the end}.
struct Remark4 {
  double initial, final_rms, weight_error;
};

Remark4 run_exact_dnn(IdentifierStructure structure) {
  IdentifierConfig cfg;
  cfg.structure = structure;
  cfg.eta_bar = 0.0;
  DnnIdentifier id(cfg);
  Matrix2 W_star;
  W_star << 0.8, -0.5, 0.3, 1.2;
  const double dt = 1e-3;
  const int steps = 100000;  // 100 s
  Vector2 qbar(0.5, -0.5);
  Remark4 r{(id.xhat() - qbar).norm(), 0.0, 0.0};
  int counted = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    // persistently exciting: incommensurate frequencies on both channels
    const Vector2 u(2 * std::sin(1.3 * t) + std::sin(3.1 * t),
                    1.5 * std::cos(0.7 * t) + std::sin(2.3 * t));
    EXPECT_EQ(id.step(Vector2::Zero(), qbar, u, dt), Status::ok);
    if (k >= steps - 10000) {
      r.final_rms += id.error().squaredNorm();
      ++counted;
    }
    qbar += dt * (cfg.A * qbar + W_star * sigma_ref(cfg, qbar) + u);
  }
  r.final_rms = std::sqrt(r.final_rms / counted);
  r.weight_error = (id.W() - W_star).norm();
  return r;
}

TEST(DnnIdentifier, Remark4ErrorVanishesForAnExactDnnPlant) {
  for (IdentifierStructure structure :
       {IdentifierStructure::series_parallel, IdentifierStructure::parallel}) {
    const Remark4 r = run_exact_dnn(structure);
    // Measured: RMS ‖Δ‖ over the last 10 s ~ 1e-8 from ‖Δ(0)‖ = 0.71, and ‖W - W*‖ ~ 1e-8.
    // Any modelling error of size η would leave Δ ~ η / 2 (|A| = 2); 1e-6 relative admits
    // none of consequence yet keeps two orders of margin over rounding and the slow PE rate.
    EXPECT_LT(r.final_rms, 1e-6 * r.initial) << "structure " << int(structure);
    // the inputs are persistently exciting, so the weights converge too
    EXPECT_LT(r.weight_error, 1e-6) << "structure " << int(structure);
  }
}

// The paper's identification experiment (Figs. 2, 3): PD drives the arm, the parallel
// identifier with the paper's values runs beside it on q̄ and u = τ.
TEST(DnnIdentifier, PaperIdentificationUnderPDStaysBounded) {
  SimConfig sim;
  sim.dt = 1e-4;
  sim.duration = 60.0;
  sim.log_every = 100;
  PDController pd;
  DnnIdentifier observer;  // paper defaults: parallel, K̄ = 10 I, η̄ = 1, W0 = ones
  const SimLog log = simulate(sim, TwoLinkArm{}, pd, SinusoidReference::paper(), &observer);
  ASSERT_FALSE(log.diverged);
  ASSERT_EQ(log.samples, 6000);
  double max_w = 0, max_delta = 0, late_sq = 0, qbar_sq = 0;
  int late = 0;
  for (std::int64_t i = 0; i < log.samples; ++i) {
    Matrix2 W;
    W << log.W[4 * i], log.W[4 * i + 1], log.W[4 * i + 2], log.W[4 * i + 3];
    const Vector2 delta(log.xhat[2 * i] - log.qbar[2 * i],
                        log.xhat[2 * i + 1] - log.qbar[2 * i + 1]);
    max_w = std::max(max_w, W.norm());
    max_delta = std::max(max_delta, delta.norm());
    if (log.t[i] >= 30.0) {
      late_sq += delta.squaredNorm();
      qbar_sq += log.qbar[2 * i] * log.qbar[2 * i] + log.qbar[2 * i + 1] * log.qbar[2 * i + 1];
      ++late;
    }
  }
  const double late_rms = std::sqrt(late_sq / late);
  const double qbar_rms = std::sqrt(qbar_sq / late);
  // Measured on this build: max ‖W‖_F = 78, max ‖Δ‖ = 3.9, late RMS ‖Δ‖ = 0.97, RMS ‖q̄‖ = 1.37.
  // Δ(0) = -q̄(0) = -(3.14, 0.6), ‖Δ(0)‖ = 3.2: the error never grows far past its start.
  EXPECT_LT(max_delta, 4.5);
  // The paper's law has no leakage and W still drifts slowly (‖W‖_F 48 at 5 s, 65 at 30 s,
  // 78 at 60 s): the modelling error (the arm's input gain is M⁻¹, not I) keeps Δ crossing the
  // dead zone. So this bound holds for this horizon only; leakage = 1e-3 levels W off near 60.
  EXPECT_LT(max_w, 100.0);
  // The dead zone stops learning inside ‖Δ‖ <= 1 (sqrt(η̄ / λmin(Q0))), so Δ ends up
  // wandering around that ball: RMS within 1.2, and below x̂ = 0's error (RMS ‖q̄‖).
  EXPECT_LT(late_rms, 1.2);
  EXPECT_LT(late_rms, 0.8 * qbar_rms);
  EXPECT_EQ(log.flag_ticks[1], 0);  // no measurement faults
  EXPECT_EQ(log.flag_ticks[2], 0);  // no identifier faults
}

TEST(IdentifierConfig, RejectsAnAWhoseLyapunovSolutionCannotBeInverted) {
  using C = IdentifierConfig;
  // Hurwitz and finite, but P = (Q0 + Dσ) / 2e300 and P⁻¹ overflows
  expect_config_error([](C& c) { c.A = -1e300 * Matrix2::Identity(); },
                      {"IdentifierConfig.A", "Lyapunov"});
  // so ill-conditioned that solve_lyapunov itself refuses: still A's error, by name
  expect_config_error([](C& c) { c.A << 0.0, 0.0, 1.15730323e157, -1.0; },
                      {"IdentifierConfig.A", "solvable", "solve_lyapunov"});
  IdentifierConfig fast;
  fast.A = -1e4 * Matrix2::Identity();  // fast but sane
  EXPECT_NO_THROW(DnnIdentifier{fast});
}

}  // namespace
