// Candidate generation: the rational teacher's rows are satisfied by w* for every modality on all 50 GridWorld and
// 50 LavaWorld layouts; budgets; determinism across thread counts; independence of the requested modalities and
// of the training list; validation.
#include "FeedbackFixtures.hpp"

#include "TestSeed.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/Comparison.hpp"
#include "hscot/feedback/Correction.hpp"
#include "hscot/feedback/Demonstration.hpp"
#include "hscot/feedback/EStop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(CandidateGenerator, SplitBudget) {
  EXPECT_EQ(splitBudget(10, 4), (std::vector<int>{3, 3, 2, 2}));
  EXPECT_EQ(splitBudget(10'000, 40), std::vector<int>(40, 250));
  EXPECT_EQ(splitBudget(2, 3), (std::vector<int>{1, 1, 0}));
  EXPECT_EQ(splitBudget(0, 2), (std::vector<int>{0, 0}));
  EXPECT_THROW((void)splitBudget(5, 0), std::invalid_argument);
  EXPECT_THROW((void)splitBudget(-1, 2), std::invalid_argument);
}

void expectRationalRowsSatisfiedByTruth(const testing::SolvedFixture& fixture, std::uint64_t seed) {
  const FeedbackSettings settings = testing::smallSettings(2'500);  // 50 queries per environment and modality
  const CandidateAtoms candidates =
      generateCandidateAtoms(fixture.family, fixture.solved, fixture.allEnvironments, settings, seed, 2);
  const Vector& w = fixture.family.trueReward;
  ASSERT_EQ(candidates.environments.size(), fixture.family.size());
  for (const Modality m : kAllModalities) {
    EXPECT_GT(candidates.atoms[m], 100U) << toString(m);
    EXPECT_EQ(candidates.inconsistentAtoms[m], 0U) << toString(m);
  }
  for (const EnvironmentCandidates& env : candidates.environments) {
    for (const Atom& atom : env.atoms) {
      ASSERT_FALSE(atom.rows.empty());
      EXPECT_TRUE(atom.consistentWithTruth);
      EXPECT_TRUE(std::isinf(atom.beta()));
      for (const Vector& v : atom.rows) {
        const double margin = w.dot(v);
        if (atom.modality() == Modality::Demonstration)
          EXPECT_GT(margin, 0.0) << "demonstration row in environment " << env.familyIndex;
        else
          EXPECT_GE(margin, -kTruthConsistencySlack * w.norm() * v.norm())
              << toString(atom.modality()) << " row in environment " << env.familyIndex;
      }
    }
  }
}

TEST(CandidateGenerator, RationalTeacherRowsHoldForEveryModalityOnGridWorld) {
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    expectRationalRowsSatisfiedByTruth(testing::registryFixture("gridworld"), seed);
  }
}

TEST(CandidateGenerator, RationalTeacherRowsHoldForEveryModalityOnLavaWorld) {
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    expectRationalRowsSatisfiedByTruth(testing::registryFixture("lavaworld"), seed);
  }
}

TEST(CandidateGenerator, BudgetsSplitOverTheTrainingEnvironmentsInOrder) {
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings = testing::smallSettings(10);
  settings.modalities = {Modality::Comparison, Modality::EStop, Modality::Correction};
  const std::vector<int> training{7, 3, 12, 0};
  const CandidateAtoms candidates = generateCandidateAtoms(fixture.family, fixture.solved, training, settings, 1, 2);
  const std::vector<int> expected{3, 3, 2, 2};
  ASSERT_EQ(candidates.environments.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    const EnvironmentCandidates& env = candidates.environments[i];
    EXPECT_EQ(env.environment, static_cast<int>(i));
    EXPECT_EQ(env.familyIndex, training[i]);
    EXPECT_EQ(env.queries[Modality::Demonstration], 0);
    for (const Modality m : {Modality::Comparison, Modality::EStop, Modality::Correction}) {
      EXPECT_EQ(env.queries[m], expected[i]);
      EXPECT_LE(env.atomsOf(m).size(), static_cast<std::size_t>(expected[i]));
    }
    EXPECT_TRUE(env.atomsOf(Modality::Demonstration).empty());  // not requested: none
    for (const Atom& atom : env.atoms) EXPECT_EQ(atom.environment, static_cast<int>(i));
  }
}

TEST(CandidateGenerator, AtomsComeInModalityOrderAndOnlyRequestedOnes) {
  const auto& fixture = testing::registryFixture("lavaworld");
  FeedbackSettings settings = testing::smallSettings(40);
  settings.modalities = {Modality::Correction, Modality::Demonstration};
  const CandidateAtoms candidates = generateCandidateAtoms(fixture.family, fixture.solved, {1, 2}, settings, 3, 1);
  for (const EnvironmentCandidates& env : candidates.environments) {
    EXPECT_FALSE(env.pool.empty());
    EXPECT_TRUE(std::is_sorted(env.atoms.begin(), env.atoms.end(),
                               [](const Atom& a, const Atom& b) { return a.modality() < b.modality(); }));
    for (const Modality m : kAllModalities)
      for (const Atom& atom : env.atomsOf(m)) EXPECT_EQ(atom.modality(), m);
    EXPECT_TRUE(env.atomsOf(Modality::Comparison).empty());
    EXPECT_TRUE(env.atomsOf(Modality::EStop).empty());
    EXPECT_FALSE(env.atomsOf(Modality::Demonstration).empty());
  }
  EXPECT_EQ(candidates.atoms[Modality::Comparison], 0U);
  EXPECT_EQ(candidates.totalAtoms(), candidates.environments[0].atoms.size() + candidates.environments[1].atoms.size());
  // Demonstrations alone need no pool.
  settings.modalities = {Modality::Demonstration};
  for (const EnvironmentCandidates& env :
       generateCandidateAtoms(fixture.family, fixture.solved, {1, 2}, settings, 3, 1).environments)
    EXPECT_TRUE(env.pool.empty());
}

void expectSameAtoms(std::span<const Atom> a, std::span<const Atom> b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << "atom " << i;
}

TEST(CandidateGenerator, SameSeedSameAtomsWithOneOrTwoThreads) {
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings = testing::smallSettings(300);
  // Boltzmann teachers draw more numbers: a stricter check.
  settings.teacher = {TeacherModel::boltzmann(2.0), TeacherModel::boltzmann(1.0), TeacherModel::boltzmann(1.0),
                      TeacherModel::boltzmann(1.0)};
  const std::vector<int> training{0, 1, 2, 3, 4, 5};
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    const CandidateAtoms one = generateCandidateAtoms(fixture.family, fixture.solved, training, settings, seed, 1);
    const CandidateAtoms two = generateCandidateAtoms(fixture.family, fixture.solved, training, settings, seed, 2);
    ASSERT_EQ(one.environments.size(), two.environments.size());
    for (std::size_t i = 0; i < one.environments.size(); ++i) {
      expectSameAtoms(one.environments[i].atoms, two.environments[i].atoms);
      const TrajectoryPool& a = one.environments[i].pool;
      const TrajectoryPool& b = two.environments[i].pool;
      ASSERT_EQ(a.size(), b.size());
      for (int t = 0; t < a.size(); t += 7) EXPECT_EQ(a.rolloutSeed(t), b.rolloutSeed(t)) << "trajectory " << t;
    }
    EXPECT_EQ(one.atoms, two.atoms);
    EXPECT_EQ(one.rows, two.rows);
    EXPECT_EQ(one.inconsistentAtoms, two.inconsistentAtoms);
    // Another seed gives other atoms.
    const CandidateAtoms other =
        generateCandidateAtoms(fixture.family, fixture.solved, training, settings, seed + 100, 1);
    EXPECT_FALSE(other.environments[0].atomsOf(Modality::Comparison).front() ==
                 one.environments[0].atomsOf(Modality::Comparison).front());
  }
}

TEST(CandidateGenerator, RequestingAnotherModalityChangesNoOtherModalitysAtoms) {
  const auto& fixture = testing::registryFixture("lavaworld");
  FeedbackSettings all = testing::smallSettings(200);
  all.teacher = PerModality<TeacherModel>::filled(TeacherModel::boltzmann(1.0));
  const std::vector<int> training{5, 30, 44};
  const CandidateAtoms full = generateCandidateAtoms(fixture.family, fixture.solved, training, all, 9, 2);
  for (const Modality m : kAllModalities) {
    SCOPED_TRACE(std::string(toString(m)));
    FeedbackSettings alone = all;
    alone.modalities = {m};
    const CandidateAtoms only = generateCandidateAtoms(fixture.family, fixture.solved, training, alone, 9, 1);
    for (std::size_t i = 0; i < training.size(); ++i) {
      EXPECT_FALSE(only.environments[i].atomsOf(m).empty());
      expectSameAtoms(only.environments[i].atomsOf(m), full.environments[i].atomsOf(m));
    }
  }
}

TEST(CandidateGenerator, AnEnvironmentsAtomsDoNotDependOnItsPlaceInTheTrainingList) {
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings = testing::smallSettings(60);  // 30 queries each for two environments
  const CandidateAtoms a = generateCandidateAtoms(fixture.family, fixture.solved, {4, 9}, settings, 2, 1);
  const CandidateAtoms b = generateCandidateAtoms(fixture.family, fixture.solved, {9, 4}, settings, 2, 1);
  for (std::size_t i = 0; i < 2; ++i) {
    std::vector<Atom> expected = b.environments[1 - i].atoms;
    for (Atom& atom : expected) atom.environment = static_cast<int>(i);
    expectSameAtoms(a.environments[i].atoms, expected);
  }
  // A larger budget extends the list of every modality.
  settings.totalBudget = 120;
  const CandidateAtoms larger = generateCandidateAtoms(fixture.family, fixture.solved, {4, 9}, settings, 2, 1);
  for (const Modality m : {Modality::Comparison, Modality::EStop, Modality::Correction}) {
    const auto small = a.environments[0].atomsOf(m);
    const auto big = larger.environments[0].atomsOf(m);
    ASSERT_GE(big.size(), small.size());
    expectSameAtoms(small, big.first(small.size()));
  }
}

TEST(CandidateGenerator, UsesTheDocumentedStreams) {
  // Pool: Rng(seed).child("pool", {k}); modality m: Rng(seed).child("feedback", {k, m}) — rebuilt by hand here.
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings = testing::smallSettings(40);
  settings.teacher = PerModality<TeacherModel>::filled(TeacherModel::boltzmann(1.0));
  const std::uint64_t seed = 77;
  const int k = 6;
  const CandidateAtoms candidates = generateCandidateAtoms(fixture.family, fixture.solved, {k}, settings, seed, 1);
  const EnvironmentCandidates& env = candidates.environments[0];
  const Mdp& mdp = fixture.family.mdps[k];
  const Vector& w = fixture.family.trueReward;
  const Rng root(seed);
  const TrajectoryPool pool =
      TrajectoryPool::build(mdp, w, {settings.trajsPerState, settings.maxHorizon}, root.child("pool", {k}));
  // The generator's pool is this one with its rollout data released: the same seeds (redrawn from the state
  // streams), hence the same trajectories.
  EXPECT_FALSE(env.pool.hasRolloutData());
  ASSERT_EQ(pool.size(), env.pool.size());
  for (int t = 0; t < pool.size(); ++t) {
    EXPECT_EQ(pool.rolloutSeed(t), env.pool.rolloutSeed(t)) << "trajectory " << t;
    EXPECT_EQ(pool.start(t), env.pool.start(t)) << "trajectory " << t;
  }
  EXPECT_EQ(pool.length(pool.size() - 1), env.pool.length(pool.size() - 1));
  EXPECT_THROW((void)env.pool.features(), std::invalid_argument);
  auto stream = [&](Modality m) { return root.child("feedback", {k, static_cast<std::uint64_t>(m)}); };
  Rng demo = stream(Modality::Demonstration);
  expectSameAtoms(env.atomsOf(Modality::Demonstration),
                  generateDemonstrationAtoms(mdp, fixture.solved[k], w, 0, settings, demo));
  Rng comparison = stream(Modality::Comparison);
  expectSameAtoms(env.atomsOf(Modality::Comparison),
                  generateComparisonAtoms(pool, w, 0, 40, TeacherModel::boltzmann(1.0), EqualAnswers::Pair, comparison));
  Rng estop = stream(Modality::EStop);
  expectSameAtoms(env.atomsOf(Modality::EStop), generateEStopAtoms(mdp, pool, w, 0, 40, settings, estop));
  Rng correction = stream(Modality::Correction);
  expectSameAtoms(env.atomsOf(Modality::Correction),
                  generateCorrectionAtoms(mdp, pool, w, 0, 40, settings, correction));
}

TEST(CandidateGenerator, RejectsBadInput) {
  const auto& fixture = testing::registryFixture("gridworld");
  const FeedbackSettings settings = testing::smallSettings(10);
  const auto run = [&](const std::vector<int>& training, const FeedbackSettings& s) {
    return generateCandidateAtoms(fixture.family, fixture.solved, training, s, 1, 1);
  };
  EXPECT_THROW((void)run({}, settings), std::invalid_argument);
  EXPECT_THROW((void)run({0, 50}, settings), std::invalid_argument);
  EXPECT_THROW((void)run({-1}, settings), std::invalid_argument);
  EXPECT_THROW((void)run({3, 3}, settings), std::invalid_argument);
  FeedbackSettings bad = settings;
  bad.trajsPerState = 0;
  EXPECT_THROW((void)run({0}, bad), std::invalid_argument);
  const std::vector<SolvedEnvironment> tooFew(fixture.solved.begin(), fixture.solved.begin() + 3);
  EXPECT_THROW((void)generateCandidateAtoms(fixture.family, tooFew, {0}, settings, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
