// Greedy set cover: the lazy evaluation picks exactly the naive greedy's sequence; ties go to the lowest index;
// uncoverable elements are reported.
#include "hscot/teaching/SetCover.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(SetCover, ByHandWithTiesToTheLowestIndex) {
  // Sets 1, 2 and 3 all gain 2 first: 1 wins. Then {3, 4} gains 2 and {2, 4} only 1; finally {0}.
  const std::vector<std::vector<int>> sets{{0}, {1, 2}, {2, 4}, {3, 4}};
  const SetCoverResult result = greedySetCover(sets, {0, 1, 2, 3, 4}, 5);
  EXPECT_EQ(result.chosen, (std::vector<int>{1, 3, 0}));
  EXPECT_EQ(result.gains, (std::vector<int>{2, 2, 1}));
  EXPECT_TRUE(result.complete());
  EXPECT_EQ(naiveGreedySetCover(sets, {0, 1, 2, 3, 4}, 5).chosen, result.chosen);
}

TEST(SetCover, ReportsUncoverableElementsAndStops) {
  const std::vector<std::vector<int>> sets{{0, 1}, {1}, {}};
  const SetCoverResult result = greedySetCover(sets, {0, 1, 2, 3}, 4);
  EXPECT_EQ(result.chosen, (std::vector<int>{0}));
  EXPECT_EQ(result.uncovered, (std::vector<int>{2, 3}));
  EXPECT_FALSE(result.complete());
  // Elements outside the target are ignored; an empty target needs nothing.
  EXPECT_TRUE(greedySetCover(sets, {}, 4).chosen.empty());
  EXPECT_EQ(greedySetCover({{5, 1}, {0}}, {0}, 6).chosen, (std::vector<int>{1}));
  // No sets at all.
  EXPECT_EQ(greedySetCover({}, {0}, 1).uncovered, (std::vector<int>{0}));
}

TEST(SetCover, AKFoldCoverCoversEveryElementKTimesOrReportsTheShortfall) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("multicover");
    for (int instance = 0; instance < 100; ++instance) {
      SCOPED_TRACE("instance " + std::to_string(instance));
      const int n = 1 + static_cast<int>(rng.below(20));
      std::vector<std::vector<int>> sets(rng.below(40));
      for (auto& set : sets)
        for (std::uint64_t j = 0, size = 1 + rng.below(5); j < size; ++j)
          set.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(n))));
      std::vector<int> target;
      for (int e = 0; e < n; ++e) target.push_back(e);
      for (const int k : {1, 2, 3}) {
        const SetCoverResult lazy = greedySetMulticover(sets, target, n, k);
        const SetCoverResult naive = naiveGreedySetCover(sets, target, n, k);
        ASSERT_EQ(lazy.chosen, naive.chosen) << "k = " << k;
        ASSERT_EQ(lazy.missing, naive.missing) << "k = " << k;
        // Covered k times by distinct chosen sets, or short by exactly what is reported: an element that occurs in
        // c sets overall (counting repeats within a set) gets min(c, k).
        std::vector<int> times(static_cast<std::size_t>(n), 0);
        std::set<int> distinct(lazy.chosen.begin(), lazy.chosen.end());
        ASSERT_EQ(distinct.size(), lazy.chosen.size());
        for (const int i : lazy.chosen)
          for (const int e : sets[static_cast<std::size_t>(i)]) ++times[static_cast<std::size_t>(e)];
        std::vector<int> available(static_cast<std::size_t>(n), 0);
        for (const auto& set : sets)
          for (const int e : set) ++available[static_cast<std::size_t>(e)];
        for (int e = 0; e < n; ++e) {
          const auto u = static_cast<std::size_t>(e);
          const int short_ = std::max(0, k - std::min(times[u], k));
          EXPECT_EQ(short_, std::max(0, k - available[u])) << "element " << e << ", k = " << k;
          const auto it = std::find(lazy.uncovered.begin(), lazy.uncovered.end(), e);
          if (short_ == 0) {
            EXPECT_EQ(it, lazy.uncovered.end());
          } else {
            ASSERT_NE(it, lazy.uncovered.end());
            EXPECT_EQ(lazy.missing[static_cast<std::size_t>(it - lazy.uncovered.begin())], short_);
          }
        }
      }
      EXPECT_EQ(greedySetMulticover(sets, target, n, 1).chosen, greedySetCover(sets, target, n).chosen);
    }
  }
  EXPECT_THROW((void)greedySetMulticover({{0}}, {0}, 1, 0), std::invalid_argument);
}

TEST(SetCover, LazyAndNaiveGreedyPickIdenticalSequencesOnRandomInstances) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("set-cover");
    std::size_t lazyEvaluations = 0;
    std::size_t naiveEvaluations = 0;
    for (int instance = 0; instance < 200; ++instance) {
      const int n = 1 + static_cast<int>(rng.below(40));
      const int m = static_cast<int>(rng.below(60));
      // Small universes and few distinct sizes make ties frequent.
      std::vector<std::vector<int>> sets(static_cast<std::size_t>(m));
      for (auto& set : sets) {
        const auto size = rng.below(6);
        for (std::uint64_t j = 0; j < size; ++j) set.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(n))));
      }
      std::vector<int> target;
      for (int e = 0; e < n; ++e)
        if (rng.uniform() < 0.8) target.push_back(e);
      SCOPED_TRACE("instance " + std::to_string(instance));
      const SetCoverResult lazy = greedySetCover(sets, target, n);
      const SetCoverResult naive = naiveGreedySetCover(sets, target, n);
      ASSERT_EQ(lazy.chosen, naive.chosen);
      ASSERT_EQ(lazy.gains, naive.gains);
      ASSERT_EQ(lazy.uncovered, naive.uncovered);
      lazyEvaluations += lazy.gainEvaluations;
      naiveEvaluations += naive.gainEvaluations;
      // The cover is a cover: chosen sets ∪ uncovered ⊇ target, and every gain was positive.
      std::set<int> covered(lazy.uncovered.begin(), lazy.uncovered.end());
      for (const int i : lazy.chosen) covered.insert(sets[static_cast<std::size_t>(i)].begin(), sets[static_cast<std::size_t>(i)].end());
      for (const int e : target) EXPECT_TRUE(covered.count(e)) << "element " << e;
      for (const int g : lazy.gains) EXPECT_GT(g, 0);
    }
    EXPECT_LT(lazyEvaluations, naiveEvaluations);
  }
}

TEST(SetCover, RejectsElementsOutsideTheUniverse) {
  EXPECT_THROW((void)greedySetCover({{0, 3}}, {0}, 3), std::invalid_argument);
  EXPECT_THROW((void)greedySetCover({{0}}, {-1}, 3), std::invalid_argument);
  EXPECT_THROW((void)naiveGreedySetCover({{0}}, {0}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
