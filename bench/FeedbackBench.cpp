// Candidate-feedback benchmark: the paper's GridWorld cell (docs/reference-behaviour.md §4.1).
//   BM_CandidateGenerationPaperGridWorld  family "gridworld" seed 1337, the first 40 environments as the training
//     set, trajsPerState 500, maxHorizon 150, all four modalities, totalBudget 10,000 each, ONE thread.
//     (Target: well under 1.5 s; the constraint universe built from it adds the rest of the 2 s cell budget.)
//   BM_FeedbackStagePaperGridWorld  the same candidate generation followed by the constraint universe (rows,
//     deduplication, redundancy removal with CLP, U_k): the whole feedback stage of one cell. Target: < 2 s.
//   BM_FeedbackStagePaperLavaWorld  the same for "lavaworld" (trajsPerState 500, maxHorizon 400).
// Generating and solving the family is outside the timed region.
#include "hscot/constraints/Universe.hpp"

#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <benchmark/benchmark.h>

#include <numeric>

namespace {

/// The paper's feedback settings: all four modalities, 500 rollouts per state, budget 10,000 each.
hscot::FeedbackSettings paperSettings(int maxHorizon) {
  hscot::FeedbackSettings settings;
  settings.modalities = {hscot::Modality::Demonstration, hscot::Modality::Comparison, hscot::Modality::EStop,
                         hscot::Modality::Correction};
  settings.trajsPerState = 500;
  settings.maxHorizon = maxHorizon;
  settings.totalBudget = 10'000;
  return settings;
}

void BM_CandidateGenerationPaperGridWorld(benchmark::State& state) {
  const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily("gridworld", 1337);
  const std::vector<hscot::SolvedEnvironment> solved = hscot::solveFamily(family, 1);
  std::vector<int> training(40);
  std::iota(training.begin(), training.end(), 0);
  const hscot::FeedbackSettings settings = paperSettings(150);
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
    state.counters[std::string(hscot::toString(m)) + "_s"] = atoms.timings.modality[m];
}
BENCHMARK(BM_CandidateGenerationPaperGridWorld)->Unit(benchmark::kMillisecond);

/// Candidate generation + constraint universe for the first 40 environments of `familyName`, on one thread.
void feedbackStage(benchmark::State& state, const char* familyName, int maxHorizon) {
  const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily(familyName, 1337);
  const std::vector<hscot::SolvedEnvironment> solved = hscot::solveFamily(family, 1);
  std::vector<int> training(40);
  std::iota(training.begin(), training.end(), 0);
  const hscot::FeedbackSettings settings = paperSettings(maxHorizon);
  const auto solver = hscot::makeDefaultLpSolver();
  std::size_t rows = 0;
  std::size_t elements = 0;
  for (auto _ : state) {
    const hscot::CandidateAtoms atoms =
        hscot::generateCandidateAtoms(family, solved, training, settings, 1337, /*threads=*/1);
    const hscot::ConstraintUniverse universe =
        hscot::buildConstraintUniverse(atoms, family.mdps.front().featureDim(), *solver);
    rows = universe.rows.size();
    elements = universe.size();
    benchmark::DoNotOptimize(elements);
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["universe"] = static_cast<double>(elements);
}

void BM_FeedbackStagePaperGridWorld(benchmark::State& state) { feedbackStage(state, "gridworld", 150); }
BENCHMARK(BM_FeedbackStagePaperGridWorld)->Unit(benchmark::kMillisecond);

void BM_FeedbackStagePaperLavaWorld(benchmark::State& state) { feedbackStage(state, "lavaworld", 400); }
BENCHMARK(BM_FeedbackStagePaperLavaWorld)->Unit(benchmark::kMillisecond);

}  // namespace
