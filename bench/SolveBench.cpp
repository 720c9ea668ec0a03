// Solver benchmarks: value iteration + successor features of the tie-averaged optimal policy.
//   BM_GridWorldFamilySolve  the paper's 50 GridWorld layouts (6×6, γ = 0.99), one core   (target < 20 ms)
//   BM_LavaWorldFamilySolve  the paper's 50 LavaWorld layouts (8×8 walled), one core
//   BM_LargeLavaWorldSolve   one 64×64 walled random-lava LavaWorld, 3,844 states             (target < 0.2 s)
// Family generation is outside the timed region.
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/SolvedFamily.hpp"

#include <benchmark/benchmark.h>

namespace {

void solveAll(benchmark::State& state, const hscot::EnvironmentFamily& family) {
  for (auto _ : state) {
    auto solved = hscot::solveFamily(family, /*threads=*/1);
    benchmark::DoNotOptimize(solved);
  }
  state.counters["layouts"] = static_cast<double>(family.size());
  state.counters["states"] = family.mdps.front().numStates();
}

void BM_GridWorldFamilySolve(benchmark::State& state) {
  solveAll(state, hscot::makeGridWorldFamily(hscot::GridWorldParams{}, 1337));
}
BENCHMARK(BM_GridWorldFamilySolve)->Unit(benchmark::kMillisecond);

void BM_LavaWorldFamilySolve(benchmark::State& state) {
  solveAll(state, hscot::makeLavaWorldFamily(hscot::LavaWorldParams{}, 1337));
}
BENCHMARK(BM_LavaWorldFamilySolve)->Unit(benchmark::kMillisecond);

void BM_LargeLavaWorldSolve(benchmark::State& state) {
  hscot::LavaWorldParams params;
  params.size = 64;
  params.numLayouts = 1;
  params.lavaWallShare = 0.0;  // one random-lava layout: ⌊3843/3⌋ = 1,281 lava cells
  solveAll(state, hscot::makeLavaWorldFamily(params, 1337));
}
BENCHMARK(BM_LargeLavaWorldSolve)->Unit(benchmark::kMillisecond);

}  // namespace
