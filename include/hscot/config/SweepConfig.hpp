#pragma once
// A sweep: many experiment cells from one TOML file (`hscot run CONFIG`, docs/run.md).
//
// A file without a [sweep] table is one cell (CellConfig.hpp) at its environment.seed. With one, the rest of the
// file is the base cell and
//   [sweep]
//   modalities = [["demonstration"], ["comparison"], ["demonstration", "estop"]]   # one cell per entry
//   seeds = [1337, 1338, 1339]                                                     # ... and per seed
// gives the product modalities × seeds (defaults: the base cell's modalities, its seed). A cell's name is
// cell.name when given (then only one modalities entry is allowed) or "<family>-<modalities>", so cells of one
// sweep never share a results folder unless they differ only in seed.
//   [sweep]
//   teachers = ["rational", "boltzmann:1", "mistake:0.1"]   # one cell per teacher model, for every modality
//   learners = ["max-margin", "soft-margin", "bayesian"]    # one cell per learner
// multiply the cells further (modalities × teachers × learners × seeds); a cell of a teachers or learners sweep is
// named "<family>-<modalities>-<teacher>-<learner>" with the parts it sweeps ("mistake-0.1": ':' becomes '-').
//   [sweep]
//   include = ["gridworld.toml", "lavaworld.toml"]   # paths relative to this file; nothing else in the file
// concatenates other sweeps. Two cells with the same name and seed are an error.

#include "hscot/config/CellConfig.hpp"

#include <filesystem>
#include <string_view>
#include <vector>

namespace hscot {

struct SweepConfig {
  std::vector<CellConfig> cells;  ///< in file order: modalities entry major, then seeds; each with its seed and name
  /// The file has a [sweep] table: `hscot run` runs it as a sweep (result folders, summary and report) even when it
  /// selects a single cell (one seed, an empty table, an include of one cell file).
  bool hasSweepTable = false;
};

/// Parses a sweep (or single-cell) config. `source` names it in errors; `folder` resolves includes.
[[nodiscard]] SweepConfig parseSweepConfig(std::string_view text, std::string_view source,
                                           const std::filesystem::path& folder);
[[nodiscard]] SweepConfig readSweepConfig(const std::filesystem::path& path);

/// Parses "1337,1340" or "1337-1346" or a mix ("1337-1339,1345") into seeds, in order. Throws on bad text.
[[nodiscard]] std::vector<std::uint64_t> parseSeedList(std::string_view text);

}  // namespace hscot
