#pragma once
// Finite-data feasibility heatmaps (the paper's Fig. 2 and Figs. 8a–h): in the two-MDP example's MDP 1, for each
// modality and budget B, the probability over `repetitions` random feedback sets (analysis/FiniteFeedback.hpp) that a
// reward w of the 2-D disk is feasible,
//   P̂(w) = #{ r : V_r w ≥ 0 } / repetitions,
// on the grid w = (x_i, y_j), x_i = −1 + 2i/(n−1), of the square [−1, 1]² (the figures mask the points outside the
// unit disk). Stored as counts. The same draws give the budget sweep's G values (analysis/BudgetSweep.hpp).
#include "hscot/analysis/BudgetSweep.hpp"
#include "hscot/analysis/FiniteFeedback.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace hscot {

struct HeatmapOptions {
  BudgetSweepOptions sweep;  ///< budgets, repetitions, protocol, seed, threads
  int resolution = 151;      ///< n grid points per axis
};

struct FeasibilityHeatmaps {
  int resolution = 0;
  int repetitions = 0;
  std::vector<int> budgets;
  std::array<Modality, kAppendixModalityCount> modalities = kAppendixModalityOrder;
  /// counts[b][k][j·n + i]: sets feasible at (x_i, y_j) for budget b and modality k (order above).
  std::vector<std::array<std::vector<std::uint16_t>, kAppendixModalityCount>> counts;
  /// Fraction of the sets feasible at w* (per budget and modality): 1 for the rational teacher.
  std::vector<std::array<double, kAppendixModalityCount>> atTruth;
  Vector trueReward;
  BudgetSweepResult sweep;  ///< G statistics of the same draws
};

/// Draws the sets (as the budget sweep) and counts feasibility on the grid.
[[nodiscard]] FeasibilityHeatmaps computeFeasibilityHeatmaps(const HeatmapOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const FeasibilityHeatmaps& heatmaps);
/// One line per (budget, modality): budget, modality, mean G, P̂(w*), area fraction of the disk with P̂ ≥ 1/2.
[[nodiscard]] std::string toCsv(const FeasibilityHeatmaps& heatmaps);

}  // namespace hscot
