// Theorem 1: the span V_k of trajectory feature differences (its closed form against enumeration), and the witness
// w̃ = w* + εu lies in W(M_1) but not in W(M_2).
#include "hscot/analysis/Identifiability.hpp"

#include "hscot/analysis/Gbec.hpp"
#include "hscot/analysis/UnlimitedData.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(Identifiability, TrajectorySpanMatchesEnumeratedDifferences) {
  const EnvironmentFamily illustration = identifiabilityIllustration();
  const EnvironmentFamily two = makeTwoMdpExample();
  for (const auto* family : {&illustration, &two})
    for (const Mdp& mdp : family->mdps) {
      const SpanGenerators span = trajectoryDifferenceSpan(mdp);
      // Episodes plus their one-step prefixes are trajectories too: their Φ differences span V_k.
      const EpisodeSet episodes = enumerateEpisodes(mdp, family->trueReward, {4, 1'000'000});
      Matrix diffs(episodes.features.rows(), mdp.featureDim());
      for (Eigen::Index i = 0; i < episodes.features.rows(); ++i) {
        const auto& path = episodes.states[static_cast<std::size_t>(i)];
        diffs.row(i) = episodes.features.row(i) - mdp.features().row(path[1]);
      }
      const Matrix all = [&] {
        Matrix m(diffs.rows() + span.generators.rows(), mdp.featureDim());
        m << diffs, span.generators;
        return m;
      }();
      EXPECT_EQ(rowSpan(all).rank, span.rank);  // nothing outside the closed form
    }
  EXPECT_EQ(trajectoryDifferenceSpan(illustration.mdps[0]).rank, 2);
  EXPECT_EQ(trajectoryDifferenceSpan(illustration.mdps[1]).rank, 3);
}

TEST(Identifiability, TheoremWitnessSatisfiesBothConditions) {
  const EnvironmentFamily family = identifiabilityIllustration();
  const FamilyIdentifiability f = analyzeFamilyIdentifiability(family, 1);
  EXPECT_EQ(f.trajectoryPairs, 1);  // V_1 ⊊ span(V_1 ∪ V_2), not the other way round
  EXPECT_EQ(f.trajectoryEnvsToFull, 2);
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  const auto solver = makeDefaultLpSolver();
  const Gbec g1 = optimalDemonstrationGbec(family.mdps[0], solved[0], family.trueReward, *solver);
  const Gbec g2 = optimalDemonstrationGbec(family.mdps[1], solved[1], family.trueReward, *solver);
  for (const TheoremWitness* w : {&f.trajectoryWitness, &f.demonstrationWitness}) {
    ASSERT_TRUE(w->found);
    EXPECT_EQ(w->first, 0);
    EXPECT_EQ(w->second, 1);
    EXPECT_TRUE(w->inFirst);
    EXPECT_TRUE(w->notInSecond);
    EXPECT_GT((w->wTilde - family.trueReward).norm(), 0.0);  // w̃ ≠ w*
    // Independently: every gBEC_1 row holds at w̃, and Δ′ (a C_2 direction, w*·Δ′ ≥ 0) is violated.
    EXPECT_GE((g1.rows * w->wTilde).minCoeff(), -1e-9);
    EXPECT_GE(family.trueReward.dot(w->deltaPrime), 0.0);
    EXPECT_LT(w->wTilde.dot(w->deltaPrime), 0.0);
  }
  // The demonstration witness leaves gBEC_2 itself.
  EXPECT_LT((g2.rows * f.demonstrationWitness.wTilde).minCoeff(), 0.0);
}

TEST(Identifiability, NoWitnessWhenTheSpansAgree) {
  const EnvironmentFamily two = makeTwoMdpExample();
  const FamilyIdentifiability f = analyzeFamilyIdentifiability(two, 1);
  EXPECT_EQ(f.trajectoryPairs, 0);
  EXPECT_FALSE(f.trajectoryWitness.found);
  EXPECT_EQ(f.trajectoryEnvsToFull, 1);
}

}  // namespace
}  // namespace hscot
