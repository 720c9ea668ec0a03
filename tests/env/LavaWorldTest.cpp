// LavaWorld (the paper's LavaMiniGrid): layout rules of both generators, features, walls, solver agreement.
#include "FamilyChecks.hpp"
#include "TestSeed.hpp"

#include "hscot/env/LavaFeatures.hpp"
#include "hscot/env/LavaWorld.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

namespace hscot {
namespace {

std::pair<int, int> goalOf(const GridLayout& layout) {
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x)
      if (layout.at(x, y) == Cell::Goal) return {x, y};
  return {-1, -1};
}

TEST(LavaWorld, TrueRewardIsThePapersNormalisedVector) {
  const Vector w = lavaTrueReward();
  EXPECT_NEAR(w(0), -0.12038367, 1e-8);
  EXPECT_NEAR(w(1), -0.96306938, 1e-8);
  EXPECT_NEAR(w(2), -0.24076734, 1e-8);
  EXPECT_NEAR(w(3), -0.00601918, 1e-8);
}

TEST(LavaWorld, WalledBoardHas36StatesOpenBoardHas64) {
  LavaWorldParams params;
  const EnvironmentFamily walled = makeLavaWorldFamily(params, 1337);
  params.walls = false;
  const EnvironmentFamily open = makeLavaWorldFamily(params, 1337);
  ASSERT_EQ(walled.size(), 50U);
  ASSERT_EQ(open.size(), 50U);
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(walled.mdps[i].numStates(), 36);
    EXPECT_EQ(open.mdps[i].numStates(), 64);
    EXPECT_EQ(walled.mdps[i].terminals().size(), 1U);  // the goal only: lava is passable
    EXPECT_EQ(open.mdps[i].terminals().size(), 1U);
    EXPECT_EQ(walled.layouts[i].count(Cell::Wall), 28);
    EXPECT_EQ(open.layouts[i].count(Cell::Wall), 0);
  }
}

TEST(LavaWorld, LavaWallLayoutsAreOneInteriorLineWithOneOrTwoHoles) {
  for (const std::uint64_t seed : testing::testSeeds(4)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeLavaWorldFamily(LavaWorldParams{}, seed);
    for (std::size_t i = 0; i < 25; ++i) {
      const GridLayout& layout = family.layouts[i];
      const int lava = layout.count(Cell::Lava);
      EXPECT_TRUE(lava == 4 || lava == 5) << "layout " << i << " has " << lava << " lava cells";
      // All lava on one interior row or one interior column.
      std::set<int> rows;
      std::set<int> cols;
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          if (layout.at(x, y) == Cell::Lava) {
            EXPECT_TRUE(x >= 1 && x <= 6 && y >= 1 && y <= 6);
            rows.insert(y);
            cols.insert(x);
          }
      EXPECT_TRUE(rows.size() == 1 || cols.size() == 1) << "layout " << i;
      const auto [gx, gy] = goalOf(layout);
      EXPECT_EQ(gx, 6);
      EXPECT_TRUE(gy >= 1 && gy <= 6);
    }
  }
}

TEST(LavaWorld, RandomLavaLayoutsHaveElevenLavaCellsAndSpareTheStartCorner) {
  for (const std::uint64_t seed : testing::testSeeds(4)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeLavaWorldFamily(LavaWorldParams{}, seed);
    for (std::size_t i = 25; i < 50; ++i) {
      const GridLayout& layout = family.layouts[i];
      EXPECT_EQ(layout.count(Cell::Lava), 11);  // ⌊35 / 3⌋
      EXPECT_EQ(layout.at(1, 1), Cell::Floor);
      const auto [gx, gy] = goalOf(layout);
      EXPECT_FALSE(gx == 1 && gy == 1);
      EXPECT_TRUE(gx >= 1 && gx <= 6 && gy >= 1 && gy <= 6);
    }
  }
}

TEST(LavaWorld, FeaturesAreDistanceOnLavaAdjacentLavaAndStep) {
  LavaWorldParams params;
  params.walls = false;
  const EnvironmentFamily family = makeLavaWorldFamily(params, 11);
  for (std::size_t i = 0; i < family.size(); ++i) {
    const GridLayout& layout = family.layouts[i];
    const Mdp& mdp = family.mdps[i];
    const auto [gx, gy] = goalOf(layout);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      const int x = mdp.label(s).x;
      const int y = mdp.label(s).y;
      int adjacent = 0;
      for (int dir = 0; dir < 4; ++dir) {
        const int nx = x + kDirectionDx[dir];
        const int ny = y + kDirectionDy[dir];
        if (layout.contains(nx, ny) && layout.at(nx, ny) == Cell::Lava) ++adjacent;
      }
      EXPECT_EQ(mdp.features()(s, 0), std::abs(x - gx) + std::abs(y - gy));
      EXPECT_EQ(mdp.features()(s, 1), layout.at(x, y) == Cell::Lava ? 1.0 : 0.0);
      EXPECT_EQ(mdp.features()(s, 2), adjacent);
      EXPECT_EQ(mdp.features()(s, 3), 1.0);
    }
    // The open board's corner (0, 0) is a state; the authors' env 0 had φ((0,0)) = [12, 0, 0, 1] for goal (6, 6).
    if (gx == 6 && gy == 6) {
      EXPECT_EQ(mdp.features()(0, 0), 12.0);
    }
  }
}

TEST(LavaWorld, EveryRewardIsNegativeSoTheGoalIsReachedQuickly) {
  const EnvironmentFamily family = makeLavaWorldFamily(LavaWorldParams{}, 1337);
  for (const Mdp& mdp : family.mdps) EXPECT_LT(mdp.stateRewards(family.trueReward).maxCoeff(), 0.0);
}

TEST(LavaWorld, SolversAgreeOnAllFiftyLayoutsWalledAndOpen) {
  LavaWorldParams params;
  testing::expectSolversAgree(makeLavaWorldFamily(params, 1337));
  params.walls = false;
  testing::expectSolversAgree(makeLavaWorldFamily(params, 1337));
}

TEST(LavaWorld, LargeBoardSolvesAndAgrees) {
  LavaWorldParams params;
  params.size = 24;
  params.numLayouts = 2;
  const EnvironmentFamily family = makeLavaWorldFamily(params, 4);
  EXPECT_EQ(family.mdps[0].numStates(), 22 * 22);
  testing::expectSolversAgree(family);
}

}  // namespace
}  // namespace hscot
