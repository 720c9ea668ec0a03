// GridWorld: layout rules, MDP structure, solver agreement on the paper's 50 layouts, determinism.
#include "FamilyChecks.hpp"
#include "TestSeed.hpp"

#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/GridWorld.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(GridWorld, PaperFamilyHasFiftyLayoutsWithOneTerminalAndOneHotFeatures) {
  const EnvironmentFamily family = makeGridWorldFamily(GridWorldParams{}, 1337);
  ASSERT_EQ(family.size(), 50U);
  EXPECT_NEAR(family.trueReward.norm(), 1.0, 1e-12);
  EXPECT_EQ(family.trueReward.size(), 4);
  for (std::size_t i = 0; i < family.size(); ++i) {
    const Mdp& mdp = family.mdps[i];
    EXPECT_EQ(mdp.numStates(), 36);
    EXPECT_EQ(mdp.numActions(), 4);
    EXPECT_EQ(mdp.gamma(), 0.99);
    ASSERT_EQ(mdp.terminals().size(), 1U);
    EXPECT_EQ(family.layouts[i].count(Cell::Goal), 1);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      EXPECT_EQ(mdp.features().row(s).sum(), 1.0);
      const int color = family.layouts[i].colorAt(mdp.label(s).x, mdp.label(s).y);
      EXPECT_EQ(mdp.features()(s, color), 1.0);
    }
  }
}

TEST(GridWorld, MovesAreDeterministicAndBoundaryBumpsStayInPlace) {
  const EnvironmentFamily family = makeGridWorldFamily(GridWorldParams{}, 7);
  const Mdp& mdp = family.mdps[0];
  // State s = 6y + x (no walls). Corner (0, 0): UP and LEFT stay, DOWN → (0, 1), RIGHT → (1, 0).
  const StateId corner = 0;
  if (mdp.isTerminal(corner)) GTEST_SKIP() << "terminal in the corner for this seed";
  EXPECT_EQ(mdp.transitions(corner, kUp)[0].next, 0);
  EXPECT_EQ(mdp.transitions(corner, kLeft)[0].next, 0);
  EXPECT_EQ(mdp.transitions(corner, kDown)[0].next, 6);
  EXPECT_EQ(mdp.transitions(corner, kRight)[0].next, 1);
  for (StateId s = 0; s < mdp.numStates(); ++s)
    for (ActionId a = 0; a < 4; ++a) EXPECT_EQ(mdp.transitions(s, a).size(), 1U);
}

TEST(GridWorld, SlipSplitsProbabilityOverPerpendicularMoves) {
  GridWorldParams params;
  params.slip = 0.1;
  params.numLayouts = 1;
  const EnvironmentFamily family = makeGridWorldFamily(params, 3);
  const Mdp& mdp = family.mdps[0];
  // An interior non-terminal state: UP goes up w.p. 0.8, left and right w.p. 0.1 each.
  StateId s = 7;  // (1, 1)
  if (mdp.isTerminal(s)) s = 8;
  const auto successors = mdp.transitions(s, kUp);
  ASSERT_EQ(successors.size(), 3U);
  double up = 0.0;
  for (const Transition& tr : successors) {
    if (tr.next == s - 6) up = tr.probability;
    else EXPECT_NEAR(tr.probability, 0.1, 1e-15);
  }
  EXPECT_NEAR(up, 0.8, 1e-15);
  // At the corner (0, 0), LEFT bumps (0.8) and its perpendicular UP bumps too: both merge into one self-loop.
  if (!mdp.isTerminal(0)) {
    double stay = 0.0;
    for (const Transition& tr : mdp.transitions(0, kLeft))
      if (tr.next == 0) stay = tr.probability;
    EXPECT_NEAR(stay, 0.9, 1e-15);
  }
}

TEST(GridWorld, SolversAgreeOnAllFiftyLayouts) {
  for (const std::uint64_t seed : testing::testSeeds(2)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    testing::expectSolversAgree(makeGridWorldFamily(GridWorldParams{}, seed));
  }
}

TEST(GridWorld, SameSeedSameFamilyOtherSeedOtherFamily) {
  const EnvironmentFamily a = makeGridWorldFamily(GridWorldParams{}, 1337);
  const EnvironmentFamily b = makeGridWorldFamily(GridWorldParams{}, 1337);
  const EnvironmentFamily c = makeGridWorldFamily(GridWorldParams{}, 1338);
  EXPECT_EQ(a.trueReward, b.trueReward);
  EXPECT_EQ(a.mdps, b.mdps);
  EXPECT_NE(a.trueReward, c.trueReward);
  EXPECT_NE(a.layouts, c.layouts);
}

TEST(GridWorld, LayoutDoesNotDependOnHowManyLayoutsAreGenerated) {
  GridWorldParams few;
  few.numLayouts = 3;
  const EnvironmentFamily small = makeGridWorldFamily(few, 99);
  const EnvironmentFamily large = makeGridWorldFamily(GridWorldParams{}, 99);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(small.layouts[i], large.layouts[i]);
}

TEST(GridWorld, ColourSharesFollowTheDrawnProportions) {
  // Over many layouts every colour appears, and no colour takes more than the largest possible share
  // 0.8 / (0.8 + 3·0.3) ≈ 0.47 of all cells on average.
  GridWorldParams params;
  params.numLayouts = 200;
  const EnvironmentFamily family = makeGridWorldFamily(params, 5);
  std::vector<double> counts(4, 0.0);
  for (const GridLayout& layout : family.layouts)
    for (const int color : layout.colors) counts[static_cast<std::size_t>(color)] += 1.0;
  for (const double count : counts) {
    EXPECT_GT(count / (200.0 * 36.0), 0.15);
    EXPECT_LT(count / (200.0 * 36.0), 0.35);
  }
}

TEST(GridWorld, InvalidParametersThrow) {
  GridWorldParams params;
  params.size = 0;
  EXPECT_THROW((void)makeGridWorldFamily(params, 1), std::invalid_argument);
  params = {};
  params.shareMin = 0.9;
  params.shareMax = 0.5;
  EXPECT_THROW((void)makeGridWorldFamily(params, 1), std::invalid_argument);
  params = {};
  params.slip = 0.5;
  EXPECT_THROW((void)makeGridWorldFamily(params, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
