#include "hscot/report/OracleComparison.hpp"

#include "hscot/core/MarkdownText.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace hscot {
namespace {

/// The index of a metric in ResultRecord::values.
std::size_t metricIndex(const char* name) {
  for (std::size_t i = 0; i < std::size(kReportMetrics); ++i)
    if (std::string(kReportMetrics[i]) == name) return i;
  return 0;
}

/// "mean ± standard error" of the report's aggregate of a method's held-out regret.
std::string meanAndError(const AggregateIndex& index, const std::string& domain, const std::string& setting,
                         const char* method) {
  const AggregateRow* row = index.find(domain, setting, method, "heldout_regret");
  return row == nullptr || row->n == 0 ? "–" : fmt::format("{:.4f} ± {:.4f}", row->mean, row->se);
}

}  // namespace

std::string oracleComparisonSection(const std::vector<ResultRecord>& records, const AggregateIndex& index) {
  const std::size_t heldOut = metricIndex("heldout_regret");
  // (domain, setting) → seed → (HSCOT, oracle).
  using Key = std::pair<std::string, std::string>;
  std::map<Key, std::map<std::uint64_t, std::pair<double, double>>> pairs;
  std::map<std::string, std::set<std::uint64_t>> seedsOf;
  for (const ResultRecord& r : records) {
    if ((r.method != "hscot" && r.method != "scot-best") || r.values.size() <= heldOut) continue;
    const Key key{r.domain, r.setting};
    auto& pair = pairs[key].try_emplace(r.seed, std::nan(""), std::nan("")).first->second;
    (r.method == "hscot" ? pair.first : pair.second) = r.values[heldOut];
  }
  std::vector<std::tuple<std::string, std::size_t, std::string>> order;  // domain, setting's rank, setting
  for (const auto& [key, seeds] : pairs) {
    bool both = false;
    for (const auto& [seed, values] : seeds) both = both || (!std::isnan(values.first) && !std::isnan(values.second));
    if (!both) continue;
    order.emplace_back(key.first, settingRank(key.second), key.second);
    for (const auto& [seed, values] : seeds) seedsOf[key.first].insert(seed);
  }
  if (order.empty()) return "";
  std::sort(order.begin(), order.end());

  std::ostringstream md;
  md << "\n## HSCOT against the best single environment (oracle), seed by seed\n\n"
        "Held-out regret of HSCOT / of scot-best (SCOT in every training environment, the lowest held-out regret kept: "
        "the most any single-environment teacher could do). Win, tie, loss: HSCOT lower by more than "
     << kOracleTie << ", within " << kOracleTie << ", higher by more.\n";
  std::string domain;
  for (const auto& [d, rank, setting] : order) {
    const std::set<std::uint64_t>& seeds = seedsOf[d];
    if (d != domain) {
      domain = d;
      md << "\n**" << markdownText(domain) << "**\n\n| setting | HSCOT | oracle | win / tie / loss |";
      for (const std::uint64_t seed : seeds) md << " " << seed << " |";
      md << "\n|---|---|---|---|";
      for (std::size_t i = 0; i < seeds.size(); ++i) md << "---|";
      md << "\n";
    }
    const auto& bySeed = pairs[{d, setting}];
    int wins = 0, ties = 0, losses = 0;
    std::ostringstream cells;
    for (const std::uint64_t seed : seeds) {
      const auto it = bySeed.find(seed);
      if (it == bySeed.end() || std::isnan(it->second.first) || std::isnan(it->second.second)) {
        cells << " – |";
        continue;
      }
      const auto [h, o] = it->second;
      if (h < o - kOracleTie) ++wins;
      else if (h > o + kOracleTie) ++losses;
      else ++ties;
      cells << fmt::format(" {:.4f} / {:.4f} |", h, o);
    }
    md << "| " << markdownText(setting) << " | " << meanAndError(index, d, setting, "hscot") << " | "
       << meanAndError(index, d, setting, "scot-best") << " | " << wins << " / "
       << ties << " / " << losses << " |" << cells.str() << "\n";
  }
  return md.str();
}

}  // namespace hscot
