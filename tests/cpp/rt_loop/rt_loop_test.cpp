// RtLoop and its Histogram. Only orderings that hold on any machine under any load are
// asserted: a sleep of 2.5 periods must overrun and skip at least 2 periods, releases stay on
// the period grid, no cycle starts before the previous one ended.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/prctl.h>

#include <cmath>
#include <ctime>
#include <vector>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;

namespace {

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

nc::RtConfig unprivileged(std::int64_t period_ns) {
  nc::RtConfig c;
  c.period_ns = period_ns;
  c.priority = 0;
  c.lock_memory = false;
  return c;
}

}  // namespace

TEST(Histogram, BinsCoverEveryValueWithinOneSixtyFourth) {
  for (std::int64_t v :
       {0LL, 1LL, 127LL, 128LL, 129LL, 1000LL, 4095LL, 4096LL, 123456789LL, (1LL << 39) + 12345}) {
    const int b = nc::Histogram::bin_of(v);
    EXPECT_LE(nc::Histogram::bin_lower(b), v) << v;
    EXPECT_GE(nc::Histogram::bin_upper(b), v) << v;
    const double width =
        static_cast<double>(nc::Histogram::bin_upper(b) - nc::Histogram::bin_lower(b));
    EXPECT_LE(width, static_cast<double>(nc::Histogram::bin_lower(b)) / 64.0) << v;
  }
  // bins tile the line: each starts right after the previous one ends
  for (int b = 1; b + 1 < nc::Histogram::kBins; ++b)
    ASSERT_EQ(nc::Histogram::bin_lower(b), nc::Histogram::bin_upper(b - 1) + 1) << b;
  EXPECT_EQ(nc::Histogram::bin_of(1LL << 50), nc::Histogram::kBins - 1);
}

TEST(Histogram, PercentilesOfKnownSamples) {
  nc::Histogram h;
  for (int v = 1; v <= 100; ++v) h.record(v);  // exact range: percentiles are exact
  EXPECT_EQ(h.count(), 100);
  EXPECT_EQ(h.min(), 1);
  EXPECT_EQ(h.max(), 100);
  EXPECT_DOUBLE_EQ(h.mean(), 50.5);
  EXPECT_EQ(h.percentile(0.5), 50);
  EXPECT_EQ(h.percentile(0.99), 99);
  EXPECT_EQ(h.percentile(1.0), 100);
  h.record(1000000);  // one outlier: p50 unchanged, max exact, p99.9 within 1.6 %
  EXPECT_EQ(h.percentile(0.5), 51);
  EXPECT_EQ(h.max(), 1000000);
  EXPECT_GE(h.percentile(0.999), 1000000 - 1000000 / 64);
  h.clear();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.percentile(0.5), 0);
  h.record(-5);  // clock oddities are clamped, not lost
  EXPECT_EQ(h.min(), 0);
}

TEST(RtLoop, RunsEveryCycleInOrderOnThePeriodGrid) {
  const std::int64_t period = 200000;  // 200 µs
  nc::RtLoop loop(unprivileged(period));
  std::vector<nc::RtCycle> seen;
  seen.reserve(200);
  std::vector<std::int64_t> ends;
  ends.reserve(200);
  const nc::RtStats st = loop.run(200, [&](const nc::RtCycle& c) {
    seen.push_back(c);
    ends.push_back(now_ns());
  });
  ASSERT_EQ(st.cycles, 200);
  ASSERT_EQ(seen.size(), 200u);
  EXPECT_EQ(loop.latency_histogram().count(), 200);
  EXPECT_EQ(loop.compute_histogram().count(), 200);
  EXPECT_GE(st.skipped, st.overruns);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].index, static_cast<std::int64_t>(i));
    EXPECT_GE(seen[i].wake_ns, seen[i].release_ns);  // never woken early
    if (i == 0) continue;
    // releases on the grid, and a skipped period is exactly where the loop fell behind
    EXPECT_EQ(seen[i].release_ns - seen[0].release_ns, (seen[i].period - seen[0].period) * period);
    EXPECT_GT(seen[i].period, seen[i - 1].period);
    EXPECT_GE(seen[i].release_ns, ends[i - 1]) << "cycle " << i << " burst after an overrun";
  }
  // every period up to the last cycle was run or counted as skipped
  EXPECT_GE(seen.back().period + 1, st.cycles);
  EXPECT_LE(seen.back().period + 1, st.cycles + st.skipped);
  const auto& l = st.latency;
  EXPECT_TRUE(l.min <= l.p50 && l.p50 <= l.p99 && l.p99 <= l.p999 && l.p999 <= l.max);
}

TEST(RtLoop, OverrunSkipsMissedPeriodsInsteadOfBursting) {
  const std::int64_t period = 1000000;  // 1 ms
  nc::RtLoop loop(unprivileged(period));
  std::vector<nc::RtCycle> seen;
  seen.reserve(10);
  const nc::RtStats st = loop.run(10, [&](const nc::RtCycle& c) {
    seen.push_back(c);
    if (c.index == 3) {  // 2.5 periods of work
      const timespec ts{0, 2500000};
      nanosleep(&ts, nullptr);
    }
  });
  EXPECT_EQ(st.cycles, 10);
  EXPECT_GE(st.overruns, 1);
  EXPECT_GE(st.skipped, 2);
  EXPECT_GE(seen[4].period - seen[3].period, 3);  // periods 4 and 5 were dropped, not run late
  EXPECT_GE(st.compute.max, 2500000);
}

TEST(RtLoop, StopsWhenTheCallbackReturnsFalseOrOnRequest) {
  nc::RtLoop loop(unprivileged(100000));
  std::int64_t calls = 0;
  nc::RtStats st = loop.run(1000, [&](const nc::RtCycle& c) { return ++calls, c.index < 4; });
  EXPECT_EQ(st.cycles, 5);
  EXPECT_EQ(calls, 5);
  calls = 0;
  st = loop.run(1000, [&](const nc::RtCycle&) {
    if (++calls == 7) loop.request_stop();
  });
  EXPECT_EQ(st.cycles, 7);
}

TEST(RtLoop, ReportsWhatItAppliedAndRestoresTheThread) {
  nc::RtConfig c = unprivileged(100000);
  c.priority = 10;
  c.timer_slack = true;
  nc::RtLoop loop(c);
  int policy_before = -1, policy_inside = -1, policy_after = -1;
  sched_param p{};
  pthread_getschedparam(pthread_self(), &policy_before, &p);
  long slack_inside = -1;
  const nc::RtStats st = loop.run(3, [&](const nc::RtCycle&) {
    pthread_getschedparam(pthread_self(), &policy_inside, &p);
    slack_inside = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  });
  pthread_getschedparam(pthread_self(), &policy_after, &p);
  // each request either took effect or says why not
  if (st.setup.sched_fifo) {
    EXPECT_EQ(policy_inside, SCHED_FIFO);
  } else {
    EXPECT_NE(st.setup.sched_errno, 0);
    EXPECT_EQ(policy_inside, policy_before);
  }
  // 1 ns as asked; recent kernels report 0 for SCHED_FIFO threads, which have no slack
  if (st.setup.timer_slack) EXPECT_LE(slack_inside, 1);
  EXPECT_EQ(policy_after, policy_before);
  EXPECT_FALSE(st.setup.memory_locked);  // not requested
  EXPECT_EQ(st.setup.mlock_errno, 0);
  EXPECT_NE(st.describe().find("SCHED_FIFO"), std::string::npos);
}

TEST(RtLoop, ClosedLoopInTheRtLoopMatchesSimulateBitForBit) {
  // the loop runner adds nothing to the arithmetic: 2000 ticks of the paper's hybrid loop
  // give exactly the state simulate() reaches
  const double dt = 1e-4;
  const nc::TwoLinkArm arm;
  const nc::SinusoidReference ref = nc::SinusoidReference::paper();
  nc::HybridController rt_ctrl, sim_ctrl;
  nc::ArmState x{{0.0, 0.0}, {3.14, 0.6}};
  nc::RtLoop loop(unprivileged(100000));
  const nc::RtStats st = loop.run(2000, [&](const nc::RtCycle& c) {
    const nc::ControlOutput u =
        rt_ctrl.step(x.q, x.qd, ref.sample(static_cast<double>(c.index) * dt), dt);
    arm.step(x, u.tau, dt);
  });
  ASSERT_EQ(st.cycles, 2000);
  nc::SimConfig sc;
  sc.duration = 2001 * dt;  // the state after tick 2000 is logged as sample 2000
  const nc::SimLog log = nc::simulate(sc, arm, sim_ctrl, ref);
  ASSERT_GE(log.samples, 2001);
  EXPECT_EQ(x.q[0], log.q[2 * 2000]);
  EXPECT_EQ(x.q[1], log.q[2 * 2000 + 1]);
  EXPECT_EQ(x.qd[0], log.qd[2 * 2000]);
  EXPECT_EQ(x.qd[1], log.qd[2 * 2000 + 1]);
  const nc::Matrix2& W = rt_ctrl.identifier().W();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(W(i / 2, i % 2), log.W[4 * 2000 + i]) << i;
}

TEST(RtConfig, RejectsBadFieldsNamingThem) {
  const auto message = [](const nc::RtConfig& c) {
    try {
      nc::RtLoop loop(c);
    } catch (const nc::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nc::RtConfig c;
  c.period_ns = 0;
  EXPECT_NE(message(c).find("RtConfig.period_ns"), std::string::npos);
  c = nc::RtConfig{};
  c.priority = 100;
  EXPECT_NE(message(c).find("RtConfig.priority"), std::string::npos);
  c = nc::RtConfig{};
  c.cpu = -2;
  EXPECT_NE(message(c).find("RtConfig.cpu"), std::string::npos);
  EXPECT_THROW(nc::RtLoop{c}, std::invalid_argument);
}
