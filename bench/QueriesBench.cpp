// Queries benchmarks (docs/queries.md), on ONE thread, with the question pool of tests/data/queries/gridworld.toml
// (323 candidate questions of all four modalities in 6 GridWorld layouts):
//   BM_ImportAnswers/<volume>      learning from the 8 designed answers of the cell's HSCOT set (rows, learner, blind
//                                  spots, regrets; with 1 also G(D), a thin cone by hit-and-run)
//   BM_NextQueries/<strategy>      one `queries next` step after 20 rational answers: the estimate, the answer options
//                                  of the 303 open questions and the strategy's batch of 5
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"
#include "hscot/run/CellRun.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

const hscot::CellResult& queriesCell() {
  static const hscot::CellResult cell = [] {
    hscot::CellConfig config = hscot::parseCellConfig(
        "[environment]\nfamily = \"gridworld\"\ncount = 8\nheldout_fraction = 0.25\nseed = 3\n[feedback]\n"
        "modalities = [\"demonstration\", \"comparison\", \"estop\", \"correction\"]\ntrajs_per_state = 6\n"
        "max_horizon = 30\ntotal_budget = 40\n[teaching]\nmethods = [\"hscot\", \"uniform\"]\nuniform_trials = 2\n",
        "bench");
    config.base.threads = 1;
    return hscot::runCell(config);
  }();
  return cell;
}

void BM_ImportAnswers(benchmark::State& state) {
  const hscot::QueryExport exported = hscot::exportQueries(queriesCell(), "hscot", 0, {{"kind", "bench"}});
  hscot::AnswerLearningOptions options;
  options.volume = state.range(0) != 0;
  for (auto _ : state) {
    const hscot::AnswerLearning learned =
        hscot::learnFromAnswers(exported.queries, exported.design.answers, &exported.design, options);
    benchmark::DoNotOptimize(learned.learned.weights.data());
  }
  state.SetLabel(options.volume ? "with G(D)" : "no G(D)");
}
BENCHMARK(BM_ImportAnswers)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_NextQueries(benchmark::State& state) {
  const hscot::QueryExport pool = hscot::exportQueries(queriesCell(), "candidates", 0, {{"kind", "bench"}});
  const std::string strategy(hscot::queryStrategyRegistry()[static_cast<std::size_t>(state.range(0))].name);
  hscot::QuestionPool asked{pool.queries, {}, std::nullopt, {}};
  const hscot::AnswerSheet all =
      hscot::simulateAnswers(pool.queries, *pool.design.trueReward, hscot::TeacherModel::rational(), 1);
  for (std::size_t i = 0; i < 20; ++i) asked.answered.push_back(all.answers[i * 16]);
  for (auto _ : state) {
    const hscot::NextQueries next = hscot::nextQueries(asked, strategy, 5, 1);
    benchmark::DoNotOptimize(next.picked.data());
  }
  state.SetLabel(strategy);
}
BENCHMARK(BM_NextQueries)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
