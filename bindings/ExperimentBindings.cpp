// Python bindings of whole experiments: one cell from a TOML config (the same result dict as the file `hscot run`
// writes), sweeps, and results folders read back (records, aggregates, the report).
#include "Bindings.hpp"

#include "hscot/config/CellConfig.hpp"
#include "hscot/config/SweepConfig.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/FolderLock.hpp"
#include "hscot/report/Report.hpp"
#include "hscot/results/BlindSpotInputs.hpp"
#include "hscot/results/BlindSpotJson.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/sweep/Sweep.hpp"
#include "hscot/sweep/SweepShard.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <optional>
#include <string_view>

namespace hscot::python {
namespace {

/// Runs a cell without the GIL and returns its result file's JSON (and, when asked, the timings).
/// With `out`, the result file is also written as `hscot run --out` writes it: out/<cell>/seed_<S>.json.
py::object runCellToPython(CellConfig config, std::optional<std::uint64_t> seed, std::optional<ThreadCount> threads,
                           bool withTimings, const std::optional<std::filesystem::path>& out,
                           const std::string& trajectories, std::string_view function, const CostLimits& limits) {
  const CellResultJsonOptions file{parseTrajectoryRecord(trajectories, function)};
  if (seed) config.base.seed = *seed;
  if (threads) config.base.threads = threads->value;
  config.base.limits = limits;
  nlohmann::ordered_json result, timings;
  {
    const py::gil_scoped_release release;
    const CellResult cell = runCell(config);
    result = toJson(cell, file);
    if (withTimings) timings = timingsJson(cell);
    if (out)
      writeFileAtomically(*out / cellName(config) / fmt::format("seed_{}.json", config.base.seed), result.dump() + "\n");
  }
  if (withTimings) return py::make_tuple(toPython(result), toPython(timings));
  return toPython(result);
}

py::dict recordDict(const ResultRecord& record) {
  py::dict dict;
  dict["cell"] = record.cell;
  dict["domain"] = record.domain;
  dict["setting"] = record.setting;
  dict["seed"] = record.seed;
  dict["method"] = record.method;
  std::size_t i = 0;
  for (const char* metric : kReportMetrics) dict[metric] = record.values.at(i++);
  return dict;
}

py::dict rowDict(const AggregateRow& row) {
  py::dict dict;
  dict["domain"] = row.domain;
  dict["setting"] = row.setting;
  dict["method"] = row.method;
  dict["metric"] = row.metric;
  dict["mean"] = row.mean;
  dict["std"] = row.std;
  dict["se"] = row.se;
  dict["n"] = row.n;
  return dict;
}

}  // namespace

void bindExperiment(py::module_& m) {
  m.def(
      "run_toml",
      [](const std::string& text, const std::string& source, std::optional<std::uint64_t> seed,
         std::optional<ThreadCount> threads, bool withTimings, std::optional<std::filesystem::path> out,
         const std::string& trajectories, std::optional<double> maxMemory, std::optional<double> maxWork) {
        return runCellToPython(parseCellConfig(text, source), seed, threads, withTimings, out, trajectories,
                               "run_toml", costLimits(maxMemory, maxWork, "run_toml"));
      },
      py::arg("text"), py::arg("source") = "<string>", py::arg("seed") = std::nullopt,
      py::arg("threads") = std::nullopt, py::arg("timings") = false, py::arg("out") = std::nullopt,
      py::arg("trajectories") = "once", py::arg("max_memory") = std::nullopt, py::arg("max_work") = std::nullopt,
      R"(Runs one experiment cell from TOML text and returns its result as a dict.

The dict equals the JSON file `hscot run` writes for the same config and seed (docs/run.md). seed and threads
override the config's; the result does not depend on threads. timings=True returns (result, timings).
trajectories: "once" (each trajectory an atom uses, with its states and actions) or "seeds" (rollout seeds only),
as `hscot run --trajectories`. max_memory (GiB) and max_work (steps) raise the limits a cell's cost estimate is
checked against before it runs, as `hscot run --max-memory --max-work` (docs/configs.md "Cost limits").)");
  m.def(
      "run_toml_family",
      [](const std::string& text, const std::string& source, std::shared_ptr<EnvironmentFamily> family,
         std::optional<std::uint64_t> seed, std::optional<ThreadCount> threads, bool withTimings,
         std::optional<std::filesystem::path> out, const std::string& trajectories, std::optional<double> maxMemory,
         std::optional<double> maxWork) {
        CellConfig config = parseCellConfig(text, source);
        config.base.given = std::move(family);
        return runCellToPython(std::move(config), seed, threads, withTimings, out, trajectories, "run_toml_family",
                               costLimits(maxMemory, maxWork, "run_toml_family"));
      },
      py::arg("text"), py::arg("source"), py::arg("family"), py::arg("seed") = std::nullopt,
      py::arg("threads") = std::nullopt, py::arg("timings") = false, py::arg("out") = std::nullopt,
      py::arg("trajectories") = "once", py::arg("max_memory") = std::nullopt, py::arg("max_work") = std::nullopt,
      "run_toml on a family object: the config's [environment] may only set seed, count and heldout_fraction.");
  m.def(
      "run_file",
      [](const std::filesystem::path& path, std::optional<std::uint64_t> seed, std::optional<ThreadCount> threads,
         bool withTimings, std::optional<std::filesystem::path> out, const std::string& trajectories,
         std::optional<double> maxMemory, std::optional<double> maxWork) {
        return runCellToPython(readCellConfig(path), seed, threads, withTimings, out, trajectories, "run_file",
                               costLimits(maxMemory, maxWork, "run_file"));
      },
      py::arg("path"), py::arg("seed") = std::nullopt, py::arg("threads") = std::nullopt,
      py::arg("timings") = false, py::arg("out") = std::nullopt, py::arg("trajectories") = "once",
      py::arg("max_memory") = std::nullopt, py::arg("max_work") = std::nullopt,
      "run_toml for a config file (one cell; a sweep is run with run_sweep).");

  m.def(
      "blind_spot_analysis",
      [](const std::string& input, const std::string& cell, const std::vector<std::uint64_t>& seeds, bool candidates,
         ThreadCount threads, std::optional<double> maxMemory, std::optional<double> maxWork) {
        BlindSpotRequest request{input, cell, seeds, candidates, threads.value,
                                 costLimits(maxMemory, maxWork, "blind_spot_analysis")};
        nlohmann::ordered_json json = nlohmann::ordered_json::array();
        {
          const py::gil_scoped_release release;
          for (const BlindSpotAnalysis& analysis : analyzeBlindSpots(request)) json.push_back(toJson(analysis));
        }
        return toPython(json);
      },
      py::arg("path"), py::arg("cell") = "", py::arg("seeds") = std::vector<std::uint64_t>{},
      py::arg("candidates") = true, py::arg("threads") = 0, py::arg("max_memory") = std::nullopt,
      py::arg("max_work") = std::nullopt,
      R"(The blind spots of every constraint set of experiment cells, as `hscot analyze blind-spots` writes them.

path: a result file (<cell>/seed_<S>.json; its cell is run again and must teach the recorded atoms) or a config
(.toml; cell and seeds select among its cells); max_memory and max_work as run_toml's. One dict per cell: {cell, seed, true_reward, sets: [...]}, each set
with its kind (candidates, U_k, U, teaching), modality, environment, method, its blind spots (blind_spots) and the
held-out regret of its most ambiguous consistent rewards (largest_regret, worst_regret, worst_reward).)");
  m.def(
      "read_sweep",
      [](const std::filesystem::path& path) {
        const SweepConfig sweep = readSweepConfig(path);
        py::list cells;
        for (const CellConfig& cell : sweep.cells) {
          py::dict dict;
          dict["cell"] = cellName(cell);
          dict["seed"] = cell.base.seed;
          dict["config_hash"] = cellConfigHash(cell);
          dict["config"] = toPython(cellConfigJson(cell));
          cells.append(dict);
        }
        return cells;
      },
      py::arg("path"), "The cells of a sweep (or single-cell) config: [{cell, seed, config_hash, config}, ...].");
  m.def(
      "run_sweep",
      [](const std::filesystem::path& path, const std::filesystem::path& out, ThreadCount threads,
         const std::string& only, const std::vector<std::uint64_t>& seeds, const std::string& shard,
         const std::string& trajectories, std::optional<double> maxMemory, std::optional<double> maxWork) {
        SweepOptions options;
        options.resultFile.trajectories = parseTrajectoryRecord(trajectories, "run_sweep");
        SweepConfig sweep = readSweepConfig(path);
        const CostLimits limits = costLimits(maxMemory, maxWork, "run_sweep");
        for (CellConfig& cell : sweep.cells) cell.base.limits = limits;
        options.shard = parseShard(shard);
        options.out = out;
        options.threads = threads.value;
        options.only = only;
        options.seeds = seeds;
        requireAffordableCells(sweep, options);  // before the lock makes the folder
        SweepResult result;
        {
          const py::gil_scoped_release release;
          // Shared, as a shard: only `hscot run` of a whole sweep has a folder to itself (core/FolderLock.hpp).
          const FolderLock lock(out, kRunLockFile, FolderLockMode::Shared, /*wait=*/false, "run_sweep");
          result = runSweep(sweep, options);
        }
        py::list cells;
        for (const SweepCellOutcome& outcome : result.cells) {
          py::dict dict;
          dict["cell"] = outcome.cell;
          dict["seed"] = outcome.seed;
          dict["file"] = outcome.file.string();
          dict["skipped"] = outcome.skipped;
          cells.append(dict);
        }
        py::dict summary;
        summary["cells"] = cells;
        summary["computed"] = result.computed;
        summary["skipped"] = result.skipped;
        summary["seconds"] = result.seconds;
        return summary;
      },
      py::arg("path"), py::arg("out") = "results", py::arg("threads") = 0, py::arg("only") = "",
      py::arg("seeds") = std::vector<std::uint64_t>{}, py::arg("shard") = "0/1", py::arg("trajectories") = "once",
      py::arg("max_memory") = std::nullopt, py::arg("max_work") = std::nullopt,
      R"(Runs (or resumes) a sweep into out/<cell>/seed_<S>.json, as `hscot run CONFIG`; returns what it did.

shard "I/N" runs only shard I of N of the selected cells (as `hscot run --shard I/N`, docs/cluster.md);
trajectories "once" or "seeds" as `hscot run --trajectories`; max_memory and max_work as run_toml's, for each
cell (every cell is checked before the first runs).)");

  m.def(
      "read_results",
      [](const std::filesystem::path& folder) {
        py::list records;
        for (const ResultRecord& record : readResults(folder)) records.append(recordDict(record));
        return records;
      },
      py::arg("folder"),
      "Per cell, seed and method the headline numbers of every result file under folder (NaN when absent).");
  m.def(
      "aggregate_results",
      [](const std::filesystem::path& folder) {
        py::list rows;
        for (const AggregateRow& row : aggregateResults(readResults(folder))) rows.append(rowDict(row));
        return rows;
      },
      py::arg("folder"), "Mean, population std, standard error and n over seeds, per domain, setting, method, metric.");
  m.def(
      "write_report",
      [](const std::filesystem::path& folder, bool figures) {
        ReportResult report;
        {
          const py::gil_scoped_release release;
          std::optional<FolderLock> lock;
          if (std::error_code error; std::filesystem::is_directory(folder, error))
            lock.emplace(folder, kRunLockFile, FolderLockMode::Shared, /*wait=*/false, "write_report");
          report = writeReport(folder, figures);
        }
        py::dict dict;
        dict["files"] = report.files;
        dict["missing"] = report.missing;
        dict["figures"] = report.figures;
        return dict;
      },
      py::arg("folder"), py::arg("figures") = false,
      "Writes folder/summary.csv and folder/report.md (and the figures when asked), as `hscot report`.");
}

}  // namespace hscot::python
