#include "hscot/report/Report.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/CsvField.hpp"
#include "hscot/core/CsvNumber.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/MarkdownText.hpp"
#include "hscot/core/ReferenceNumbers.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/report/LearnerOutcomes.hpp"
#include "hscot/report/OracleComparison.hpp"
#include "hscot/report/PlotScript.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace hscot {
namespace {

using ParsedJson = nlohmann::json;

constexpr std::size_t kMetrics = std::size(kReportMetrics);

/// A setting's place in reports: the single modalities in the modality table's order, then demonstrations with another
/// one (the paper's mixed settings), … — by the number of modalities, then each one's place in the table (so rankings
/// come after the paper's four). A setting that is not modality names joined by '+' (a teacher or learner suffix)
/// comes after every one that is.
std::size_t modalitySettingRank(const std::string& setting) {
  constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> places;
  std::size_t start = 0;
  while (start <= setting.size()) {
    const std::size_t end = std::min(setting.find('+', start), setting.size());
    const auto modality = modalityFromString(std::string_view(setting).substr(start, end - start));
    if (!modality || places.size() == 4) return kUnknown;
    places.push_back(modalityIndex(*modality) + 1);
    start = end + 1;
  }
  std::size_t rank = places.size();
  for (std::size_t i = 0; i < 4; ++i) rank = rank * 100 + (i < places.size() ? places[i] : 0);
  return rank;
}

double numberOrNan(const ParsedJson& value) { return value.is_number() ? value.get<double>() : std::nan(""); }

std::string published(const std::string& domain, const std::string& setting, const std::string& method,
                      const std::string& metric) {
  // The authors' LavaMiniGrid is our walled "lavaworld" in paper semantics and "lavaworld-open" as they ran it.
  const std::string paperDomain = domain == "lavaworld-open" ? std::string("lavaworld") : domain;
  return publishedReportValue(paperDomain, setting, method, metric);
}

std::string meanPlusMinus(const AggregateRow* row, bool standardError, int decimals) {
  if (row == nullptr || row->n == 0) return "–";
  return fmt::format("{:.{}f} ± {:.{}f}", row->mean, decimals, standardError ? row->se : row->std, decimals);
}

/// Distinct values of a field, in report order.
std::vector<std::string> domainsOf(const std::vector<AggregateRow>& rows) {
  std::vector<std::string> out;
  for (const AggregateRow& r : rows)
    if (std::find(out.begin(), out.end(), r.domain) == out.end()) out.push_back(r.domain);
  return out;
}
std::vector<std::string> settingsOf(const std::vector<AggregateRow>& rows, const std::string& domain) {
  std::vector<std::string> out;
  for (const AggregateRow& r : rows)
    if (r.domain == domain && std::find(out.begin(), out.end(), r.setting) == out.end()) out.push_back(r.setting);
  return out;
}
std::vector<std::string> methodsOf(const std::vector<AggregateRow>& rows) {
  std::vector<std::string> out;
  for (const AggregateRow& r : rows)
    if (std::find(out.begin(), out.end(), r.method) == out.end()) out.push_back(r.method);
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return std::make_pair(teacherRank(a), a) < std::make_pair(teacherRank(b), b);
  });
  return out;
}

/// A per-domain table: rows = settings, columns = methods (value, and the paper's beside hscot and uniform).
void metricTable(std::ostringstream& md, const std::vector<AggregateRow>& rows, const AggregateIndex& index,
                 const std::string& metric, bool standardError, int decimals) {
  const std::vector<std::string> methods = methodsOf(rows);
  for (const std::string& domain : domainsOf(rows)) {
    // The paper's columns only for a domain of the paper (one with a published value of this metric).
    bool paperDomain = false;
    for (const std::string& setting : settingsOf(rows, domain))
      for (const char* m : {"hscot", "uniform"}) paperDomain = paperDomain || !published(domain, setting, m, metric).empty();
    const auto withPaper = [&](const std::string& m) { return paperDomain && (m == "hscot" || m == "uniform"); };
    md << "\n**" << markdownText(domain) << "**\n\n| setting |";
    for (const std::string& m : methods) {
      md << " " << markdownText(m) << " |";
      if (withPaper(m)) md << " " << markdownText(m) << " (paper) |";
    }
    md << "\n|---|";
    for (const std::string& m : methods) md << (withPaper(m) ? "---|---|" : "---|");
    md << "\n";
    for (const std::string& setting : settingsOf(rows, domain)) {
      md << "| " << markdownText(setting) << " |";
      for (const std::string& m : methods) {
        md << " " << meanPlusMinus(index.find(domain, setting, m, metric), standardError, decimals) << " |";
        if (withPaper(m)) {
          const std::string paper = published(domain, setting, m, metric);
          md << " " << (paper.empty() ? "–" : paper) << " |";
        }
      }
      md << "\n";
    }
  }
}

/// The teacher part of a cell's setting: " @<teacher>" when the requested modalities' teacher is not rational (one
/// model if they share it, else "<modality>=<model>,..."). Empty for the paper's cells and for files written before
/// teacher models.
std::string teacherQualifier(const ParsedJson& feedback) {
  std::string out;
  if (!feedback.contains("teacher")) return out;
  std::vector<std::pair<std::string, std::string>> models;
  for (const ParsedJson& m : feedback.at("modalities")) {
    const std::string modality = m.get<std::string>();
    models.emplace_back(modality, feedback.at("teacher").value(modality, std::string("rational")));
  }
  bool shared = true;
  for (const auto& model : models) shared = shared && model.second == models.front().second;
  if (shared && !models.empty() && models.front().second != "rational") out += " @" + models.front().second;
  if (!shared) {
    out += " @";
    for (std::size_t i = 0; i < models.size(); ++i) out += (i ? "," : "") + models[i].first + "=" + models[i].second;
  }
  return out;
}

/// Appends " / <learner>" to the settings of the records whose domain and setting occur with more than one learner
/// in the folder (a learners sweep): a profile that uses one learner throughout keeps its plain settings.
void qualifyLearners(std::vector<ResultRecord>& records) {
  std::map<std::string, std::set<std::string>> learners;
  for (const ResultRecord& r : records) learners[r.domain + "/" + r.setting].insert(r.learner);
  for (ResultRecord& r : records)
    if (learners[r.domain + "/" + r.setting].size() > 1) r.setting += " / " + r.learner;
}

}  // namespace

std::size_t settingRank(const std::string& setting) { return modalitySettingRank(setting); }

std::vector<std::pair<std::string, std::uint64_t>> parseSweepManifest(std::string_view text) {
  std::vector<std::pair<std::string, std::uint64_t>> entries;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t space = line.rfind(' ');
    if (space == std::string_view::npos || space == 0) continue;
    const std::string_view digits = line.substr(space + 1);
    std::uint64_t seed = 0;
    const auto [last, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
    if (error != std::errc() || last != digits.data() + digits.size() || digits.empty()) continue;
    entries.emplace_back(std::string(line.substr(0, space)), seed);
  }
  return entries;
}

std::vector<ResultRecord> readResults(const std::filesystem::path& folder, LearnerOutcomes* outcomes) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) throwInvalid("report: {}: no such folder", folder.string());
  std::vector<std::filesystem::path> files;
  for (const auto& cell : std::filesystem::directory_iterator(folder)) {
    if (!cell.is_directory()) continue;
    for (const auto& entry : std::filesystem::directory_iterator(cell.path())) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("seed_", 0) == 0 && name.size() > 10 && name.ends_with(".json") && !name.ends_with(".timings.json"))
        files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throwInvalid("report: {} holds no result file (<cell>/seed_<S>.json)", folder.string());

  std::vector<ResultRecord> records;
  for (const std::filesystem::path& file : files) {
    ParsedJson json;
    try {
      json = ParsedJson::parse(readTextFile(file));
      if (json.value("job", "") != "run") throwInvalid("not a result of hscot run");
      if (outcomes != nullptr) outcomes->add(json);
      std::string setting;
      const ParsedJson& settings = json.at("config").at("settings");
      // The [feedback] table's modalities (files written before the echo took the config's key names: settings.modalities).
      const ParsedJson& feedback = settings.contains("feedback") ? settings.at("feedback") : settings;
      for (const ParsedJson& m : feedback.at("modalities"))
        setting += (setting.empty() ? "" : "+") + m.get<std::string>();
      setting += teacherQualifier(feedback);
      const ParsedJson& config = json.at("config");
      const std::string learner =
          config.contains("learner") ? config.at("learner").value("objective", std::string("max-margin")) : "max-margin";
      for (const auto& [method, entry] : json.at("methods").items()) {
        ResultRecord record;
        record.cell = json.at("cell").get<std::string>();
        record.domain = json.at("config").at("family").get<std::string>();
        record.setting = setting;
        record.learner = learner;
        record.seed = json.at("seed").get<std::uint64_t>();
        record.method = method;
        const ParsedJson& summary = entry.at("summary");
        for (const char* metric : kReportMetrics) {  // the cell file's summary key is "mean_<metric>"
          const std::string key = std::string("mean_") + metric;  // absent from files of older versions: NaN
          record.values.push_back(summary.contains(key) ? numberOrNan(summary.at(key)) : std::nan(""));
        }
        records.push_back(std::move(record));
      }
    } catch (const std::exception& e) {
      throwInvalid("report: {}: {}", file.string(), e.what());
    }
  }
  qualifyLearners(records);
  return records;
}

AggregateIndex::AggregateIndex(const std::vector<AggregateRow>& rows) {
  for (const AggregateRow& r : rows) index_[r.domain + "/" + r.setting + "/" + r.method + "/" + r.metric] = &r;
}

const AggregateRow* AggregateIndex::find(const std::string& domain, const std::string& setting,
                                         const std::string& method, const std::string& metric) const {
  const auto it = index_.find(domain + "/" + setting + "/" + method + "/" + metric);
  return it == index_.end() ? nullptr : it->second;
}

std::vector<AggregateRow> aggregateResults(const std::vector<ResultRecord>& records) {
  using Key = std::tuple<std::string, std::size_t, std::string, std::size_t, std::string, std::size_t>;
  std::map<Key, std::vector<double>> groups;
  for (const ResultRecord& r : records) {
    for (std::size_t m = 0; m < kMetrics && m < r.values.size(); ++m) {
      const Key key{r.domain, modalitySettingRank(r.setting), r.setting, teacherRank(r.method), r.method, m};
      auto& values = groups[key];
      if (!std::isnan(r.values[m])) values.push_back(r.values[m]);
    }
  }
  std::vector<AggregateRow> rows;
  for (const auto& [key, values] : groups) {
    AggregateRow row;
    row.domain = std::get<0>(key);
    row.setting = std::get<2>(key);
    row.method = std::get<4>(key);
    row.metric = kReportMetrics[std::get<5>(key)];
    row.n = values.size();
    if (row.n == 0) {
      row.mean = row.std = row.se = std::nan("");
    } else {
      double sum = 0.0;
      for (const double v : values) sum += v;
      row.mean = sum / static_cast<double>(row.n);
      double squares = 0.0;
      for (const double v : values) squares += (v - row.mean) * (v - row.mean);
      row.std = std::sqrt(squares / static_cast<double>(row.n));  // population standard deviation
      row.se = row.std / std::sqrt(static_cast<double>(row.n));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

ReportResult writeReport(const std::filesystem::path& folder, bool drawFigures) {
  ReportResult result;
  result.records = readResults(folder, &result.outcomes);
  result.rows = aggregateResults(result.records);

  std::set<std::pair<std::string, std::uint64_t>> present;
  for (const ResultRecord& r : result.records) present.emplace(r.cell, r.seed);
  result.files = present.size();
  const std::filesystem::path manifest = folder / kSweepManifest;
  std::error_code error;
  if (std::filesystem::is_regular_file(manifest, error)) {
    for (const auto& [cell, seed] : parseSweepManifest(readTextFile(manifest)))
      if (!present.count({cell, seed})) result.missing.push_back(fmt::format("{} seed {}", cell, seed));
  }

  std::ostringstream csv;
  csv << "domain,setting,method,metric,mean,std,se,n\n";
  for (const AggregateRow& r : result.rows)
    csv << csvField(r.domain) << ',' << csvField(r.setting) << ',' << csvField(r.method) << ',' << r.metric << ','
        << csvNumber(r.mean) << ',' << csvNumber(r.std) << ',' << csvNumber(r.se) << ',' << r.n << '\n';
  writeFileAtomically(folder / "summary.csv", csv.str());

  const AggregateIndex index(result.rows);
  std::set<std::uint64_t> seeds;
  for (const ResultRecord& r : result.records) seeds.insert(r.seed);
  std::ostringstream md;
  md << "# Report\n\n" << result.files << " result files (cell × seed), " << seeds.size()
     << " seeds. Means over seeds; a uniform seed is the mean of its trials. Paper values: "
        "data/reference/reference-numbers.json, described in docs/reference-behaviour.md §13 (≈: read off the "
        "published bar charts).\n";
  if (!result.missing.empty()) {
    md << "\n**Missing** (expected by " << kSweepManifest << "): ";
    for (std::size_t i = 0; i < result.missing.size(); ++i) md << (i ? ", " : "") << markdownText(result.missing[i]);
    md << "\n";
  }

  md << "\n## Table 1: environments activated (mean ± std over seeds)\n\n| setting |";
  const std::vector<std::string> domains = domainsOf(result.rows);
  for (const std::string& d : domains)
    md << " " << markdownText(d) << " HSCOT | (paper) | " << markdownText(d) << " uniform | (paper) |";
  md << " aggregate HSCOT | aggregate uniform |\n|---|";
  for (std::size_t i = 0; i < domains.size(); ++i) md << "---|---|---|---|";
  md << "---|---|\n";
  for (const char* setting : {"demonstration", "correction", "comparison", "estop"}) {  // the paper's Table 1 rows
    bool any = false;
    for (const std::string& d : domains) any = any || index.find(d, setting, "hscot", "environments") != nullptr;
    if (!any) continue;
    md << "| " << setting << " |";
    double sumH = 0.0, sumU = 0.0;
    int nH = 0, nU = 0;
    for (const std::string& d : domains) {
      for (const char* method : {"hscot", "uniform"}) {
        const AggregateRow* row = index.find(d, setting, method, "environments");
        const std::string paper = published(d, setting, method, "environments");
        md << " " << meanPlusMinus(row, false, 1) << " | " << (paper.empty() ? "–" : paper) << " |";
        if (row != nullptr && row->n > 0) {
          (std::string(method) == "hscot" ? sumH : sumU) += row->mean;
          ++(std::string(method) == "hscot" ? nH : nU);
        }
      }
    }
    md << " " << (nH ? fmt::format("{:.1f}", sumH / nH) : "–") << " | " << (nU ? fmt::format("{:.1f}", sumU / nU) : "–")
       << " |\n";
  }
  md << "\n(The paper's Table 1 caption says ± std; the authors' notebook computes standard errors, "
        "docs/reference-behaviour.md §10.4 and §13.3. Aggregate = the mean of the domain means.)\n";

  md << "\n## Held-out regret (mean ± standard error over seeds; first-index ties)\n";
  metricTable(md, result.rows, index, "heldout_regret", true, 4);
  md << "\n## Held-out regret of the worst ŵ-greedy tie (mean ± standard error)\n";
  metricTable(md, result.rows, index, "heldout_worst_tie_regret", true, 4);
  md << "\n## Coverage of U, exact (mean ± standard error)\n";
  metricTable(md, result.rows, index, "exact_coverage", true, 3);
  md << "\n## Coverage of U, by implication (mean ± standard error)\n";
  metricTable(md, result.rows, index, "implied_coverage", true, 3);
  md << oracleComparisonSection(result.records, index);
  md << "\n## Atoms chosen |D| (mean ± standard error)\n";
  metricTable(md, result.rows, index, "atoms", true, 1);
  md << "\n## Reward distance: EPIC on the held-out environments (mean ± standard error; 0 = w* up to shaping and "
        "scale)\n";
  metricTable(md, result.rows, index, "heldout_epic", true, 4);
  md << "\n## Reward distance: cosine similarity of ŵ and w* (mean ± standard error)\n";
  metricTable(md, result.rows, index, "cosine_similarity", true, 4);
  md << "\n## Blind directions of the taught cone: dim of its lineality space (mean ± standard error)\n";
  metricTable(md, result.rows, index, "blind_directions", true, 2);
  md << result.outcomes.section();
  if (drawFigures) {
    const std::filesystem::path figures = folder / "figures";
    std::string labels;  // the teachers' display names, from their registry
    for (const TeacherEntry& teacher : teacherRegistry())
      labels += fmt::format("{}{}={}", labels.empty() ? "" : ";", teacher.name, teacher.label);
    const PlotScriptResult plot = runPlotScript("report", {folder.string(), "--out", figures.string(), "--method-labels",
                                                           labels});
    result.figures = plot.drawn ? fmt::format("figures in {}", figures.string()) : plot.message;
    // A robustness sweep (cells that vary the teacher model or the learner) also gets its noise curves and
    // findings (python/hscot/plots/robustness.py writes robustness.md and figures/robustness_<domain>.*).
    const bool robustness = std::any_of(result.rows.begin(), result.rows.end(), [](const AggregateRow& r) {
      return r.setting.find(" @") != std::string::npos || r.setting.find(" / ") != std::string::npos;
    });
    if (plot.drawn && robustness) {
      const PlotScriptResult curves = runPlotScript("robustness", {folder.string(), "--out", figures.string()});
      md << "\n## Robustness\n\n"
         << (curves.drawn ? "Noise curves below; findings and the table of every noise level in "
                            "[robustness.md](robustness.md).\n"
                          : "(Not drawn: " + curves.message + ")\n");
    }
    if (plot.drawn) {
      md << "\n## Figures\n\n";
      std::vector<std::string> names;
      for (const auto& entry : std::filesystem::directory_iterator(figures))
        if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
      std::sort(names.begin(), names.end());
      for (const std::string& name : names)
        md << "![" << markdownText(name) << "](figures/" << markdownLinkTarget(name) << ")\n";
    } else {
      md << "\n(Figures were not drawn: " << plot.message << ")\n";
    }
  }
  writeFileAtomically(folder / "report.md", md.str());
  return result;
}

}  // namespace hscot
