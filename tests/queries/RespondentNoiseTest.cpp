// Noise calibration of a respondent (feedback/NoiseCalibration.hpp, queries/AnswerImport.hpp respondentNoise): a
// simulated respondent of known noise (boltzmann:0.5, boltzmann:1, mistake:0.1, mistake:0.2) answers GridWorld
// comparisons; against the true reward the 95% intervals cover the truth in at least 8 of 10 seeds from 50 answers,
// and from 200 answers the estimate is also within ±30% of β (±0.05 of p); the estimate maximises the likelihood,
// rational answers leave β open above, and no usable answer is a reason, not a throw.

#include "hscot/feedback/NoiseCalibration.hpp"

#include "QueryTestCells.hpp"
#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

namespace hscot {
namespace {

using hscot::testing::seedTrace;
using hscot::testing::testSeeds;

/// The question pool of a comparisons-only GridWorld cell (the queries tests' cell with 240 comparisons; the return
/// gaps |g| under w* run from 0.3 to 17, median 4).
const QueryExport& comparisonPool() {
  static const QueryExport pool = [] {
    const CellConfig config = parseCellConfig(R"([environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
seed = 3
[feedback]
modalities = ["comparison"]
trajs_per_state = 6
max_horizon = 30
total_budget = 240
[teaching]
methods = ["hscot"]
[run]
threads = 2
)",
                                              "noise-test.toml");
    return exportQueries(runCell(config), "candidates", 0, {{"kind", "test"}});
  }();
  return pool;
}

/// A simulated `teacher`'s answers to `answers` comparisons of the pool drawn with `seed`, and the queries asked.
std::pair<QuerySet, AnswerSheet> noisyAnswers(const TeacherModel& teacher, std::uint64_t seed, std::size_t answers) {
  const QueryExport& pool = comparisonPool();
  QuerySet asked = pool.queries;
  asked.queries.clear();
  std::vector<std::size_t> places;
  Rng rng = Rng(seed).child("asked");
  for (const std::size_t k : rng.sampleWithoutReplacement(pool.queries.queries.size(), answers)) {
    places.push_back(k);
    asked.queries.push_back(pool.queries.queries[k]);
  }
  AnswerSheet sheet = simulateAnswers(asked, *pool.design.trueReward, teacher, seed, places);
  return {std::move(asked), std::move(sheet)};
}

/// The whole import (learnFromAnswers) of those answers, with or without the design's true reward.
AnswerLearning noisyImport(const TeacherModel& teacher, std::uint64_t seed, std::size_t answers,
                           bool knownReward = true) {
  const auto [asked, sheet] = noisyAnswers(teacher, seed, answers);
  AnswerLearningOptions options;
  options.volume = false;
  options.threads = 1;
  return learnFromAnswers(asked, sheet.answers, knownReward ? &comparisonPool().design : nullptr, options);
}

/// The noise of those answers against the true reward, without learning ŵ (the import's deletion filter runs an LP
/// per answer of contradictory answers: the slow part, and no part of the estimate).
NoiseCalibration noiseAgainstTruth(const TeacherModel& teacher, std::uint64_t seed, std::size_t answers) {
  const auto [asked, sheet] = noisyAnswers(teacher, seed, answers);
  AnswerLearning learning;
  learning.trueReward = comparisonPool().design.trueReward;
  for (const QueryAnswer& a : sheet.answers) {
    const Query& q = *asked.find(a.id);
    learning.answers.push_back({a, q.modality, answerRows(a, q, asked, nullptr), std::nullopt, std::nullopt, {}});
  }
  return respondentNoise(learning);
}

struct Calibration {
  int within = 0;   ///< seeds whose estimate is within the bound of the truth
  int covered = 0;  ///< seeds whose 95% interval holds the truth
  int seeds = 0;
};

/// Over 10 seeds: how often the estimate of `teacher`'s parameter is within ±`bound` (relative for β) and its
/// interval covers it.
Calibration calibrate(const TeacherModel& teacher, std::size_t answers, double bound) {
  const bool boltzmann = teacher.kind == TeacherModelKind::Boltzmann;
  const double truth = teacher.parameter;
  Calibration c;
  for (const std::uint64_t seed : testSeeds(10)) {
    SCOPED_TRACE(seedTrace(seed));
    const NoiseCalibration noise = noiseAgainstTruth(teacher, seed, answers);
    EXPECT_EQ(noise.against, "true_reward");
    const std::optional<NoiseEstimate>& e = boltzmann ? noise.boltzmann : noise.mistake;
    if (!e) {
      ADD_FAILURE() << noise.unavailable;
      continue;
    }
    EXPECT_LE(e->low, e->estimate);
    EXPECT_LE(e->estimate, e->high);
    ++c.seeds;
    c.within += std::abs(e->estimate - truth) <= (boltzmann ? bound * truth : bound) ? 1 : 0;
    c.covered += e->low <= truth && truth <= e->high ? 1 : 0;
  }
  std::printf("%s, %zu answers: within ±%g%s in %d of %d seeds, the 95%% interval covers it in %d\n",
              toString(teacher).c_str(), answers, boltzmann ? 100 * bound : bound, boltzmann ? "%" : "", c.within,
              c.seeds, c.covered);
  return c;
}

const std::vector<TeacherModel> kRespondents{TeacherModel::boltzmann(0.5), TeacherModel::boltzmann(1.0),
                                             TeacherModel::mistake(0.1), TeacherModel::mistake(0.2)};

double boundOf(const TeacherModel& teacher) { return teacher.kind == TeacherModelKind::Boltzmann ? 0.3 : 0.05; }

// From 50 answers the estimates are as good as the answers allow, not ±30% / ±0.05 in 8 of 10 seeds: the
// Cramér–Rao spread of β̂ here is ≥ 27% of β (at β = 0.5, 32% at β = 1; docs/queries.md), p̂'s binomial
// √(p(1 − p)/50) is 0.042 at p = 0.1 and 0.057 at p = 0.2. What 50 answers do give is honest intervals.
TEST(RespondentNoise, From50AnswersThe95PercentIntervalsCoverTheTruthIn8Of10Seeds) {
  for (const TeacherModel& teacher : kRespondents) {
    const Calibration c = calibrate(teacher, 50, boundOf(teacher));
    if (c.seeds == 10) {
      EXPECT_GE(c.covered, 8) << toString(teacher);
    }
  }
}

TEST(RespondentNoise, From200AnswersBetaIsWithin30PercentAndPWithin005In8Of10Seeds) {
  for (const TeacherModel& teacher : kRespondents) {
    const Calibration c = calibrate(teacher, 200, boundOf(teacher));
    if (c.seeds == 10) {
      EXPECT_GE(c.within, 8) << toString(teacher);
      EXPECT_GE(c.covered, 8) << toString(teacher);
    }
  }
}

TEST(RespondentNoise, AgainstTheLearnedRewardNoMoreAnswersLookLikeMistakes) {
  std::size_t againstTruth = 0, againstLearned = 0;
  for (const std::uint64_t seed : testSeeds(10)) {
    SCOPED_TRACE(seedTrace(seed));
    const AnswerLearning known = noisyImport(TeacherModel::mistake(0.2), seed, 50);
    const AnswerLearning unknown = noisyImport(TeacherModel::mistake(0.2), seed, 50, false);
    EXPECT_EQ(unknown.noise.against, "learned");
    ASSERT_TRUE(known.noise.mistake && unknown.noise.mistake) << unknown.noise.unavailable;
    againstTruth += known.noise.mistake->disagreeing;
    againstLearned += unknown.noise.mistake->disagreeing;
  }
  std::printf("mistake:0.2, 50 answers: %zu disagreeing with the true reward, %zu with the learned one\n", againstTruth,
              againstLearned);
  if (testSeeds(10).size() == 10) {  // on the whole (101 against 100 here); one answer set can go either way
    EXPECT_LE(againstLearned, againstTruth);
  }
}

TEST(RespondentNoise, RationalAnswersLeaveBetaOpenAboveAndNoAnswerGivesAReason) {
  const AnswerLearning rational = noisyImport(TeacherModel::rational(), 1, 50);
  ASSERT_TRUE(rational.noise.boltzmann);
  EXPECT_TRUE(rational.noise.boltzmann->highOpen);
  EXPECT_EQ(rational.noise.mistake->estimate, 0.0);
  EXPECT_GT(rational.noise.mistake->high, 0.0);

  const NoiseCalibration none = calibrateNoise({}, "learned");
  EXPECT_FALSE(none.boltzmann);
  EXPECT_EQ(none.unavailable, "no comparison answered A or B");
  const std::vector<double> ties{0.0, 0.0};
  EXPECT_FALSE(calibrateNoise(ties, "true_reward").mistake);
  EXPECT_THROW((void)estimateBoltzmannBeta(ties), std::invalid_argument);
}

TEST(RespondentNoise, TheEstimateMaximisesTheLikelihoodAndTheIntervalDrops192) {
  const std::vector<double> gains{0.5, -0.2, 1.0, 0.3, -0.4, 0.8, 0.1, 0.6, 0.9, -0.1, 0.7, 0.2};
  const NoiseEstimate e = estimateBoltzmannBeta(gains);
  ASSERT_FALSE(e.lowOpen || e.highOpen);
  const double top = boltzmannLogLikelihood(e.estimate, gains);
  EXPECT_GE(top, boltzmannLogLikelihood(e.estimate * 1.01, gains));
  EXPECT_GE(top, boltzmannLogLikelihood(e.estimate / 1.01, gains));
  EXPECT_NEAR(top - boltzmannLogLikelihood(e.low, gains), kProfileLikelihoodDrop, 1e-6);
  EXPECT_NEAR(top - boltzmannLogLikelihood(e.high, gains), kProfileLikelihoodDrop, 1e-6);
  const NoiseEstimate m = estimateMistakeRate(gains);
  EXPECT_EQ(m.disagreeing, 3u);
  EXPECT_DOUBLE_EQ(m.estimate, 0.25);
}

}  // namespace
}  // namespace hscot
