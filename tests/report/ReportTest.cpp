// The report: aggregates over seeds are exact (mean, population std, standard error, n; NaN left out), rows come in
// the paper's order, summary.csv and report.md are written from result files, missing cells are listed.
#include "hscot/report/Report.hpp"

#include "hscot/core/AtomicFile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace hscot {
namespace {

ResultRecord record(const std::string& domain, const std::string& setting, std::uint64_t seed,
                    const std::string& method, double heldOut) {
  ResultRecord r;
  r.cell = domain + "-" + setting;
  r.domain = domain;
  r.setting = setting;
  r.seed = seed;
  r.method = method;
  r.values.assign(std::size(kReportMetrics), 1.0);
  r.values[0] = heldOut;
  return r;
}

TEST(Report, AggregatesAreExact) {
  const std::vector<ResultRecord> records{
      record("lavaworld", "estop", 1, "uniform", 1.0),   record("lavaworld", "estop", 2, "uniform", 2.0),
      record("lavaworld", "estop", 3, "uniform", 6.0),   record("lavaworld", "estop", 4, "uniform", std::nan("")),
      record("gridworld", "demonstration+estop", 1, "hscot", 0.5), record("gridworld", "demonstration", 1, "uniform", 3.0),
      record("gridworld", "demonstration", 1, "hscot", 0.0),
  };
  const std::vector<AggregateRow> rows = aggregateResults(records);
  // Order: gridworld first; demonstration before demonstration+estop; hscot before uniform; metrics in order.
  ASSERT_EQ(rows.size(), 4U * std::size(kReportMetrics));
  EXPECT_EQ(rows[0].domain, "gridworld");
  EXPECT_EQ(rows[0].setting, "demonstration");
  EXPECT_EQ(rows[0].method, "hscot");
  EXPECT_EQ(rows[0].metric, "heldout_regret");
  EXPECT_EQ(rows[std::size(kReportMetrics)].method, "uniform");
  EXPECT_EQ(rows[2 * std::size(kReportMetrics)].setting, "demonstration+estop");
  const AggregateRow& lava = rows[3 * std::size(kReportMetrics)];
  EXPECT_EQ(lava.domain, "lavaworld");
  EXPECT_EQ(lava.n, 3U);  // the NaN seed is left out
  EXPECT_DOUBLE_EQ(lava.mean, 3.0);
  const double std = std::sqrt((4.0 + 1.0 + 9.0) / 3.0);  // population standard deviation
  EXPECT_DOUBLE_EQ(lava.std, std);
  EXPECT_DOUBLE_EQ(lava.se, std / std::sqrt(3.0));
  EXPECT_EQ(rows[3 * std::size(kReportMetrics) + 1].n, 4U);  // the other metrics have all four seeds
}

/// A minimal result file of `hscot run` with the given per-method summaries.
std::string resultFile(const std::string& cell, const std::string& family, const std::string& modality,
                       std::uint64_t seed, double hscotRegret, double uniformRegret) {
  const auto summary = [](double regret, double envs) {
    return "{\"runs\": 1, \"mean_heldout_regret\": " + std::to_string(regret) +
           ", \"mean_heldout_worst_tie_regret\": " + std::to_string(regret) +
           ", \"mean_train_regret\": 0, \"mean_exact_coverage\": 1, \"mean_implied_coverage\": 1, "
           "\"mean_environments\": " +
           std::to_string(envs) + ", \"mean_atoms\": 5}";
  };
  return "{\"job\": \"run\", \"cell\": \"" + cell + "\", \"seed\": " + std::to_string(seed) +
         ", \"config\": {\"family\": \"" + family + "\", \"settings\": {\"modalities\": [\"" + modality +
         "\"]}}, \"methods\": {\"hscot\": {\"summary\": " + summary(hscotRegret, 4.0) +
         "}, \"uniform\": {\"summary\": " + summary(uniformRegret, 6.0) + "}}}\n";
}

TEST(Report, ManifestEntriesKeepCellNamesWithSpaces) {
  using Entries = std::vector<std::pair<std::string, std::uint64_t>>;
  EXPECT_EQ(parseSweepManifest("gridworld-estop 1\n<svg onload=x> a-estop 18446744073709551615\n"),
            (Entries{{"gridworld-estop", 1}, {"<svg onload=x> a-estop", 18446744073709551615ULL}}));
  EXPECT_EQ(parseSweepManifest("no-seed\n 3\ncell x\ncell 2"), (Entries{{"cell", 2}}));  // malformed lines skipped
  EXPECT_TRUE(parseSweepManifest("").empty());
}

TEST(Report, EscapesNamesInReportAndQuotesThemInSummary) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "hscot-report-names-test";
  std::filesystem::remove_all(folder);
  const std::string family = "<b>x|y,\\\"z\\\"";  // <b>x|y,\"z\" inside the JSON text: <b>x|y,"z"
  writeFileAtomically(folder / "c" / "seed_1.json", resultFile("c", family, "estop", 1, 0.0, 2.0));
  writeFileAtomically(folder / kSweepManifest, "c 1\n<i>a b 2\n");
  (void)writeReport(folder);
  const std::string md = readTextFile(folder / "report.md");
  EXPECT_EQ(md.find("<b>"), std::string::npos);
  EXPECT_EQ(md.find("<i>"), std::string::npos);
  EXPECT_NE(md.find("**&lt;b&gt;x\\|y,\"z\"**"), std::string::npos);
  EXPECT_NE(md.find("&lt;i&gt;a b seed 2"), std::string::npos);  // the missing cell, its space kept
  const std::string csv = readTextFile(folder / "summary.csv");
  EXPECT_NE(csv.find("\n\"<b>x|y,\"\"z\"\"\",estop,hscot,heldout_regret,"), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(Report, WritesSummaryAndReportFromResultFilesAndListsMissingCells) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "hscot-report-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "gridworld-estop");
  writeFileAtomically(folder / "gridworld-estop" / "seed_1.json", resultFile("gridworld-estop", "gridworld", "estop", 1, 0.0, 2.0));
  writeFileAtomically(folder / "gridworld-estop" / "seed_2.json", resultFile("gridworld-estop", "gridworld", "estop", 2, 0.5, 4.0));
  writeFileAtomically(folder / "gridworld-estop" / "seed_1.timings.json", "{}\n");  // not a result
  writeFileAtomically(folder / kSweepManifest, "gridworld-estop 1\ngridworld-estop 2\ngridworld-estop 3\n");
  const ReportResult report = writeReport(folder);
  EXPECT_EQ(report.files, 2U);
  EXPECT_EQ(report.missing, std::vector<std::string>{"gridworld-estop seed 3"});
  const std::string csv = readTextFile(folder / "summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "domain,setting,method,metric,mean,std,se,n");
  EXPECT_NE(csv.find("gridworld,estop,hscot,heldout_regret,0.25,0.25,0.17677669529663687,2\n"), std::string::npos);
  EXPECT_NE(csv.find("gridworld,estop,uniform,heldout_regret,3,1,0.70710678118654746,2\n"), std::string::npos);
  const std::string md = readTextFile(folder / "report.md");
  EXPECT_NE(md.find("Table 1"), std::string::npos);
  EXPECT_NE(md.find("5.8 ± 0.4"), std::string::npos);  // the paper's GridWorld E-stop HSCOT environments
  EXPECT_NE(md.find("gridworld-estop seed 3"), std::string::npos);

  writeFileAtomically(folder / "gridworld-estop" / "seed_3.json", "{\"job\": \"run\"");
  EXPECT_THROW((void)writeReport(folder), std::invalid_argument);
  std::filesystem::remove_all(folder);
  EXPECT_THROW((void)writeReport(folder), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
