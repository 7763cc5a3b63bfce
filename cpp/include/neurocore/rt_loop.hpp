// A fixed-period real-time loop for Linux: wakes on an absolute CLOCK_MONOTONIC deadline,
// runs one callback, and records wake-up latency and compute time per cycle, like cyclictest.
//
//   neurocore::RtLoop loop(neurocore::RtConfig{});   // 10 kHz, SCHED_FIFO 80, mlockall
//   neurocore::RtStats stats = loop.run(10000, [&](const neurocore::RtCycle& c) { ... });
//
// Everything that can fail or allocate happens in the constructor (ConfigError on bad
// parameters, histograms allocated and touched) or once at the start of run() (scheduler,
// memory lock, timer slack: each reported in RtStats::setup, never thrown). The cycle itself
// makes only clock_nanosleep / clock_gettime calls besides the callback.
#pragma once

#include <sched.h>
#include <time.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace neurocore {

// Counts of non-negative durations in nanoseconds, log-linear bins: exact below 128 ns, then
// 64 bins per power of two (bin width ≤ 1/64 of its lower edge, 1.6 %), up to 2^40 ns (18 min;
// larger values land in the last bin). record() is O(1), noexcept and never allocates.
class Histogram {
 public:
  static constexpr int kExactBits = 7;                    // values below 2^7 are exact
  static constexpr int kSubBins = 1 << (kExactBits - 1);  // bins per power of two above
  static constexpr int kMaxBits = 40;                     // top bin starts at 2^40 - width
  static constexpr int kBins = (1 << kExactBits) + (kMaxBits - kExactBits) * kSubBins;

  Histogram();
  void record(std::int64_t ns) noexcept {
    const std::int64_t v = ns < 0 ? 0 : ns;
    ++counts_[static_cast<std::size_t>(bin_of(v))];
    ++count_;
    sum_ += static_cast<double>(v);
    if (v < min_) min_ = v;
    if (v > max_) max_ = v;
  }
  void clear() noexcept;

  std::int64_t count() const noexcept { return count_; }
  std::int64_t min() const noexcept { return count_ ? min_ : 0; }  // exact
  std::int64_t max() const noexcept { return max_; }               // exact
  double mean() const noexcept { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  // The smallest bin upper edge below which at least a fraction p of the samples lie, capped at
  // max(): an upper bound on the p-quantile, at most 1.6 % above it (exact below 128 ns).
  std::int64_t percentile(double p) const noexcept;

  static int bin_of(std::int64_t v) noexcept;
  static std::int64_t bin_lower(int bin) noexcept;  // smallest value in the bin
  static std::int64_t bin_upper(int bin) noexcept;  // largest value in the bin

 private:
  std::vector<std::int64_t> counts_;
  std::int64_t count_ = 0, min_ = 0, max_ = 0;
  double sum_ = 0;
};

struct RtConfig {
  std::int64_t period_ns = 100000;  // loop period [ns]; 100 µs is the paper's 10 kHz
  // SCHED_FIFO priority for the thread that calls run(), 1..99; 0 leaves the policy alone
  int priority = 80;
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack
  bool timer_slack = true;  // prctl(PR_SET_TIMERSLACK, 1): wake-ups not coalesced by 50 µs
  int cpu = -1;             // pin the calling thread to this CPU; -1 leaves the affinity alone

  void validate() const;  // throws ConfigError naming the field
};

// What run() could apply: each `errno` is 0 on success, the failing call's errno otherwise
// (EPERM without CAP_SYS_NICE / CAP_IPC_LOCK, for instance). Skipped requests are not errors.
struct RtSetup {
  bool sched_fifo = false, memory_locked = false, timer_slack = false, cpu_pinned = false;
  int sched_errno = 0, mlock_errno = 0, slack_errno = 0, affinity_errno = 0;

  std::string describe() const;  // one line per request, e.g. "SCHED_FIFO 80: failed (EPERM)"
};

struct RtCycle {
  std::int64_t index;       // 0, 1, ... over executed cycles (skipped periods not counted)
  std::int64_t period;      // index of the period on the release grid (counts skipped ones)
  std::int64_t release_ns;  // the deadline slept to, CLOCK_MONOTONIC [ns]
  std::int64_t wake_ns;     // when the thread ran again [ns]
};

struct RtDistribution {
  std::int64_t min = 0, p50 = 0, p99 = 0, p999 = 0, max = 0;  // [ns]
  double mean = 0;                                            // [ns]
};

struct RtStats {
  std::int64_t cycles = 0;    // callbacks run
  std::int64_t overruns = 0;  // cycles that ended after the next release time
  std::int64_t skipped = 0;   // release times dropped after overruns, so that no cycle bursts
  RtDistribution latency;     // wake_ns - release_ns
  RtDistribution compute;     // callback duration
  RtSetup setup;
  double wall_seconds = 0;

  std::string describe() const;  // cyclictest-style summary, several lines
};

class RtLoop {
 public:
  explicit RtLoop(const RtConfig& config = RtConfig{});
  const RtConfig& config() const noexcept { return config_; }

  // Runs `tick(const RtCycle&)` once per period, `cycles` times, or until the callback returns
  // false (when it returns bool) or request_stop() is called. The first release is one period
  // after the call. A cycle that ends past the next release counts as an overrun and the loop
  // resumes at the first release still ahead, skipping the missed ones instead of running them
  // back to back. Applies the real-time settings to the calling thread first and restores its
  // scheduling policy, timer slack and affinity afterwards; memory stays locked.
  template <class Tick>
  RtStats run(std::int64_t cycles, Tick&& tick) noexcept;

  void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }  // any thread
  const Histogram& latency_histogram() const noexcept { return latency_; }
  const Histogram& compute_histogram() const noexcept { return compute_; }

 private:
  struct Saved;  // the thread's settings before run()
  RtSetup apply(Saved& saved) noexcept;
  void restore(const Saved& saved) noexcept;
  RtStats finish(std::int64_t cycles, std::int64_t overruns, std::int64_t skipped,
                 const RtSetup& setup, std::int64_t start_ns, std::int64_t end_ns) const noexcept;
  static std::int64_t now_ns() noexcept;
  static void sleep_until(std::int64_t ns) noexcept;

  RtConfig config_;
  Histogram latency_, compute_;
  std::atomic<bool> stop_{false};
};

struct RtLoop::Saved {
  int policy = SCHED_OTHER;
  sched_param param{};
  long slack = -1;  // -1: not read, not restored
  bool have_affinity = false;
  cpu_set_t affinity{};
};

template <class Tick>
RtStats RtLoop::run(std::int64_t cycles, Tick&& tick) noexcept {
  Saved saved;
  const RtSetup setup = apply(saved);
  latency_.clear();
  compute_.clear();
  stop_.store(false, std::memory_order_relaxed);

  const std::int64_t period = config_.period_ns;
  const std::int64_t start = now_ns();
  std::int64_t release = start + period, grid = 0;
  std::int64_t done = 0, overruns = 0, skipped = 0, end = start;
  for (; done < cycles && !stop_.load(std::memory_order_relaxed); ++done) {
    sleep_until(release);
    const std::int64_t wake = now_ns();
    const RtCycle cycle{done, grid, release, wake};
    bool go = true;
    if constexpr (std::is_same_v<decltype(tick(cycle)), bool>) {
      go = tick(cycle);
    } else {
      tick(cycle);
    }
    end = now_ns();
    latency_.record(wake - release);
    compute_.record(end - wake);
    release += period;
    ++grid;
    if (end > release) {  // overrun: resume at the first release still ahead
      const std::int64_t missed = (end - release) / period + 1;
      ++overruns;
      skipped += missed;
      release += missed * period;
      grid += missed;
    }
    if (!go) {
      ++done;
      break;
    }
  }
  restore(saved);
  return finish(done, overruns, skipped, setup, start, end);
}

}  // namespace neurocore
