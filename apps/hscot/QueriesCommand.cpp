// hscot queries export|next: a teaching set (or the question pool) as questions for people, with pictures and an
// answering page (queries/QueryExport.hpp), and the next questions to ask when the reward is unknown
// (queries/ActiveQueries.hpp). docs/queries.md.
#include "Commands.hpp"
#include "CostOptions.hpp"
#include "OptionChecks.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/config/SweepConfig.hpp"
#include "hscot/queries/ActiveBenchmark.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/QueryExport.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace hscot::cli {
namespace {

struct NextOptions {
  std::string folder;
  std::string strategy = "volume-removal";
  std::size_t batch = 5;
  std::uint64_t seed = 1;
  bool pictures = true;
  std::string learner = "max-margin";
};

void runNext(const NextOptions& o) {
  std::vector<std::string> lines;
  const NextQueries next = askNextQueries(o.folder, o.strategy, o.batch, o.seed, o.pictures, &lines, o.learner);
  for (const std::string& line : lines) fmt::print("{}\n", line);
  fmt::print("{} of {} pool questions answered so far; next by {}:", next.answered, next.poolSize, o.strategy);
  for (const Query& q : next.batch.queries) fmt::print(" {}", q.id);
  fmt::print("\n");
}

struct BenchmarkOptions {
  std::string config;
  std::string out;
  ActiveBenchmarkOptions options;
  CostOptions cost;
};

void runBenchmark(const BenchmarkOptions& o) {
  SweepConfig sweep = readSweepConfig(o.config);
  for (CellConfig& cell : sweep.cells) {  // every cell within the limits before the first runs
    cell.base.limits = o.cost.limits();
    cell.base.threads = o.options.threads;
    requireAffordable(cell);
  }
  const ActiveBenchmark benchmark = runActiveBenchmark(sweep, o.options);
  for (const std::string& line : writeActiveBenchmark(benchmark, o.out)) fmt::print("{}\n", line);
}

}  // namespace

void addQueriesCommand(CLI::App& app) {
  CLI::App* queries = app.add_subcommand("queries", "questions for people: export a teaching set, ask the next ones");
  queries->require_subcommand(1);

  auto e = std::make_shared<QueryExportRequest>();
  auto exportCost = std::make_shared<CostOptions>();
  CLI::App* exp = queries->add_subcommand(
      "export", "write queries.json, design.json, index.html and pictures/ for a method's teaching set");
  exp->add_option("INPUT", e->input, "a result file (<cell>/seed_<S>.json) or a config (.toml)")
      ->required()
      ->check(kNonEmptyPath);
  exp->add_option("--method", e->method, "the teacher whose teaching set to export, or \"candidates\" (the pool)");
  exp->add_option("--run", e->run, "the trial of a repeated teacher (uniform)")->check(integerIn(0, 1'000'000));
  exp->add_option("--cell", e->cell, "configs: the cell");
  exp->add_option("--seed", e->seed, "configs: the cell's seed")->check(seedValue());
  exp->add_option("--out", e->out, "the folder to write")->required()->check(kNonEmptyPath);
  exp->add_option("--threads", e->threads, "0 = every core")->check(threadCount());
  exp->add_flag("!--no-pictures", e->pictures, "do not draw pictures/");
  exportCost->add(*exp);
  exp->callback([e, exportCost] {
    e->limits = exportCost->limits();
    for (const std::string& line : exportQueryFolder(*e)) fmt::print("{}\n", line);
  });

  auto n = std::make_shared<NextOptions>();
  CLI::App* next = queries->add_subcommand(
      "next", "pick the next questions from a question pool (queries export --method candidates) and its answers");
  next->add_option("STATE_DIR", n->folder, "the pool's folder")->required()->check(kNonEmptyPath);
  next->add_option("--strategy", n->strategy, "how to choose: " + queryStrategyNames());
  next->add_option("--batch", n->batch, "questions to ask")->check(integerIn(1, 10'000));
  next->add_option("--seed", n->seed, "the strategy's stream")->check(seedValue());
  next->add_flag("!--no-pictures", n->pictures, "do not draw pictures/");
  next->add_option("--learner", n->learner, "the learner of the estimate the strategy reads (default max-margin)");
  next->callback([n] { runNext(*n); });

  auto b = std::make_shared<BenchmarkOptions>();
  CLI::App* bench = queries->add_subcommand(
      "benchmark", "compare the strategies of queries next with simulated respondents against HSCOT with w*");
  bench->add_option("CONFIG", b->config, "a config whose cells (modality, seed) give the question pools")
      ->required()
      ->check(kNonEmptyPath);
  bench->add_option("--out", b->out, "the folder for active-queries.csv, .md and figures/")->required();
  bench->add_option("--strategies", b->options.strategies, "default: every strategy")->delimiter(',');
  bench->add_option("--respondents", b->options.respondents, "teacher models answering, e.g. rational,mistake:0.1")
      ->delimiter(',');
  bench->add_option("--questions", b->options.questions, "questions asked per loop")->check(integerIn(1, 100'000));
  bench->add_option("--batch", b->options.batch, "questions per round")->check(integerIn(1, 10'000));
  bench->add_option("--target", b->options.regretTarget, "the held-out regret to reach")->check(numberIn(0, 1e300));
  bench->add_option("--learner", b->options.learner, "the learner of every loop (default max-margin)");
  bench->add_option("--threads", b->options.threads, "0 = every core")->check(threadCount());
  b->cost.add(*bench);
  bench->callback([b] { runBenchmark(*b); });
}

}  // namespace hscot::cli
