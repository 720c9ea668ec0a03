// hscot queries export|next: a teaching set (or the question pool) as questions for people, with pictures and an
// answering page (queries/QueryExport.hpp), and the next questions to ask when the reward is unknown
// (queries/ActiveQueries.hpp). docs/queries.md.
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/results/CellInputs.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace hscot::cli {
namespace {

struct ExportOptions {
  std::string input;
  std::string method = "hscot";
  std::size_t run = 0;
  std::string cell;
  std::uint64_t seed = 0;
  bool seedGiven = false;
  std::string out;
  unsigned threads = 0;
  bool pictures = true;
};

void runExport(const ExportOptions& o) {
  const std::filesystem::path input(o.input);
  CellResult cell = [&] {
    if (input.extension() == ".json") {
      if (!o.cell.empty() || o.seedGiven)
        throwInvalid("queries export: --cell and --seed select a cell of a config, not of a result file");
      return rerunResultCell(parseJsonDocument(readTextFile(input), input.string()), input.string(), o.threads);
    }
    std::vector<CellConfig> cells = selectConfigCells(input, o.cell, o.seedGiven ? std::vector{o.seed}
                                                                                  : std::vector<std::uint64_t>{},
                                                      "queries export");
    if (cells.size() > 1)
      throwInvalid("queries export: {} has {} cells; choose one with --cell and --seed", input.string(),
                   cells.size());
    cells.front().base.threads = o.threads;
    return runCell(cells.front());
  }();
  const nlohmann::ordered_json source = {{"kind", input.extension() == ".json" ? "result" : "config"},
                                         {"file", input.filename().string()}};
  const QueryExport exported = exportQueries(cell, o.method, o.run, source);
  for (const std::string& line : writeQueryFolder(exported, o.out, {o.pictures})) fmt::print("{}\n", line);
}

struct NextOptions {
  std::string folder;
  std::string strategy = "volume-removal";
  std::size_t batch = 5;
  std::uint64_t seed = 1;
  bool pictures = true;
};

void runNext(const NextOptions& o) {
  const NextQueries next = nextQueries(readQuestionPool(o.folder), o.strategy, o.batch, o.seed);
  for (const std::string& line : writeQueryPage(next.batch, o.folder, {o.pictures})) fmt::print("{}\n", line);
  fmt::print("{} of {} pool questions answered so far; next by {}:", next.answered, next.poolSize, o.strategy);
  for (const Query& q : next.batch.queries) fmt::print(" {}", q.id);
  fmt::print("\n");
}

}  // namespace

void addQueriesCommand(CLI::App& app) {
  CLI::App* queries = app.add_subcommand("queries", "questions for people: export a teaching set, ask the next ones");
  queries->require_subcommand(1);

  auto e = std::make_shared<ExportOptions>();
  CLI::App* exp = queries->add_subcommand(
      "export", "write queries.json, design.json, index.html and pictures/ for a method's teaching set");
  exp->add_option("INPUT", e->input, "a result file (<cell>/seed_<S>.json) or a config (.toml)")
      ->required()
      ->check(kNonEmptyPath);
  exp->add_option("--method", e->method, "the teacher whose teaching set to export, or \"candidates\" (the pool)");
  exp->add_option("--run", e->run, "the trial of a repeated teacher (uniform)")->check(integerIn(0, 1'000'000));
  exp->add_option("--cell", e->cell, "configs: the cell");
  exp->add_option("--seed", e->seed, "configs: the cell's seed")->check(seedValue())->each([e](const std::string&) {
    e->seedGiven = true;
  });
  exp->add_option("--out", e->out, "the folder to write")->required()->check(kNonEmptyPath);
  exp->add_option("--threads", e->threads, "0 = every core")->check(threadCount());
  exp->add_flag("!--no-pictures", e->pictures, "do not draw pictures/");
  exp->callback([e] { runExport(*e); });

  auto n = std::make_shared<NextOptions>();
  CLI::App* next = queries->add_subcommand(
      "next", "pick the next questions from a question pool (queries export --method candidates) and its answers");
  next->add_option("STATE_DIR", n->folder, "the pool's folder")->required()->check(kNonEmptyPath);
  next->add_option("--strategy", n->strategy, "how to choose: " + queryStrategyNames());
  next->add_option("--batch", n->batch, "questions to ask")->check(integerIn(1, 10'000));
  next->add_option("--seed", n->seed, "the strategy's stream")->check(seedValue());
  next->add_flag("!--no-pictures", n->pictures, "do not draw pictures/");
  next->callback([n] { runNext(*n); });
}

}  // namespace hscot::cli
