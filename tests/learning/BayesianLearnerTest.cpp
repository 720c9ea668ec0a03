// The Bayesian learner: the same samples at any thread count; its posterior concentrates on w* as rational answers
// grow; a symmetric likelihood gives the symmetric answer; bad settings are errors.
#include "hscot/learning/BayesianLearner.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "feedback/FeedbackFixtures.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/learning/LearnerRegistry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

double degreesBetween(const Vector& a, const Vector& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

/// The first `count` atoms of the candidates (environment by environment), as a learner with atomRows sees them.
struct GivenAtoms {
  Matrix rows;
  std::vector<LearnerRowSource> sources;
};

GivenAtoms firstAtoms(const CandidateAtoms& candidates, std::size_t count, int d) {
  std::vector<Vector> rows;
  GivenAtoms out;
  std::size_t atom = 0;
  for (const EnvironmentCandidates& env : candidates.environments)
    for (const Atom& a : env.atoms) {
      if (atom == count) break;
      for (const Vector& v : a.rows) {
        rows.push_back(v);
        out.sources.push_back({atom, a.modality()});
      }
      ++atom;
    }
  out.rows.resize(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t i = 0; i < rows.size(); ++i) out.rows.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return out;
}

CandidateAtoms rationalCandidates(std::uint64_t seed) {
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings = testing::smallSettings(2'000);
  settings.modalities = {Modality::Demonstration, Modality::Comparison};
  return generateCandidateAtoms(fixture.family, fixture.solved, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, settings, seed, 2);
}

TEST(BayesianLearner, TheChainGivesTheSameSamplesAtOneAndTwoThreads) {
  const CandidateAtoms candidates = rationalCandidates(1337);
  const GivenAtoms given = firstAtoms(candidates, 30, 4);
  LearnerOptions options;
  options.bayesSamples = 300;
  options.bayesBurnIn = 200;
  const LearnerResult one = learnBayesian(LearnerInput{given.rows, given.sources, 42, 1}, options);
  const LearnerResult two = learnBayesian(LearnerInput{given.rows, given.sources, 42, 2}, options);
  ASSERT_TRUE(one.posterior && two.posterior);
  EXPECT_EQ(one.weights, two.weights);
  EXPECT_EQ(one.posterior->mean, two.posterior->mean);
  EXPECT_EQ(one.posterior->map, two.posterior->map);
  EXPECT_EQ(one.posterior->credibleAngleDegrees, two.posterior->credibleAngleDegrees);
  EXPECT_EQ(one.posterior->samples, 1'200U);
  const LearnerResult other = learnBayesian(LearnerInput{given.rows, given.sources, 43, 2}, options);
  EXPECT_NE(other.posterior->mean, one.posterior->mean);  // the seed matters
}

TEST(BayesianLearner, ThePosteriorConcentratesOnTheTruthAsRationalAnswersGrow) {
  const Vector& truth = testing::registryFixture("gridworld").family.trueReward;
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    const CandidateAtoms candidates = rationalCandidates(seed);
    std::vector<double> spread;
    std::vector<double> error;
    for (const std::size_t count : {3U, 30U, 300U}) {
      const GivenAtoms given = firstAtoms(candidates, count, 4);
      const LearnerResult learned = learnBayesian(LearnerInput{given.rows, given.sources, seed, 2});
      ASSERT_EQ(learned.status, LearnerStatus::Posterior);
      spread.push_back(learned.posterior->credibleAngleDegrees);
      error.push_back(degreesBetween(learned.weights, truth));
    }
    EXPECT_GT(spread[0], spread[1]);
    EXPECT_GT(spread[1], spread[2]);
    EXPECT_GT(error[0], error[2]);
    EXPECT_LT(error[2], 10.0) << "posterior mean " << error[2] << "° from w* with 300 rational atoms";
  }
}

TEST(BayesianLearner, ASymmetricLikelihoodGivesTheSymmetricAnswer) {
  // One comparison row e1 in d = 2: the posterior ∝ σ(β cos θ) is symmetric about e1, so the mean direction and
  // the MAP are e1 (to the sampling error).
  const Matrix rows = testing::rowsOf({{1.0, 0.0}});
  LearnerOptions options;
  options.bayesSamples = 4'000;
  const LearnerResult learned = learnBayesian(LearnerInput{rows, {}, 7, 1}, options);
  EXPECT_LT(degreesBetween(learned.weights, Vector::Unit(2, 0)), 5.0);
  EXPECT_LT(degreesBetween(learned.posterior->map, Vector::Unit(2, 0)), 5.0);
  EXPECT_GT(learned.posterior->acceptanceRate, 0.1);
  EXPECT_LT(learned.posterior->meanResultantLength, 1.0);
}

TEST(BayesianLearner, AMistakeRateStopsAConfidentWrongAnswerFromWinning) {
  // w* = e1: four right answers of gap 1 and one wrong answer of gap 8. Bradley–Terry trusts the wrong one (its
  // gap makes it confident); with ε = 0.2 every answer may be a uniform mistake and the four outvote it.
  const Matrix rows = testing::rowsOf({{1.0, 0.2}, {1.0, -0.2}, {1.0, 0.4}, {1.0, -0.4}, {-8.0, 0.0}});
  LearnerOptions pure;
  pure.bayesBeta = 2.0;
  LearnerOptions expecting = pure;
  expecting.bayesMistakeRate = 0.2;
  const LearnerResult trusting = learnBayesian(LearnerInput{rows, {}, 5, 1}, pure);
  const LearnerResult robust = learnBayesian(LearnerInput{rows, {}, 5, 1}, expecting);
  EXPECT_LT(trusting.weights(0), 0.0);
  EXPECT_GT(robust.weights(0), 0.0);
  EXPECT_LT(degreesBetween(robust.weights, Vector::Unit(2, 0)), 45.0);
}

TEST(BayesianLearner, BadInputThrowsAndEmptyInputLearnsNothing) {
  const Matrix rows = testing::rowsOf({{1.0, 0.0}, {0.0, 1.0}});
  const std::vector<LearnerRowSource> oneSource{{0, Modality::Comparison}};
  EXPECT_THROW((void)learnBayesian(LearnerInput{rows, oneSource, 1, 1}), std::invalid_argument);
  for (const auto& bad : std::vector<std::function<void(LearnerOptions&)>>{
           [](LearnerOptions& o) { o.bayesBeta = 0.0; }, [](LearnerOptions& o) { o.bayesChains = 0; },
           [](LearnerOptions& o) { o.bayesSamples = 0; }, [](LearnerOptions& o) { o.bayesBurnIn = -1; },
           [](LearnerOptions& o) { o.bayesMistakeRate = 1.0; },
           [](LearnerOptions& o) { o.bayesSamples = 1'000'000; }}) {
    LearnerOptions options;
    bad(options);
    EXPECT_THROW((void)learnBayesian(LearnerInput{rows, {}, 1, 1}, options), std::invalid_argument);
  }
  const Matrix zero = Matrix::Zero(3, 2);
  EXPECT_EQ(learnBayesian(LearnerInput{zero, {}, 1, 1}).status, LearnerStatus::EmptyInput);
}

TEST(BayesianLearner, ARankingIsOnePlackettLuceFactorAndTwoOfThemAComparison) {
  // Three options with returns R = w·Φ; the ranking's rows are Φ_1 − Φ_2 and Φ_2 − Φ_3 (best first).
  const Vector phi1 = (Vector(3) << 1.0, 0.2, -0.5).finished();
  const Vector phi2 = (Vector(3) << 0.3, 0.9, 0.1).finished();
  const Vector phi3 = (Vector(3) << -0.4, 0.1, 0.8).finished();
  Matrix rows(2, 3);
  rows.row(0) = (phi1 - phi2).transpose();
  rows.row(1) = (phi2 - phi3).transpose();
  const std::vector<LearnerRowSource> ranking{{0, Modality::Ranking}, {0, Modality::Ranking}};
  LearnerOptions options;
  options.bayesBeta = 2.0;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    Vector w(3);
    for (Eigen::Index j = 0; j < 3; ++j) w(j) = rng.normal();
    const Vector u = w.normalized();
    const double r1 = options.bayesBeta * u.dot(phi1), r2 = options.bayesBeta * u.dot(phi2),
                 r3 = options.bayesBeta * u.dot(phi3);
    // P(1 ≻ 2 ≻ 3) = e^{r1}/(e^{r1} + e^{r2} + e^{r3}) · e^{r2}/(e^{r2} + e^{r3}).
    const double direct = r1 - std::log(std::exp(r1) + std::exp(r2) + std::exp(r3)) + r2 -
                          std::log(std::exp(r2) + std::exp(r3));
    EXPECT_NEAR(bayesianLogLikelihood(LearnerInput{rows, ranking, 1, 1}, w, options), direct, 1e-12);
    // Two options ranked: the Bradley–Terry likelihood of the comparison row.
    const Matrix one = rows.topRows(1);
    const std::vector<LearnerRowSource> pair{{0, Modality::Ranking}};
    const std::vector<LearnerRowSource> comparison{{0, Modality::Comparison}};
    EXPECT_NEAR(bayesianLogLikelihood(LearnerInput{one, pair, 1, 1}, w, options),
                bayesianLogLikelihood(LearnerInput{one, comparison, 1, 1}, w, options), 1e-12);
    // The mistake mixture mixes each stage over the options still unplaced: 3, then 2.
    options.bayesMistakeRate = 0.2;
    const double p1 = std::exp(r1) / (std::exp(r1) + std::exp(r2) + std::exp(r3));
    const double p2 = std::exp(r2) / (std::exp(r2) + std::exp(r3));
    EXPECT_NEAR(bayesianLogLikelihood(LearnerInput{rows, ranking, 1, 1}, w, options),
                std::log(0.2 / 3 + 0.8 * p1) + std::log(0.2 / 2 + 0.8 * p2), 1e-12);
    options.bayesMistakeRate = 0.0;
  }
}

}  // namespace
}  // namespace hscot
