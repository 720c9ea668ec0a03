// The Minigrid task under the Minigrid Lava families' default w*: from the start, every greedy policy of w* reaches
// the goal and never enters lava, in 400 generated layouts of every named configuration.
#include "hscot/env/MinigridLava.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hscot {
namespace {

constexpr int kLayoutsPerConfiguration = 400;

enum class Mark : char { New, Open, Done };

/// The optimal actions under w, proved optimal by policy iteration's stopping rule. LavaCrossing rooms that only lava
/// can reach have loop-optimal states, on which value iteration converges geometrically (thousands of sweeps); so a
/// few hundred sweeps propose a greedy policy π, exact policy evaluation gives V^π and Q^π, and
/// max_a Q^π(s, a) ≤ V^π(s) at every state proves π optimal. The tied optimal actions are read off Q^π with value
/// iteration's tie tolerance. Full value iteration when the check fails.
std::vector<std::vector<ActionId>> optimalActions(const Mdp& mdp, const Vector& w) {
  ValueIterationOptions proposal;
  proposal.maxIterations = 300;
  const Policy policy = Policy::greedy(mdp, solveValueIteration(mdp, w, proposal));
  const PolicyEvaluationResult exact = evaluatePolicy(mdp, policy, w);
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (exact.q.row(s).maxCoeff() > exact.values(s) + 1e-12) return solveValueIteration(mdp, w).optimalActions;
  return optimalActionsFromQ(mdp, exact.q, ValueIterationOptions{}.tieTolerance);
}

/// Follows every tied optimal action from s (the MDPs are deterministic). Returns "" when every such path ends in a
/// goal state, else what went wrong.
std::string greedyPathsReachGoal(const Mdp& mdp, const std::vector<std::vector<ActionId>>& optimal,
                                 const GridLayout& layout, StateId s, std::vector<Mark>& marks) {
  const StateLabel& at = mdp.label(s);
  if (mdp.isTerminal(s))
    return layout.at(at.x, at.y) == Cell::Goal ? "" : "enters lava at (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ")";
  if (marks[static_cast<std::size_t>(s)] == Mark::Open) return "loops forever";
  if (marks[static_cast<std::size_t>(s)] == Mark::Done) return "";
  marks[static_cast<std::size_t>(s)] = Mark::Open;
  for (const ActionId a : optimal[static_cast<std::size_t>(s)]) {
    const StateId next = mdp.transitions(s, a).front().next;
    if (std::string problem = greedyPathsReachGoal(mdp, optimal, layout, next, marks); !problem.empty()) return problem;
  }
  marks[static_cast<std::size_t>(s)] = Mark::Done;
  return "";
}

/// greedyPathsReachGoal from the MDP's start state under w.
std::string greedyPathsFromStart(const Mdp& mdp, const Vector& w, const GridLayout& layout) {
  StateId start = 0;
  while (mdp.startDistribution()(start) == 0.0) ++start;
  std::vector<Mark> marks(static_cast<std::size_t>(mdp.numStates()), Mark::New);
  return greedyPathsReachGoal(mdp, optimalActions(mdp, w), layout, start, marks);
}

TEST(MinigridTask, TheProvedOptimalActionsAreValueIterations) {
  const EnvironmentFamily family = makeEnvironmentFamily("lavacrossing-s9n3", 7);
  for (std::size_t k = 0; k < 10; ++k)
    EXPECT_EQ(optimalActions(family.mdps[k], family.trueReward),
              solveValueIteration(family.mdps[k], family.trueReward).optimalActions)
        << k;
}

TEST(MinigridTask, DefaultRewardIsTheTaskReward) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    if (entry.kind != "minigrid-lava") continue;
    const EnvironmentFamily family = entry.make(1337);
    EXPECT_TRUE(family.trueReward.isApprox(minigridTaskTrueReward())) << entry.name;
    EXPECT_NEAR(family.trueReward.norm(), 1.0, 1e-12);
  }
}

TEST(MinigridTask, EveryGreedyPathFromTheStartReachesTheGoalAvoidingLava) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    if (entry.kind != "minigrid-lava") continue;
    FamilySpec spec = entry.spec();
    spec.parameters.set("layouts", std::int64_t{kLayoutsPerConfiguration});
    resolveFamilySpec(spec);
    const EnvironmentFamily family = makeFamily(spec, 20261215);
    ASSERT_EQ(family.size(), static_cast<std::size_t>(kLayoutsPerConfiguration));
    int failures = 0;
    for (std::size_t k = 0; k < family.size(); ++k) {
      const std::string problem = greedyPathsFromStart(family.mdps[k], family.trueReward, family.layouts[k]);
      if (!problem.empty() && ++failures <= 3) ADD_FAILURE() << entry.name << " layout " << k << ": a greedy path " << problem;
    }
    EXPECT_EQ(failures, 0) << entry.name;
  }
}

TEST(MinigridTask, TheLavaWorldRewardStaysAvailableAndOftenPaysForLava) {
  FamilySpec spec = namedFamilySpec("lavacrossing-s9n1");
  spec.parameters.set("reward", std::string("lavaworld"));
  spec.parameters.set("layouts", std::int64_t{50});
  resolveFamilySpec(spec);
  const EnvironmentFamily family = makeFamily(spec, 1337);
  int intoLava = 0;
  for (std::size_t k = 0; k < family.size(); ++k) {
    if (greedyPathsFromStart(family.mdps[k], family.trueReward, family.layouts[k]).find("lava") != std::string::npos)
      ++intoLava;
  }
  EXPECT_GT(intoLava, 25) << "the LavaWorld w* makes lava pay in most of these layouts (documented)";
}

}  // namespace
}  // namespace hscot
