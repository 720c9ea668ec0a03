#pragma once
// The report of a results folder (`hscot report DIR`): every cell's result file is read back, the per-seed numbers
// of every (domain, setting, method, metric) are aggregated over seeds, and written as
//   DIR/summary.csv   domain,setting,method,metric,mean,std,se,n   (one row per group; std is the population
//                     standard deviation and se = std/√n, as the authors' figures use, docs/reference-behaviour.md §10.4)
//   DIR/figures/  Fig. 5 (held-out regret), Fig. 6 (coverage) per domain and the teaching maps, PNG and SVG
//   DIR/report.md     the paper's Table 1 (environments activated, mean ± std), held-out regret and coverage tables
//                     (mean ± se), with the paper's published values beside ours where docs/reference-behaviour.md §13 gives
//                     them, and the cells a sweep expected but the folder lacks.
// A seed's number for a method is that method's summary in the cell file: for uniform, the mean over its trials
// (as the paper: trials are averaged within a seed, seeds are the replicates). NaN (no held-out environment) is
// left out of its group.

#include "hscot/report/LearnerOutcomes.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {

/// The metrics aggregated, in report order, with the summary key they are read from.
inline constexpr const char* kReportMetrics[] = {"heldout_regret",   "heldout_worst_tie_regret", "train_regret",
                                                 "exact_coverage",   "implied_coverage",         "environments",
                                                 "atoms",            "blind_directions",
                                                 "cosine_similarity", "heldout_epic"};

/// One cell × seed × method: the per-seed numbers (metric order as kReportMetrics; NaN when absent).
struct ResultRecord {
  std::string cell;
  std::string domain;   ///< the family
  /// Modalities joined by '+'; then " @<teacher>" when the teacher is not rational, and " / <learner>" when cells of
  /// the same domain and modalities in the folder use more than one learner (a learners sweep).
  std::string setting;
  std::string learner;  ///< learner.objective of the cell
  std::uint64_t seed = 0;
  std::string method;
  std::vector<double> values;
};

struct AggregateRow {
  std::string domain, setting, method, metric;
  double mean = 0.0, std = 0.0, se = 0.0;
  std::size_t n = 0;  ///< seeds with a value
};

/// Look-up of aggregate rows by (domain, setting, method, metric); the rows must outlive the index.
class AggregateIndex {
 public:
  explicit AggregateIndex(const std::vector<AggregateRow>& rows);
  /// The row, or nullptr when the group does not exist.
  [[nodiscard]] const AggregateRow* find(const std::string& domain, const std::string& setting,
                                         const std::string& method, const std::string& metric) const;

 private:
  std::map<std::string, const AggregateRow*> index_;
};

struct ReportResult {
  std::string figures;  ///< one line: the figures drawn, or why they were skipped (empty when not asked for)
  std::vector<ResultRecord> records;
  std::vector<AggregateRow> rows;
  std::vector<std::string> missing;  ///< "<cell> seed <S>" expected by DIR/sweep.json but absent
  std::size_t files = 0;
  LearnerOutcomes outcomes;  ///< the learner's statuses and centring, and the rational teachers' inconsistent atoms
};

/// A setting's place in the report's order (the paper's: demonstration, comparison, estop, correction, then
/// demonstration with each of the others); unknown settings after them.
[[nodiscard]] std::size_t settingRank(const std::string& setting);

/// Reads every DIR/<cell>/seed_<S>.json. Throws std::invalid_argument naming a file that does not parse or lacks a
/// field, or when DIR holds no result file.
/// `outcomes`, when given, also tallies every file's learner outcomes.
[[nodiscard]] std::vector<ResultRecord> readResults(const std::filesystem::path& folder,
                                                    LearnerOutcomes* outcomes = nullptr);

/// Groups by (domain, setting, method, metric); rows sorted by domain, then the paper's setting order, then method
/// order (hscot, hscot-implication, uniform, scot-largest, scot-random), then metric order.
[[nodiscard]] std::vector<AggregateRow> aggregateResults(const std::vector<ResultRecord>& records);

/// Reads, aggregates and writes summary.csv and report.md into `folder` (atomically). With drawFigures, then draws
/// the paper's Fig. 5 and Fig. 6 and the teaching maps into folder/figures with python/hscot/plots/report.py
/// (matplotlib; report/PlotScript.hpp); when that is not possible the tables are still written and `figures`
/// says why in one line.
ReportResult writeReport(const std::filesystem::path& folder, bool drawFigures = false);

/// The file listing the cells of a sweep (written by `hscot run` into the results folder): one "<cell> <seed>" per
/// line. `report` compares it with what is there.
inline constexpr const char* kSweepManifest = "sweep-cells.txt";

/// The (cell, seed) entries of a manifest's text. The seed is the line's last word and the cell everything before the
/// space ahead of it, so a cell name with spaces (a folder name may have them) reads back whole; a line without a
/// seed is skipped.
[[nodiscard]] std::vector<std::pair<std::string, std::uint64_t>> parseSweepManifest(std::string_view text);

}  // namespace hscot
