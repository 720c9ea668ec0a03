// hscot run [CONFIG]: one experiment cell end to end (experiment/CellRun.hpp). Without CONFIG, the built-in default
// (the paper's GridWorld demonstration cell, HSCOT vs uniform; configs/run/default.toml spells it out).
#include "Commands.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/experiment/CellRun.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>

namespace hscot::cli {
namespace {

struct RunOptions {
  std::string config;
  std::string out = "results";
  std::optional<std::uint64_t> seed;
  std::optional<unsigned> threads;
};

std::string number(double value, int decimals) {
  return std::isnan(value) ? std::string("-") : fmt::format("{:.{}f}", value, decimals);
}

void runRunCommand(const RunOptions& options) {
  CellConfig config = options.config.empty() ? parseCellConfig("", "the built-in default config")
                                             : readCellConfig(options.config);
  if (options.seed) config.base.seed = *options.seed;
  if (options.threads) config.base.threads = *options.threads;
  const unsigned threads = config.base.threads == 0 ? defaultThreadCount() : config.base.threads;
  const std::string name = cellName(config);
  fmt::print("hscot run: cell {} (family {}, seed {}, {} thread{})\n", name, config.base.family, config.base.seed,
             threads, threads == 1 ? "" : "s");

  const CellResult result = runCell(config);
  fmt::print("{} environments: {} for training, {} held out; {} candidate atoms; |U| = {}\n\n", result.family.size(),
             result.split.training.size(), result.split.heldOut.size(), result.candidates.totalAtoms(),
             result.universe.size());

  fmt::print("{:<18} {:>5} {:>9} {:>9} {:>10} {:>9} {:>9} {:>5} {:>5}  {}\n", "method", "runs", "held-out", "(worst)",
             "train", "cov", "cov-impl", "envs", "|D|", "learner");
  for (const MethodResult& method : result.methods) {
    const MethodSummary s = summarize(method);
    const MethodRun& first = method.runs.front();
    std::string learner(toString(first.learned.status));
    if (method.runs.size() > 1) {
      std::size_t separated = 0;
      for (const MethodRun& run : method.runs) separated += run.learned.status == LearnerStatus::Separated ? 1 : 0;
      learner = fmt::format("{}/{} separated", separated, method.runs.size());
    }
    fmt::print("{:<18} {:>5} {:>9} {:>9} {:>10} {:>9} {:>9} {:>5} {:>5}  {}\n", toString(method.method), s.runs,
               number(s.heldOutRegret, 4), number(s.heldOutWorstTieRegret, 4), number(s.trainRegret, 4),
               number(s.exactCoverage, 3), number(s.impliedCoverage, 3), number(s.environmentsUsed, 1),
               number(s.atoms, 1), learner);
  }
  fmt::print("\n(held-out and train: mean regret, first-index ties; (worst): the worst ŵ-greedy tie; means over runs)\n");
  fmt::print("time: family {:.3f}s, solve {:.3f}s, candidates {:.3f}s, universe {:.3f}s", result.seconds.family,
             result.seconds.solve, result.seconds.candidates, result.seconds.universe);
  for (const MethodResult& method : result.methods) {
    double seconds = 0.0;
    for (const MethodRun& run : method.runs) seconds += run.seconds.teach + run.seconds.learn + run.seconds.evaluate;
    fmt::print(", {} {:.3f}s", toString(method.method), seconds);
  }
  fmt::print("; total {:.3f}s\n", result.seconds.total);

  const std::filesystem::path folder = std::filesystem::path(options.out) / name;
  const std::filesystem::path file = folder / fmt::format("seed_{}.json", config.base.seed);
  std::filesystem::create_directories(folder);
  writeFileAtomically(file, toJson(result).dump() + "\n");
  writeFileAtomically(folder / fmt::format("seed_{}.timings.json", config.base.seed), timingsJson(result).dump(2) + "\n");
  fmt::print("wrote {}\n", file.string());
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "run one experiment cell: feedback, universe, teachers, learner, regret");
  run->add_option("CONFIG", options->config, "cell config (TOML; docs/configs.md); default: the built-in paper cell");
  run->add_option("--seed", options->seed, "root seed; overrides environment.seed");
  run->add_option("--out", options->out, "results folder (default: results); writes OUT/<cell>/seed_<S>.json");
  run->add_option("--threads", options->threads, "threads (0 = every core); overrides run.threads");
  run->callback([options] { runRunCommand(*options); });
}

}  // namespace hscot::cli
