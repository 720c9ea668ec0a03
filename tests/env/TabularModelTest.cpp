// Gymnasium-style tabular models P[s][a] = [(p, s', r, done), ...]: a slippery 2×2 FrozenLake written out by hand in
// Gymnasium's shape, merged duplicates, terminals from done, rewards checked against w·φ(s').
#include "hscot/env/TabularModel.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

// FrozenLake "SF/HG", slippery: each action moves in its direction or either perpendicular one with probability 1/3
// each (staying at the border); actions 0 left, 1 down, 2 right, 3 up; H (2) and G (3) end the episode.
TabularModel frozenLake2x2() {
  const int dx[4] = {-1, 0, 1, 0};
  const int dy[4] = {0, 1, 0, -1};
  TabularModel P(4, std::vector<std::vector<TabularOutcome>>(4));
  for (int s = 0; s < 4; ++s)
    for (int a = 0; a < 4; ++a) {
      if (s == 2 || s == 3) {
        P[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)] = {{1.0, s, 0.0, true}};
        continue;
      }
      for (const int b : {(a + 3) % 4, a, (a + 1) % 4}) {
        const int x = std::clamp(s % 2 + dx[b], 0, 1);
        const int y = std::clamp(s / 2 + dy[b], 0, 1);
        const int next = 2 * y + x;
        P[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].push_back(
            {1.0 / 3.0, next, next == 3 ? 1.0 : 0.0, next >= 2});
      }
    }
  return P;
}

Matrix goalFeature() {
  Matrix phi = Matrix::Zero(4, 2);
  phi(3, 0) = 1.0;  // goal
  phi(2, 1) = 1.0;  // hole
  return phi;
}

TEST(TabularModel, FrozenLakeBecomesAnMdp) {
  TabularMdpOptions options;
  options.gamma = 0.9;
  options.rewardWeights = Vector::Unit(2, 0);  // the listed rewards are 1 on entering G: w = (1, 0)
  const Mdp mdp = mdpFromTabularModel(frozenLake2x2(), goalFeature(), options);
  EXPECT_EQ(mdp.numStates(), 4);
  EXPECT_EQ(mdp.numActions(), 4);
  EXPECT_EQ(mdp.terminals(), (std::vector<StateId>{2, 3}));
  // State 0, action 0 (left): left and up stay in 0 (merged to 2/3), down enters the hole.
  const auto left = mdp.transitions(0, 0);
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].next, 0);
  EXPECT_NEAR(left[0].probability, 2.0 / 3.0, 1e-15);
  EXPECT_EQ(left[1].next, 2);
  const ValueIterationResult solution = solveValueIteration(mdp, Vector::Unit(2, 0));
  EXPECT_GT(solution.values(1), solution.values(0));  // state 1 is next to the goal
}

TEST(TabularModel, ErrorsNameTheOutcome) {
  const auto errorOf = [](TabularModel P, TabularMdpOptions options = {}) {
    try {
      (void)mdpFromTabularModel(P, goalFeature(), options);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  TabularModel short_ = frozenLake2x2();
  short_[1][2][0].probability = 0.1;
  EXPECT_NE(errorOf(short_).find("P[1][2]: probabilities sum to 0.766"), std::string::npos) << errorOf(short_);
  TabularModel far = frozenLake2x2();
  far[0][1][1].next = 9;
  EXPECT_NE(errorOf(far).find("P[0][1][1]: next state 9 is out of range [0, 4)"), std::string::npos);
  TabularMdpOptions wrongReward;
  wrongReward.rewardWeights = Vector::Unit(2, 1);
  EXPECT_NE(errorOf(frozenLake2x2(), wrongReward).find("differs from w·φ"), std::string::npos);
  TabularModel mixed = frozenLake2x2();
  mixed[0][1][1].done = false;  // enters the hole without ending the episode
  EXPECT_NE(errorOf(mixed).find("enters state 2 with done = "), std::string::npos) << errorOf(mixed);
  EXPECT_NE(errorOf(mixed).find("but other outcomes enter it with done = "), std::string::npos) << errorOf(mixed);
  TabularModel ragged = frozenLake2x2();
  ragged[1].pop_back();
  EXPECT_NE(errorOf(ragged).find("P[1]: 3 actions, expected 4"), std::string::npos);
}

}  // namespace
}  // namespace hscot
