// Per-call latency of the per-tick paths over a long closed-loop run: every call timed on its
// own with steady_clock (clock_gettime(CLOCK_MONOTONIC), vDSO), the samples kept and sorted, so
// the percentiles are exact. The timer's own cost is measured the same way and reported beside
// them (and subtracted in the "net" columns).
//
//   neurocore_latency [--ticks N=1000000] [--json FILE]
//
// Timed per tick of the paper's hybrid loop (plant simulated in the same loop):
//   control  reference sample + hybrid step (identifier + law), through the virtual interfaces
//   plant    TwoLinkArm::step (RK4)
//   tick     both, i.e. one closed-loop step without logging
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include "neurocore/neurocore.hpp"

namespace nc = neurocore;
using Clock = std::chrono::steady_clock;

namespace {

struct Summary {
  std::int64_t min, p50, p99, p999, max;
  double mean;
};

Summary summarize(std::vector<std::int64_t>& v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double p) {
    const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
  };
  double sum = 0;
  for (const std::int64_t x : v) sum += static_cast<double>(x);
  return {v.front(), at(0.5), at(0.99), at(0.999), v.back(), sum / static_cast<double>(v.size())};
}

inline std::int64_t ns(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t ticks = 1000000;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--ticks") && i + 1 < argc) {
      ticks = std::atoll(argv[++i]);
    } else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) {
      json = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--ticks N] [--json FILE]\n", argv[0]);
      return 2;
    }
  }
  if (ticks < 1000) ticks = 1000;
  const auto n = static_cast<std::size_t>(ticks);
  std::vector<std::int64_t> timer(n), control(n), plant(n), tick(n);

  // the timer alone: two reads back to back
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    timer[i] = ns(a, b);
  }

  const nc::TwoLinkArm arm;
  nc::HybridController hybrid;
  const nc::SinusoidReference paper = nc::SinusoidReference::paper();
  nc::Controller& controller = hybrid;
  const nc::Reference& reference = paper;
  const double dt = 1e-4;
  nc::ArmState x{{0.0, 0.0}, {3.14, 0.6}};
  nc::Status flags = nc::Status::ok;
  double worst_error = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const auto a = Clock::now();
    const nc::ReferenceSample r = reference.sample(t);
    const nc::ControlOutput u = controller.step(x.q, x.qd, r, dt);
    const auto b = Clock::now();
    flags |= arm.step(x, u.tau, dt);
    const auto c = Clock::now();
    control[i] = ns(a, b);
    plant[i] = ns(b, c);
    tick[i] = ns(a, c);
    flags |= u.status;
    if (t > 10) worst_error = std::max(worst_error, (x.q - r.q).cwiseAbs().maxCoeff());
  }

  const Summary ts = summarize(timer);
  struct Row {
    const char* name;
    Summary s;
  };
  const Row rows[] = {{"timer", ts},
                      {"control", summarize(control)},
                      {"plant", summarize(plant)},
                      {"tick", summarize(tick)}};
  std::printf("per-call latency over %lld ticks of the paper's hybrid loop [ns]\n",
              static_cast<long long>(ticks));
  std::printf("%-8s %8s %8s %8s %8s %10s %8s   net p50 (minus timer p50)\n", "", "min", "p50",
              "p99", "p99.9", "max", "mean");
  for (std::size_t k = 0; k < std::size(rows); ++k) {
    const Row& row = rows[k];
    std::printf("%-8s %8lld %8lld %8lld %8lld %10lld %8.1f", row.name,
                static_cast<long long>(row.s.min), static_cast<long long>(row.s.p50),
                static_cast<long long>(row.s.p99), static_cast<long long>(row.s.p999),
                static_cast<long long>(row.s.max), row.s.mean);
    if (k > 0) std::printf("   %lld", static_cast<long long>(row.s.p50 - ts.p50));
    std::printf("\n");
  }
  std::printf("max |q - q*| after t = 10 s: %.3e rad; status flags seen: 0x%x\n", worst_error,
              static_cast<unsigned>(flags));

  if (json) {
    std::FILE* f = std::fopen(json, "w");
    if (!f) {
      std::perror(json);
      return 1;
    }
    std::fprintf(f, "{\n  \"ticks\": %lld,\n  \"unit\": \"ns\",\n  \"timer_overhead_p50\": %lld,\n",
                 static_cast<long long>(ticks), static_cast<long long>(ts.p50));
    std::fprintf(f, "  \"max_tracking_error_after_10s\": %.6e,\n  \"series\": {\n", worst_error);
    for (std::size_t k = 0; k < std::size(rows); ++k) {
      const Summary& s = rows[k].s;
      std::fprintf(f,
                   "    \"%s\": {\"min\": %lld, \"p50\": %lld, \"p99\": %lld, \"p99.9\": %lld, "
                   "\"max\": %lld, \"mean\": %.2f}%s\n",
                   rows[k].name, static_cast<long long>(s.min), static_cast<long long>(s.p50),
                   static_cast<long long>(s.p99), static_cast<long long>(s.p999),
                   static_cast<long long>(s.max), s.mean, k + 1 < std::size(rows) ? "," : "");
    }
    std::fprintf(f, "  }\n}\n");
    std::fclose(f);
  }
  return 0;
}
