// Correction atoms: the rational teacher's improvements (valid, same start, strictly better), the pool search
// against brute force, corrections spread over the pool (not the authors' first start states), and a Boltzmann
// teacher's mistake rate.
#include "FeedbackFixtures.hpp"

#include "TestSeed.hpp"
#include "hscot/feedback/Correction.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(Correction, BestPoolAlternativeMatchesBruteForce) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[2];
  const TrajectoryPool pool = TrajectoryPool::build(mdp, fixture.family.trueReward, {6, 40}, Rng(2).child("pool"));
  for (int i = 0; i < pool.size(); ++i) {
    int best = -1;
    const PoolRange range = pool.byStart(pool.start(i));
    for (int j = range.begin; j < range.end; ++j)
      if (j != i && (best < 0 || pool.returnOf(j) > pool.returnOf(best))) best = j;
    EXPECT_EQ(bestPoolAlternative(pool, i), best) << "rollout " << i;
  }
  const TrajectoryPool single = TrajectoryPool::build(mdp, fixture.family.trueReward, {1, 40}, Rng(2).child("pool"));
  EXPECT_EQ(bestPoolAlternative(single, 0), -1);
  EXPECT_THROW((void)bestPoolAlternative(single, single.size()), std::invalid_argument);
  Rng rng(1);
  const Mdp& other = fixture.family.mdps[3];
  EXPECT_THROW((void)generateCorrectionAtoms(other, pool, fixture.family.trueReward, 0, 5, FeedbackSettings{}, rng),
               std::invalid_argument);  // the pool belongs to another MDP
}

TEST(Correction, RationalCorrectionsAreStrictImprovementsFromTheSameStart) {
  const auto& fixture = testing::registryFixture("lavaworld");
  const Vector& w = fixture.family.trueReward;
  FeedbackSettings settings;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    std::size_t fresh = 0;
    std::size_t fromPool = 0;
    for (std::size_t k = 0; k < fixture.family.size(); k += 5) {
      const Mdp& mdp = fixture.family.mdps[k];
      const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {5, 60}, Rng(seed).child("pool", {k}));
      Rng rng = Rng(seed).child("correction", {k});
      const std::vector<Atom> atoms = generateCorrectionAtoms(mdp, pool, w, 1, 60, settings, rng);
      EXPECT_LE(atoms.size(), 60U);
      std::set<int> rollouts;
      for (const Atom& atom : atoms) {
        const auto& c = std::get<CorrectionAtom>(atom.payload);
        EXPECT_TRUE(rollouts.insert(c.rollout).second) << "a rollout corrected twice";
        EXPECT_NO_THROW(c.corrected.validate(mdp));
        EXPECT_EQ(c.corrected.start(), pool.start(c.rollout));
        const Vector phi = discountedFeatureCount(mdp, c.corrected);
        EXPECT_GT(w.dot(phi), pool.returnOf(c.rollout));
        ASSERT_EQ(atom.rows.size(), 1U);
        EXPECT_EQ(atom.rows[0], (phi - pool.feature(c.rollout).transpose()).eval());  // Φ stored bit for bit
        EXPECT_GT(w.dot(atom.rows[0]), 0.0);
        EXPECT_TRUE(atom.consistentWithTruth);
        if (c.correctedPoolIndex >= 0) {
          EXPECT_EQ(c.corrected, pool.trajectory(c.correctedPoolIndex));
          EXPECT_NE(c.correctedPoolIndex, c.rollout);
          ++fromPool;
        } else {
          EXPECT_LE(c.corrected.length(), pool.length(c.rollout));  // a fresh rollout has ξ_R's horizon
          ++fresh;
        }
      }
    }
    EXPECT_GT(fromPool, 0U);
    EXPECT_GT(fresh, 0U);  // fresh rollouts sometimes beat every pool trajectory of the start
  }
}

TEST(Correction, CorrectedRolloutsAreSpreadOverTheWholePool) {
  // The authors keep the first corrections to finish, which come from one or two start states (§12.6); a
  // uniform draw covers the start states.
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const TrajectoryPool pool = TrajectoryPool::build(mdp, fixture.family.trueReward, {50, 60}, Rng(5).child("pool"));
  Rng rng(5);
  const std::vector<Atom> atoms =
      generateCorrectionAtoms(mdp, pool, fixture.family.trueReward, 0, 250, FeedbackSettings{}, rng);
  std::set<StateId> starts;
  for (const Atom& atom : atoms) starts.insert(pool.start(std::get<CorrectionAtom>(atom.payload).rollout));
  EXPECT_GT(atoms.size(), 150U);
  EXPECT_GT(starts.size(), static_cast<std::size_t>(mdp.numNonTerminal()) * 3 / 4);
}

TEST(Correction, BoltzmannAcceptsAtTheBradleyTerryRate) {
  // correctionTrials = 0: the offered alternative is the best other pool trajectory of the start, a deterministic
  // function of the pool, and every rollout is queried once. The teacher accepts an alternative with gap g with
  // probability σ(βg); accepted worse ones (g < 0) are violated rows.
  const auto& fixture = testing::registryFixture("gridworld");
  const Vector& w = fixture.family.trueReward;
  const double beta = 1.0;
  FeedbackSettings settings;
  settings.correctionTrials = 0;
  settings.teacher[Modality::Correction] = TeacherModel::boltzmann(beta);
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    testing::CountBound wrongBound;
    testing::CountBound acceptBound;
    int wrong = 0;
    int accepted = 0;
    for (std::size_t k = 0; k < 20; ++k) {
      const Mdp& mdp = fixture.family.mdps[k];
      const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {3, 60}, Rng(seed).child("pool", {k}));
      for (int i = 0; i < pool.size(); ++i) {
        const int alternative = bestPoolAlternative(pool, i);
        const double g = pool.returnOf(alternative) - pool.returnOf(i);
        if (g == 0.0) continue;
        acceptBound.add(preferenceProbability(beta, g));
        if (g < 0.0) wrongBound.add(preferenceProbability(beta, g));
      }
      Rng rng = Rng(seed).child("correction", {k});
      for (const Atom& atom : generateCorrectionAtoms(mdp, pool, w, 0, pool.size(), settings, rng)) {
        EXPECT_EQ(std::get<CorrectionAtom>(atom.payload).correctedPoolIndex,
                  bestPoolAlternative(pool, std::get<CorrectionAtom>(atom.payload).rollout));
        ++accepted;
        wrong += atom.consistentWithTruth ? 0 : 1;
      }
    }
    EXPECT_GT(wrongBound.expected, 30.0);
    EXPECT_NEAR(wrong, wrongBound.expected, wrongBound.halfWidth());
    EXPECT_NEAR(accepted, acceptBound.expected, acceptBound.halfWidth());
  }
}

}  // namespace
}  // namespace hscot
