// The train/held-out split: sizes, disjoint sorted lists covering every environment, determinism in the seed.
#include "hscot/run/TrainTestSplit.hpp"



#include <gtest/gtest.h>

#include <algorithm>

namespace hscot {
namespace {

TEST(TrainTestSplit, PaperSplitIsFortyTrainingAndTenHeldOut) {
  const TrainTestSplit split = splitEnvironments(50, 0.2, 1337);
  ASSERT_EQ(split.training.size(), 40U);
  ASSERT_EQ(split.heldOut.size(), 10U);
  EXPECT_TRUE(std::is_sorted(split.training.begin(), split.training.end()));
  EXPECT_TRUE(std::is_sorted(split.heldOut.begin(), split.heldOut.end()));
  std::vector<int> all = split.training;
  all.insert(all.end(), split.heldOut.begin(), split.heldOut.end());
  std::sort(all.begin(), all.end());
  for (int i = 0; i < 50; ++i) EXPECT_EQ(all[static_cast<std::size_t>(i)], i);
}

TEST(TrainTestSplit, SameSeedSameSplitOtherSeedOtherSplit) {
  EXPECT_EQ(splitEnvironments(50, 0.2, 7).heldOut, splitEnvironments(50, 0.2, 7).heldOut);
  EXPECT_NE(splitEnvironments(50, 0.2, 7).heldOut, splitEnvironments(50, 0.2, 8).heldOut);
}

TEST(TrainTestSplit, RoundsDownWithoutFloatingPointSurprises) {
  EXPECT_EQ(splitEnvironments(10, 0.3, 1).training.size(), 7U);
  EXPECT_EQ(splitEnvironments(3, 0.0, 1).training.size(), 3U);
  EXPECT_EQ(splitEnvironments(3, 0.5, 1).training.size(), 1U);
}

TEST(TrainTestSplit, BadFractionsThrow) {
  EXPECT_THROW((void)splitEnvironments(50, 1.0, 1), std::invalid_argument);
  EXPECT_THROW((void)splitEnvironments(50, -0.1, 1), std::invalid_argument);
  EXPECT_THROW((void)splitEnvironments(2, 0.9, 1), std::invalid_argument);
  EXPECT_THROW((void)splitEnvironments(0, 0.2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
