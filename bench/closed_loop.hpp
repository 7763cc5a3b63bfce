// The timing loop every closed-loop benchmark shares: simulate() from a reset controller each
// iteration, and the loop's own time per tick (SimLog::wall_seconds, without the log's
// allocation) as the counter ns_per_tick beside Google Benchmark's time for the whole call.
#pragma once

#include <benchmark/benchmark.h>

#include "neurocore/simulator.hpp"

template <class Config, class Plant, class Controller, class Reference>
void time_closed_loop(benchmark::State& state, const Config& config, Plant& plant,
                      Controller& controller, const Reference& reference) {
  double loop_seconds = 0;
  for (auto _ : state) {
    controller.reset();
    const neurocore::SimLog log = neurocore::simulate(config, plant, controller, reference);
    loop_seconds += log.wall_seconds;
    benchmark::DoNotOptimize(log.q.data());
  }
  const double ticks =
      static_cast<double>(config.steps()) * static_cast<double>(state.iterations());
  state.counters["ns_per_tick"] = 1e9 * loop_seconds / ticks;
}
