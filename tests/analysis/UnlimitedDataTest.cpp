// Unlimited-data regions: episodes enumerated exactly; Propositions 1 and 2's inclusions hold on every enumerated MDP
// (by LP implication), their strictness exactly where Assumption 1 holds; Proposition 3's inclusion can fail because
// a halted trajectory (staying at s_t) is not itself a trajectory of a grid world, and then the LP's witness is real.
#include "hscot/analysis/UnlimitedData.hpp"

#include "hscot/analysis/LayoutSweep.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

SolvedEnvironment solve(const Mdp& mdp, const Vector& w) {
  SolvedEnvironment s;
  s.optimal = solveValueIteration(mdp, w);
  s.successorFeatures = computeOptimalSuccessorFeatures(mdp, s.optimal);
  return s;
}

TEST(UnlimitedData, EnumeratesEveryEpisode) {
  const EnvironmentFamily two = makeTwoMdpExample();
  const EpisodeSet episodes = enumerateEpisodes(two.mdps[0], two.trueReward, {3, 1'000'000});
  // From s5 (next to the terminal s2) the one-step episode s5 → s2 exists; every episode ends in the terminal.
  bool oneStep = false;
  for (const auto& path : episodes.states) {
    EXPECT_TRUE(two.mdps[0].isTerminal(path.back()));
    EXPECT_LE(path.size(), 4u);
    if (path == std::vector<StateId>{5, 2}) oneStep = true;
  }
  EXPECT_TRUE(oneStep);
  EXPECT_GT(episodes.truncated, 0);
  EXPECT_THROW((void)enumerateEpisodes(two.mdps[0], two.trueReward, {0, 10}), std::invalid_argument);
  EXPECT_THROW((void)enumerateEpisodes(two.mdps[0], two.trueReward, {8, 10}), std::invalid_argument);
}

TEST(UnlimitedData, PropositionInclusionsHoldOnEnumeratedMdps) {
  const auto solver = makeDefaultLpSolver();
  UnlimitedDataOptions options;
  options.enumeration.horizon = 5;
  const EnvironmentFamily two = makeTwoMdpExample();
  std::vector<std::pair<Mdp, Vector>> cases;
  for (const Mdp& m : two.mdps) cases.emplace_back(m, two.trueReward);
  for (const int k : {1, 3, 5}) cases.emplace_back(buildTwoColourMdp(enumerateTwoColourLayouts(k)[7]), twoColourTrueReward());
  int strictDemo = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(i);
    const auto& [mdp, w] = cases[i];
    const UnlimitedDataResult r = analyzeUnlimitedData("case", mdp, solve(mdp, w), w, options, *solver);
    EXPECT_TRUE(r.trueRewardFeasible);
    // Propositions 1 and 2: H_comparison ⊆ H_demo and ⊆ H_correction on every MDP.
    EXPECT_TRUE(r.checks[0].inclusion);
    EXPECT_TRUE(r.checks[1].inclusion);
    for (std::size_t m = 0; m < 3; ++m) {
      const RegionCheck& c = r.checks[m];
      // Where the assumption holds, the inclusion is strict and the volumes are ordered.
      if (c.assumption) {
        EXPECT_TRUE(c.strict);
        EXPECT_LT(r.volume[0].value, r.volume[m + 1].value);
      }
      if (c.inclusion) {
        EXPECT_LE(r.volume[0].value, r.volume[m + 1].value + 1e-12);
      }
    }
    if (r.checks[0].assumption) ++strictDemo;
  }
  EXPECT_GT(strictDemo, 0);
}

TEST(UnlimitedData, EStopInclusionFailureHasAGenuineWitness) {
  // Terminal on the only red cell: every E-stop row is a multiple of e_blue − e_red, while comparisons of episodes of
  // different lengths cut another half-plane.
  TwoColourLayout layout;
  layout.red[0] = true;
  layout.terminal = 0;
  const Mdp mdp = buildTwoColourMdp(layout);
  const Vector w = twoColourTrueReward();
  const auto solver = makeDefaultLpSolver();
  UnlimitedDataOptions options;
  options.enumeration.horizon = 5;
  const UnlimitedDataResult r = analyzeUnlimitedData("red terminal", mdp, solve(mdp, w), w, options, *solver);
  ASSERT_FALSE(r.checks[2].inclusion);
  const Matrix& comparison = r.rows[0];
  const Matrix& estop = r.rows[3];
  bool found = false;
  for (Eigen::Index i = 0; i < estop.rows(); ++i) {
    const ConeImplicationResult implied = coneImplies(comparison, estop.row(i).transpose(), *solver);
    if (implied.status != ImplicationStatus::NotImplied) continue;
    found = true;
    EXPECT_GE((comparison * implied.witness).minCoeff(), -1e-8);  // inside H_comparison
    EXPECT_LT(estop.row(i).dot(implied.witness), 0.0);             // outside H_estop
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace hscot
