// Rollouts: valid trajectories of the MDP, the stopping rule, determinism per stream, and the sampling
// distributions of actions and successors (binomial bounds).
#include "FeedbackFixtures.hpp"
#include "TestSeed.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/feedback/Rollout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

void expectWellFormed(const Mdp& mdp, const Trajectory& tau, StateId start, int horizon) {
  EXPECT_NO_THROW(tau.validate(mdp));
  EXPECT_EQ(tau.start(), start);
  EXPECT_LE(tau.length(), horizon);
  // It stops on entering a terminal, and only then before the horizon.
  if (tau.endedInTerminal()) {
    EXPECT_TRUE(mdp.isTerminal(tau.last()));
  } else {
    EXPECT_EQ(tau.length(), horizon);
  }
}

TEST(Rollout, RandomRolloutsAreValidAndStopAtTerminalsOrTheHorizon) {
  const auto& fixture = testing::registryFixture("gridworld");
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    int ended = 0;
    for (std::size_t k = 0; k < 10; ++k) {
      const Mdp& mdp = fixture.family.mdps[k];
      for (StateId s = 0; s < mdp.numStates(); ++s) {
        const Trajectory tau = randomRollout(mdp, s, 40, rng);
        expectWellFormed(mdp, tau, s, 40);
        ended += tau.endedInTerminal() ? 1 : 0;
        if (mdp.isTerminal(s)) {
          EXPECT_EQ(tau.length(), 0);
        }
      }
    }
    EXPECT_GT(ended, 10);  // some rollouts do reach the terminal, so the early stop is exercised
  }
}

TEST(Rollout, OptimalRolloutsTakeOnlyOptimalActions) {
  const auto& fixture = testing::registryFixture("lavaworld");
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    for (std::size_t k = 0; k < fixture.family.size(); k += 7) {
      const Mdp& mdp = fixture.family.mdps[k];
      const ValueIterationResult& vi = fixture.solved[k].optimal;
      const auto start = static_cast<StateId>(rng.below(static_cast<std::uint64_t>(mdp.numStates())));
      const Trajectory tau = optimalRollout(mdp, vi, start, 80, rng);
      expectWellFormed(mdp, tau, start, 80);
      for (int t = 0; t < tau.length(); ++t) {
        const auto& optimal = vi.optimalActions[static_cast<std::size_t>(tau.states()[static_cast<std::size_t>(t)])];
        EXPECT_NE(std::find(optimal.begin(), optimal.end(), tau.actions()[static_cast<std::size_t>(t)]), optimal.end());
      }
    }
  }
}

TEST(Rollout, DeterministicPerStream) {
  const Mdp& mdp = testing::registryFixture("gridworld").family.mdps[3];
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng a = Rng(seed).child("rollout", {1});
    Rng b = Rng(seed).child("rollout", {1});
    Rng c = Rng(seed).child("rollout", {2});
    std::vector<Trajectory> fromA, fromB, fromC;
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      fromA.push_back(randomRollout(mdp, s, 100, a));
      fromB.push_back(randomRollout(mdp, s, 100, b));
      fromC.push_back(randomRollout(mdp, s, 100, c));
    }
    EXPECT_EQ(fromA, fromB);
    EXPECT_NE(fromA, fromC);              // another stream, other walks (36 of them: never all equal by chance)
    EXPECT_EQ(a.nextU64(), b.nextU64());  // and the streams advanced alike
  }
}

TEST(Rollout, RejectsBadArguments) {
  const Mdp& mdp = testing::registryFixture("gridworld").family.mdps[0];
  Rng rng(1);
  EXPECT_THROW((void)randomRollout(mdp, -1, 5, rng), std::invalid_argument);
  EXPECT_THROW((void)randomRollout(mdp, mdp.numStates(), 5, rng), std::invalid_argument);
  EXPECT_THROW((void)randomRollout(mdp, 0, -1, rng), std::invalid_argument);
  EXPECT_EQ(randomRollout(mdp, 0, 0, rng).length(), 0);
  EXPECT_THROW((void)policyRollout(mdp, 0, 3, rng, [](StateId, Rng&) { return ActionId{4}; }), std::invalid_argument);
  ValueIterationResult wrong;
  EXPECT_THROW((void)optimalRollout(mdp, wrong, 0, 3, rng), std::invalid_argument);
}

TEST(Rollout, ActionsAndSuccessorsFollowTheirDistributions) {
  // A slippery GridWorld: from an interior cell, UP goes up with 1 − 2·0.2 and left/right with 0.2 each.
  GridWorldParams params;
  params.slip = 0.2;
  params.numLayouts = 1;
  const Mdp mdp = makeGridWorldFamily(params, 7).mdps[0];
  StateId interior = -1;
  for (StateId s = 0; s < mdp.numStates() && interior < 0; ++s)
    if (!mdp.isTerminal(s) && mdp.transitions(s, kUp).size() == 3) interior = s;
  ASSERT_GE(interior, 0);
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    constexpr int kDraws = 20'000;
    std::vector<int> successorCount(static_cast<std::size_t>(mdp.numStates()), 0);
    std::vector<int> actionCount(4, 0);
    for (int i = 0; i < kDraws; ++i) {
      ++successorCount[static_cast<std::size_t>(sampleSuccessor(mdp, interior, kUp, rng))];
      ++actionCount[static_cast<std::size_t>(sampleUniformAction(mdp, rng))];
    }
    for (const Transition& tr : mdp.transitions(interior, kUp)) {
      const double sd = std::sqrt(kDraws * tr.probability * (1.0 - tr.probability));
      EXPECT_NEAR(successorCount[static_cast<std::size_t>(tr.next)], kDraws * tr.probability, 4.0 * sd + 1.0);
    }
    for (const int count : actionCount) EXPECT_NEAR(count, kDraws / 4.0, 4.0 * std::sqrt(kDraws * 0.25 * 0.75) + 1.0);
  }
}

}  // namespace
}  // namespace hscot
