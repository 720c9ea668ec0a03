// Shards of a sweep: parsing I/N, longest-processing-time assignment (every cell in exactly one shard, deterministic,
// balanced within the largest cost, independent of input order and of finished cells), and sharded sweeps that merge
// into the same files as an unsharded one.
#include "hscot/sweep/SweepShard.hpp"

#include "TestSeed.hpp"
#include "sweep/SmallSweep.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/report/Report.hpp"
#include "hscot/sweep/Sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <span>

namespace hscot {
namespace {

using testing::freshFolder;
using testing::kSmallSweep;

using testing::seedTrace;
using testing::testSeeds;

std::vector<double> loads(const std::vector<ShardItem>& items, const std::vector<std::size_t>& shard, std::size_t n) {
  std::vector<double> load(n, 0.0);
  for (std::size_t i = 0; i < items.size(); ++i) load[shard[i]] += items[i].cost;
  return load;
}

std::vector<std::pair<std::string, std::uint64_t>> namesOf(const std::vector<SweepCellOutcome>& cells) {
  std::vector<std::pair<std::string, std::uint64_t>> names;
  for (const SweepCellOutcome& c : cells) names.emplace_back(c.cell, c.seed);
  return names;
}

TEST(SweepShard, ParsesIndexSlashCount) {
  EXPECT_EQ(parseShard("0/1").index, 0U);
  EXPECT_EQ(parseShard("2/3").index, 2U);
  EXPECT_EQ(parseShard("2/3").count, 3U);
  EXPECT_EQ(parseShard("31/32").count, 32U);
  try {
    (void)parseShard("3/3");
    FAIL() << "3/3 accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "--shard: expected I/N with 0 <= I < N, got '3/3'");
  }
  for (const char* bad : {"", "1", "/3", "1/", "a/3", "-1/3", "1/-3", "1/0", "0/0", "1/3x", " 1/3", "1//3", "1/3/4",
                          "+1/3", "99999999999999999999999/3"})
    EXPECT_THROW((void)parseShard(bad), std::invalid_argument) << bad;
}

TEST(SweepShard, LongestFirstByHandWithTiesByNameAndLowestShard) {
  // Order: a 5, b 4, then c and d (both 3, by name), e 2. a→0 (5,0); b→1 (5,4); c→1 (5,7); d→0 (8,7); e→1 (8,9).
  const std::vector<ShardItem> items{{3, "d", 1}, {5, "a", 1}, {2, "e", 1}, {4, "b", 1}, {3, "c", 1}};
  EXPECT_EQ(assignShards(items, 2), (std::vector<std::size_t>{0, 0, 1, 1, 1}));
  // Equal costs and names: the seed decides; equal loads: the lowest shard.
  const std::vector<ShardItem> seeds{{1, "x", 9}, {1, "x", 3}, {1, "x", 5}};
  EXPECT_EQ(assignShards(seeds, 3), (std::vector<std::size_t>{2, 0, 1}));
  // More shards than items: the last shards stay empty.
  EXPECT_EQ(assignShards(seeds, 5), (std::vector<std::size_t>{2, 0, 1}));
  EXPECT_TRUE(assignShards({}, 4).empty());
  EXPECT_THROW((void)assignShards(items, 0), std::invalid_argument);
}

TEST(SweepShard, RandomInstancesAreCoveredBalancedAndOrderIndependent) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("sweep-shard");
    for (int instance = 0; instance < 200; ++instance) {
      const std::size_t n = static_cast<std::size_t>(rng.below(60));
      const std::size_t count = 1 + static_cast<std::size_t>(rng.below(12));
      std::vector<ShardItem> items;
      for (std::size_t i = 0; i < n; ++i) {  // few distinct costs and names, so that ties are frequent
        const double cost = instance % 2 == 0 ? static_cast<double>(1 + rng.below(4)) * 1000.0 : rng.uniform(0, 10);
        items.push_back({cost, "cell" + std::to_string(rng.below(5)), i});
      }
      const std::vector<std::size_t> shard = assignShards(items, count);
      ASSERT_EQ(shard.size(), n);
      for (const std::size_t s : shard) ASSERT_LT(s, count);  // every item in exactly one shard
      EXPECT_EQ(assignShards(items, count), shard);           // deterministic
      if (n > 0) {
        const std::vector<double> load = loads(items, shard, count);
        double largest = 0.0;
        for (const ShardItem& item : items) largest = std::max(largest, item.cost);
        const auto [low, high] = std::minmax_element(load.begin(), load.end());
        EXPECT_LE(*high - *low, largest + 1e-9) << "n " << n << " shards " << count;
      }
      // The same items in another order get the same shards.
      std::vector<std::size_t> perm(n);
      for (std::size_t i = 0; i < n; ++i) perm[i] = i;
      rng.shuffle(std::span<std::size_t>(perm));
      std::vector<ShardItem> shuffled;
      for (const std::size_t i : perm) shuffled.push_back(items[i]);
      const std::vector<std::size_t> again = assignShards(shuffled, count);
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(again[k], shard[perm[k]]);
    }
  }
}

TEST(SweepShard, PaperSweepShardsPartitionItsCells) {
  const SweepConfig sweep = readSweepConfig(std::filesystem::path(HSCOT_SOURCE_DIR) / "configs/paper/all.toml");
  for (const std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{32}, std::size_t{200}}) {
    SCOPED_TRACE(count);
    std::map<std::pair<std::string, std::uint64_t>, int> seen;
    std::vector<double> load;
    for (std::size_t i = 0; i < count; ++i) {
      double sum = 0.0;
      for (const CellConfig& cell : shardCells(sweep.cells, {i, count})) {
        ++seen[{cellName(cell), cell.base.seed}];
        sum += expectedCellCost(cell);
      }
      load.push_back(sum);
    }
    ASSERT_EQ(seen.size(), sweep.cells.size());
    for (const auto& [cell, times] : seen) EXPECT_EQ(times, 1) << cell.first << " seed " << cell.second;
    double largest = 0.0;
    for (const CellConfig& cell : sweep.cells) largest = std::max(largest, expectedCellCost(cell));
    const auto [low, high] = std::minmax_element(load.begin(), load.end());
    EXPECT_LE(*high - *low, largest);
  }
  EXPECT_THROW((void)shardCells(sweep.cells, {3, 3}), std::invalid_argument);
}

TEST(SweepShard, ShardsMergeIntoTheUnshardedFilesWhateverIsFinished) {
  const SweepConfig sweep = parseSweepConfig(kSmallSweep, "s.toml", ".");
  const std::filesystem::path whole = freshFolder("shard-test-whole");
  const std::filesystem::path sharded = freshFolder("shard-test-sharded");
  SweepOptions options;
  options.threads = 2;
  options.out = whole;
  const SweepResult unsharded = runSweep(sweep, options);
  ASSERT_EQ(unsharded.computed, 6U);

  // Shard 1 of 2 first: its cells and the manifest of the whole sweep.
  options.out = sharded;
  options.shard = {1, 2};
  const SweepResult second = runSweep(sweep, options);
  EXPECT_EQ(second.selected, 6U);
  EXPECT_EQ(second.present, second.cells.size());
  EXPECT_EQ(readTextFile(sharded / kSweepManifest), readTextFile(whole / kSweepManifest));
  // Shard 0 of 2 with shard 1's cells finished, then again with its own finished: the same cells each time.
  options.shard = {0, 2};
  const SweepResult first = runSweep(sweep, options);
  EXPECT_EQ(first.computed, first.cells.size());
  EXPECT_EQ(first.present, 6U);
  EXPECT_EQ(first.cells.size() + second.cells.size(), 6U);
  const SweepResult firstAgain = runSweep(sweep, options);
  EXPECT_EQ(firstAgain.skipped, first.cells.size());
  EXPECT_EQ(namesOf(firstAgain.cells), namesOf(first.cells));
  // ... and on the folder where every cell is finished.
  options.out = whole;
  EXPECT_EQ(namesOf(runSweep(sweep, options).cells), namesOf(first.cells));

  std::set<std::pair<std::string, std::uint64_t>> both;
  for (const SweepResult* part : {&first, &second})
    for (const SweepCellOutcome& c : part->cells) EXPECT_TRUE(both.emplace(c.cell, c.seed).second) << c.cell;
  EXPECT_EQ(both.size(), 6U);
  for (const SweepCellOutcome& c : unsharded.cells) {
    const std::filesystem::path relative = std::filesystem::relative(c.file, whole);
    EXPECT_EQ(readTextFile(sharded / relative), readTextFile(c.file)) << relative;
  }
  EXPECT_EQ(readTextFile(sharded / kSweepManifest), readTextFile(whole / kSweepManifest));

  // A shard without cells succeeds and writes the manifest only.
  const std::filesystem::path empty = freshFolder("shard-test-empty");
  options.out = empty;
  options.shard = {7, 8};
  const SweepResult none = runSweep(sweep, options);
  EXPECT_TRUE(none.cells.empty());
  EXPECT_EQ(none.computed, 0U);
  EXPECT_EQ(none.selected, 6U);
  EXPECT_EQ(readTextFile(empty / kSweepManifest), readTextFile(whole / kSweepManifest));
  options.shard = {8, 8};
  EXPECT_THROW((void)runSweep(sweep, options), std::invalid_argument);
  for (const auto& folder : {whole, sharded, empty}) std::filesystem::remove_all(folder);
}

TEST(SweepShard, ShardCountsBeyondTheItemsCostNoMemoryAndChangeNoShard) {
  // With N ≥ n shards every item has a shard of its own, the same as with exactly n; 10⁸ shards allocate nothing
  // in proportion to N (an allocation of 10⁸ loads would take 800 MB).
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("sweep-shard-huge");
    const std::size_t n = 1 + static_cast<std::size_t>(rng.below(40));
    std::vector<ShardItem> items;
    for (std::size_t i = 0; i < n; ++i) items.push_back({static_cast<double>(rng.below(3)), "c", i});
    const std::vector<std::size_t> exact = assignShards(items, n);
    EXPECT_EQ(assignShards(items, 100'000'000), exact);
    EXPECT_EQ(assignShards(items, n + 1), exact);
    for (std::size_t count = 1; count < n; ++count) {
      const std::vector<std::size_t> shard = assignShards(items, count);
      for (const std::size_t s : shard) ASSERT_LT(s, count);
    }
  }
}

}  // namespace
}  // namespace hscot

