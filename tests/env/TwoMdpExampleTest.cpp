// The paper's two-MDP example: optimal actions, Q values and successor features against the authors' stored
// outputs (docs/reference-behaviour.md §13.2).
#include "hscot/env/FourMoveGrid.hpp"

#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/mdp/SuccessorFeatures.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

using Actions = std::vector<ActionId>;

TEST(TwoMdpExample, Mdp1OptimalActionsAndSuccessorFeaturesMatchThePaper) {
  const EnvironmentFamily family = makeTwoMdpExample();
  const Mdp& mdp = family.mdps[0];
  ASSERT_EQ(mdp.numStates(), 6);
  ASSERT_EQ(mdp.terminals(), std::vector<StateId>{2});
  const ValueIterationResult vi = solveValueIteration(mdp, family.trueReward);
  EXPECT_EQ(vi.optimalActions[0], Actions{kDown});
  EXPECT_EQ(vi.optimalActions[1], Actions{kRight});
  EXPECT_EQ(vi.optimalActions[3], Actions{kRight});
  EXPECT_EQ(vi.optimalActions[4], Actions{kRight});
  EXPECT_EQ(vi.optimalActions[5], Actions{kUp});

  const double q0[4] = {-1.1887, -0.9557, -1.1887, -1.2103};
  const double q1[4] = {-1.2103, -0.7204, -1.1887, -0.2425};
  const double q5[4] = {-0.2425, -0.4826, -0.7204, -0.4826};
  for (ActionId a = 0; a < 4; ++a) {
    EXPECT_NEAR(vi.q(0, a), q0[a], 1e-4);
    EXPECT_NEAR(vi.q(1, a), q1[a], 1e-4);
    EXPECT_NEAR(vi.q(5, a), q5[a], 1e-4);
  }

  const SuccessorFeatures psi = computeOptimalSuccessorFeatures(mdp, vi);
  EXPECT_NEAR(psi.at(0, kUp)(0), 0.0, 1e-12);
  EXPECT_NEAR(psi.at(0, kUp)(1), 4.90099501, 1e-8);  // 1 + .99 + .99² + .99³ + .99⁴
  EXPECT_NEAR(psi.at(0, kDown)(0), 0.0, 1e-12);
  EXPECT_NEAR(psi.at(0, kDown)(1), 3.940399, 1e-8);  // 1 + .99 + .99² + .99³
  EXPECT_NEAR(psi.at(0, kRight)(0), 1.0, 1e-12);
  EXPECT_NEAR(psi.at(0, kRight)(1), 0.99, 1e-12);
  EXPECT_NEAR(psi.at(1, kRight)(0), 0.0, 1e-12);
  EXPECT_NEAR(psi.at(1, kRight)(1), 1.0, 1e-12);
}

TEST(TwoMdpExample, Mdp2OptimalActionsMatchThePaperIncludingTies) {
  const EnvironmentFamily family = makeTwoMdpExample();
  const Mdp& mdp = family.mdps[1];
  ASSERT_EQ(mdp.terminals(), std::vector<StateId>{0});
  const ValueIterationResult vi = solveValueIteration(mdp, family.trueReward);
  EXPECT_EQ(vi.optimalActions[1], Actions{kLeft});
  EXPECT_EQ(vi.optimalActions[2], Actions{kLeft});
  EXPECT_EQ(vi.optimalActions[3], Actions{kUp});
  EXPECT_EQ(vi.optimalActions[4], (Actions{kUp, kLeft}));
  EXPECT_EQ(vi.optimalActions[5], (Actions{kUp, kLeft}));
}

TEST(TwoMdpExample, TrueRewardIsUnitNormAndRedCostsFourTimesBlue) {
  const EnvironmentFamily family = makeTwoMdpExample();
  EXPECT_NEAR(family.trueReward.norm(), 1.0, 1e-7);
  EXPECT_NEAR(family.trueReward(0) / family.trueReward(1), 4.0, 1e-6);
}

}  // namespace
}  // namespace hscot
