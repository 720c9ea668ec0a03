#pragma once
// The report's comparison of HSCOT with the oracle best single environment ("scot-best", teaching/Scot.hpp), seed by
// seed: where one environment is not enough, HSCOT's held-out regret is below the best any single-environment
// teacher could reach (docs/benchmarks.md).
//
// Per domain and setting: each seed's held-out regrets "HSCOT / oracle", the means ± standard errors, and how often
// HSCOT wins (lower by more than kOracleTie), ties (within kOracleTie) or loses.

#include "hscot/report/Report.hpp"

#include <string>
#include <vector>

namespace hscot {

/// Held-out regrets closer than this are a tie.
inline constexpr double kOracleTie = 1e-3;

/// The report section (Markdown), or "" when the records hold no cell with both "hscot" and "scot-best".
/// `index` holds the report's aggregates (their means ± standard errors head each row).
[[nodiscard]] std::string oracleComparisonSection(const std::vector<ResultRecord>& records, const AggregateIndex& index);

}  // namespace hscot
