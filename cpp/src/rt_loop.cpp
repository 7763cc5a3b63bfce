#include "neurocore/rt_loop.hpp"

#include <pthread.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

#include "check.hpp"

namespace neurocore {

// ---- Histogram ----------------------------------------------------------------------------

Histogram::Histogram() : counts_(kBins, 0) {
  clear();
}

void Histogram::clear() noexcept {
  std::fill(counts_.begin(), counts_.end(), 0);
  count_ = 0;
  min_ = INT64_MAX;
  max_ = 0;
  sum_ = 0;
}

int Histogram::bin_of(std::int64_t v) noexcept {
  if (v < (1 << kExactBits)) return static_cast<int>(v < 0 ? 0 : v);
  const int k = 63 - __builtin_clzll(static_cast<unsigned long long>(v));  // floor(log2 v)
  if (k >= kMaxBits) return kBins - 1;
  const int sub = static_cast<int>(v >> (k - kExactBits + 1)) - kSubBins;  // 0 .. kSubBins-1
  return (1 << kExactBits) + (k - kExactBits) * kSubBins + sub;
}

std::int64_t Histogram::bin_lower(int bin) noexcept {
  if (bin < (1 << kExactBits)) return bin;
  const int j = bin - (1 << kExactBits), k = kExactBits + j / kSubBins;
  return static_cast<std::int64_t>(kSubBins + j % kSubBins) << (k - kExactBits + 1);
}

std::int64_t Histogram::bin_upper(int bin) noexcept {
  if (bin < (1 << kExactBits)) return bin;
  if (bin == kBins - 1) return INT64_MAX;  // the overflow bin
  return bin_lower(bin + 1) - 1;
}

std::int64_t Histogram::percentile(double p) const noexcept {
  if (count_ == 0) return 0;
  if (!(p > 0)) return min();
  if (p >= 1) return max_;
  const auto target = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(p * static_cast<double>(count_))));
  std::int64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += counts_[static_cast<std::size_t>(b)];
    if (seen >= target) return std::min(bin_upper(b), max_);
  }
  return max_;
}

// ---- configuration and set-up -------------------------------------------------------------

void RtConfig::validate() const {
  if (!(period_ns >= 1000 && period_ns <= 1000000000LL))
    check::fail("RtConfig.period_ns", "between 1000 (1 MHz) and 1e9 (1 Hz)",
                std::to_string(period_ns));
  const int top = sched_get_priority_max(SCHED_FIFO);
  if (priority < 0 || priority > top)
    check::fail("RtConfig.priority", "0 (no SCHED_FIFO) or 1.." + std::to_string(top),
                std::to_string(priority));
  if (cpu < -1 || cpu >= CPU_SETSIZE)
    check::fail("RtConfig.cpu", "-1 (no pinning) or 0.." + std::to_string(CPU_SETSIZE - 1),
                std::to_string(cpu));
}

RtLoop::RtLoop(const RtConfig& config) : config_(config) {
  config_.validate();
}

namespace {

// Touches a stack region once, so that locked memory covers it before the first cycle.
[[gnu::noinline]] void prefault_stack() noexcept {
  volatile unsigned char buffer[64 * 1024];
  for (std::size_t i = 0; i < sizeof(buffer); i += 4096) buffer[i] = 0;
}

const char* errno_name(int e) noexcept {
  switch (e) {
    case EPERM:
      return "EPERM";
    case EINVAL:
      return "EINVAL";
    case ENOMEM:
      return "ENOMEM";
    case EAGAIN:
      return "EAGAIN";
    case ESRCH:
      return "ESRCH";
    default:
      return "error";
  }
}

}  // namespace

RtSetup RtLoop::apply(Saved& saved) noexcept {
  RtSetup s;
  const pthread_t self = pthread_self();
  pthread_getschedparam(self, &saved.policy, &saved.param);
  if (config_.cpu >= 0) {
    saved.have_affinity = pthread_getaffinity_np(self, sizeof saved.affinity, &saved.affinity) == 0;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(config_.cpu, &set);
    s.affinity_errno = pthread_setaffinity_np(self, sizeof set, &set);
    s.cpu_pinned = s.affinity_errno == 0;
  }
  if (config_.lock_memory) {
    s.memory_locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    s.mlock_errno = s.memory_locked ? 0 : errno;
    prefault_stack();
  }
  if (config_.timer_slack) {
    saved.slack = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
    s.timer_slack = prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0) == 0;
    s.slack_errno = s.timer_slack ? 0 : errno;
  }
  if (config_.priority > 0) {
    sched_param param{};
    param.sched_priority = config_.priority;
    s.sched_errno = pthread_setschedparam(self, SCHED_FIFO, &param);
    s.sched_fifo = s.sched_errno == 0;
  }
  return s;
}

void RtLoop::restore(const Saved& saved) noexcept {
  const pthread_t self = pthread_self();
  if (config_.priority > 0) pthread_setschedparam(self, saved.policy, &saved.param);
  if (saved.slack > 0) prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(saved.slack), 0, 0, 0);
  if (saved.have_affinity) pthread_setaffinity_np(self, sizeof saved.affinity, &saved.affinity);
}

std::int64_t RtLoop::now_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void RtLoop::sleep_until(std::int64_t ns) noexcept {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
  // absolute deadline: a signal restarts the same sleep instead of drifting
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

namespace {
RtDistribution distribution(const Histogram& h) noexcept {
  return {h.min(), h.percentile(0.5), h.percentile(0.99), h.percentile(0.999), h.max(), h.mean()};
}
}  // namespace

RtStats RtLoop::finish(std::int64_t cycles, std::int64_t overruns, std::int64_t skipped,
                       const RtSetup& setup, std::int64_t start_ns,
                       std::int64_t end_ns) const noexcept {
  RtStats st;
  st.cycles = cycles;
  st.overruns = overruns;
  st.skipped = skipped;
  st.latency = distribution(latency_);
  st.compute = distribution(compute_);
  st.setup = setup;
  st.wall_seconds = 1e-9 * static_cast<double>(end_ns - start_ns);
  return st;
}

// ---- reports ------------------------------------------------------------------------------

std::string RtSetup::describe() const {
  std::ostringstream os;
  const auto line = [&](const char* what, bool ok, int err) {
    os << what << ": " << (ok ? "ok" : err ? "failed (" : "not requested");
    if (!ok && err) os << errno_name(err) << ": " << std::strerror(err) << ")";
    os << "\n";
  };
  line("SCHED_FIFO", sched_fifo, sched_errno);
  line("mlockall", memory_locked, mlock_errno);
  line("timer slack 1 ns", timer_slack, slack_errno);
  line("CPU affinity", cpu_pinned, affinity_errno);
  return os.str();
}

std::string RtStats::describe() const {
  std::ostringstream os;
  const auto row = [&](const char* name, const RtDistribution& d) {
    os << name << " [ns]  min " << d.min << "  p50 " << d.p50 << "  p99 " << d.p99 << "  p99.9 "
       << d.p999 << "  max " << d.max << "  mean " << static_cast<std::int64_t>(d.mean) << "\n";
  };
  os << "cycles " << cycles << "  overruns " << overruns << "  skipped periods " << skipped
     << "  wall " << wall_seconds << " s\n";
  row("wake-up latency", latency);
  row("compute time   ", compute);
  os << setup.describe();
  return os.str();
}

}  // namespace neurocore
