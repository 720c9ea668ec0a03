// Candidate-feedback benchmark: the paper's GridWorld cell (python-reference §4.1.1).
//   BM_CandidateGenerationPaperGridWorld  family "gridworld" seed 1337, the first 40 environments as the training
//     set, trajsPerState 500, maxHorizon 150, all four modalities, totalBudget 10,000 each, ONE thread.
//     (Target: well under 1.5 s; the constraint universe built from it adds the rest of the 2 s cell budget.)
// Generating and solving the family is outside the timed region.
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"

#include <benchmark/benchmark.h>

#include <numeric>

namespace {

void BM_CandidateGenerationPaperGridWorld(benchmark::State& state) {
  const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily("gridworld", 1337);
  const std::vector<hscot::SolvedEnvironment> solved = hscot::solveFamily(family, 1);
  std::vector<int> training(40);
  std::iota(training.begin(), training.end(), 0);
  hscot::FeedbackSettings settings;
  settings.modalities = {hscot::Modality::Demonstration, hscot::Modality::Comparison, hscot::Modality::EStop,
                         hscot::Modality::Correction};
  settings.trajsPerState = 500;
  settings.maxHorizon = 150;
  settings.totalBudget = 10'000;
  hscot::CandidateAtoms atoms;
  for (auto _ : state) {
    atoms = hscot::generateCandidateAtoms(family, solved, training, settings, 1337, /*threads=*/1);
    benchmark::DoNotOptimize(atoms);
  }
  std::size_t poolSize = 0;
  std::size_t steps = 0;
  for (const auto& env : atoms.environments) {
    poolSize += static_cast<std::size_t>(env.pool.size());
    for (int i = 0; i < env.pool.size(); ++i) steps += static_cast<std::size_t>(env.pool.length(i));
  }
  state.counters["trajectories"] = static_cast<double>(poolSize);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["atoms"] = static_cast<double>(atoms.totalAtoms());
  state.counters["pool_s"] = atoms.timings.pool;
  for (const hscot::Modality m : hscot::kAllModalities)
    state.counters[std::string(hscot::toString(m)) + "_s"] = atoms.timings.modality[static_cast<std::size_t>(m)];
}
BENCHMARK(BM_CandidateGenerationPaperGridWorld)->Unit(benchmark::kMillisecond);

}  // namespace
