#pragma once
// Splitting a sweep into N shards (`hscot run CONFIG --shard I/N`), e.g. one per task of a Slurm job array.
//
// Shard I of N runs a deterministic part of the selected cells (after --only and --seeds); the N parts are disjoint
// and cover the selection. The assignment depends only on the selected cells (their expected costs, names and
// seeds), never on which are already finished nor on their order in the config, so every shard computes the same
// split on its own, and a shard run again (resumed) gets the same cells back. Shards share one results folder: each
// cell's file is written by exactly one shard.

#include "hscot/config/SweepConfig.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

struct Shard {
  std::size_t index = 0;  ///< I, 0-based (as SLURM_ARRAY_TASK_ID)
  std::size_t count = 1;  ///< N >= 1
};

/// Parses "I/N" (decimal, 0 <= I < N). Throws std::invalid_argument
/// "--shard: expected I/N with 0 <= I < N, got '<text>'".
[[nodiscard]] Shard parseShard(std::string_view text);

/// One thing to place: its cost and a unique (name, seed) that orders ties.
struct ShardItem {
  double cost = 0.0;
  std::string name;
  std::uint64_t seed = 0;
};

/// The shard (0..count-1) of every item, in item order, by longest-processing-time greedy (see SweepShard.cpp).
/// Throws std::invalid_argument when count is 0.
[[nodiscard]] std::vector<std::size_t> assignShards(const std::vector<ShardItem>& items, std::size_t count);

/// The cells of `shard`, in their order in `cells`, balancing expectedCellCost (Sweep.hpp) over the shards.
[[nodiscard]] std::vector<CellConfig> shardCells(const std::vector<CellConfig>& cells, Shard shard);

}  // namespace hscot
