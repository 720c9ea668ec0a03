// Blocked GridWorld: walls on the blocked colours, a passable terminal, walls block moves, determinism, no layout
// spans R^d while the family does, the reduction on tiny grids, parameter errors, the registry name.
#include "FamilyChecks.hpp"
#include "TestSeed.hpp"

#include "hscot/analysis/Identifiability.hpp"
#include "hscot/env/BlockedGridWorld.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace hscot {
namespace {

int blockedGridRank(const Matrix& rows) { return static_cast<int>(Eigen::FullPivLU<Matrix>(rows).rank()); }

std::string blockedGridError(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

/// The resolve error of gridworld-blocked with `key` set to `value`.
std::string blockedGridResolveError(const std::string& key, std::int64_t value) {
  FamilySpec spec = namedFamilySpec("gridworld-blocked");
  spec.parameters.set(key, value);
  return blockedGridError([&] { resolveFamilySpec(spec); });
}

bool blockedGridContains(const std::vector<int>& colors, int color) {
  return std::find(colors.begin(), colors.end(), color) != colors.end();
}

TEST(BlockedGridWorld, SameSeedSameFamilyOtherSeedOtherFamily) {
  const EnvironmentFamily a = makeBlockedGridWorldFamily({}, 1337);
  const EnvironmentFamily b = makeBlockedGridWorldFamily({}, 1337);
  const EnvironmentFamily c = makeBlockedGridWorldFamily({}, 1338);
  EXPECT_EQ(a.trueReward, b.trueReward);
  EXPECT_EQ(a.mdps, b.mdps);
  EXPECT_EQ(a.layouts, b.layouts);
  EXPECT_NE(a.trueReward, c.trueReward);
  EXPECT_NE(a.layouts, c.layouts);

  BlockedGridWorldParams few;
  few.numLayouts = 3;
  const EnvironmentFamily small = makeBlockedGridWorldFamily(few, 1337);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(small.layouts[i], a.layouts[i]) << i;
}

TEST(BlockedGridWorld, NoBlockedColourIsOnAStateAndTheTerminalIsPassable) {
  const BlockedGridWorldParams params;
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeBlockedGridWorldFamily(params, seed);
    ASSERT_EQ(family.size(), 50U);
    EXPECT_EQ(family.trueReward.size(), 6);
    int oneBlocked = 0;
    int twoBlocked = 0;
    for (std::size_t i = 0; i < family.size(); ++i) {
      SCOPED_TRACE("layout " + std::to_string(i));
      Rng rng = Rng(seed).child("layout", {i});
      const BlockedLayout drawn = sampleBlockedLayout(params, rng);
      const GridLayout& layout = family.layouts[i];
      ASSERT_EQ(drawn.layout, layout);
      ASSERT_GE(drawn.blocked.size(), 1U);  // 36 cells: never reduced
      ASSERT_LE(drawn.blocked.size(), 2U);
      (drawn.blocked.size() == 1 ? oneBlocked : twoBlocked)++;

      const Mdp& mdp = family.mdps[i];
      EXPECT_EQ(mdp.numStates(), 36 - layout.count(Cell::Wall));
      EXPECT_EQ(layout.count(Cell::Goal), 1);
      ASSERT_EQ(mdp.terminals().size(), 1U);
      const StateLabel& terminal = mdp.label(mdp.terminals().front());
      EXPECT_EQ(layout.at(terminal.x, terminal.y), Cell::Goal);
      for (std::size_t cell = 0; cell < layout.cells.size(); ++cell)
        EXPECT_EQ(layout.cells[cell] == Cell::Wall, layout.colors[cell] == -1) << "cell " << cell;
      for (StateId s = 0; s < mdp.numStates(); ++s) {
        const StateLabel& label = mdp.label(s);
        ASSERT_NE(layout.at(label.x, label.y), Cell::Wall);
        const int color = layout.colorAt(label.x, label.y);
        EXPECT_FALSE(blockedGridContains(drawn.blocked, color)) << "state " << s;
        EXPECT_EQ(mdp.features().row(s).sum(), 1.0);
        EXPECT_EQ(mdp.features()(s, color), 1.0);
      }
      for (const int color : drawn.blocked) EXPECT_EQ(mdp.features().col(color).cwiseAbs().sum(), 0.0) << color;
    }
    EXPECT_GT(oneBlocked, 0);
    EXPECT_GT(twoBlocked, 0);
  }
}

TEST(BlockedGridWorld, MovesIntoAWallStayInPlace) {
  const EnvironmentFamily family = makeEnvironmentFamily("gridworld-blocked", 1337);
  int checked = 0;
  for (std::size_t i = 0; i < family.size(); ++i) {
    const Mdp& mdp = family.mdps[i];
    const GridLayout& layout = family.layouts[i];
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      if (mdp.isTerminal(s)) continue;
      const StateLabel& label = mdp.label(s);
      if (!layout.contains(label.x + 1, label.y) || layout.at(label.x + 1, label.y) != Cell::Wall) continue;
      const auto successors = mdp.transitions(s, kRight);
      ASSERT_EQ(successors.size(), 1U);
      EXPECT_EQ(successors[0].next, s);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(BlockedGridWorld, NoLayoutSpansRdButTheFamilyDoes) {
  for (const std::uint64_t seed : testing::testSeeds(5)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeEnvironmentFamily("gridworld-blocked", seed);
    const int d = static_cast<int>(family.trueReward.size());
    ASSERT_EQ(d, 6);
    Eigen::Index total = 0;
    for (const Mdp& mdp : family.mdps) total += mdp.numStates();
    Matrix stacked(total, d);
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < family.size(); ++i) {
      const Mdp& mdp = family.mdps[i];
      EXPECT_LE(blockedGridRank(mdp.features()), d - 1) << "layout " << i;
      EXPECT_LT(trajectoryDifferenceSpan(mdp).rank, d) << "layout " << i;
      stacked.middleRows(row, mdp.numStates()) = mdp.features();
      row += mdp.numStates();
    }
    EXPECT_EQ(blockedGridRank(stacked), d);
  }
}

TEST(BlockedGridWorld, OnATinyGridTheBlockedColoursAreReducedToLeaveTwoPassableCells) {
  // Four cells, two colours, one of them blocked: when the blocked colour covers three or four cells nothing is
  // blocked, so that the terminal and one other state remain.
  BlockedGridWorldParams params;
  params.size = 2;
  params.numColors = 2;
  params.blockedMin = 1;
  params.blockedMax = 1;
  int reduced = 0;
  for (std::uint64_t i = 0; i < 50; ++i) {
    SCOPED_TRACE("layout " + std::to_string(i));
    Rng rng = Rng(7).child("layout", {i});
    const BlockedLayout drawn = sampleBlockedLayout(params, rng);
    ASSERT_EQ(drawn.layout.count(Cell::Goal), 1);
    ASSERT_LE(drawn.blocked.size(), 1U);
    ASSERT_GE(4 - drawn.layout.count(Cell::Wall), 2);
    if (drawn.blocked.empty()) {
      ++reduced;
      EXPECT_EQ(drawn.layout.count(Cell::Wall), 0);
    } else {
      for (std::size_t cell = 0; cell < 4; ++cell)
        EXPECT_NE(drawn.layout.colors[cell], drawn.blocked.front()) << "cell " << cell;
    }
  }
  EXPECT_GT(reduced, 0);
  EXPECT_LT(reduced, 50);
  params.numLayouts = 20;
  const EnvironmentFamily family = makeBlockedGridWorldFamily(params, 7);
  for (const Mdp& mdp : family.mdps) EXPECT_GE(mdp.numStates(), 2);
}

TEST(BlockedGridWorld, SolversAgree) { testing::expectSolversAgree(makeEnvironmentFamily("gridworld-blocked", 1337)); }

TEST(BlockedGridWorld, ParameterErrorsAreOneLineNamingTheParameter) {
  const std::string tooMany = blockedGridResolveError("blocked_max", 6);
  EXPECT_EQ(tooMany, "blocked_max: 6 is not less than colors = 6 (at least one colour must stay passable)");
  const std::string crossed = blockedGridResolveError("blocked_min", 3);
  EXPECT_EQ(crossed, "blocked_min: 3 is more than blocked_max = 2");
  FamilySpec shares = namedFamilySpec("gridworld-blocked");
  shares.parameters.set("share_min", 0.9);
  shares.parameters.set("share_max", 0.5);
  const std::string shareError = blockedGridError([&] { resolveFamilySpec(shares); });
  EXPECT_EQ(shareError.rfind("share_min: ", 0), 0U) << shareError;
  FamilySpec gamma = namedFamilySpec("gridworld-blocked");
  EXPECT_EQ(blockedGridError([&] { gamma.parameters.set("gamma", 1.0); }), "gamma: 1 is out of range [0, 1)");
  for (const std::string& message : {tooMany, crossed, shareError}) EXPECT_EQ(message.find('\n'), std::string::npos);
  FamilySpec one = namedFamilySpec("gridworld-blocked");
  EXPECT_NE(blockedGridError([&] { one.parameters.set("colors", std::int64_t{1}); }).find("colors: 1 is out of range"),
            std::string::npos);
}

TEST(BlockedGridWorld, RegistryNameResolvesToTheKindAtItsDefaults) {
  const EnvironmentFamily named = makeEnvironmentFamily("gridworld-blocked", 1337);
  const EnvironmentFamily direct = makeBlockedGridWorldFamily({}, 1337, "gridworld-blocked");
  EXPECT_EQ(named.name, "gridworld-blocked");
  EXPECT_EQ(named.spec.kind, "blocked-gridworld");
  EXPECT_EQ(named.mdps, direct.mdps);
  EXPECT_EQ(named.layouts, direct.layouts);
  EXPECT_EQ(named.trueReward, direct.trueReward);
  const FamilySpec kindDefaults = namedFamilySpec("blocked-gridworld");
  EXPECT_EQ(kindDefaults.parameters, named.spec.parameters);
}

}  // namespace
}  // namespace hscot
