// Teacher models: their text reads back; at their limits (β = ∞, p = 0, δ = 0) every model gives the rational
// teacher's atoms, atom for atom, for every modality; mistakes happen at the rate p and break the truth's rows;
// skip and equal act only below their threshold; a myopic teacher judges with its own discount.
#include "FeedbackFixtures.hpp"

#include "TestSeed.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/Comparison.hpp"
#include "hscot/feedback/TeacherModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(TeacherModel, TextReadsBackToTheSameModel) {
  for (const TeacherModel& model :
       {TeacherModel::rational(), TeacherModel::boltzmann(2.5), TeacherModel::mistake(0.1), TeacherModel::skip(0.05),
        TeacherModel::equal(1e-3), TeacherModel::myopic(0.5), TeacherModel::mistake(0.123456789012345)}) {
    EXPECT_EQ(parseTeacherModel(toString(model)), model) << toString(model);
  }
  EXPECT_EQ(toString(TeacherModel::mistake(0.1)), "mistake:0.1");
  EXPECT_EQ(parseTeacherModel("boltzmann:inf"), TeacherModel::rational());
  EXPECT_TRUE(std::isinf(TeacherModel::mistake(0.2).beta()));
  EXPECT_EQ(TeacherModel::boltzmann(3.0).beta(), 3.0);
}

TEST(TeacherModel, BadTextIsAOneLineError) {
  const auto message = [](std::string_view text) {
    try {
      (void)parseTeacherModel(text);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("noisy:1").find("unknown teacher model \"noisy:1\" (expected rational, boltzmann:β"),
            std::string::npos);
  EXPECT_NE(message("mistake").find("expected mistake:p"), std::string::npos);
  EXPECT_NE(message("mistake:x").find("\"x\" is not a number"), std::string::npos);
  EXPECT_NE(message("mistake:0.1x").find("is not a number"), std::string::npos);
  EXPECT_NE(message("mistake:1").find("p must be in [0, 1)"), std::string::npos);
  EXPECT_NE(message("boltzmann:0").find("β must be in (0, 1e+09]"), std::string::npos);
  EXPECT_NE(message("skip:-1").find("δ must be in [0,"), std::string::npos);
  EXPECT_NE(message("equal:nan").find("δ must be in [0,"), std::string::npos);
  EXPECT_NE(message("myopic:1").find("γ' must be in [0, 1)"), std::string::npos);
  EXPECT_NE(message("rational:1").find("takes no parameter"), std::string::npos);
}

TEST(TeacherModel, BinaryDecisionsFollowTheirDefinitions) {
  Rng rng(3);
  EXPECT_EQ(decideBinary(TeacherModel::rational(), 1.0, 1.0, rng).answer, BinaryAnswer::First);
  EXPECT_EQ(decideBinary(TeacherModel::rational(), 0.0, 0.0, rng).answer, BinaryAnswer::None);
  EXPECT_EQ(decideBinary(TeacherModel::skip(0.5), 0.4, 0.4, rng).answer, BinaryAnswer::None);
  EXPECT_EQ(decideBinary(TeacherModel::skip(0.5), -0.6, -0.6, rng).answer, BinaryAnswer::Second);
  const BinaryDecision equal = decideBinary(TeacherModel::equal(0.5), -0.4, -0.4, rng);
  EXPECT_EQ(equal.answer, BinaryAnswer::Equal);
  EXPECT_EQ(equal.provenance, TeacherAnswer::Equal);
  EXPECT_EQ(decideBinary(TeacherModel::equal(0.0), 0.0, 0.0, rng).answer, BinaryAnswer::None);
  const BinaryDecision myopic = decideBinary(TeacherModel::myopic(0.1), 1.0, -0.2, rng);
  EXPECT_EQ(myopic.answer, BinaryAnswer::Second);
  EXPECT_EQ(myopic.provenance, TeacherAnswer::Changed);
  // p = 0 draws nothing: the stream is where it was.
  const Rng before = rng;
  EXPECT_EQ(decideBinary(TeacherModel::mistake(0.0), 1.0, 1.0, rng).answer, BinaryAnswer::First);
  Rng a = before;
  Rng b = rng;
  EXPECT_EQ(a.uniform(), b.uniform());
}

/// Atoms equal apart from who answered (the model recorded in Atom::teacher).
void expectSameAtomsAsRational(const std::vector<Atom>& rational, const std::vector<Atom>& other,
                               const TeacherModel& model) {
  ASSERT_EQ(rational.size(), other.size()) << toString(model);
  for (std::size_t i = 0; i < rational.size(); ++i) {
    Atom a = other[i];
    EXPECT_EQ(a.teacher, model);
    EXPECT_EQ(a.answer, TeacherAnswer::AsRational);
    a.teacher = rational[i].teacher;
    EXPECT_TRUE(a == rational[i]) << toString(model) << ", atom " << i;
  }
}

TEST(TeacherModel, EveryModelAtItsLimitIsTheRationalTeacherAtomForAtom) {
  const auto& fixture = testing::registryFixture("gridworld");
  const std::vector<int> training{0, 1, 2};
  const FeedbackSettings rational = testing::smallSettings(150);
  const double gamma = fixture.family.mdps[0].gamma();
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    const CandidateAtoms expected = generateCandidateAtoms(fixture.family, fixture.solved, training, rational, seed, 2);
    for (const TeacherModel& model : {TeacherModel::boltzmann(std::numeric_limits<double>::infinity()),
                                      TeacherModel::mistake(0.0), TeacherModel::skip(0.0), TeacherModel::equal(0.0),
                                      TeacherModel::myopic(gamma)}) {
      FeedbackSettings settings = rational;
      settings.teacher = PerModality<TeacherModel>::filled(model);
      const CandidateAtoms got = generateCandidateAtoms(fixture.family, fixture.solved, training, settings, seed, 2);
      for (std::size_t k = 0; k < training.size(); ++k)
        expectSameAtomsAsRational(expected.environments[k].atoms, got.environments[k].atoms, model);
    }
  }
}

TEST(TeacherModel, MistakesHappenAtRateP) {
  // Comparisons flip with probability p: over n answered queries the number of changed answers is Binomial(n, p),
  // within 4 standard deviations of np; every changed answer violates w* (its gap is not zero) and every kept one
  // holds.
  const auto& fixture = testing::registryFixture("gridworld");
  const double p = 0.2;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    FeedbackSettings settings = testing::smallSettings(2'000);
    settings.teacher = PerModality<TeacherModel>::filled(TeacherModel::mistake(p));
    const CandidateAtoms candidates =
        generateCandidateAtoms(fixture.family, fixture.solved, {0, 1, 2, 3, 4}, settings, seed, 2);
    PerModality<int> changed{};
    PerModality<int> total{};
    for (const EnvironmentCandidates& env : candidates.environments)
      for (const Atom& atom : env.atoms) {
        ++total[atom.modality()];
        if (atom.answer == TeacherAnswer::Changed) ++changed[atom.modality()];
        if (atom.modality() == Modality::Comparison) {
          EXPECT_EQ(atom.consistentWithTruth, atom.answer != TeacherAnswer::Changed);
        }
        if (atom.answer == TeacherAnswer::AsRational) {
          EXPECT_TRUE(atom.consistentWithTruth);
        }
      }
    const double n = total[Modality::Comparison];
    ASSERT_GT(n, 500);
    EXPECT_NEAR(changed[Modality::Comparison], n * p, 4.0 * std::sqrt(n * p * (1 - p)));
    // Demonstrations: another action with probability p; some of them are optimal too, so at most np changed.
    EXPECT_GT(changed[Modality::Demonstration], 0);
    EXPECT_LT(changed[Modality::Demonstration], total[Modality::Demonstration] * p + 4.0 * std::sqrt(n));
    // E-stops and corrections gain atoms where the rational teacher had none ("halt"/"correct" by mistake).
    EXPECT_GT(changed[Modality::EStop], 0);
    EXPECT_GT(changed[Modality::Correction], 0);
  }
}

TEST(TeacherModel, SkipAndEqualActOnlyBelowTheirThreshold) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Vector& w = fixture.family.trueReward;
  const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {20, 60}, Rng(5).child("pool", {0}));
  const double delta = 0.5;
  Rng skipStream(9);
  const std::vector<Atom> skipped =
      generateComparisonAtoms(pool, w, 0, 2'000, TeacherModel::skip(delta), EqualAnswers::Pair, skipStream);
  Rng equalStream(9);
  const std::vector<Atom> equal =
      generateComparisonAtoms(pool, w, 0, 2'000, TeacherModel::equal(delta), EqualAnswers::Pair, equalStream);
  Rng noneStream(9);
  const std::vector<Atom> none =
      generateComparisonAtoms(pool, w, 0, 2'000, TeacherModel::equal(delta), EqualAnswers::None, noneStream);
  std::size_t pairs = 0;
  for (const Atom& atom : skipped) {
    const auto& c = std::get<ComparisonAtom>(atom.payload);
    EXPECT_GE(pool.returnOf(c.preferred) - pool.returnOf(c.other), delta);
  }
  for (const Atom& atom : equal) {
    const auto& c = std::get<ComparisonAtom>(atom.payload);
    const double gap = pool.returnOf(c.preferred) - pool.returnOf(c.other);
    if (atom.answer == TeacherAnswer::Equal) {
      ++pairs;
      EXPECT_LT(std::abs(gap), delta);
      ASSERT_EQ(atom.rows.size(), 2U);
      EXPECT_TRUE(atom.rows[0] == -atom.rows[1]);
    } else {
      EXPECT_GE(gap, delta);
      EXPECT_EQ(atom.rows.size(), 1U);
    }
  }
  // The same draws (no threshold model draws a number): equal = skip's atoms plus the pairs; none = skip.
  EXPECT_GT(pairs, 0U);
  EXPECT_EQ(equal.size(), skipped.size() + pairs);
  EXPECT_EQ(none.size(), skipped.size());
}

TEST(TeacherModel, AMyopicTeacherJudgesWithItsOwnDiscount) {
  // γ' = 0: the teacher compares only the first reward entered, R' = w·φ(s_1).
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Vector& w = fixture.family.trueReward;
  const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {20, 60}, Rng(5).child("pool", {0}));
  Rng rng(11);
  const std::vector<Atom> atoms =
      generateComparisonAtoms(pool, w, 0, 1'000, TeacherModel::myopic(0.0), EqualAnswers::Pair, rng);
  const auto firstReward = [&](int i) { return w.dot(mdp.features().row(pool.states(i)[1]).transpose()); };
  std::size_t changed = 0;
  for (const Atom& atom : atoms) {
    const auto& c = std::get<ComparisonAtom>(atom.payload);
    EXPECT_GT(firstReward(c.preferred), firstReward(c.other));
    if (atom.answer == TeacherAnswer::Changed) {
      ++changed;
      EXPECT_LT(pool.returnOf(c.preferred), pool.returnOf(c.other));
    }
  }
  EXPECT_GT(atoms.size(), 0U);
  EXPECT_GT(changed, 0U);
}

}  // namespace
}  // namespace hscot
