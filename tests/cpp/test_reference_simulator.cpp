// References (docs/theory.md section 4) and the closed-loop simulator, ending with the paper's
// claims (docs/theory.md section 5) on its default 20 s scenario.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "neurocore/neurocore.hpp"

namespace {

using namespace neurocore;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// --- sinusoid, constant ----------------------------------------------------------------------

TEST(SinusoidReference, DerivativesMatchFiniteDifferences) {
  const SinusoidReference r(Vector2(0.7, 1.3), Vector2(2.0, 0.5), Vector2(0.3, -1.0),
                            Vector2(0.1, -0.2));
  const double h = 1e-5;  // central differences: truncation h² ~ 1e-10 times the 3rd derivative
  for (double t = -3.0; t < 10.0; t += 0.37) {
    const ReferenceSample s = r.sample(t), a = r.sample(t + h), b = r.sample(t - h);
    EXPECT_LT(((a.q - b.q) / (2 * h) - s.qd).norm(), 1e-8);
    EXPECT_LT(((a.qd - b.qd) / (2 * h) - s.qdd).norm(), 1e-8);
    EXPECT_NEAR(s.q[0], 0.1 + 0.7 * std::sin(2.0 * t + 0.3), 1e-15);
  }
}

TEST(SinusoidReference, PaperIsSinCos) {
  const SinusoidReference r = SinusoidReference::paper();
  for (double t = 0.0; t < 20.0; t += 0.1) {
    const ReferenceSample s = r.sample(t);
    // cos t is computed as sin(t + π/2): one rounding of the phase, ~1e-16 relative to t
    const double tol = 1e-15 * (1 + t);
    EXPECT_NEAR(s.q[0], std::sin(t), tol);
    EXPECT_NEAR(s.q[1], std::cos(t), tol);
    EXPECT_NEAR(s.qd[0], std::cos(t), tol);
    EXPECT_NEAR(s.qd[1], -std::sin(t), tol);
    EXPECT_NEAR(s.qdd[0], -std::sin(t), tol);
    EXPECT_NEAR(s.qdd[1], -std::cos(t), tol);
  }
  EXPECT_THROW(
      SinusoidReference(Vector2(kNaN, 1), Vector2::Ones(), Vector2::Zero(), Vector2::Zero()),
      ConfigError);
}

TEST(ConstantReference, HoldsStill) {
  const ConstantReference r(Vector2(0.5, -1.0));
  const ReferenceSample s = r.sample(123.0);
  EXPECT_EQ(s.q, Vector2(0.5, -1.0));
  EXPECT_EQ(s.qd, Vector2::Zero());
  EXPECT_EQ(s.qdd, Vector2::Zero());
  EXPECT_THROW(ConstantReference(Vector2(kInf, 0)), ConfigError);
}

// --- sampled reference: a natural cubic spline -----------------------------------------------

// The natural cubic spline of one joint written independently: a dense solve for the knot
// second derivatives, then the interval polynomial in power form around t_i.
struct NaturalSpline {
  std::vector<double> t, y, m;

  NaturalSpline(std::vector<double> t_, std::vector<double> y_) : t(t_), y(y_) {
    const int n = int(t.size());
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    S(0, 0) = S(n - 1, n - 1) = 1.0;  // m_0 = m_{n-1} = 0
    for (int i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      S(i, i - 1) = h0;
      S(i, i) = 2 * (h0 + h1);
      S(i, i + 1) = h1;
      rhs[i] = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    }
    const Eigen::VectorXd sol = S.fullPivLu().solve(rhs);
    m.assign(sol.data(), sol.data() + n);
  }

  // value, first and second derivative at s in [t_0, t_{n-1})
  Eigen::Vector3d eval(double s) const {
    int i = 0;
    while (i + 2 < int(t.size()) && s >= t[i + 1]) ++i;
    const double h = t[i + 1] - t[i], x = s - t[i];
    const double a = y[i];
    const double b = (y[i + 1] - y[i]) / h - h * (2 * m[i] + m[i + 1]) / 6;
    const double c = m[i] / 2;
    const double d = (m[i + 1] - m[i]) / (6 * h);
    return {a + x * (b + x * (c + x * d)), b + x * (2 * c + 3 * d * x), 2 * c + 6 * d * x};
  }
};

TEST(SampledReference, MatchesAnIndependentNaturalSpline) {
  const std::vector<double> t{0.0, 0.4, 1.0, 1.3, 2.5, 3.0};
  const std::vector<double> y0{0.0, 0.8, -0.2, 0.1, 1.5, 1.0}, y1{1.0, 1.0, 0.0, -1.0, 0.5, 2.0};
  std::vector<Vector2> q;
  for (std::size_t k = 0; k < t.size(); ++k) q.emplace_back(y0[k], y1[k]);
  const SampledReference ref(t, q);
  const NaturalSpline s0(t, y0), s1(t, y1);
  for (double s = 0.0; s < 3.0; s += 0.01) {
    const ReferenceSample r = ref.sample(s);
    const Eigen::Vector3d e0 = s0.eval(s), e1 = s1.eval(s);
    // two exact formulas for the same cubic: a few roundings of O(1..10) terms
    EXPECT_NEAR(r.q[0], e0[0], 1e-12) << s;
    EXPECT_NEAR(r.q[1], e1[0], 1e-12) << s;
    EXPECT_NEAR(r.qd[0], e0[1], 1e-11) << s;
    EXPECT_NEAR(r.qd[1], e1[1], 1e-11) << s;
    EXPECT_NEAR(r.qdd[0], e0[2], 1e-10) << s;
    EXPECT_NEAR(r.qdd[1], e1[2], 1e-10) << s;
  }
}

TEST(SampledReference, KnotsContinuityNaturalEndsAndLines) {
  const std::vector<double> t{0.0, 0.5, 0.7, 1.6, 2.0};
  std::vector<Vector2> q{{0.0, 1.0}, {1.0, -1.0}, {0.5, 0.0}, {-0.5, 2.0}, {0.0, 0.0}};
  const SampledReference ref(t, q);
  const double e = 1e-9;  // one-sided limits; q''' is at most ~1e3 here, so jumps < 1e-6
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_LT((ref.sample(t[k]).q - q[k]).norm(), 1e-14);  // interpolates the knots
    if (k == 0 || k + 1 == t.size()) continue;
    const ReferenceSample l = ref.sample(t[k] - e), r = ref.sample(t[k] + e);
    EXPECT_LT((l.q - r.q).norm(), 1e-7);
    EXPECT_LT((l.qd - r.qd).norm(), 1e-6);
    EXPECT_LT((l.qdd - r.qdd).norm(), 1e-5);
  }
  // natural ends: q'' -> 0 at both ends from inside
  EXPECT_LT(ref.sample(t.front() + e).qdd.norm(), 1e-5);
  EXPECT_LT(ref.sample(t.back() - e).qdd.norm(), 1e-5);
  // outside [t_0, t_N-1]: hold the end values, at rest (NaN holds the first value)
  for (double s : {-5.0, kNaN}) {
    EXPECT_EQ(ref.sample(s).q, q.front());
    EXPECT_EQ(ref.sample(s).qd, Vector2::Zero());
  }
  for (double s : {10.0, kInf}) {
    EXPECT_EQ(ref.sample(s).q, q.back());
    EXPECT_EQ(ref.sample(s).qd, Vector2::Zero());
  }
  // the end points themselves belong to the spline: its velocity, not zero (a run that starts
  // at t_0 must see the trajectory's initial velocity on its first tick)
  for (double s : {t.front(), t.back()}) {
    const ReferenceSample at = ref.sample(s);
    const ReferenceSample inside = ref.sample(s == t.front() ? s + e : s - e);
    EXPECT_LT((at.q - inside.q).norm(), 1e-7);
    EXPECT_LT((at.qd - inside.qd).norm(), 1e-6);
    EXPECT_GT(at.qd.norm(), 0.1);
  }

  // a straight line is reproduced exactly: m = 0, linear interpolation
  std::vector<Vector2> line;
  const std::vector<double> tl{0.0, 0.3, 1.1, 1.5, 4.0};
  for (double s : tl) line.emplace_back(2.0 - 0.5 * s, 3.0 * s);
  const SampledReference straight(tl, line);
  for (double s = 0.0; s < 4.0; s += 0.05) {
    const ReferenceSample r = straight.sample(s);
    EXPECT_LT((r.q - Vector2(2.0 - 0.5 * s, 3.0 * s)).norm(), 1e-14);
    EXPECT_LT((r.qd - Vector2(-0.5, 3.0)).norm(), 1e-13);
    EXPECT_LT(r.qdd.norm(), 1e-13);
  }
  // two samples make a line too
  const SampledReference two({1.0, 3.0}, {Vector2(0, 0), Vector2(2, -2)});
  EXPECT_LT((two.sample(2.0).q - Vector2(1, -1)).norm(), 1e-15);
}

TEST(SampledReference, RejectsBadSamples) {
  auto expect_error = [](std::vector<double> t, std::vector<Vector2> q, const char* words) {
    try {
      SampledReference r(t, q);
      ADD_FAILURE() << "accepted, expected: " << words;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  const Vector2 z = Vector2::Zero();
  expect_error({0.0, 2.0, 1.0}, {z, z, z}, "strictly increasing");
  expect_error({0.0, 1.0, 1.0}, {z, z, z}, "strictly increasing");
  expect_error({0.0, 1.0, 2.0}, {z, z}, "SampledReference.q");
  expect_error({0.0}, {z}, "at least 2");
  expect_error({0.0, kNaN}, {z, z}, "SampledReference.t[1]");
  expect_error({0.0, 1.0}, {z, Vector2(kInf, 0)}, "SampledReference.q[1]");
}

// --- point to point ---------------------------------------------------------------------------

TEST(PointToPointReference, MinimumJerkMovesHoldsAndRepeats) {
  const Vector2 a(0.2, -1.0), b(1.0, 0.5);
  const double T = 1.5, H = 0.5;
  const PointToPointReference r(a, b, T, H);
  // the profile's own values: s(1/2) = 1/2, s'(1/2) = 15/8 per move time, s''(1/2) = 0
  const ReferenceSample mid = r.sample(0.5 * T);
  EXPECT_LT((mid.q - (a + b) / 2).norm(), 1e-15);
  EXPECT_LT((mid.qd - 15.0 / 8.0 * (b - a) / T).norm(), 1e-14);
  EXPECT_LT(mid.qdd.norm(), 1e-14);
  // s''(τ) peaks at τ = 1/2 - √3/6 with 10/√3
  const ReferenceSample peak = r.sample((0.5 - std::sqrt(3.0) / 6) * T);
  EXPECT_LT((peak.qdd - 10 / std::sqrt(3.0) * (b - a) / (T * T)).norm(), 1e-12);
  // at rest at goal through the hold, on the way back half-way through the second move, at
  // rest at start after it, the same one period later, and at start before t = 0, at ±inf, NaN
  for (double t : {T, T + 0.3 * H, T + H}) {
    const ReferenceSample s = r.sample(t);
    EXPECT_LT((s.q - b).norm(), 1e-15) << t;
    EXPECT_LT(s.qd.norm() + s.qdd.norm(), 1e-12) << t;
  }
  EXPECT_LT((r.sample(T + H + 0.5 * T).q - (a + b) / 2).norm(), 1e-15);
  EXPECT_LT((r.sample(T + H + 0.5 * T).qd + 15.0 / 8.0 * (b - a) / T).norm(), 1e-14);
  for (double t : {2 * T + H + 0.1, 2 * (T + H), -3.0, kInf, -kInf, kNaN}) {
    const ReferenceSample s = r.sample(t);
    EXPECT_LT((s.q - a).norm(), 1e-12) << t;
    EXPECT_LT(s.qd.norm() + s.qdd.norm(), 1e-9) << t;
  }
  const double period = 2 * (T + H);
  for (double t = 0.0; t < period; t += 0.13)
    EXPECT_LT((r.sample(t + 3 * period).q - r.sample(t).q).norm(), 1e-12) << t;
}

TEST(PointToPointReference, DerivativesMatchFiniteDifferencesAndAreContinuous) {
  const Vector2 a(-0.4, 0.3), b(0.6, -0.9);
  const PointToPointReference r(a, b, 2.0, 0.0);  // no hold: the moves meet at rest
  const double h = 1e-5;
  for (double t = 0.005; t < 8.0; t += 0.049) {
    const ReferenceSample s = r.sample(t), p = r.sample(t + h), m = r.sample(t - h);
    EXPECT_LT(((p.q - m.q) / (2 * h) - s.qd).norm(), 1e-8) << t;
    EXPECT_LT(((p.qd - m.qd) / (2 * h) - s.qdd).norm(), 1e-7) << t;
  }
  // q*, q*' and q*'' continuous where a move meets the next (t = 2, 4): no step for the arm
  for (double t : {2.0, 4.0}) {
    const ReferenceSample p = r.sample(t + 1e-9), m = r.sample(t - 1e-9);
    EXPECT_LT((p.q - m.q).norm() + (p.qd - m.qd).norm() + (p.qdd - m.qdd).norm(), 1e-7) << t;
  }
}

TEST(PointToPointReference, RejectsBadParameters) {
  auto expect_error = [](auto make, const char* words) {
    try {
      make();
      ADD_FAILURE() << "accepted, expected: " << words;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  const Vector2 z = Vector2::Zero(), one = Vector2::Ones();
  expect_error([&] { PointToPointReference(z, one, 0.0, 1.0); }, "move_time");
  expect_error([&] { PointToPointReference(z, one, -1.0, 1.0); }, "move_time");
  expect_error([&] { PointToPointReference(z, one, kNaN, 1.0); }, "move_time");
  expect_error([&] { PointToPointReference(z, one, 1.0, -0.1); }, "hold_time");
  expect_error([&] { PointToPointReference(z, one, 1.0, kInf); }, "hold_time");
  expect_error([&] { PointToPointReference(Vector2(kNaN, 0), one, 1.0, 0.0); },
               "PointToPointReference.start");
  expect_error([&] { PointToPointReference(z, Vector2(0, kInf), 1.0, 0.0); },
               "PointToPointReference.goal");
  expect_error([&] { PointToPointReference(z, Vector2(1e300, 0), 1e-200, 0.0); }, "finite");
  expect_error(
      [&] { PointToPointReferenceT<Dynamic>(VectorX::Zero(3), VectorX::Ones(2), 1.0, 0.0); },
      "PointToPointReference.goal");
}

// --- simulator -------------------------------------------------------------------------------

TEST(Simulator, ValidatesSimConfig) {
  auto expect_error = [](SimConfig c, const char* field) {
    PDController pd;
    try {
      simulate(c, TwoLinkArm{}, pd, ConstantReference(Vector2::Zero()));
      ADD_FAILURE() << field << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  SimConfig c;
  c.duration = 0.01;
  for (double dt : {0.0, -1e-4, kNaN, kInf, 2 * SimConfig::kMaxDt}) {
    SimConfig bad = c;
    bad.dt = dt;
    expect_error(bad, "SimConfig.dt");
  }
  SimConfig bad = c;
  bad.log_every = 0;
  expect_error(bad, "SimConfig.log_every");
  bad = c;
  bad.duration = -1.0;
  expect_error(bad, "SimConfig.duration");
  bad = c;
  bad.duration = 0.4 * bad.dt;  // rounds to zero steps
  expect_error(bad, "SimConfig.duration");
  bad = c;
  bad.q0[1] = kNaN;
  expect_error(bad, "SimConfig.q0");
  bad = c;
  bad.noise_std_qd[0] = -0.1;
  expect_error(bad, "SimConfig.noise_std_qd");
  bad = c;
  bad.disturbance.random_bandwidth = 0.0;
  expect_error(bad, "Disturbance.random_bandwidth");
  // the largest allowed step is accepted
  bad = c;
  bad.dt = SimConfig::kMaxDt;
  PDController pd;
  EXPECT_NO_THROW(simulate(bad, TwoLinkArm{}, pd, ConstantReference(Vector2::Zero())));
}

TEST(Simulator, LogShapeAndTimeColumn) {
  SimConfig c;
  c.dt = 1e-3;
  c.duration = 1.0;  // 1000 steps
  for (int every : {1, 7, 1000, 5000}) {
    c.log_every = every;
    PDController pd;
    const SimLog log = simulate(c, TwoLinkArm{}, pd, SinusoidReference::paper());
    const std::int64_t rows = (1000 + every - 1) / every;  // ceil(steps / log_every)
    EXPECT_EQ(c.log_samples(), rows);
    EXPECT_EQ(log.samples, rows);
    EXPECT_EQ(log.ticks, 1000);
    EXPECT_FALSE(log.diverged);
    ASSERT_EQ(log.t.size(), std::size_t(rows));
    EXPECT_EQ(log.q.size(), std::size_t(2 * rows));
    EXPECT_EQ(log.W.size(), std::size_t(4 * rows));
    EXPECT_EQ(log.status.size(), std::size_t(rows));
    for (std::int64_t i = 0; i < rows; ++i)
      EXPECT_EQ(log.t[i], static_cast<double>(i * every) * c.dt);
    // row 0 is the initial state and the reference at t = 0
    EXPECT_EQ(log.q[0], c.q0[0]);
    EXPECT_EQ(log.qd[1], c.qd0[1]);
    EXPECT_EQ(log.q_ref[1], 1.0);  // cos 0
    // no identifier anywhere: x̂ and W are NaN
    EXPECT_TRUE(std::isnan(log.xhat[0]) && std::isnan(log.W[3]));
  }
}

TEST(Simulator, DeterministicForASeed) {
  SimConfig c;
  c.dt = 1e-3;
  c.duration = 2.0;
  c.noise_std_q = Vector2(1e-3, 1e-3);
  c.disturbance.random_std = Vector2(0.5, 0.5);
  auto run = [&](std::uint64_t seed) {
    SimConfig s = c;
    s.seed = seed;
    HybridController hybrid;
    return simulate(s, TwoLinkArm{}, hybrid, SinusoidReference::paper());
  };
  const SimLog a = run(7), b = run(7), other = run(8);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.W, b.W);
  EXPECT_EQ(a.qbar, b.qbar);
  EXPECT_NE(a.q, other.q);
  EXPECT_NE(a.tau, other.tau);
}

TEST(Simulator, DivergingRunStopsWithTruncatedFiniteLogs) {
  // gains far beyond RK4's stability limit at dt = 1e-2 (ω dt ~ 1e4) and no measurement bound:
  // the state grows by orders of magnitude per tick until the plant overflows
  PDConfig pcfg;
  pcfg.kp = 1e12;
  pcfg.kd = 1e8;
  pcfg.safety.measurement_bound = kInf;
  PDController pd(pcfg);
  SimConfig c;
  c.dt = 1e-2;
  c.duration = 10.0;  // 1000 steps
  c.log_every = 3;
  const SimLog log = simulate(c, TwoLinkArm{}, pd, SinusoidReference::paper());
  ASSERT_TRUE(log.diverged);
  EXPECT_LT(log.ticks, 1000);
  EXPECT_EQ(log.samples, (log.ticks + 2) / 3);  // every 3rd tick up to the failing one
  EXPECT_EQ(log.t.size(), std::size_t(log.samples));
  EXPECT_EQ(log.tau.size(), std::size_t(2 * log.samples));
  EXPECT_EQ(log.flag_ticks[3], 1);  // plant_fault, once: the run stopped there
  for (double v : log.tau) EXPECT_TRUE(std::isfinite(v));
  for (double v : log.q) EXPECT_TRUE(std::isfinite(v));  // the plant kept its last finite state
}

// --- the paper's claims ----------------------------------------------------------------------

// RMS of ‖q - q*‖ over t >= 5 s (after the transient from q'(0) = (3.14, 0.6)).
double rms_tracking(const SimLog& log) {
  double sum = 0;
  int n = 0;
  for (std::int64_t i = 0; i < log.samples; ++i) {
    if (log.t[i] < 5.0) continue;
    const double e0 = log.q[2 * i] - log.q_ref[2 * i], e1 = log.q[2 * i + 1] - log.q_ref[2 * i + 1];
    sum += e0 * e0 + e1 * e1;
    ++n;
  }
  return std::sqrt(sum / n);
}

SimLog paper_run(Controller& controller) {
  SimConfig c;  // 20 s, dt = 1e-4, q(0) = 0, q'(0) = (3.14, 0.6)
  c.log_every = 10;
  return simulate(c, TwoLinkArm{}, controller, SinusoidReference::paper());
}

TEST(PaperClaims, HybridTracksFarBetterThanPDAndTheBoundaryLayerRemovesChattering) {
  PDController pd;
  HybridController hybrid;
  HybridConfig no_learning_cfg;
  no_learning_cfg.learning = false;
  HybridController no_learning(no_learning_cfg);
  HybridConfig sign_cfg;
  sign_cfg.switching = SwitchingLaw::sign;
  HybridController sign(sign_cfg);

  const SimLog l_pd = paper_run(pd), l_h = paper_run(hybrid), l_nl = paper_run(no_learning),
               l_sign = paper_run(sign);
  for (const SimLog* l : {&l_pd, &l_h, &l_nl, &l_sign}) {
    ASSERT_FALSE(l->diverged);
    ASSERT_EQ(l->samples, 20000);
  }
  const double e_pd = rms_tracking(l_pd), e_h = rms_tracking(l_h), e_nl = rms_tracking(l_nl),
               e_sign = rms_tracking(l_sign);
  // Measured on this build: RMS error PD 1.34, hybrid 5.4e-3, learning off 7.8e-2, sign law
  // 2.8e-3; torque variation hybrid 511, sign law 3.0e7. The bounds are the claims as stated.
  // "the hybrid controller tracks far better than PD"
  EXPECT_LT(100 * e_h, e_pd);
  // learning helps ("no training phase is needed": it learns on line)
  EXPECT_LT(e_h, e_nl);
  // "the boundary layer removes the chattering of the pure sign law", at little cost
  EXPECT_LT(100 * l_h.torque_variation, l_sign.torque_variation);
  EXPECT_LT(e_h, 5 * e_sign);
}

}  // namespace
