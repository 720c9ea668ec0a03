// Experiment-cell benchmarks: one paper-scale cell end to end on ONE thread (family generation, solving, candidates,
// universe, teachers, learner, regrets), i.e. what `hscot run` does for one seed.
//   BM_PaperGridWorldCell   GridWorld, 50 environments (40 training), demonstrations, HSCOT + 10 uniform trials.
//                           Target: < 1 s (the authors' code: about 11 CPU-hours for the same cell).
//   BM_PaperGridWorldCellComparison  the same with comparisons (10,000 candidates, pools of 500 × 150 steps).
//   BM_PaperLavaWorldCellEStop       LavaWorld with E-stops (pools of 500 × 400 steps).
#include "hscot/run/CellRun.hpp"

#include <benchmark/benchmark.h>

namespace {

void runCellBenchmark(benchmark::State& state, const char* text) {
  hscot::CellConfig config = hscot::parseCellConfig(text, "bench");
  config.base.threads = 1;
  double universe = 0.0;
  double atoms = 0.0;
  for (auto _ : state) {
    const hscot::CellResult result = hscot::runCell(config);
    universe = static_cast<double>(result.universe.size());
    atoms = static_cast<double>(result.methods.front().runs.front().teaching.size());
    benchmark::DoNotOptimize(universe);
  }
  state.counters["universe"] = universe;
  state.counters["hscot_atoms"] = atoms;
}

void BM_PaperGridWorldCell(benchmark::State& state) { runCellBenchmark(state, ""); }
BENCHMARK(BM_PaperGridWorldCell)->Unit(benchmark::kMillisecond);

void BM_PaperGridWorldCellComparison(benchmark::State& state) {
  runCellBenchmark(state, "[feedback]\nmodalities = [\"comparison\"]\n");
}
BENCHMARK(BM_PaperGridWorldCellComparison)->Unit(benchmark::kMillisecond);

void BM_PaperLavaWorldCellEStop(benchmark::State& state) {
  runCellBenchmark(state, "[environment]\nfamily = \"lavaworld\"\n[feedback]\nmodalities = [\"estop\"]\nmax_horizon = 400\n");
}
BENCHMARK(BM_PaperLavaWorldCellEStop)->Unit(benchmark::kMillisecond);

}  // namespace
