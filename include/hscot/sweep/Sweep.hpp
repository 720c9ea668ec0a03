#pragma once
// Running a sweep of cells (`hscot run CONFIG`): cells in parallel, resumable, selectable.
//
// Files: cell c with seed S writes OUT/<cell>/seed_<S>.json (the result, CellRun.hpp) and seed_<S>.timings.json
// (its stage times), each atomically (a temporary file, then a rename), the result last. A cell whose result file
// exists and records the same config_hash is finished and skipped; every other cell is (re)computed. Since a cell's
// result depends only on its config and seed, a sweep killed at any moment and restarted produces the same result
// files, byte for byte, as an uninterrupted one (the timings files differ: they are measurements).
//
// Parallelism: cells are handed out by index to `threads` workers (core/Parallel.hpp), each cell running on one
// thread, so no result depends on the thread count. Cells are ordered by expected cost, longest first (pool size
// and the number of teacher runs), so the last cells to finish are short.
//
// Shards (SweepShard.hpp): with options.shard = I/N only shard I's part of the selected cells runs. The manifest
// OUT/sweep-cells.txt still lists every selected cell of the whole sweep (plus those already listed), so every shard
// writes the same manifest and `hscot report` can tell which cells of the sweep are missing.

#include "hscot/config/SweepConfig.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/sweep/SweepShard.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hscot {

struct SweepOptions {
  std::filesystem::path out = "results";
  unsigned threads = 0;                 ///< 0 = every core
  std::string only;                     ///< glob on cell names ('*' and '?'); empty = all
  std::vector<std::uint64_t> seeds;     ///< empty = all
  Shard shard;                          ///< run only this shard of the selection (default 0/1: all of it)
  CellResultJsonOptions resultFile;     ///< how the result files record trajectories
  /// Called after each cell (done, total, cell name, seed, skipped) from the worker that ran it; may be empty.
  std::function<void(std::size_t, std::size_t, const std::string&, std::uint64_t, bool)> progress;
};

struct SweepCellOutcome {
  std::string cell;
  std::uint64_t seed = 0;
  std::filesystem::path file;
  bool skipped = false;   ///< already finished with the same config hash
  double seconds = 0.0;   ///< wall time of this cell (0 when skipped)
};

struct SweepResult {
  std::vector<SweepCellOutcome> cells;  ///< the selected cells of this shard, in config order
  std::size_t selected = 0;             ///< cells selected in the whole sweep (every shard)
  std::size_t present = 0;              ///< of those, the cells whose result file exists after this run
  std::size_t computed = 0;
  std::size_t skipped = 0;
  double seconds = 0.0;  ///< wall time of the sweep
};

/// The selected cells of `sweep` (by options.only and options.seeds), in config order.
[[nodiscard]] std::vector<CellConfig> selectCells(const SweepConfig& sweep, const SweepOptions& options);

/// Expected cost of a cell in arbitrary units, for ordering and sharding only: the rollouts of its trajectory pools
/// (trajs_per_state × max_horizon, when a modality needs pools) plus 2000 per teacher run (its regret evaluations).
[[nodiscard]] double expectedCellCost(const CellConfig& cell);

/// Throws std::invalid_argument, before anything is written, when a selected cell of options.shard, on one thread as a
/// sweep runs it, has a cost estimate beyond its limits (config/CostEstimate.hpp).
void requireAffordableCells(const SweepConfig& sweep, const SweepOptions& options);

/// Runs (or resumes) the selected cells of options.shard. Throws std::invalid_argument for a selection that matches
/// no cell, a cell beyond its cost limits (requireAffordableCells, before anything is written) or a results file
/// that cannot be written; a cell that fails stops the sweep with its name in the message (finished cells stay on
/// disk). A shard without cells only writes the manifest.
SweepResult runSweep(const SweepConfig& sweep, const SweepOptions& options);

/// Whether `file` holds a finished result of `cell` (exists, parses, same config_hash).
[[nodiscard]] bool isFinished(const std::filesystem::path& file, const CellConfig& cell);

/// Shell-style glob match: '*' any run, '?' one character.
[[nodiscard]] bool globMatch(std::string_view pattern, std::string_view text);

}  // namespace hscot
