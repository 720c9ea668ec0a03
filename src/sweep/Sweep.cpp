#include "hscot/sweep/Sweep.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/FolderLock.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Stopwatch.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/report/Report.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <stdexcept>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

namespace hscot {
namespace {

std::filesystem::path resultFile(const std::filesystem::path& out, const CellConfig& cell) {
  return out / cellName(cell) / fmt::format("seed_{}.json", cell.base.seed);
}

/// Writes the manifest unless it already holds `text` (the shards of one sweep all write the same text; each write is
/// atomic under its own temporary name, so concurrent shards leave one whole copy).
void writeManifest(const std::filesystem::path& file, const std::string& text) {
  std::error_code error;
  if (std::filesystem::is_regular_file(file, error) && readTextFile(file) == text) return;
  writeFileAtomically(file, text);
}

/// The manifest of expected cells (every selected cell of every shard, plus those already listed), so that
/// `hscot report` can say which are missing. Read, merged and written under the manifest lock, so that concurrent
/// shards never lose each other's entries.
void addToManifest(const std::filesystem::path& out, const std::vector<CellConfig>& selected) {
  const FolderLock lock(out, kManifestLockFile, FolderLockMode::Exclusive, /*wait=*/true, "the manifest");
  std::set<std::pair<std::string, std::uint64_t>> manifest;
  const std::filesystem::path manifestFile = out / kSweepManifest;
  if (std::error_code error; std::filesystem::is_regular_file(manifestFile, error)) {
    for (const auto& entry : parseSweepManifest(readTextFile(manifestFile))) manifest.insert(entry);
  }
  for (const CellConfig& cell : selected) manifest.emplace(cellName(cell), cell.base.seed);
  std::string manifestText;
  for (const auto& [name, seed] : manifest) manifestText += fmt::format("{} {}\n", name, seed);
  writeManifest(manifestFile, manifestText);
}

}  // namespace

double expectedCellCost(const CellConfig& cell) {
  bool pools = false;
  for (const Modality m : cell.base.feedback.modalities) pools = pools || modalityDescriptor(m).usesPool;
  double runs = 0.0;
  for (const std::string& m : cell.methods) runs += teacherNamed(m).repeated ? cell.teaching.uniformTrials : 1;
  const double rollouts = pools ? static_cast<double>(cell.base.feedback.trajsPerState) * cell.base.feedback.rolloutHorizon() : 0.0;
  return rollouts + 2'000.0 * runs;
}

bool globMatch(std::string_view pattern, std::string_view text) {
  // Iterative matching with backtracking to the last '*'.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<CellConfig> selectCells(const SweepConfig& sweep, const SweepOptions& options) {
  std::vector<CellConfig> selected;
  for (const CellConfig& cell : sweep.cells) {
    if (!options.only.empty() && !globMatch(options.only, cellName(cell))) continue;
    if (!options.seeds.empty() &&
        std::find(options.seeds.begin(), options.seeds.end(), cell.base.seed) == options.seeds.end())
      continue;
    selected.push_back(cell);
  }
  return selected;
}

bool isFinished(const std::filesystem::path& file, const CellConfig& cell) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return false;
  std::ifstream in(file);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object() || !json.contains("config_hash")) return false;
  return json["config_hash"] == cellConfigHash(cell);
}

void requireAffordableCells(const SweepConfig& sweep, const SweepOptions& options) {
  for (CellConfig cell : shardCells(selectCells(sweep, options), options.shard)) {
    cell.base.threads = 1;  // each cell of a sweep runs on one thread
    requireAffordable(cell);
  }
}

SweepResult runSweep(const SweepConfig& sweep, const SweepOptions& options) {
  const auto start = StopwatchClock::now();
  const std::vector<CellConfig> selected = selectCells(sweep, options);
  if (selected.empty())
    throwInvalid("run: no cell of the sweep matches the selection (--only '{}', --seeds)", options.only);
  const std::vector<CellConfig> cells = shardCells(selected, options.shard);
  requireAffordableCells(sweep, options);

  addToManifest(options.out, selected);

  SweepResult result;
  result.selected = selected.size();
  result.cells.resize(cells.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    SweepCellOutcome& outcome = result.cells[i];
    outcome.cell = cellName(cells[i]);
    outcome.seed = cells[i].base.seed;
    outcome.file = resultFile(options.out, cells[i]);
    outcome.skipped = isFinished(outcome.file, cells[i]);
    if (!outcome.skipped) pending.push_back(i);
  }
  result.skipped = cells.size() - pending.size();
  std::stable_sort(pending.begin(), pending.end(), [&](std::size_t a, std::size_t b) {
    return expectedCellCost(cells[a]) > expectedCellCost(cells[b]);
  });

  std::atomic<std::size_t> done{result.skipped};
  std::mutex failureMutex;
  std::string failure;
  if (options.progress)
    for (const SweepCellOutcome& outcome : result.cells)
      if (outcome.skipped) options.progress(done.load(), cells.size(), outcome.cell, outcome.seed, true);
  parallelFor(pending.size(), options.threads, [&](std::size_t j) {
    {
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure.empty()) return;  // stop handing out work after a failure
    }
    const std::size_t i = pending[j];
    SweepCellOutcome& outcome = result.cells[i];
    const auto cellStart = StopwatchClock::now();
    try {
      CellConfig cell = cells[i];
      cell.base.threads = 1;
      const CellResult cellResult = runCell(cell);
      std::filesystem::path timings = outcome.file;
      timings.replace_extension(".timings.json");
      // Both or neither; the result file last, since it marks the cell as done.
      writeFilesAtomically({{timings, timingsJson(cellResult).dump(2) + "\n"},
                            {outcome.file, toJson(cellResult, options.resultFile).dump() + "\n"}});
    } catch (const std::exception& error) {
      const std::lock_guard<std::mutex> lock(failureMutex);
      // runCell's errors name the config and the cell; anything else (out of memory, …) is named here.
      if (failure.empty())
        failure = dynamic_cast<const std::invalid_argument*>(&error) != nullptr
                      ? std::string(error.what())
                      : fmt::format("cell {} seed {}: {}", outcome.cell, outcome.seed, error.what());
      return;
    }
    outcome.seconds = secondsSince(cellStart);
    const std::size_t finished = ++done;
    if (options.progress) options.progress(finished, cells.size(), outcome.cell, outcome.seed, false);
  });
  if (!failure.empty()) throwInvalid("{}", failure);
  result.computed = pending.size();
  for (const CellConfig& cell : selected) {
    std::error_code error;
    result.present += std::filesystem::is_regular_file(resultFile(options.out, cell), error) ? 1 : 0;
  }
  result.seconds = secondsSince(start);
  return result;
}

}  // namespace hscot
