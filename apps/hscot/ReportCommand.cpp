// hscot report DIR: aggregate a results folder into summary.csv and report.md (report/Report.hpp).
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/core/FolderLock.hpp"
#include "hscot/report/Report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace hscot::cli {
namespace {

void runReportCommand(const std::string& folder) {
  std::optional<FolderLock> lock;  // not while a whole sweep writes the folder (core/FolderLock.hpp)
  if (std::error_code error; std::filesystem::is_directory(folder, error))
    lock.emplace(folder, kRunLockFile, FolderLockMode::Shared, /*wait=*/false, "hscot report");
  const ReportResult report = writeReport(folder, /*drawFigures=*/true);
  std::size_t groups = 0;
  for (const AggregateRow& row : report.rows) groups += row.metric == std::string(kReportMetrics[0]) ? 1 : 0;
  fmt::print("hscot report: {} result files, {} (domain, setting, method) groups\n", report.files, groups);
  if (!report.missing.empty()) {
    fmt::print("{} expected cells are missing:", report.missing.size());
    for (const std::string& m : report.missing) fmt::print(" {};", m);
    fmt::print("\n");
  }
  fmt::print("wrote {}/summary.csv and {}/report.md; {}\n", folder, folder, report.figures);
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* report = app.add_subcommand("report", "aggregate a results folder: summary.csv, report.md");
  report->add_option("DIR", *folder, "the results folder of hscot run")->required()->check(kNonEmptyPath);
  report->callback([folder] { runReportCommand(*folder); });
}

}  // namespace hscot::cli
