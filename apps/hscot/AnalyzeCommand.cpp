// hscot analyze NAME: the reward-ambiguity analyses (analysis/*.hpp). Each prints its key numbers, writes
// DIR/NAME.json and DIR/NAME.csv atomically and draws DIR/NAME*.png with python/hscot/plots/analysis.py.
#include "BlindSpotsAnalysis.hpp"
#include "Commands.hpp"
#include "CostOptions.hpp"
#include "OptionChecks.hpp"

#include "Format.hpp"
#include "hscot/analysis/BudgetSweep.hpp"
#include "hscot/config/SweepConfig.hpp"
#include "hscot/analysis/FeasibilityHeatmap.hpp"
#include "hscot/analysis/Identifiability.hpp"
#include "hscot/analysis/LayoutSweep.hpp"
#include "hscot/analysis/TwoMdpAnalysis.hpp"
#include "hscot/analysis/UnlimitedData.hpp"
#include "hscot/analysis/VolumeValidation.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/ReferenceNumbers.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/report/PlotScript.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>

namespace hscot::cli {
namespace {

const std::vector<std::string> kAnalyses = {"volume",       "two-mdp", "identifiability", "budget-sweep",
                                            "heatmap",      "unlimited", "layout-sweep"};

struct AnalyzeOptions {
  std::string name;
  std::string input;  ///< blind-spots: the result file or config
  CostOptions cost;   ///< blind-spots: what each cell's run may use
  std::string cell;
  std::string seeds;
  bool noCandidates = false;
  std::vector<std::string> families;  ///< identifiability: the named families (default: the paper's two)
  std::string out = "results/analysis";
  std::uint64_t seed = kDefaultSeed;
  unsigned threads = 0;
  bool noPlots = false;
  std::optional<int> repetitions;
  bool reference = false;
  std::optional<int> horizon;
  std::optional<int> resolution;
};

std::string yesNo(bool b) { return b ? "yes" : "NO"; }

std::string interval(const VolumeEstimate& e) {
  if (!std::isfinite(e.value)) return fmt::format("- ({})", toString(e.status));
  return fmt::format("{:.4g} [{:.4g}, {:.4g}] {}", e.value, e.lower, e.upper, toString(e.status));
}

void writeOutputs(const AnalyzeOptions& o, const std::string& name, const nlohmann::ordered_json& json,
                  const std::string& csv) {
  const std::filesystem::path dir(o.out);
  writeFileAtomically(dir / (name + ".json"), json.dump(1) + "\n");
  writeFileAtomically(dir / (name + ".csv"), csv);
  fmt::print("wrote {} and {}\n", (dir / (name + ".json")).string(), (dir / (name + ".csv")).string());
  if (o.noPlots) return;
  const PlotScriptResult plot = runPlotScript("analysis", {name, dir.string()});
  fmt::print("{}\n", plot.drawn ? fmt::format("drew {}", (dir / (name + "*.png")).string()) : plot.message);
}

void runVolume(const AnalyzeOptions& o) {
  VolumeValidationOptions options;
  options.seed = o.seed;
  const VolumeValidationResult r = runVolumeValidation(options);
  fmt::print("{:<28} {:>2} {:>4} {:>11}  {:<44} {:<44}\n", "cone", "d", "rows", "reference", "sampling (95% interval)",
             "hit-and-run (95% interval)");
  for (const VolumeCase& c : r.cases)
    fmt::print("{:<28} {:>2} {:>4} {:>11}  {:<44} {:<44}\n", c.name, c.dimension, c.rows,
               std::isfinite(c.reference) ? fmt::format("{:.5g}", c.reference) : "-",
               interval(c.sampling) + (std::isfinite(c.reference) && c.sampling.status == VolumeStatus::Converged
                                           ? (c.sampling.contains(c.reference) ? " ok" : " MISS")
                                           : ""),
               interval(c.hitAndRun) + (std::isfinite(c.reference) && c.hitAndRun.status == VolumeStatus::Converged
                                            ? (c.hitAndRun.contains(c.reference) ? " ok" : " MISS")
                                            : ""));
  writeOutputs(o, "volume", toJson(r), toCsv(r));
}

void runTwoMdp(const AnalyzeOptions& o) {
  const TwoMdpResult r = analyzeTwoMdp();
  fmt::print("w* = {}\n", formatVector(r.trueReward));
  for (std::size_t k = 0; k < r.members.size(); ++k) {
    const TwoMdpMember& m = r.members[k];
    fmt::print("{}: {} gBEC rows, {} irredundant; w* feasible: {}\n", m.name, m.gbec.rows.rows(), m.gbec.keptRows.rows(),
               yesNo(m.gbec.trueRewardFeasible));
    for (Eigen::Index i = 0; i < m.gbec.keptRows.rows(); ++i)
      fmt::print("  row {}  margin {:.6f}\n", formatVector(m.gbec.keptRows.row(i).transpose()),
                 m.gbec.margins[static_cast<std::size_t>(i)]);
    fmt::print("  authors' rows:");
    for (Eigen::Index i = 0; i < m.referenceRows.rows(); ++i)
      fmt::print(" {} ({:.6f})", formatVector(m.referenceRows.row(i).transpose()),
                 m.referenceMargins[static_cast<std::size_t>(i)]);
    fmt::print("; largest row deviation {:.2g}\n", r.rowDeviation[k]);
    fmt::print("  area: grid {}x{} {:.4f} (authors {:.4f}), exact {:.6f} of [-1,1]^2; G (unit disk, exact) {:.6f}\n",
               r.gridResolution, r.gridResolution, m.gridArea, m.referenceArea, m.exactSquareArea, m.volume.value);
  }
  fmt::print("gBEC_1 inside gBEC_2: {}; gBEC_2 inside gBEC_1: {} (so gBEC_1 {} gBEC_2)\n", yesNo(r.firstInsideSecond),
             yesNo(r.secondInsideFirst),
             r.firstInsideSecond && !r.secondInsideFirst ? "is a strict subset of" : "is not a strict subset of");
  writeOutputs(o, "two-mdp", toJson(r), toCsv(r));
}

void printSweep(const BudgetSweepResult& r) {
  const bool authors = r.options.budgets == std::vector<int>{1, 2, 3, 5, 7, 10, 15, 20};
  fmt::print("G(D) (exact, unit disk) over {} sets, protocol {}: mean ± std [authors' disk grid mean]{}\n",
             r.options.repetitions, toString(r.options.feedback.protocol),
             authors && r.options.feedback.protocol == FeedbackProtocol::Reference ? " {authors' stored mean ± std}" : "");
  fmt::print("{:>3}", "B");
  for (const Modality m : r.modalities) fmt::print("  {:<34}", toString(m));
  fmt::print("  order\n");
  for (std::size_t b = 0; b < r.cells.size(); ++b) {
    fmt::print("{:>3}", r.options.budgets[b]);
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k) {
      const BudgetCell& c = r.cells[b][k];
      std::string cell = fmt::format("{:.4f} ± {:.4f} [{:.4f}]", c.mean, c.std, c.gridMean);
      if (authors && r.options.feedback.protocol == FeedbackProtocol::Reference)
        cell += fmt::format(" {{{:.3f}}}", authorsBudgetTable().mean[k][b]);
      fmt::print("  {:<34}", cell);
    }
    const auto& o = r.ordering[b];
    fmt::print("  {}{}{}\n", o[0] ? "≤" : ">", o[1] ? "≤" : ">", o[2] ? "≤" : ">");
  }
  fmt::print("ordering G_demo ≤ G_comp ≤ G_corr ≤ G_estop at every budget: {}\n", yesNo(r.orderingHoldsEverywhere()));
  if (r.demoAtThree) {
    const char* names[3] = {"comparison", "correction", "estop"};
    fmt::print("cross-over (first B with mean ≤ demonstration mean at B = 3, {:.4f}):", *r.demoAtThree);
    for (std::size_t k = 0; k < 3; ++k)
      fmt::print(" {} {}", names[k], r.crossover[k] ? fmt::format("B = {}", *r.crossover[k]) : "none");
    fmt::print("\n");
  }
}

BudgetSweepOptions sweepOptions(const AnalyzeOptions& o) {
  BudgetSweepOptions options;
  options.seed = o.seed;
  options.threads = o.threads;
  if (o.reference) {
    options.feedback.protocol = FeedbackProtocol::Reference;
    options.repetitions = 10;
  }
  if (o.repetitions) options.repetitions = *o.repetitions;
  if (o.horizon) options.feedback.horizon = *o.horizon;
  return options;
}

void runBudget(const AnalyzeOptions& o) {
  const BudgetSweepResult r = runBudgetSweep(sweepOptions(o));
  printSweep(r);
  writeOutputs(o, o.reference ? "budget-sweep-reference" : "budget-sweep", toJson(r), toCsv(r));
}

void runHeatmap(const AnalyzeOptions& o) {
  HeatmapOptions options;
  options.sweep = sweepOptions(o);
  if (o.resolution) options.resolution = *o.resolution;
  const FeasibilityHeatmaps maps = computeFeasibilityHeatmaps(options);
  fmt::print("feasibility heatmaps: MDP 1 of two-mdp, {} sets per panel, {}x{} grid, protocol {}\n", maps.repetitions,
             maps.resolution, maps.resolution, toString(options.sweep.feedback.protocol));
  fmt::print("{:>3}", "B");
  for (const Modality m : maps.modalities) fmt::print("  {:<26}", toString(m));
  fmt::print("\n");
  for (std::size_t b = 0; b < maps.budgets.size(); ++b) {
    fmt::print("{:>3}", maps.budgets[b]);
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k)
      fmt::print("  {:<26}", fmt::format("G {:.4f}, P(w*) {:.2f}", maps.sweep.cells[b][k].mean, maps.atTruth[b][k]));
    fmt::print("\n");
  }
  writeOutputs(o, o.reference ? "heatmap-reference" : "heatmap", toJson(maps), toCsv(maps));
}

void runUnlimited(const AnalyzeOptions& o) {
  UnlimitedSuiteOptions options;
  options.analysis.seed = o.seed;
  options.threads = o.threads;
  if (o.horizon) options.analysis.enumeration.horizon = *o.horizon;
  const UnlimitedSuiteResult r = runUnlimitedSuite(options);
  fmt::print("unlimited-data regions: episodes of at most {} steps; G exact (d = 2 arcs, d = 3 Girard)\n",
             options.analysis.enumeration.horizon);
  fmt::print("{:<26} {:>7} {:>8} {:>8} {:>8} {:>8}  {:<17} {:<17} {:<10} {}\n", "mdp", "episodes", "G_comp", "G_demo",
             "G_corr", "G_estop", "incl demo/corr/es", "assumption d/c/e", "corr⊆demo", "Fig.3 order");
  int inclusionFailures = 0, inclusionFailuresWithAssumption = 0, strictAll = 0;
  for (const UnlimitedDataResult& m : r.mdps) {
    std::string incl, assumption;
    for (const RegionCheck& c : m.checks) {
      incl += c.inclusion ? "y" : "N";
      assumption += c.assumption ? "y" : "n";
      if (!c.inclusion) {
        ++inclusionFailures;
        if (c.assumption) ++inclusionFailuresWithAssumption;
      }
    }
    if (m.checks[0].assumption && m.checks[1].assumption && m.checks[2].assumption) ++strictAll;
    fmt::print("{:<26} {:>7} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f}  {:<17} {:<17} {:<10} {}\n", m.name, m.episodes,
               m.volume[0].value, m.volume[1].value, m.volume[2].value, m.volume[3].value, incl, assumption,
               yesNo(m.correctionInsideDemo), yesNo(m.figureOrder));
  }
  fmt::print("{} MDPs; inclusion failures {} ({} where the assumption holds); all three strict in {} MDPs\n",
             r.mdps.size(), inclusionFailures, inclusionFailuresWithAssumption, strictAll);
  writeOutputs(o, "unlimited", toJson(r), toCsv(r));
}

void runLayouts(const AnalyzeOptions& o) {
  LayoutSweepOptions options;
  options.seed = o.seed;
  options.threads = o.threads;
  const LayoutSweepResult r = runLayoutSweep(options);
  const nlohmann::json& authors = referenceEntry("/authors/layout_sweep");
  fmt::print("layout sweep: {} 2x3 layouts ({} distinct); w* feasible in {}/{}; irredundant rows min {} max {} mean {:.2f}"
             " (authors: {} distinct, {}/{}, {}, {}, {})\n",
             r.layouts.size(), r.distinct, r.feasible, r.layouts.size(), r.minRows, r.maxRows, r.meanRows,
             authors.at("distinct").dump(), authors.at("true_reward_feasible").dump(), authors.at("layouts").dump(),
             authors.at("rows").at("min").dump(), authors.at("rows").at("max").dump(), authors.at("rows").at("mean").dump());
  const std::vector<double> authorsMean = referenceNumbers("/authors/layout_sweep/grid_mean");
  const std::vector<double> authorsStd = referenceNumbers("/authors/layout_sweep/grid_std");
  fmt::print("{:>2} {:>5} {:>18} {:>18} {:>18} {:>24} {:>18}\n", "k", "n", "grid 300 area", "exact area", "G (disk)",
             "all layouts: area / G", "authors' area");
  for (std::size_t i = 0; i < r.groups.size(); ++i) {
    const LayoutGroupStats& g = r.groups[i];
    fmt::print("{:>2} {:>5} {:>18} {:>18} {:>18} {:>24} {:>18}\n", g.k, g.count,
               fmt::format("{:.4f} ± {:.4f}", g.gridMean, g.gridStd), fmt::format("{:.4f} ± {:.4f}", g.exactMean, g.exactStd),
               fmt::format("{:.4f} ± {:.4f}", g.volumeMean, g.volumeStd),
               fmt::format("({}) {:.4f} / {:.4f}", g.populationCount, g.populationSquareMean, g.populationVolumeMean),
               i < authorsMean.size() ? fmt::format("{:.4f} ± {:.4f}", authorsMean[i], authorsStd[i]) : "–");
  }
  writeOutputs(o, "layout-sweep", toJson(r), toCsv(r));
}

void runIdentifiabilityCommand(const AnalyzeOptions& o) {
  IdentifiabilityOptions options;
  if (!o.families.empty()) options.families = o.families;
  options.seed = o.seed;
  options.threads = o.threads;
  const IdentifiabilityResult r = runIdentifiability(options);
  fmt::print("{:<30} {:>2} {:>4}  {:<16} {:<16} {:>10} {:>10}  {:<12} {:<12}\n", "family", "d", "K", "rank V_k (min-max)",
             "rank U_k (min-max)", "pairs V", "pairs U", "envs V->R^d", "envs U->R^d");
  for (const FamilyIdentifiability& f : r.families) {
    const auto range = [](const std::vector<int>& v) {
      return fmt::format("{}-{}", *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
    };
    const auto envs = [](int n) { return n < 0 ? std::string("never") : std::to_string(n); };
    fmt::print("{:<30} {:>2} {:>4}  {:<18} {:<18} {:>8} {:>10}  {:<12} {:<12}\n", f.family, f.dimension, f.environments,
               range(f.trajectoryRanks), range(f.demonstrationRanks), f.trajectoryPairs, f.demonstrationPairs,
               envs(f.trajectoryEnvsToFull),
               fmt::format("{} (greedy {})", envs(f.demonstrationEnvsToFull), envs(f.demonstrationGreedyToFull)));
    std::map<int, int> histogram;  // rank of V_k → members
    for (const int rank : f.trajectoryRanks) ++histogram[rank];
    std::string ranks;
    for (const auto& [rank, members] : histogram) ranks += fmt::format("{}rank {}: {}", ranks.empty() ? "" : ", ", rank, members);
    fmt::print("  members of full rank {}: {} of {}; rank V_k: {}\n", f.dimension, histogram[f.dimension],
               f.environments, ranks);
    for (const TheoremWitness* w : {&f.trajectoryWitness, &f.demonstrationWitness}) {
      if (!w->found) continue;
      fmt::print("  witness ({} span) M_1 = env {}, M_2 = env {}: eps {:.4g}, w~ = {}; |u·S_1| {:.1e}, min gBEC_1 margin "
                 "{:.4g}, w~·Δ' = {:.4g} -> in W(M_1): {}, not in W(M_2): {}\n",
                 w->kind == SpanKind::Trajectory ? "trajectory" : "demonstration", w->first, w->second, w->epsilon,
                 formatVector(w->wTilde, 4), w->orthogonalityResidual, w->firstMinimum, w->violation, yesNo(w->inFirst),
                 yesNo(w->notInSecond));
    }
  }
  writeOutputs(o, "identifiability", toJson(r), toCsv(r));
}

void runAnalyze(const AnalyzeOptions& options) {
  if (options.name == "blind-spots") {
    BlindSpotRequest request;
    request.input = options.input;
    request.cell = options.cell;
    if (!options.seeds.empty()) request.seeds = parseSeedList(options.seeds);
    request.candidates = !options.noCandidates;
    request.threads = options.threads == 0 ? defaultThreadCount() : options.threads;
    request.limits = options.cost.limits();
    runBlindSpots(request, options.out);
    return;
  }
  if (!options.families.empty() && options.name != "identifiability")
    throwInvalid("analyze {}: --families belongs to analyze identifiability", options.name);
  if (!options.input.empty() || !options.cell.empty() || !options.seeds.empty() || options.noCandidates ||
      options.cost.maxMemoryGib || options.cost.maxWork)
    throwInvalid("analyze {}: INPUT, --cell, --seeds, --no-candidates, --max-memory and --max-work belong to analyze "
                 "blind-spots",
                 options.name);
  const bool all = options.name == "all";
  if (!all && std::find(kAnalyses.begin(), kAnalyses.end(), options.name) == kAnalyses.end())
    throwInvalid("unknown analysis '{}' (known: {}, blind-spots, all)", options.name, join(kAnalyses));
  if (options.repetitions && *options.repetitions < 1)
    throwInvalid("--repetitions {} must be at least 1", *options.repetitions);
  if (options.horizon && *options.horizon < 1) throwInvalid("--horizon {} must be at least 1", *options.horizon);
  AnalyzeOptions o = options;
  if (o.threads == 0) o.threads = defaultThreadCount();
  const auto runOne = [&](const std::string& name, const AnalyzeOptions& opts) {
    const auto start = std::chrono::steady_clock::now();
    fmt::print("== hscot analyze {} (seed {}, {} thread{}) ==\n", name, opts.seed, opts.threads,
               opts.threads == 1 ? "" : "s");
    if (name == "volume") runVolume(opts);
    else if (name == "two-mdp") runTwoMdp(opts);
    else if (name == "budget-sweep") runBudget(opts);
    else if (name == "heatmap") runHeatmap(opts);
    else if (name == "unlimited") runUnlimited(opts);
    else if (name == "layout-sweep") runLayouts(opts);
    else runIdentifiabilityCommand(opts);
    fmt::print("time {:.2f}s\n\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  if (!all) {
    runOne(o.name, o);
    return;
  }
  for (const std::string& name : kAnalyses) runOne(name, o);
  AnalyzeOptions reference = o;  // the authors' settings of the budget sweep, compared with their table
  reference.reference = true;
  runOne("budget-sweep", reference);
}

}  // namespace

void addAnalyzeCommand(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* analyze = app.add_subcommand(
      "analyze", "reward-ambiguity analyses: volume, two-mdp, identifiability, budget-sweep, heatmap, unlimited, "
                 "layout-sweep, or all; blind-spots RESULT_OR_CONFIG");
  analyze->add_option("NAME", options->name, "which analysis (or all)")->required();
  analyze->add_option("INPUT", options->input,
                      "blind-spots: a result file (<cell>/seed_<S>.json) or a config (.toml) to analyse")
      ->check(kNonEmptyPath);
  analyze->add_option("--cell", options->cell, "blind-spots of a config: only this cell");
  analyze->add_option("--seeds", options->seeds, "blind-spots of a config: only these seeds (1337-1339,1345)");
  analyze->add_option("--families", options->families,
                      "identifiability: the named families to analyse (default: gridworld lavaworld)")
      ->delimiter(',');
  analyze->add_flag("--no-candidates", options->noCandidates,
                    "blind-spots: skip the per-environment candidate sets (U_k, U and the teaching sets only)");
  analyze->add_option("--out", options->out, "output folder for NAME.json, NAME.csv and figures (default results/analysis)")
      ->check(kNonEmptyPath);
  analyze->add_option("--seed", options->seed, "root seed (default 1337)")->check(seedValue());
  analyze->add_option("--threads", options->threads, "threads (0 = every core); results do not depend on it")
      ->check(threadCount());
  analyze->add_flag("--no-plots", options->noPlots, "do not draw figures");
  options->cost.add(*analyze);
  analyze->add_option("--repetitions", options->repetitions,
                      "feedback sets per (modality, budget): budget-sweep and heatmap (default 100; 10 with --reference)")
      ->check(integerIn(1, 65535));
  analyze->add_flag("--reference", options->reference,
                    "budget-sweep/heatmap: the authors' settings (undiscounted sums, horizon 20, 10 trials)");
  analyze->add_option("--horizon", options->horizon, "random-rollout horizon (budget-sweep, heatmap; default 20) or "
                                                     "episode horizon (unlimited; default 7)")
      ->check(integerIn(1, 10000));
  analyze->add_option("--resolution", options->resolution, "heatmap grid points per axis (default 151)")
      ->check(integerIn(2, 2001));
  analyze->callback([options] { runAnalyze(*options); });
}

}  // namespace hscot::cli
