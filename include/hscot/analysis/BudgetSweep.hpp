#pragma once
// The budget sweep (the paper's Fig. 7, Appendix "Feasible-region volume results"): G(D) against the budget B for
// the four modalities in the two-MDP example's MDP 1, `repetitions` random feedback sets per (modality, B)
// (analysis/FiniteFeedback.hpp), mean ± population std; and the check of the paper's ordering
//   G_demo ≤ G_comp ≤ G_corr ≤ G_estop   (of the means, at every budget).
// G is exact (arcs, d = 2); the authors' measure (fraction of the unit disk's points of a 200 × 200 grid on
// [−1, 1]²) is reported beside it. The reference protocol (the authors' settings: undiscounted sums, horizon 20,
// 10 trials) is compared with their stored table (docs/reference-behaviour.md §13.1), and so is the cross-over: the first
// budget at which each other modality's mean falls to the demonstration mean at B = 3.
#include "hscot/analysis/FiniteFeedback.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hscot {

struct BudgetSweepOptions {
  std::vector<int> budgets{1, 2, 3, 5, 7, 10, 15, 20};
  int repetitions = 100;  ///< the reference protocol's default is 10 (the authors' NUM_TRIALS)
  FiniteFeedbackOptions feedback;
  int diskGrid = 200;  ///< the authors' grid
  std::uint64_t seed = 1337;
  unsigned threads = 0;
};

/// Statistics of one (modality, budget) cell.
struct BudgetCell {
  double mean = 0.0, std = 0.0, median = 0.0, min = 0.0, max = 0.0;  ///< of the exact G
  double gridMean = 0.0, gridStd = 0.0;                               ///< of the authors' disk-grid measure
  double meanRows = 0.0;                                              ///< rows per set
  int emptySets = 0;                                                  ///< sets without any row (G = 1)
  std::vector<double> values;                                         ///< G of each repetition
};

/// The appendix analyses cover the paper's four modalities, and only them (a modality added since is not in the
/// appendix; the ordering check and the cross-over below compare the four by name).
inline constexpr std::size_t kAppendixModalityCount = 4;
/// The paper's four in the enumerators' order: the order their feedback is drawn in.
inline constexpr std::array<Modality, kAppendixModalityCount> kPaperModalities{
    Modality::Demonstration, Modality::Comparison, Modality::EStop, Modality::Correction};
/// The appendix's order of the modalities (its figures, tables and the authors' stored table).
inline constexpr std::array<Modality, kAppendixModalityCount> kAppendixModalityOrder{
    Modality::Demonstration, Modality::Comparison, Modality::Correction, Modality::EStop};

struct BudgetSweepResult {
  BudgetSweepOptions options;
  std::array<Modality, kAppendixModalityCount> modalities = kAppendixModalityOrder;
  std::vector<std::array<BudgetCell, kAppendixModalityCount>> cells;  ///< per budget, per modality (order above)
  std::vector<std::array<bool, 3>> ordering;          ///< per budget: demo ≤ comp, comp ≤ corr, corr ≤ estop
  /// Cross-over: per modality (comp, corr, estop) the first budget whose mean ≤ the demonstration mean at B = 3.
  std::array<std::optional<int>, 3> crossover;
  std::optional<double> demoAtThree;
  [[nodiscard]] bool orderingHoldsEverywhere() const;
};

/// Runs the sweep on the two-MDP example's MDP 1.
[[nodiscard]] BudgetSweepResult runBudgetSweep(const BudgetSweepOptions& options = {});
/// The same from given draws (the heatmap command shares them).
[[nodiscard]] BudgetSweepResult summarizeBudgetSweep(const FeedbackDraws& draws, const BudgetSweepOptions& options);

/// The authors' stored means and stds (docs/reference-behaviour.md §13.1): [modality in the order above][budget 1..20 as in the
/// default list]; empty when the budgets are not the default ones.
struct ReferenceTable {
  std::array<std::array<double, 8>, kAppendixModalityCount> mean;  ///< [modality, appendix order][budget]
  std::array<std::array<double, 8>, kAppendixModalityCount> std;
};
[[nodiscard]] const ReferenceTable& authorsBudgetTable();

[[nodiscard]] nlohmann::ordered_json toJson(const BudgetSweepResult& result);
/// One line per (budget, modality): budget, modality, mean, std, median, grid_mean, grid_std, mean_rows (and the
/// authors' mean/std for the reference protocol).
[[nodiscard]] std::string toCsv(const BudgetSweepResult& result);

}  // namespace hscot
