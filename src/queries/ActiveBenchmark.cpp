// The active-query benchmark (include/hscot/queries/ActiveBenchmark.hpp).

#include "hscot/queries/ActiveBenchmark.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/CsvField.hpp"
#include "hscot/core/CsvNumber.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/MarkdownText.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/feedback/TeacherModel.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"
#include "hscot/report/PlotScript.hpp"
#include "hscot/run/CellRun.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace hscot {
namespace {

struct PreparedCell {
  std::string name, modality;
  std::uint64_t seed = 0;
  QueryExport pool;
  std::size_t hscotAtoms = 0;
  double hscotRegret = 0.0, uniformRegret = std::numeric_limits<double>::quiet_NaN();
};

std::string modalityName(const CellConfig& config) {
  std::string out;
  for (const Modality m : config.base.feedback.modalities) out.append(out.empty() ? "" : "+").append(toString(m));
  return out;
}

/// One loop of asking, answering and learning (header comment).
std::vector<ActiveCurvePoint> activeLoop(const PreparedCell& cell, const TeacherModel& respondent,
                                         std::size_t respondentIndex, const std::string& strategy,
                                         const ActiveBenchmarkOptions& options) {
  const QuerySet& pool = cell.pool.queries;
  const QueryDesign& design = cell.pool.design;
  const std::uint64_t respondentSeed = Rng(cell.seed).child("respondent", {respondentIndex}).nextU64();
  QuestionPool state{pool, {}, std::nullopt, {}};
  AnswerLearningOptions learning;
  learning.learner = options.learner;
  learning.demonstratorKnowsTruth = false;
  learning.volume = false;
  std::vector<ActiveCurvePoint> curve;
  while (state.answered.size() < std::min(options.questions, pool.queries.size())) {
    const std::size_t batch = std::min(options.batch, options.questions - state.answered.size());
    const NextQueries next = nextQueries(state, strategy, batch, cell.seed, options.learner);
    if (next.picked.empty()) break;
    const AnswerSheet answers = simulateAnswers(next.batch, *design.trueReward, respondent, respondentSeed,
                                                next.picked);
    for (const QueryAnswer& a : answers.answers) state.answered.push_back(a);
    const AnswerLearning learned = learnFromAnswers(pool, state.answered, &design, learning);
    curve.push_back({state.answered.size(), learned.heldOutRegret->meanRegret});
  }
  return curve;
}

}  // namespace

ActiveBenchmark runActiveBenchmark(const SweepConfig& config, const ActiveBenchmarkOptions& given) {
  ActiveBenchmark out;
  out.options = given;
  if (out.options.strategies.empty())
    for (const QueryStrategyEntry& s : queryStrategyRegistry()) out.options.strategies.emplace_back(s.name);
  std::set<std::string> strategies;  // a strategy named twice would run its loops twice
  for (const std::string& s : out.options.strategies) {
    (void)queryStrategyNamed(s);
    if (!strategies.insert(s).second) throwInvalid("queries benchmark: --strategies: '{}' is given twice", s);
  }
  (void)learnerNamed(out.options.learner);
  std::vector<TeacherModel> respondents;
  for (const std::string& r : out.options.respondents) respondents.push_back(parseTeacherModel(r));
  if (respondents.empty()) throwInvalid("queries benchmark: name at least one respondent");
  if (out.options.questions < 1 || out.options.batch < 1)
    throwInvalid("queries benchmark: --questions and --batch must be at least 1");
  if (config.cells.empty()) throwInvalid("queries benchmark: the config has no cell");

  std::vector<PreparedCell> cells;
  for (CellConfig c : config.cells) {
    c.base.threads = given.threads;
    const CellResult result = runCell(c);
    PreparedCell p;
    p.name = cellName(c);
    p.modality = modalityName(c);
    p.seed = c.base.seed;
    p.pool = exportQueries(result, "candidates", 0, {{"kind", "config"}, {"file", nullptr}});
    for (const MethodResult& m : result.methods) {
      if (m.method == "hscot") {
        p.hscotAtoms = m.runs.front().teaching.size();
        p.hscotRegret = m.runs.front().heldOut.meanRegret;
      } else if (m.method == "uniform") {
        p.uniformRegret = summarize(m).heldOutRegret;
      }
    }
    if (!p.hscotAtoms)
      throwInvalid("queries benchmark: cell {} must run the hscot teacher ([teaching] methods)", p.name);
    cells.push_back(std::move(p));
  }

  const std::size_t perCell = respondents.size() * out.options.strategies.size();
  out.runs.resize(cells.size() * perCell);
  parallelFor(out.runs.size(), given.threads, [&](std::size_t slot) {
    const PreparedCell& cell = cells[slot / perCell];
    const std::size_t r = (slot % perCell) / out.options.strategies.size();
    const std::string& strategy = out.options.strategies[slot % out.options.strategies.size()];
    ActiveRun& run = out.runs[slot];
    run = {cell.name, cell.modality, cell.seed, out.options.respondents[r], strategy, {}, cell.hscotAtoms,
           cell.hscotRegret, cell.uniformRegret};
    run.curve = activeLoop(cell, respondents[r], r, strategy, out.options);
  });
  return out;
}

std::string activeBenchmarkCsv(const ActiveBenchmark& benchmark) {
  std::string out = "cell,modality,seed,respondent,strategy,questions,heldout_regret,hscot_atoms,hscot_heldout_regret,"
                    "uniform_heldout_regret\n";
  for (const ActiveRun& run : benchmark.runs)
    for (const ActiveCurvePoint& p : run.curve)
      out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csvField(run.cell), run.modality, run.seed,
                         csvField(run.respondent), csvField(run.strategy), p.questions, csvNumber(p.heldOutRegret),
                         run.hscotAtoms, csvNumber(run.hscotHeldOutRegret), csvNumber(run.uniformHeldOutRegret));
  return out;
}

namespace {
/// The regret after `questions` answers (the last point at or before it; NaN before the first).
double regretAt(const ActiveRun& run, std::size_t questions) {
  double value = std::numeric_limits<double>::quiet_NaN();
  for (const ActiveCurvePoint& p : run.curve)
    if (p.questions <= questions) value = p.heldOutRegret;
  return value;
}
std::string number(double x) { return std::isnan(x) ? "–" : fmt::format("{:.3g}", x); }
}  // namespace

std::string activeBenchmarkMarkdown(const ActiveBenchmark& benchmark) {
  std::vector<std::size_t> checkpoints;
  for (const std::size_t c : {1, 3, 5, 10, 20, 30, 50, 100})
    if (c < benchmark.options.questions) checkpoints.push_back(c);
  checkpoints.push_back(benchmark.options.questions);
  std::string out = fmt::format(
      "# Which questions to ask\n\nHeld-out regret of ŵ after n answered questions, mean over seeds, per strategy of "
      "`hscot queries next` (batch {}), against HSCOT with the true w* (its teaching set |D| and regret) and uniform "
      "teaching with |D| atoms. \"to ≤ {}\": the questions needed to reach held-out regret ≤ {} (mean over seeds of "
      "the first such n; \"not reached\" when a seed never does within {}).\n",
      benchmark.options.batch, benchmark.options.regretTarget, benchmark.options.regretTarget,
      benchmark.options.questions);
  if (benchmark.options.learner != "max-margin")
    out += fmt::format("\nŵ is learnt by the {} learner.\n", markdownText(benchmark.options.learner));
  std::map<std::pair<std::string, std::string>, std::vector<const ActiveRun*>> groups;  // (modality, respondent)
  std::vector<std::pair<std::string, std::string>> order;
  for (const ActiveRun& run : benchmark.runs) {
    const auto key = std::pair{run.modality, run.respondent};
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&run);
  }
  for (const auto& key : order) {
    const std::vector<const ActiveRun*>& runs = groups[key];
    double hscotAtoms = 0.0, hscotRegret = 0.0, uniformRegret = 0.0;
    std::size_t cells = 0;
    std::map<std::string, bool> seenCell;
    for (const ActiveRun* run : runs) {
      if (seenCell[run->cell + std::to_string(run->seed)]) continue;
      seenCell[run->cell + std::to_string(run->seed)] = true;
      hscotAtoms += static_cast<double>(run->hscotAtoms);
      hscotRegret += run->hscotHeldOutRegret;
      uniformRegret += run->uniformHeldOutRegret;
      ++cells;
    }
    const auto n = static_cast<double>(cells);
    out += fmt::format("\n## {}, respondent {}\n\nHSCOT with w*: |D| = {:.1f}, held-out regret {}; uniform at |D|: {} "
                       "({} seeds).\n\n| strategy |", markdownText(key.first), markdownText(key.second),
                       hscotAtoms / n, number(hscotRegret / n), number(uniformRegret / n), cells);
    for (const std::size_t c : checkpoints) out += fmt::format(" n = {} |", c);
    out += fmt::format(" to ≤ {} |\n|---|", benchmark.options.regretTarget);
    for (std::size_t i = 0; i <= checkpoints.size(); ++i) out += "---|";
    out += "\n";
    for (const std::string& strategy : benchmark.options.strategies) {
      out += "| " + markdownText(strategy) + " |";
      for (const std::size_t c : checkpoints) {
        double sum = 0.0;
        std::size_t count = 0;
        for (const ActiveRun* run : runs)
          if (run->strategy == strategy && !std::isnan(regretAt(*run, c))) sum += regretAt(*run, c), ++count;
        out.append(" ").append(number(count ? sum / static_cast<double>(count) : std::nan(""))).append(" |");
      }
      double reached = 0.0;
      std::size_t seeds = 0;
      bool all = true;
      for (const ActiveRun* run : runs) {
        if (run->strategy != strategy) continue;
        ++seeds;
        const auto hit = std::find_if(run->curve.begin(), run->curve.end(), [&](const ActiveCurvePoint& p) {
          return p.heldOutRegret <= benchmark.options.regretTarget;
        });
        if (hit == run->curve.end()) all = false;
        else reached += static_cast<double>(hit->questions);
      }
      out += all && seeds ? fmt::format(" {:.1f} |\n", reached / static_cast<double>(seeds)) : " not reached |\n";
    }
  }
  return out;
}

std::vector<std::string> writeActiveBenchmark(const ActiveBenchmark& benchmark, const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throwInvalid("queries benchmark: cannot create {}: {}", folder.string(), error.message());
  writeFilesAtomically({{folder / "active-queries.csv", activeBenchmarkCsv(benchmark)},
                        {folder / "active-queries.md", activeBenchmarkMarkdown(benchmark)}});
  return {fmt::format("wrote {} and {}", (folder / "active-queries.csv").string(),
                      (folder / "active-queries.md").string()),
          runPlotScript("active", {folder.string()}).message};
}

}  // namespace hscot
