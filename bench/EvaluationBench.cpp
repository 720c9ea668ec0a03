// Regret evaluation: one learned ŵ over the paper's 50 GridWorld layouts (seed 1337), one thread, as every teacher
// run of a cell evaluates it (train and held-out together).
//   BM_EvaluateRegretsPaperGridWorld/warm:0|1  value iteration under ŵ from V_0 = 0 (cold) or from the w*-optimal
//     policy's values under ŵ (warm, the default), then the exact evaluation of ŵ's policy and of the worst tied one.
//     ŵ = w* + 0.05·n for a fixed normal n (near w*, as a well-taught ŵ is). Counter sweeps = VI sweeps per layout.
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/evaluation/Regret.hpp"

#include <benchmark/benchmark.h>

#include <numeric>

namespace {

void BM_EvaluateRegretsPaperGridWorld(benchmark::State& state) {
  const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily("gridworld", 1337);
  const std::vector<hscot::SolvedEnvironment> solved = hscot::solveFamily(family, 1);
  std::vector<int> all(family.size());
  std::iota(all.begin(), all.end(), 0);
  hscot::Rng rng(11);
  hscot::Vector learned = family.trueReward;
  for (Eigen::Index j = 0; j < learned.size(); ++j) learned(j) += 0.05 * rng.normal();
  hscot::RegretOptions options;
  options.warmStart = state.range(0) != 0;
  double sweeps = 0.0;
  for (auto _ : state) {
    const hscot::RegretSummary summary = hscot::evaluateRegrets(family, solved, all, learned, options, 1);
    sweeps = 0.0;
    for (const hscot::RegretResult& r : summary.results) sweeps += r.learnedSolveSweeps;
    benchmark::DoNotOptimize(summary.meanRegret);
  }
  state.counters["sweeps"] = sweeps / static_cast<double>(family.size());
}
BENCHMARK(BM_EvaluateRegretsPaperGridWorld)->ArgName("warm")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
