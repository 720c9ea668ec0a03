// Comparison atoms: the rational teacher's preferences and rows, exact ties, and a Boltzmann teacher whose
// mistakes occur at the Bradley–Terry rate.
#include "FeedbackFixtures.hpp"
#include "TestSeed.hpp"
#include "hscot/feedback/Comparison.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(Comparison, RationalTeacherPrefersTheHigherReturn) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[1];
  const Vector& w = fixture.family.trueReward;
  const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {10, 60}, Rng(3).child("pool", {1}));
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    const std::vector<Atom> atoms =
        generateComparisonAtoms(pool, w, 5, 300, TeacherModel::rational(), EqualAnswers::Pair, rng);
    EXPECT_LE(atoms.size(), 300U);
    EXPECT_GT(atoms.size(), 200U);  // exact ties are rare but possible (equal colour sequences)
    for (const Atom& atom : atoms) {
      const auto& c = std::get<ComparisonAtom>(atom.payload);
      EXPECT_EQ(atom.environment, 5);
      EXPECT_NE(c.preferred, c.other);
      EXPECT_GT(pool.returnOf(c.preferred), pool.returnOf(c.other));
      ASSERT_EQ(atom.rows.size(), 1U);
      EXPECT_EQ(atom.rows[0], (pool.feature(c.preferred) - pool.feature(c.other)).transpose().eval());
      EXPECT_GE(w.dot(atom.rows[0]), -1e-12);
      EXPECT_TRUE(atom.consistentWithTruth);
    }
  }
}

TEST(Comparison, ExactTiesGiveNoAtomAndConsumeTheQuery) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Vector zero = Vector::Zero(mdp.featureDim());  // every return is 0: every pair is a tie
  const TrajectoryPool pool = TrajectoryPool::build(mdp, zero, {3, 20}, Rng(1).child("pool", {0}));
  Rng rng(8);
  const TeacherModel boltzmann = TeacherModel::boltzmann(1.0);
  EXPECT_TRUE(generateComparisonAtoms(pool, zero, 0, 50, boltzmann, EqualAnswers::Pair, rng).empty());
  EXPECT_TRUE(generateComparisonAtoms(TrajectoryPool(), zero, 0, 50, boltzmann, EqualAnswers::Pair, rng).empty());
  EXPECT_THROW((void)generateComparisonAtoms(pool, zero, 0, -1, boltzmann, EqualAnswers::Pair, rng),
               std::invalid_argument);
}

TEST(Comparison, BoltzmannMistakesOccurAtTheBradleyTerryRate) {
  // At β = 1 a drawn pair with return gap Δ yields a row violated by w* with probability σ(−|Δ|). Over all atoms
  // the number of violated rows is a sum of independent Bernoulli(σ(−β|Δ_i|)): it must lie within 4 standard
  // deviations of Σ σ(−β|Δ_i|).
  const auto& fixture = testing::registryFixture("gridworld");
  const Vector& w = fixture.family.trueReward;
  const double beta = 1.0;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    testing::CountBound bound;
    int violated = 0;
    for (std::size_t k = 0; k < 10; ++k) {
      const TrajectoryPool pool =
          TrajectoryPool::build(fixture.family.mdps[k], w, {10, 60}, Rng(seed).child("pool", {k}));
      Rng rng = Rng(seed).child("comparison", {k});
      for (const Atom& atom :
           generateComparisonAtoms(pool, w, 0, 300, TeacherModel::boltzmann(beta), EqualAnswers::Pair, rng)) {
        const auto& c = std::get<ComparisonAtom>(atom.payload);
        const double gap = std::abs(pool.returnOf(c.preferred) - pool.returnOf(c.other));
        bound.add(logistic(-beta * gap));
        const bool wrong = pool.returnOf(c.preferred) < pool.returnOf(c.other);
        EXPECT_EQ(atom.consistentWithTruth, !wrong);
        violated += wrong ? 1 : 0;
      }
    }
    EXPECT_GT(bound.expected, 50.0);  // the test has power: many expected mistakes
    EXPECT_NEAR(violated, bound.expected, bound.halfWidth())
        << "expected " << bound.expected << " ± " << bound.halfWidth();
  }
}

}  // namespace
}  // namespace hscot
