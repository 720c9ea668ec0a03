#include "hscot/analysis/FeasibilityHeatmap.hpp"

#include "AnalysisJson.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/env/TwoMdpExample.hpp"

#include <algorithm>

namespace hscot {
namespace {

using analysis_detail::Json;

/// Fraction of the disk's grid points with P̂ ≥ 1/2.
double majorityArea(const std::vector<std::uint16_t>& counts, int n, int repetitions) {
  std::int64_t inside = 0;
  std::int64_t total = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -1.0 + 2.0 * i / (n - 1);
      const double y = -1.0 + 2.0 * j / (n - 1);
      if (x * x + y * y > 1.0) continue;
      ++total;
      if (2 * counts[static_cast<std::size_t>(j * n + i)] >= repetitions) ++inside;
    }
  return static_cast<double>(inside) / static_cast<double>(total);
}

}  // namespace

FeasibilityHeatmaps computeFeasibilityHeatmaps(const HeatmapOptions& options) {
  if (options.resolution < 2 || options.resolution > 2001)
    throwInvalid("heatmap: resolution {} must be in [2, 2001]", options.resolution);
  if (options.sweep.repetitions > 65535) throwInvalid("heatmap: at most 65535 repetitions");
  const EnvironmentFamily family = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  const Rng root(options.sweep.seed);
  const std::vector<Modality> modalities(kPaperModalities.begin(), kPaperModalities.end());
  const FeedbackDraws draws =
      drawFeedbackSets(family.mdps[0], solved[0], family.trueReward, modalities, options.sweep.budgets,
                       options.sweep.repetitions, options.sweep.feedback, root.child("budget-sweep"), options.sweep.threads);
  FeasibilityHeatmaps maps;
  maps.resolution = options.resolution;
  maps.repetitions = options.sweep.repetitions;
  maps.budgets = options.sweep.budgets;
  maps.trueReward = family.trueReward;
  maps.sweep = summarizeBudgetSweep(draws, options.sweep);
  const int n = options.resolution;
  maps.counts.resize(maps.budgets.size());
  maps.atTruth.resize(maps.budgets.size());
  parallelFor(maps.budgets.size() * 4, options.sweep.threads, [&](std::size_t task) {
    const std::size_t b = task / 4;
    const std::size_t k = task % 4;
    const auto m = static_cast<std::size_t>(
        std::find(modalities.begin(), modalities.end(), maps.modalities[k]) - modalities.begin());
    std::vector<std::uint16_t> counts(static_cast<std::size_t>(n * n), 0);
    int truthHits = 0;
    for (const Matrix& V : draws.sets[m][b]) {
      if (V.rows() == 0 || (V * maps.trueReward).minCoeff() >= -tolerance::kConeImplication) ++truthHits;
      for (int j = 0; j < n; ++j) {
        const double y = -1.0 + 2.0 * j / (n - 1);
        for (int i = 0; i < n; ++i) {
          const double x = -1.0 + 2.0 * i / (n - 1);
          bool ok = true;
          for (Eigen::Index r = 0; r < V.rows() && ok; ++r) ok = V(r, 0) * x + V(r, 1) * y >= 0.0;
          if (ok) ++counts[static_cast<std::size_t>(j * n + i)];
        }
      }
    }
    maps.counts[b][k] = std::move(counts);
    maps.atTruth[b][k] = static_cast<double>(truthHits) / maps.repetitions;
  });
  return maps;
}

nlohmann::ordered_json toJson(const FeasibilityHeatmaps& maps) {
  Json j;
  j["analysis"] = "heatmap";
  j["seed"] = maps.sweep.options.seed;
  j["protocol"] = std::string(toString(maps.sweep.options.feedback.protocol));
  j["mdp"] = "two-mdp MDP 1";
  j["resolution"] = maps.resolution;
  j["repetitions"] = maps.repetitions;
  j["budgets"] = maps.budgets;
  j["true_reward"] = analysis_detail::toJsonVector(maps.trueReward);
  Json modalities = Json::array();
  for (const Modality m : maps.modalities) modalities.push_back(std::string(toString(m)));
  j["modalities"] = modalities;
  Json panels = Json::array();
  for (std::size_t b = 0; b < maps.budgets.size(); ++b)
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k) {
      Json p;
      p["budget"] = maps.budgets[b];
      p["modality"] = std::string(toString(maps.modalities[k]));
      p["mean_G"] = maps.sweep.cells[b][k].mean;
      p["at_truth"] = maps.atTruth[b][k];
      p["majority_area"] = majorityArea(maps.counts[b][k], maps.resolution, maps.repetitions);
      p["counts"] = maps.counts[b][k];
      panels.push_back(p);
    }
  j["panels"] = panels;
  return j;
}

std::string toCsv(const FeasibilityHeatmaps& maps) {
  using analysis_detail::csvNumber;
  std::string out = "budget,modality,mean_G,at_truth,majority_area\n";
  for (std::size_t b = 0; b < maps.budgets.size(); ++b)
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k)
      out += fmt::format("{},{},{},{},{}\n", maps.budgets[b], toString(maps.modalities[k]),
                         csvNumber(maps.sweep.cells[b][k].mean), csvNumber(maps.atTruth[b][k]),
                         csvNumber(majorityArea(maps.counts[b][k], maps.resolution, maps.repetitions)));
  return out;
}

}  // namespace hscot
