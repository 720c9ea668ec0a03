// Reward distances: EPIC against a direct implementation of its definition (canonicalisation with every
// expectation summed over (s, a, s'), then the Pearson correlation under the coverage distribution), its invariances
// and range, and the cosine similarity.
#include "hscot/evaluation/RewardDistance.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

/// EPIC straight from its definition, for R(s, a, s') = w·φ(s'), D_S uniform over all states, D_A uniform over all
/// actions, and D the coverage distribution of the header (built here from its description).
double epicByDefinition(const Mdp& mdp, const Vector& wa, const Vector& wb) {
  const int S = mdp.numStates(), A = mdp.numActions();
  const double gamma = mdp.gamma();
  const auto reward = [&](const Vector& w, StateId next) { return mdp.features().row(next).dot(w); };
  // E_{S, S' ~ D_S, A ~ D_A} of R(x, A, S') for any x: R does not depend on x or A.
  const auto expectation = [&](const Vector& w) {
    double sum = 0.0;
    for (StateId x = 0; x < S; ++x)
      for (ActionId a = 0; a < A; ++a)
        for (StateId y = 0; y < S; ++y) sum += reward(w, y) / (double(S) * A * S);
    return sum;
  };
  const double ea = expectation(wa), eb = expectation(wb);
  struct Sample {
    double weight, ca, cb;
  };
  std::vector<Sample> samples;
  std::vector<StateId> covered;
  for (StateId s = 0; s < S; ++s) {
    if (mdp.isTerminal(s)) continue;
    bool any = false;
    for (ActionId a = 0; a < A; ++a) any = any || !mdp.transitions(s, a).empty();
    if (any) covered.push_back(s);
  }
  for (const StateId s : covered) {
    int actions = 0;
    for (ActionId a = 0; a < A; ++a) actions += mdp.transitions(s, a).empty() ? 0 : 1;
    for (ActionId a = 0; a < A; ++a)
      for (const Transition& t : mdp.transitions(s, a)) {
        // C(R)(s,a,s') = R(s,a,s') + γ E[R(s',A,S')] − E[R(s,A,S')] − γ E[R(S,A,S')]
        const double ca = reward(wa, t.next) + gamma * ea - ea - gamma * ea;
        const double cb = reward(wb, t.next) + gamma * eb - eb - gamma * eb;
        samples.push_back({t.probability / actions / static_cast<double>(covered.size()), ca, cb});
      }
  }
  double ma = 0, mb = 0;
  for (const Sample& x : samples) ma += x.weight * x.ca, mb += x.weight * x.cb;
  double cov = 0, va = 0, vb = 0;
  for (const Sample& x : samples) {
    cov += x.weight * (x.ca - ma) * (x.cb - mb);
    va += x.weight * (x.ca - ma) * (x.ca - ma);
    vb += x.weight * (x.cb - mb) * (x.cb - mb);
  }
  return std::sqrt((1.0 - cov / std::sqrt(va * vb)) / 2.0);
}

Vector randomRewardWeights(Rng& rng, int d) {
  Vector w(d);
  for (int j = 0; j < d; ++j) w(j) = rng.normal();
  return w;
}

TEST(RewardDistance, EpicEqualsItsDefinitionOnRandomLayoutsAndRewards) {
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    const EnvironmentFamily family = makeEnvironmentFamily("lavaworld", seed);
    GridWorldParams slippery;
    slippery.numLayouts = 3;
    slippery.slip = 0.1;
    const EnvironmentFamily grids = makeGridWorldFamily(slippery, seed);
    Rng rng = Rng(seed).child("epic-test");
    for (const Mdp* mdp : {&family.mdps[0], &family.mdps[1], &grids.mdps[0], &grids.mdps[2]}) {
      for (int trial = 0; trial < 5; ++trial) {
        const Vector a = randomRewardWeights(rng, mdp->featureDim()), b = randomRewardWeights(rng, mdp->featureDim());
        const double epic = epicDistance(*mdp, a, b);
        EXPECT_NEAR(epic, epicByDefinition(*mdp, a, b), 1e-12) << mdp->name();
        EXPECT_GE(epic, 0.0);
        EXPECT_LE(epic, 1.0);
        EXPECT_NEAR(epicDistance(*mdp, b, a), epic, 1e-12);  // symmetric
      }
    }
  }
}

TEST(RewardDistance, EpicIgnoresScaleAndShiftAndSeesSign) {
  GridWorldParams params;
  params.numLayouts = 2;
  const EnvironmentFamily family = makeGridWorldFamily(params, 1337);
  const Mdp& mdp = family.mdps[0];
  const Vector& w = family.trueReward;
  EXPECT_NEAR(epicDistance(mdp, w, 3.5 * w), 0.0, 1e-7);
  EXPECT_NEAR(epicDistance(mdp, w, -w), 1.0, 1e-12);
  // One-hot features: w + c·1 is r + c, a constant shift (potential shaping): EPIC 0, though it may change the
  // optimal policy when the episode can end (the E-stop blind spot).
  EXPECT_NEAR(epicDistance(mdp, w, w + 0.7 * Vector::Ones(w.size())), 0.0, 1e-7);
  EXPECT_TRUE(std::isnan(epicDistance(mdp, Vector::Zero(w.size()), w)));  // a constant reward: undefined
  EXPECT_TRUE(std::isnan(epicDistance(mdp, Vector::Ones(w.size()), w)));
  EXPECT_THROW((void)epicDistance(mdp, Vector::Ones(w.size() + 1), w), std::invalid_argument);
}

TEST(RewardDistance, CosineAndTheFamilySummary) {
  Vector a(3), b(3);
  a << 1, 0, 0;
  b << 1, 1, 0;
  EXPECT_NEAR(cosineSimilarity(a, b), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(std::isnan(cosineSimilarity(Vector::Zero(3), b)));
  EXPECT_THROW((void)cosineSimilarity(a, Vector::Ones(2)), std::invalid_argument);

  GridWorldParams params;
  params.numLayouts = 3;
  const EnvironmentFamily family = makeGridWorldFamily(params, 1338);
  const RewardDistances same = rewardDistances(family, {0, 2}, 2.0 * family.trueReward);
  EXPECT_NEAR(same.cosine, 1.0, 1e-12);
  ASSERT_EQ(same.epic.size(), 2U);
  EXPECT_NEAR(same.meanEpic, 0.0, 1e-7);
  const RewardDistances zero = rewardDistances(family, {1}, Vector::Zero(family.trueReward.size()));
  EXPECT_TRUE(std::isnan(zero.cosine));
  EXPECT_TRUE(std::isnan(zero.meanEpic));
  EXPECT_THROW((void)rewardDistances(family, {3}, family.trueReward), std::invalid_argument);
  // q is a distribution over the states entered.
  EXPECT_NEAR(coverageStateDistribution(family.mdps[0]).sum(), 1.0, 1e-12);
}

}  // namespace
}  // namespace hscot
