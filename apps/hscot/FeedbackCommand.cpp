// hscot feedback CONFIG: candidate atoms and the constraint universe (run/FeedbackRun.hpp).
#include "Commands.hpp"
#include "CostOptions.hpp"
#include "OptionChecks.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/results/FeedbackResultJson.hpp"
#include "hscot/run/FeedbackRun.hpp"

#include <fmt/format.h>

#include <optional>

namespace hscot::cli {
namespace {

struct FeedbackOptions {
  std::string config;
  std::string out;
  std::optional<unsigned> threads;
  bool perEnvironment = false;
  CostOptions cost;
};

void runFeedbackCommand(const FeedbackOptions& options) {
  FeedbackConfig config = readFeedbackConfig(options.config);
  if (options.threads) config.threads = *options.threads;
  config.limits = options.cost.limits();
  requireAffordable(config, !options.out.empty());  // the atoms' file too, when it is written
  const unsigned threads = config.threads == 0 ? defaultThreadCount() : config.threads;
  fmt::print("hscot feedback: {} (family {}, seed {}, {} thread{})\n", options.config, familyName(config), config.seed,
             threads, threads == 1 ? "" : "s");
  const FeedbackRunResult result = runFeedback(config);
  const CandidateAtoms& candidates = result.candidates;
  const ConstraintUniverse& universe = result.universe;
  fmt::print("{} environments: {} for training, {} held out\n\n", result.family.size(), result.split.training.size(),
             result.split.heldOut.size());

  fmt::print("{:<14} {:>8} {:>9} {:>11} {:>9} {:>10} {:>14} {:>7}\n", "modality", "atoms", "rows", "inconsistent",
             "distinct", "non-redund.", "elements of U", "time");
  for (const Modality m : config.feedback.modalities) {
    const UniverseCounts& c = universe.perModality[m];
    fmt::print("{:<14} {:>8} {:>9} {:>11} {:>9} {:>10} {:>14} {:>6.2f}s\n", toString(m), candidates.atoms[m],
               c.rawRows, candidates.inconsistentAtoms[m], c.distinctRows, c.nonRedundantRows, c.universeElements,
               candidates.timings.modality[m]);
  }
  const UniverseCounts& all = universe.total;
  fmt::print("{:<14} {:>8} {:>9} {:>11} {:>9} {:>10} {:>14}\n", "all", candidates.totalAtoms(), all.rawRows, "",
             all.distinctRows, all.nonRedundantRows, universe.size());
  if (all.zeroRows > 0) fmt::print("({} zero rows dropped)\n", all.zeroRows);
  if (!universe.keptBecauseLpFailed.empty())
    fmt::print("warning: {} elements of U were kept only because an LP failed\n", universe.keptBecauseLpFailed.size());

  std::size_t minElements = universe.size();
  std::size_t maxElements = 0;
  for (const auto& elements : universe.environmentElements) {
    minElements = std::min(minElements, elements.size());
    maxElements = std::max(maxElements, elements.size());
  }
  fmt::print("\n|U| = {}; per training environment |U_k| from {} to {}\n", universe.size(), minElements, maxElements);
  if (options.perEnvironment) {
    // One column per modality the files list (feedback/Modality.hpp modalityListed).
    std::vector<Modality> shown;
    for (const Modality m : kAllModalities)
      if (modalityListed(m, result.config.feedback.modalities)) shown.push_back(m);
    fmt::print("\n{:<5} {:>6}", "env", "family");
    for (const Modality m : shown) fmt::print(" {:>6}", modalityNames(m).column);
    fmt::print(" {:>6}\n", "|U_k|");
    for (std::size_t k = 0; k < candidates.environments.size(); ++k) {
      const EnvironmentCandidates& env = candidates.environments[k];
      fmt::print("{:<5} {:>6}", k, env.familyIndex);
      for (const Modality m : shown) fmt::print(" {:>6}", env.atomsOf(m).size());
      fmt::print(" {:>6}\n", universe.environmentElements[k].size());
    }
  }
  fmt::print("\ntime: family {:.3f}s, solve {:.3f}s, pools + atoms {:.3f}s (pools {:.2f} thread-s), universe {:.3f}s\n",
             result.seconds.family, result.seconds.solve, result.seconds.candidates, candidates.timings.pool,
             result.seconds.universe);
  if (!options.out.empty()) {
    writeFileAtomically(options.out, toJson(result).dump() + "\n");
    fmt::print("wrote {}\n", options.out);
  }
}

}  // namespace

void addFeedbackCommand(CLI::App& app) {
  auto options = std::make_shared<FeedbackOptions>();
  CLI::App* feedback =
      app.add_subcommand("feedback", "generate candidate feedback atoms and the constraint universe from a TOML config");
  feedback->add_option("CONFIG", options->config, "feedback config (TOML; docs/configs.md)")->required();
  feedback->add_option("--out", options->out, "write atoms, rows with provenance, U and U_k as JSON")
      ->check(kNonEmptyPath);
  feedback->add_option("--threads", options->threads, "threads (0 = every core); overrides run.threads")
      ->check(threadCount());
  feedback->add_flag("--per-environment", options->perEnvironment, "print the atoms and |U_k| of every environment");
  options->cost.add(*feedback);
  feedback->callback([options] { runFeedbackCommand(*options); });
}

}  // namespace hscot::cli
