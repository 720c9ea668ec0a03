#pragma once
// The active-query benchmark (`hscot queries benchmark CONFIG --out DIR`, docs/queries.md "Which questions to ask"):
// how fast each strategy of `hscot queries next` learns a reward it does not know, against HSCOT with the true w*
// (the teaching lower bound: its teaching set |D| and regret) and uniform queries.
//
// For every cell of CONFIG (a modality and a seed) the cell is run (HSCOT and uniform teach with w*, as `hscot run`
// does), its candidates become the question pool (queries/QueryExport.hpp method "candidates"), and for every
// respondent model and strategy, one loop from no answers: ask `batch` questions (nextQueries, streams
// Rng(cell seed).child("next", {answered})), let the simulated respondent answer them (SimulatedRespondent.hpp, its
// stream Rng(cell seed).child("respondent", {r}) per respondent r, the question's pool place inside), learn ŵ from
// every answer so far (AnswerImport.hpp, the options' learner, default max-margin, no known reward) and record the held-out regret of ŵ under w*;
// until `questions` have been answered or the pool is exhausted. Loops run in parallel, one slot each, so the
// result does not depend on the thread count.

#include "hscot/config/SweepConfig.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hscot {

struct ActiveBenchmarkOptions {
  std::vector<std::string> strategies;  ///< empty: every registered strategy
  std::vector<std::string> respondents{"rational", "mistake:0.1"};
  std::size_t questions = 30;
  std::size_t batch = 1;
  double regretTarget = 0.01;  ///< "questions to reach held-out regret ≤ this"
  /// The learner of every loop: it learns ŵ from the answers so far, for the strategy and for the regret.
  std::string learner = "max-margin";
  unsigned threads = 0;
};

struct ActiveCurvePoint {
  std::size_t questions = 0;
  double heldOutRegret = 0.0;
};

struct ActiveRun {
  std::string cell;
  std::string modality;  ///< the cell's modalities joined by '+'
  std::uint64_t seed = 0;
  std::string respondent;
  std::string strategy;
  std::vector<ActiveCurvePoint> curve;  ///< after every batch
  std::size_t hscotAtoms = 0;           ///< |D| of HSCOT with the true w*, in the same cell
  double hscotHeldOutRegret = 0.0;
  double uniformHeldOutRegret = 0.0;    ///< uniform's mean over its trials (NaN when the cell has none)
};

struct ActiveBenchmark {
  ActiveBenchmarkOptions options;
  std::vector<ActiveRun> runs;  ///< cell major, then respondent, then strategy
};

[[nodiscard]] ActiveBenchmark runActiveBenchmark(const SweepConfig& config, const ActiveBenchmarkOptions& options);

/// active-queries.csv: one row per (run, point).
[[nodiscard]] std::string activeBenchmarkCsv(const ActiveBenchmark& benchmark);
/// active-queries.md: per modality and respondent, each strategy's mean held-out regret after 5, 10, 20, ... questions
/// and the questions it needs to reach the target (the mean over seeds of the first count with regret ≤ target;
/// "not reached" when a seed never does), beside HSCOT's |D| and regret and uniform's regret at |D|.
[[nodiscard]] std::string activeBenchmarkMarkdown(const ActiveBenchmark& benchmark);

/// Writes both files and draws figures/active-queries.png/svg (python/hscot/plots/active.py); returns the lines to
/// print.
std::vector<std::string> writeActiveBenchmark(const ActiveBenchmark& benchmark, const std::filesystem::path& folder);

}  // namespace hscot
