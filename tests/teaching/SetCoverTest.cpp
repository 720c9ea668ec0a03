// Greedy set cover: the lazy evaluation picks exactly the naive greedy's sequence; ties go to the lowest index;
// uncoverable elements are reported.
#include "hscot/teaching/SetCover.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"

#include <gtest/gtest.h>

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
