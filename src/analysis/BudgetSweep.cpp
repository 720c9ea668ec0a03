#include "hscot/analysis/BudgetSweep.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/analysis/GridArea.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/ReferenceNumbers.hpp"
#include "hscot/env/TwoMdpExample.hpp"

#include <algorithm>
#include <stdexcept>
#include <cmath>

namespace hscot {
namespace {

using analysis_detail::Json;

void validate(const BudgetSweepOptions& options) {
  if (options.budgets.empty()) throwInvalid("budget sweep: the list of budgets is empty");
  for (const int b : options.budgets)
    if (b < 1) throwInvalid("budget sweep: budget {} must be at least 1", b);
  if (options.repetitions < 1) throwInvalid("budget sweep: repetitions {} must be at least 1", options.repetitions);
  if (options.diskGrid < 2) throwInvalid("budget sweep: diskGrid {} must be at least 2", options.diskGrid);
  options.feedback.validate();
}

bool defaultBudgets(const std::vector<int>& budgets) { return budgets == std::vector<int>{1, 2, 3, 5, 7, 10, 15, 20}; }

}  // namespace

bool BudgetSweepResult::orderingHoldsEverywhere() const {
  for (const auto& o : ordering)
    if (!(o[0] && o[1] && o[2])) return false;
  return true;
}

const ReferenceTable& authorsBudgetTable() {
  static const ReferenceTable table = [] {
    ReferenceTable t{};
    for (std::size_t k = 0; k < t.mean.size(); ++k) {
      const std::vector<double> mean = referenceNumbers(fmt::format("/authors/budget_sweep/mean/{}", k));
      const std::vector<double> sd = referenceNumbers(fmt::format("/authors/budget_sweep/std/{}", k));
      if (mean.size() != t.mean[k].size() || sd.size() != t.std[k].size())
        throw std::logic_error("data/reference/reference-numbers.json: /authors/budget_sweep needs 8 budgets a row");
      std::copy(mean.begin(), mean.end(), t.mean[k].begin());
      std::copy(sd.begin(), sd.end(), t.std[k].begin());
    }
    return t;
  }();
  return table;
}

BudgetSweepResult summarizeBudgetSweep(const FeedbackDraws& draws, const BudgetSweepOptions& options) {
  validate(options);
  BudgetSweepResult result;
  result.options = options;
  result.options.budgets = draws.budgets;
  result.options.repetitions = draws.repetitions;
  for (std::size_t b = 0; b < draws.budgets.size(); ++b) {
    std::array<BudgetCell, kAppendixModalityCount> row;
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k) {
      const auto it = std::find(draws.modalities.begin(), draws.modalities.end(), result.modalities[k]);
      if (it == draws.modalities.end()) throwInvalid("budget sweep: the draws lack modality {}", toString(result.modalities[k]));
      const auto& sets = draws.sets[static_cast<std::size_t>(it - draws.modalities.begin())][b];
      BudgetCell& cell = row[k];
      std::vector<double> grid;
      double rows = 0.0;
      for (const Matrix& V : sets) {
        // G exact in the plane (arcs); an empty set leaves the whole disk.
        const double g = V.cols() == 2 ? coneVolume2d(V).value : std::numeric_limits<double>::quiet_NaN();
        cell.values.push_back(g);
        grid.push_back(V.cols() == 2 ? diskGridFraction(V, options.diskGrid) : std::numeric_limits<double>::quiet_NaN());
        rows += static_cast<double>(V.rows());
        if (V.rows() == 0) ++cell.emptySets;
      }
      const auto n = static_cast<double>(sets.size());
      const auto meanStd = [n](const std::vector<double>& x, double& mean, double& sd) {
        mean = 0.0;
        for (const double v : x) mean += v;
        mean /= n;
        double ss = 0.0;
        for (const double v : x) ss += (v - mean) * (v - mean);
        sd = std::sqrt(ss / n);  // population std, as the authors report
      };
      meanStd(cell.values, cell.mean, cell.std);
      meanStd(grid, cell.gridMean, cell.gridStd);
      std::vector<double> sorted = cell.values;
      std::sort(sorted.begin(), sorted.end());
      const std::size_t mid = sorted.size() / 2;
      cell.median = sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
      cell.min = sorted.front();
      cell.max = sorted.back();
      cell.meanRows = rows / n;
    }
    result.ordering.push_back({row[0].mean <= row[1].mean, row[1].mean <= row[2].mean, row[2].mean <= row[3].mean});
    result.cells.push_back(row);
  }
  // Cross-over against the demonstration mean at B = 3.
  for (std::size_t b = 0; b < draws.budgets.size(); ++b)
    if (draws.budgets[b] == 3) result.demoAtThree = result.cells[b][0].mean;
  if (result.demoAtThree)
    for (std::size_t k = 1; k < kAppendixModalityCount; ++k)
      for (std::size_t b = 0; b < draws.budgets.size(); ++b)
        if (result.cells[b][k].mean <= *result.demoAtThree) {
          result.crossover[k - 1] = draws.budgets[b];
          break;
        }
  return result;
}

BudgetSweepResult runBudgetSweep(const BudgetSweepOptions& options) {
  validate(options);
  const EnvironmentFamily family = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  const Rng root(options.seed);
  const std::vector<Modality> modalities(kPaperModalities.begin(), kPaperModalities.end());
  const FeedbackDraws draws = drawFeedbackSets(family.mdps[0], solved[0], family.trueReward, modalities, options.budgets,
                                               options.repetitions, options.feedback, root.child("budget-sweep"),
                                               options.threads);
  return summarizeBudgetSweep(draws, options);
}

nlohmann::ordered_json toJson(const BudgetSweepResult& result) {
  using analysis_detail::number;
  Json j;
  j["analysis"] = "budget-sweep";
  j["seed"] = result.options.seed;
  j["protocol"] = std::string(toString(result.options.feedback.protocol));
  j["mdp"] = "two-mdp MDP 1";
  j["budgets"] = result.options.budgets;
  j["repetitions"] = result.options.repetitions;
  j["horizon"] = result.options.feedback.horizon;
  j["disk_grid"] = result.options.diskGrid;
  Json modalities = Json::array();
  for (const Modality m : result.modalities) modalities.push_back(std::string(toString(m)));
  j["modalities"] = modalities;
  const bool withReference = defaultBudgets(result.options.budgets);
  Json cells = Json::array();
  for (std::size_t b = 0; b < result.cells.size(); ++b)
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k) {
      const BudgetCell& c = result.cells[b][k];
      Json cj;
      cj["budget"] = result.options.budgets[b];
      cj["modality"] = std::string(toString(result.modalities[k]));
      cj["mean"] = number(c.mean);
      cj["std"] = number(c.std);
      cj["median"] = number(c.median);
      cj["min"] = number(c.min);
      cj["max"] = number(c.max);
      cj["grid_mean"] = number(c.gridMean);
      cj["grid_std"] = number(c.gridStd);
      cj["mean_rows"] = c.meanRows;
      cj["empty_sets"] = c.emptySets;
      if (withReference) {
        cj["authors_mean"] = authorsBudgetTable().mean[k][b];
        cj["authors_std"] = authorsBudgetTable().std[k][b];
      }
      cells.push_back(cj);
    }
  j["cells"] = cells;
  Json ordering = Json::array();
  for (std::size_t b = 0; b < result.ordering.size(); ++b)
    ordering.push_back({{"budget", result.options.budgets[b]},
                        {"demo_le_comp", result.ordering[b][0]},
                        {"comp_le_corr", result.ordering[b][1]},
                        {"corr_le_estop", result.ordering[b][2]}});
  j["ordering"] = ordering;
  j["ordering_holds_everywhere"] = result.orderingHoldsEverywhere();
  j["demo_mean_at_3"] = result.demoAtThree ? Json(*result.demoAtThree) : Json(nullptr);
  Json cross;
  const char* names[3] = {"comparison", "correction", "estop"};
  for (std::size_t k = 0; k < 3; ++k) cross[names[k]] = result.crossover[k] ? Json(*result.crossover[k]) : Json(nullptr);
  j["crossover"] = cross;
  return j;
}

std::string toCsv(const BudgetSweepResult& result) {
  using analysis_detail::csvNumber;
  const bool withReference = defaultBudgets(result.options.budgets);
  std::string out = "budget,modality,mean,std,median,grid_mean,grid_std,mean_rows,authors_mean,authors_std\n";
  for (std::size_t b = 0; b < result.cells.size(); ++b)
    for (std::size_t k = 0; k < kAppendixModalityCount; ++k) {
      const BudgetCell& c = result.cells[b][k];
      out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", result.options.budgets[b], toString(result.modalities[k]),
                         csvNumber(c.mean), csvNumber(c.std), csvNumber(c.median), csvNumber(c.gridMean),
                         csvNumber(c.gridStd), csvNumber(c.meanRows),
                         withReference ? csvNumber(authorsBudgetTable().mean[k][b]) : "",
                         withReference ? csvNumber(authorsBudgetTable().std[k][b]) : "");
    }
  return out;
}

}  // namespace hscot
