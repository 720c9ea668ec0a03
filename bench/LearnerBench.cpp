// Learner benchmarks: the three learners of a noisy cell on ONE thread, and what they cost a whole cell.
//   BM_LearnersOnATeachingSet/<learner>  ŵ from a 15-atom GridWorld comparison teaching set (k-fold HSCOT's size at
//                                        k = 3), answers from a mistake:0.1 teacher: one learn.
//   BM_RobustnessCell/<learner>          one cell of configs/robustness/gridworld.toml (comparisons, mistake:0.1:
//                                        HSCOT, k-fold HSCOT, 5 uniform trials), end to end.
//   BM_MaxMarginWideRandomRows/<n>/<unique>  ŵ of the max-margin learner for n random rows in d = 2n (N(0, 1)
//                                        entries): unique = 1 the default (the centre of the optimal face, whose
//                                        dimension is reported; 0 where the LP's duals certify a unique optimum),
//                                        0 the backend's vertex.
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/run/CellRun.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <string>

namespace {

constexpr std::array<const char*, 3> kLearners{"max-margin", "soft-margin", "bayesian"};

struct TeachingRows {
  hscot::Matrix rows;
  std::vector<hscot::LearnerRowSource> sources;
};

/// The first 15 comparison atoms of a GridWorld layout answered by a mistake:0.1 teacher.
const TeachingRows& noisyRows() {
  static const TeachingRows rows = [] {
    const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily("gridworld", 1337);
    const std::vector<hscot::SolvedEnvironment> solved = hscot::solveFamily(family, 1);
    hscot::FeedbackSettings settings;
    settings.modalities = {hscot::Modality::Comparison};
    settings.trajsPerState = 40;
    settings.maxHorizon = 60;
    settings.totalBudget = 15;
    settings.teacher[hscot::Modality::Comparison] = hscot::TeacherModel::mistake(0.1);
    const hscot::CandidateAtoms candidates = hscot::generateCandidateAtoms(family, solved, {0}, settings, 1337, 1);
    TeachingRows out;
    const auto& atoms = candidates.environments.front().atoms;
    out.rows.resize(static_cast<Eigen::Index>(atoms.size()), family.trueReward.size());
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      out.rows.row(static_cast<Eigen::Index>(i)) = atoms[i].rows.front().transpose();
      out.sources.push_back({i, hscot::Modality::Comparison});
    }
    return out;
  }();
  return rows;
}

void BM_LearnersOnATeachingSet(benchmark::State& state) {
  const hscot::LearnerEntry& learner = hscot::learnerNamed(kLearners[static_cast<std::size_t>(state.range(0))]);
  const TeachingRows& given = noisyRows();
  const auto solver = hscot::makeDefaultLpSolver();
  hscot::LearnerOptions options;
  options.bayesBeta = 2.0;
  options.bayesMistakeRate = 0.05;
  using Sources = std::span<const hscot::LearnerRowSource>;
  const Sources sources = learner.atomRows ? Sources(given.sources) : Sources();
  for (auto _ : state) {
    const hscot::LearnerResult result = learner.learn(hscot::LearnerInput{given.rows, sources, 7, 1}, *solver, options);
    benchmark::DoNotOptimize(result.weights.data());
  }
  state.SetLabel(std::string(learner.name));
}
BENCHMARK(BM_LearnersOnATeachingSet)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_RobustnessCell(benchmark::State& state) {
  const std::string learner = kLearners[static_cast<std::size_t>(state.range(0))];
  hscot::CellConfig config = hscot::parseCellConfig(
      "[environment]\nfamily = \"gridworld\"\n[feedback]\nmodalities = [\"comparison\"]\ntrajs_per_state = 40\n"
      "max_horizon = 60\ntotal_budget = 1000\n[feedback.teacher]\ncomparison = \"mistake:0.1\"\n[teaching]\n"
      "methods = [\"hscot\", \"hscot-kfold\", \"uniform\"]\nuniform_trials = 5\nsupport_degrees = 20\n[learner]\n"
      "objective = \"" + learner + "\"\nbeta = 2\nmistake_rate = 0.05\n",
      "bench");
  config.base.threads = 1;
  for (auto _ : state) {
    const hscot::CellResult result = hscot::runCell(config);
    benchmark::DoNotOptimize(result.methods.size());
  }
  state.SetLabel(learner);
}
BENCHMARK(BM_RobustnessCell)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_MaxMarginWideRandomRows(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  // Stream 2: the rows docs/learning.md quotes (on streams 0 and 1 at n = 400 the face search, which the margin LP's
  // unique-optimum certificate now makes unnecessary, met a slice that CLP calls infeasible).
  hscot::Rng rng = hscot::Rng(1337).child("wide-random-rows", {2});
  hscot::Matrix rows(n, 2 * n);
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    for (Eigen::Index j = 0; j < rows.cols(); ++j) rows(i, j) = rng.normal();
  hscot::LearnerOptions options;
  options.uniqueOptimum = state.range(1) != 0;
  const auto solver = hscot::makeDefaultLpSolver();
  int dimension = -1;
  std::string status;
  for (auto _ : state) {
    const hscot::LearnerResult result = hscot::learnReward(rows, *solver, options);
    benchmark::DoNotOptimize(result.weights.data());
    dimension = result.faceDimension;
    status = hscot::toString(result.status);
  }
  state.counters["face_dimension"] = dimension;
  state.SetLabel(status);
}
BENCHMARK(BM_MaxMarginWideRandomRows)
    ->Args({200, 1})
    ->Args({400, 1})
    ->Args({400, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
