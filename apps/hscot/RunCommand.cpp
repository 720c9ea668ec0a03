// hscot run [CONFIG]: one experiment cell end to end (run/CellRun.hpp), or a sweep of cells
// (sweep/Sweep.hpp), or one shard of a sweep (--shard I/N; sweep/SweepShard.hpp). Without CONFIG, the
// built-in default (the paper's GridWorld demonstration cell, HSCOT vs uniform; configs/run/default.toml spells it
// out).
#include "Commands.hpp"
#include "CostOptions.hpp"
#include "Interrupt.hpp"
#include "OptionChecks.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/FolderLock.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/report/Report.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/sweep/Sweep.hpp"
#include "hscot/sweep/SweepShard.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <filesystem>
#include <optional>

namespace hscot::cli {
namespace {

struct RunOptions {
  std::string config;
  std::string out = "results";
  std::optional<std::uint64_t> seed;
  std::optional<unsigned> threads;
  std::string only;
  std::string seeds;
  std::string shard;
  bool quiet = false;
  bool estimate = false;
  CostOptions cost;
  std::string trajectories = "once";
  [[nodiscard]] CellResultJsonOptions resultFile() const {
    return {parseTrajectoryRecord(trajectories, "--trajectories")};
  }
};

std::string number(double value, int decimals) {
  return std::isnan(value) ? std::string("-") : fmt::format("{:.{}f}", value, decimals);
}

std::string clock(double seconds) {
  const auto s = static_cast<long>(std::lround(seconds));
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

/// Many cells: run (or resume) them in parallel, with a progress line on a terminal, then print the aggregate table.
/// A shard (--shard) runs its part only and leaves the aggregation to `hscot report` once every shard is done.
void runSweepCommand(const SweepConfig& sweep, const RunOptions& options, const std::optional<Shard>& shard) {
  SweepOptions sweepOptions;
  sweepOptions.out = options.out;
  sweepOptions.only = options.only;
  sweepOptions.resultFile = options.resultFile();
  if (!options.seeds.empty()) sweepOptions.seeds = parseSeedList(options.seeds);  // before the lock makes the folder
  if (shard) sweepOptions.shard = *shard;
  requireAffordableCells(sweep, sweepOptions);  // before the lock makes the folder
  // A whole sweep ends with the report, so it has the folder to itself; the shards of one sweep share it.
  // A sweep that fails before its first result leaves no folder (only its manifest would be in it).
  const FolderLock lock(options.out, kRunLockFile, shard ? FolderLockMode::Shared : FolderLockMode::Exclusive,
                        /*wait=*/false, shard ? "hscot run --shard" : "hscot run",
                        {std::string(kManifestLockFile), kSweepManifest});
  const unsigned threads = options.threads ? *options.threads : sweep.cells.front().base.threads;
  sweepOptions.threads = threads;
  const std::vector<CellConfig> selectedCells = selectCells(sweep, sweepOptions);
  const std::size_t selected = selectedCells.size();
  const std::size_t shown = threads == 0 ? defaultThreadCount() : threads;
  if (!shard) {
    fmt::print("hscot run: {} of {} cells, {} thread{}, results in {}\n", selected, sweep.cells.size(), shown,
               shown == 1 ? "" : "s", options.out);
  } else {
    const std::size_t mine = shardCells(selectedCells, *shard).size();
    if (mine == 0 && selected > 0)
      fmt::print("hscot run: shard {}/{} has no cells ({} cells selected of {}, {} shards); nothing to run\n",
                 shard->index, shard->count, selected, sweep.cells.size(), shard->count);
    else
      fmt::print("hscot run: shard {}/{}: {} of {} selected cells ({} in the sweep), {} thread{}, results in {}\n",
                 shard->index, shard->count, mine, selected, sweep.cells.size(), shown, shown == 1 ? "" : "s",
                 options.out);
  }
  std::fflush(stdout);
  setCellProgress(0, shard ? shardCells(selectedCells, *shard).size() : selected);
  const bool showProgress = !options.quiet && isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  std::mutex printing;
  if (showProgress) {
    sweepOptions.progress = [&](std::size_t done, std::size_t total, const std::string&, std::uint64_t, bool) {
      const std::lock_guard<std::mutex> printingLock(printing);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = done == 0 ? 0.0 : elapsed / static_cast<double>(done) * static_cast<double>(total - done);
      fmt::print(stderr, "\r{}/{} cells, {} elapsed, ETA {}   ", done, total, clock(elapsed), clock(eta));
      std::fflush(stderr);
    };
  }
  sweepOptions.progress = [&, show = std::move(sweepOptions.progress)](std::size_t done, std::size_t total,
                                                                       const std::string& cell, std::uint64_t seed,
                                                                       bool skipped) {
    setCellProgress(done, total);  // for the line printed when interrupted (Interrupt.hpp)
    if (show) show(done, total, cell, seed, skipped);
  };
  const SweepResult result = runSweep(sweep, sweepOptions);
  if (showProgress) fmt::print(stderr, "\n");
  fmt::print("{} cells computed, {} already finished (skipped), {:.1f} s\n", result.computed, result.skipped,
             result.seconds);
  if (shard) {
    if (result.present < result.selected)
      fmt::print("{} of the {} selected cells are in {}; when every shard is done: hscot report {}\n", result.present,
                 result.selected, options.out, options.out);
    else
      fmt::print("all {} selected cells are in {}; aggregate them with: hscot report {}\n", result.selected,
                 options.out, options.out);
    return;
  }
  const ReportResult report = writeReport(options.out, /*drawFigures=*/true);
  const AggregateIndex index(report.rows);
  std::vector<std::pair<std::string, std::string>> groups;
  std::vector<std::string> methods;
  for (const AggregateRow& row : report.rows) {
    if (std::find(groups.begin(), groups.end(), std::make_pair(row.domain, row.setting)) == groups.end())
      groups.emplace_back(row.domain, row.setting);
    if (std::find(methods.begin(), methods.end(), row.method) == methods.end()) methods.push_back(row.method);
  }
  // The two teachers compared: the first of the registry that ran, and its same-size random control (the teacher
  // sized by it, e.g. HSCOT and uniform), else the next one that ran.
  std::sort(methods.begin(), methods.end(),
            [](const std::string& a, const std::string& b) { return teacherRank(a) < teacherRank(b); });
  std::vector<std::string> compared;
  if (!methods.empty()) compared.push_back(methods.front());
  for (const std::string& m : methods)
    if (compared.size() == 1 && findTeacher(m) != nullptr && findTeacher(m)->sizedBy == compared.front()) compared.push_back(m);
  for (const std::string& m : methods)
    if (compared.size() < 2 && m != compared.front()) compared.push_back(m);
  const auto label = [](const std::string& m) {
    const TeacherEntry* entry = findTeacher(m);
    return entry == nullptr ? m : std::string(entry->label);
  };
  std::vector<std::pair<std::string, std::size_t>> columns;  // header, width
  for (const char* what : {" held-out", " envs"})
    for (const std::string& m : compared) {
      const std::string header = label(m) + what;
      columns.emplace_back(header, std::max<std::size_t>(header.size(), what[1] == 'h' ? 17 : 11));
    }
  fmt::print("\n{:<10} {:<25}", "domain", "setting");
  for (const auto& [header, width] : columns) fmt::print(" {:>{}}", header, width);
  fmt::print("\n");
  const auto cell = [&](const std::string& d, const std::string& s, const std::string& m, const char* metric,
                        int decimals) {
    const AggregateRow* row = index.find(d, s, m, metric);
    if (row == nullptr || row->n == 0) return std::string("-");
    return fmt::format("{:.{}f} ± {:.{}f}", row->mean, decimals, row->se, decimals);
  };
  for (const auto& [d, s] : groups) {
    fmt::print("{:<10} {:<25}", d, s);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& m = compared[c % compared.size()];
      const bool regret = c < compared.size();
      fmt::print(" {:>{}}", cell(d, s, m, regret ? "heldout_regret" : "environments", regret ? 4 : 1),
                 columns[c].second);
    }
    fmt::print("\n");
  }
  fmt::print("\n(mean ± standard error over seeds) wrote {}/summary.csv and {}/report.md; {}\n", options.out,
             options.out, report.figures);
  if (!report.missing.empty()) fmt::print("{} expected cells are missing (listed in report.md)\n", report.missing.size());
}

/// --estimate: each cell's estimated memory and work and its largest terms, against the limits; nothing runs.
void printEstimates(const std::vector<CellConfig>& cells, bool sweep) {
  for (CellConfig cell : cells) {
    if (sweep) cell.base.threads = 1;
    const CostEstimate estimate = estimateCellCost(cell);
    const CostLimits& limits = cell.base.limits;
    const CostTerm& memory = estimate.largestMemory();
    const CostTerm& work = estimate.largestWork();
    const bool within = estimate.memoryBytes() <= limits.memoryBytes && estimate.workSteps() <= limits.workSteps;
    fmt::print("{} seed {}: memory {} ({} {}), work {:.3g} steps ({} {:.3g}); {}\n", cellName(cell), cell.base.seed,
               formatBytes(estimate.memoryBytes()), memory.what, formatBytes(memory.amount), estimate.workSteps(),
               work.what, work.amount, within ? "within the limits" : "over the limits");
  }
  if (!cells.empty())
    fmt::print("limits: {} of memory, {:.3g} steps of work (--max-memory, --max-work)\n",
               formatBytes(cells.front().base.limits.memoryBytes), cells.front().base.limits.workSteps);
}

void runRunCommand(const RunOptions& options) {
  std::optional<Shard> shard;
  if (!options.shard.empty()) shard = parseShard(options.shard);
  if (shard && options.config.empty()) throwInvalid("run: --shard needs a sweep CONFIG");
  if (!options.config.empty()) {
    SweepConfig sweep = readSweepConfig(options.config);
    for (CellConfig& cell : sweep.cells) {
      cell.base.limits = options.cost.limits();
      if (options.seed) cell.base.seed = *options.seed;
    }
    if (sweep.hasSweepTable || sweep.cells.size() > 1 || !options.only.empty() || !options.seeds.empty() || shard) {
      if (options.seed) throwInvalid("run: --seed sets the seed of one cell; select seeds of a sweep with --seeds");
      if (options.estimate) {
        SweepOptions selection;
        selection.only = options.only;
        if (!options.seeds.empty()) selection.seeds = parseSeedList(options.seeds);
        if (shard) selection.shard = *shard;
        printEstimates(shardCells(selectCells(sweep, selection), selection.shard), true);
        return;
      }
      runSweepCommand(sweep, options, shard);
      return;
    }
  }
  CellConfig config = options.config.empty() ? parseCellConfig("", "the built-in default config")
                                             : readCellConfig(options.config);
  config.base.limits = options.cost.limits();
  if (options.seed) config.base.seed = *options.seed;
  if (options.threads) config.base.threads = *options.threads;
  if (options.estimate) {
    printEstimates({config}, false);
    return;
  }
  requireAffordable(config);  // before the results folder is made
  const unsigned threads = config.base.threads == 0 ? defaultThreadCount() : config.base.threads;
  const std::string name = cellName(config);
  const FolderLock lock(options.out, kRunLockFile, FolderLockMode::Shared, /*wait=*/false, "hscot run");
  fmt::print("hscot run: cell {} (family {}, seed {}, {} thread{})\n", name, familyName(config.base), config.base.seed,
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
    fmt::print("{:<18} {:>5} {:>9} {:>9} {:>10} {:>9} {:>9} {:>5} {:>5}  {}\n", method.method, s.runs,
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
    fmt::print(", {} {:.3f}s", method.method, seconds);
  }
  fmt::print("; total {:.3f}s\n", result.seconds.total);

  const std::filesystem::path folder = std::filesystem::path(options.out) / name;
  const std::filesystem::path file = folder / fmt::format("seed_{}.json", config.base.seed);
  writeFilesAtomically({{folder / fmt::format("seed_{}.timings.json", config.base.seed), timingsJson(result).dump(2) + "\n"},
                        {file, toJson(result, options.resultFile()).dump() + "\n"}});
  fmt::print("wrote {}\n", file.string());
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "run one experiment cell: feedback, universe, teachers, learner, regret");
  run->add_option("CONFIG", options->config, "cell config (TOML; docs/configs.md); default: the built-in paper cell");
  run->add_option("--seed", options->seed, "root seed; overrides environment.seed")
      ->check(seedValue());
  run->add_option("--out", options->out, "results folder (default: results); writes OUT/<cell>/seed_<S>.json")
      ->check(kNonEmptyPath);
  run->add_option("--threads", options->threads, "threads (0 = every core); overrides run.threads")
      ->check(threadCount());
  run->add_option("--only", options->only, "sweep: run only the cells whose name matches this glob ('*', '?')");
  run->add_option("--seeds", options->seeds, "sweep: run only these seeds, e.g. 1337,1340 or 1337-1339");
  run->add_option("--shard", options->shard,
                  "sweep: run only shard I of N (I/N, 0 <= I < N) of the selected cells, balanced by expected cost");
  run->add_flag("--quiet", options->quiet, "no progress line");
  run->add_flag("--estimate", options->estimate,
                "print each cell's estimated memory and work against the limits, and run nothing");
  options->cost.add(*run);
  run->add_option("--trajectories", options->trajectories,
                  "how result files record the atoms' trajectories, each once per cell: 'once' (states and actions, "
                  "the default) or 'seeds' (rollout seeds only; docs/run.md)")
      ->check(CLI::IsMember({"once", "seeds"}));
  run->callback([options] { runRunCommand(*options); });
}

}  // namespace hscot::cli
