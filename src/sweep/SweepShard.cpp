#include "hscot/sweep/SweepShard.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/sweep/Sweep.hpp"

#include <algorithm>
#include <charconv>
#include <numeric>

namespace hscot {

Shard parseShard(std::string_view text) {
  const auto fail = [&] { throwInvalid("--shard: expected I/N with 0 <= I < N, got '{}'", text); };
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) fail();
  const auto number = [&](std::string_view part) {
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size()) fail();
    return value;
  };
  const Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.count == 0 || shard.index >= shard.count) fail();
  return shard;
}

// Longest processing time first (Graham 1969). Items are sorted by cost, largest first, ties broken by name and then
// seed (ascending), which is a total order because (name, seed) is unique; each item in turn goes to the shard with
// the smallest load so far (sum of its items' costs), ties to the lowest shard index. The result is therefore a
// function of the set of items alone.
//
// Balance: let p_max be the largest cost. Before the first item all loads are 0, so max − min = 0 ≤ p_max. An item
// of cost p goes to a shard of load min; if that shard becomes the largest, the new max − min is at most
// (min + p) − min = p ≤ p_max (every other load is ≥ min); otherwise max is unchanged and min cannot decrease. So
// max load − min load ≤ p_max at the end. Sorting longest first also bounds the largest load by (4/3 − 1/(3N)) times
// the best possible one.
//
// Cost: O(n log n) for the sort plus O(n·min(n, N)) for the scans.
std::vector<std::size_t> assignShards(const std::vector<ShardItem>& items, std::size_t count) {
  if (count == 0) throwInvalid("assignShards: the shard count must be at least 1");
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const ShardItem& x = items[a];
    const ShardItem& y = items[b];
    if (x.cost != y.cost) return x.cost > y.cost;
    if (x.name != y.name) return x.name < y.name;
    return x.seed < y.seed;
  });
  // Only the first min(N, n) shards can receive an item (an empty shard of lower index is always among the lightest),
  // so only they are kept: the memory does not grow with N (--shard 0/100000000 is 100000000 empty shards but one).
  std::vector<double> load(std::max<std::size_t>(1, std::min(count, items.size())), 0.0);
  std::vector<std::size_t> shard(items.size(), 0);
  for (const std::size_t i : order) {
    const std::size_t lightest = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shard[i] = lightest;
    load[lightest] += items[i].cost;
  }
  return shard;
}

std::vector<CellConfig> shardCells(const std::vector<CellConfig>& cells, Shard shard) {
  if (shard.count == 0 || shard.index >= shard.count)
    throwInvalid("shardCells: shard {}/{} is out of range", shard.index, shard.count);
  std::vector<ShardItem> items;
  items.reserve(cells.size());
  for (const CellConfig& cell : cells) items.push_back({expectedCellCost(cell), cellName(cell), cell.base.seed});
  const std::vector<std::size_t> assigned = assignShards(items, shard.count);
  std::vector<CellConfig> mine;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (assigned[i] == shard.index) mine.push_back(cells[i]);
  return mine;
}

}  // namespace hscot
