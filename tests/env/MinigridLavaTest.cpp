// Minigrid LavaGap / LavaCrossing: the layout rules of Minigrid 3.1.0 as invariants, and the (x, y, dir) MDP.
#include "FamilyChecks.hpp"
#include "TestSeed.hpp"

#include "hscot/env/MinigridLava.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <set>
#include <tuple>

namespace hscot {
namespace {

/// Cells reachable from the agent's start through floor (lava and walls block; the goal counts as reachable).
bool goalReachable(const GridLayout& layout) {
  std::vector<bool> seen(layout.cells.size(), false);
  std::deque<std::pair<int, int>> queue{{1, 1}};
  seen[static_cast<std::size_t>(layout.index(1, 1))] = true;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    if (layout.at(x, y) == Cell::Goal) return true;
    for (int dir = 0; dir < 4; ++dir) {
      const int nx = x + kDirectionDx[dir];
      const int ny = y + kDirectionDy[dir];
      if (!layout.contains(nx, ny)) continue;
      const Cell cell = layout.at(nx, ny);
      const auto index = static_cast<std::size_t>(layout.index(nx, ny));
      if (seen[index] || cell == Cell::Wall || cell == Cell::Lava) continue;
      seen[index] = true;
      queue.emplace_back(nx, ny);
    }
  }
  return false;
}

void expectCommonRoom(const GridLayout& layout, int size) {
  ASSERT_EQ(layout.width, size);
  ASSERT_EQ(layout.height, size);
  for (int i = 0; i < size; ++i) {
    EXPECT_EQ(layout.at(i, 0), Cell::Wall);
    EXPECT_EQ(layout.at(i, size - 1), Cell::Wall);
    EXPECT_EQ(layout.at(0, i), Cell::Wall);
    EXPECT_EQ(layout.at(size - 1, i), Cell::Wall);
  }
  ASSERT_TRUE(layout.agent.has_value());
  EXPECT_EQ(*layout.agent, (AgentPose{1, 1, 0}));
  EXPECT_EQ(layout.at(size - 2, size - 2), Cell::Goal);
  EXPECT_EQ(layout.count(Cell::Goal), 1);
  EXPECT_TRUE(goalReachable(layout));
}

TEST(LavaGap, OneLavaColumnWithExactlyOneGap) {
  for (const int size : {5, 6, 7}) {
    for (const std::uint64_t seed : testing::testSeeds(40)) {
      SCOPED_TRACE(testing::seedTrace(seed) + " size " + std::to_string(size));
      Rng rng(seed);
      const GridLayout layout = sampleLavaGapLayout(size, rng);
      expectCommonRoom(layout, size);
      int lavaColumn = -1;
      for (int x = 0; x < size; ++x)
        for (int y = 0; y < size; ++y)
          if (layout.at(x, y) == Cell::Lava) {
            if (lavaColumn < 0) lavaColumn = x;
            EXPECT_EQ(x, lavaColumn) << "lava in two columns";
          }
      ASSERT_GE(lavaColumn, 2);
      ASSERT_LE(lavaColumn, size - 3);
      int gaps = 0;
      for (int y = 1; y <= size - 2; ++y) gaps += layout.at(lavaColumn, y) == Cell::Lava ? 0 : 1;
      EXPECT_EQ(gaps, 1);
      EXPECT_EQ(layout.count(Cell::Lava), size - 3);
    }
  }
}

TEST(LavaGap, EveryAllowedGapPositionOccurs) {
  // S7: gap_x ∈ {2, 3, 4}, gap_y ∈ {1..5}: all 15 combinations appear over enough draws.
  std::set<std::pair<int, int>> seen;
  Rng rng(2024);
  for (int draw = 0; draw < 2000; ++draw) {
    const GridLayout layout = sampleLavaGapLayout(7, rng);
    for (int x = 2; x <= 4; ++x)
      if (layout.at(x, 1) == Cell::Lava || layout.at(x, 2) == Cell::Lava)
        for (int y = 1; y <= 5; ++y)
          if (layout.at(x, y) == Cell::Floor) seen.insert({x, y});
  }
  EXPECT_EQ(seen.size(), 15U);
}

TEST(LavaCrossing, RiversOnEvenLinesWithOneOpeningEachNeverAtAnIntersection) {
  const std::pair<int, int> configs[] = {{9, 1}, {9, 2}, {9, 3}, {11, 5}};
  for (const auto& [size, crossings] : configs) {
    for (const std::uint64_t seed : testing::testSeeds(40)) {
      SCOPED_TRACE(testing::seedTrace(seed) + " S" + std::to_string(size) + "N" + std::to_string(crossings));
      Rng rng(seed);
      const GridLayout layout = sampleLavaCrossingLayout(size, crossings, rng);
      expectCommonRoom(layout, size);
      // A river is a full interior line with at most one non-lava cell; find them.
      std::vector<int> riverColumns;
      std::vector<int> riverRows;
      for (int i = 1; i <= size - 2; ++i) {
        int lavaInColumn = 0;
        int lavaInRow = 0;
        for (int k = 1; k <= size - 2; ++k) {
          lavaInColumn += layout.at(i, k) == Cell::Lava;
          lavaInRow += layout.at(k, i) == Cell::Lava;
        }
        if (lavaInColumn >= size - 3) riverColumns.push_back(i);
        if (lavaInRow >= size - 3) riverRows.push_back(i);
      }
      EXPECT_EQ(static_cast<int>(riverColumns.size() + riverRows.size()), crossings);
      auto isRiverColumn = [&](int x) { return std::find(riverColumns.begin(), riverColumns.end(), x) != riverColumns.end(); };
      auto isRiverRow = [&](int y) { return std::find(riverRows.begin(), riverRows.end(), y) != riverRows.end(); };
      for (const int x : riverColumns) {
        EXPECT_EQ(x % 2, 0);
        int openings = 0;
        for (int y = 1; y <= size - 2; ++y)
          if (layout.at(x, y) != Cell::Lava) {
            ++openings;
            EXPECT_FALSE(isRiverRow(y)) << "opening at an intersection (" << x << ", " << y << ")";
          }
        EXPECT_EQ(openings, 1) << "column " << x;
      }
      for (const int y : riverRows) {
        EXPECT_EQ(y % 2, 0);
        int openings = 0;
        for (int x = 1; x <= size - 2; ++x)
          if (layout.at(x, y) != Cell::Lava) {
            ++openings;
            EXPECT_FALSE(isRiverColumn(x)) << "opening at an intersection (" << x << ", " << y << ")";
          }
        EXPECT_EQ(openings, 1) << "row " << y;
      }
      // No lava outside the rivers.
      for (int y = 1; y <= size - 2; ++y)
        for (int x = 1; x <= size - 2; ++x)
          if (layout.at(x, y) == Cell::Lava) {
            EXPECT_TRUE(isRiverColumn(x) || isRiverRow(y)) << "stray lava at (" << x << ", " << y << ")";
          }
    }
  }
}

TEST(MinigridLavaMdp, StatesAreCellsTimesDirectionsWithTurnsAndForward) {
  MinigridLavaParams params;
  params.size = 6;
  Rng rng(5);
  const GridLayout layout = sampleLavaGapLayout(6, rng);
  const Mdp mdp = buildMinigridLavaMdp(layout, params);
  EXPECT_EQ(mdp.numStates(), 4 * 16);
  EXPECT_EQ(mdp.numActions(), 3);
  EXPECT_EQ(static_cast<int>(mdp.terminals().size()), 4 * (layout.count(Cell::Lava) + 1));
  const StateId start = minigridStateOf(mdp, 1, 1, 0);
  EXPECT_EQ(mdp.startDistribution()(start), 1.0);
  EXPECT_EQ(mdp.transitions(start, 0)[0].next, minigridStateOf(mdp, 1, 1, 3));  // left: right → up
  EXPECT_EQ(mdp.transitions(start, 1)[0].next, minigridStateOf(mdp, 1, 1, 1));  // right: right → down
  EXPECT_EQ(mdp.transitions(start, 2)[0].next, minigridStateOf(mdp, 2, 1, 0));  // forward
  const StateId facingWall = minigridStateOf(mdp, 1, 1, 3);
  EXPECT_EQ(mdp.transitions(facingWall, 2)[0].next, facingWall);  // walls block
  EXPECT_EQ(minigridStateOf(mdp, 0, 0, 0), -1);
}

TEST(MinigridLavaMdp, NoOpsAreSelfLoopsAndLavaCanBePassable) {
  MinigridLavaParams params;
  params.includeNoOps = true;
  params.lavaIsTerminal = false;
  Rng rng(8);
  const GridLayout layout = sampleLavaGapLayout(5, rng);
  const Mdp mdp = buildMinigridLavaMdp(layout, params);
  EXPECT_EQ(mdp.numActions(), 7);
  EXPECT_EQ(mdp.terminals().size(), 4U);  // the goal's four directions only
  for (StateId s = 0; s < mdp.numStates(); ++s)
    for (ActionId a = 3; a < 7; ++a) EXPECT_EQ(mdp.transitions(s, a)[0].next, s);
}

TEST(MinigridLavaMdp, SolversAgreeOnEveryRegisteredConfiguration) {
  for (const auto& [kind, size, crossings] :
       std::vector<std::tuple<MinigridLavaKind, int, int>>{{MinigridLavaKind::LavaGap, 7, 0},
                                                           {MinigridLavaKind::LavaCrossing, 9, 3},
                                                           {MinigridLavaKind::LavaCrossing, 11, 5}}) {
    MinigridLavaParams params;
    params.kind = kind;
    params.size = size;
    params.numCrossings = crossings;
    params.numLayouts = 10;
    testing::expectSolversAgree(makeMinigridLavaFamily(params, 1337, "test"));
  }
}

TEST(MinigridLavaMdp, InvalidSizesThrow) {
  Rng rng(1);
  EXPECT_THROW((void)sampleLavaGapLayout(4, rng), std::invalid_argument);
  EXPECT_THROW((void)sampleLavaCrossingLayout(10, 1, rng), std::invalid_argument);
  EXPECT_THROW((void)sampleLavaCrossingLayout(9, 7, rng), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
