// The robust-EM learner: on consistent rows it is the max-margin learner; answers flipped against many others are
// flagged (posterior > 1/2) and left out, so ŵ comes back to the clean fit; an answer's rows are judged together;
// the same input gives the same result; bad settings are refused.
#include "hscot/learning/RobustEmLearner.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hscot {
namespace {

double angleBetween(const Vector& a, const Vector& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

/// n rows that w* satisfies, each with |v̂·ŵ*| ≥ 0.05 (no row on the hyperplane), d = w*.size().
Matrix cleanRows(const Vector& truth, int n, Rng& rng) {
  const auto d = truth.size();
  Matrix rows(n, d);
  for (int i = 0; i < n;) {
    Vector v(d);
    for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
    const double gain = v.normalized().dot(truth.normalized());
    if (std::abs(gain) < 0.05) continue;
    rows.row(i++) = (gain > 0 ? v : Vector(-v)).transpose();
  }
  return rows;
}

TEST(RobustEmLearner, OnConsistentRowsItIsTheMaxMarginLearner) {
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testing::testSeeds(4)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng(seed);
    Vector truth(4);
    for (Eigen::Index j = 0; j < 4; ++j) truth(j) = rng.normal();
    for (const int n : {3, 12, 40}) {
      const Matrix rows = cleanRows(truth, n, rng);
      const LearnerResult plain = learnReward(rows, *solver);
      const LearnerResult robust = learnRobustEm(LearnerInput{rows, {}, seed, 1}, *solver);
      ASSERT_TRUE(robust.robust.has_value());
      EXPECT_TRUE(robust.robust->distrusted.empty());
      EXPECT_TRUE(robust.robust->converged);
      EXPECT_EQ(robust.robust->iterations, 1);
      EXPECT_EQ(robust.status, plain.status);
      ASSERT_EQ(robust.weights.size(), 4);
      EXPECT_LE((robust.weights - plain.weights).lpNorm<Eigen::Infinity>(), 1e-9) << "n = " << n;
      for (const double rho : robust.robust->mistakePosterior) EXPECT_LE(rho, 0.2 + 1e-12);  // ρ < p (header)
    }
  }
}

TEST(RobustEmLearner, FlagsPlantedFlipsAndRecoversTheCleanFit) {
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testing::testSeeds(5)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng(seed);
    Vector truth(4);
    for (Eigen::Index j = 0; j < 4; ++j) truth(j) = rng.normal();
    Matrix rows = cleanRows(truth, 40, rng);
    // Flip three answers the truth holds with a clear margin (a confident mistake each).
    std::vector<std::size_t> flipped;
    for (Eigen::Index i = 0; i < rows.rows() && flipped.size() < 3; ++i)
      if (rows.row(i).normalized().dot(truth.normalized()) > 0.3) {
        rows.row(i) *= -1.0;
        flipped.push_back(static_cast<std::size_t>(i));
      }
    ASSERT_EQ(flipped.size(), 3u);
    Matrix clean(rows.rows() - 3, 4);
    for (Eigen::Index i = 0, k = 0; i < rows.rows(); ++i)
      if (std::find(flipped.begin(), flipped.end(), static_cast<std::size_t>(i)) == flipped.end())
        clean.row(k++) = rows.row(i);
    const LearnerResult cleanFit = learnReward(clean, *solver);
    const LearnerResult trusting = learnReward(rows, *solver);
    const LearnerResult robust = learnRobustEm(LearnerInput{rows, {}, seed, 1}, *solver);
    ASSERT_TRUE(robust.robust.has_value());
    for (const std::size_t f : flipped)
      EXPECT_NE(std::find(robust.robust->distrusted.begin(), robust.robust->distrusted.end(), f),
                robust.robust->distrusted.end())
          << "flipped row " << f << " is not flagged";
    EXPECT_LE(robust.robust->distrusted.size(), flipped.size() + 2);
    for (std::size_t k = 0; k < robust.robust->atoms.size(); ++k) {
      const bool left = std::find(robust.robust->distrusted.begin(), robust.robust->distrusted.end(),
                                  robust.robust->atoms[k]) != robust.robust->distrusted.end();
      EXPECT_EQ(left, robust.robust->mistakePosterior[k] > 0.5) << "atom " << robust.robust->atoms[k];
    }
    EXPECT_LT(angleBetween(robust.weights, cleanFit.weights), 0.1);
    EXPECT_LE(angleBetween(robust.weights, cleanFit.weights), angleBetween(trusting.weights, cleanFit.weights) + 1e-9);
    EXPECT_EQ(robust.status, LearnerStatus::SoftMargin);  // the flipped rows are violated
    EXPECT_GE(robust.violatedRows, 3u);
    // Deterministic.
    const LearnerResult again = learnRobustEm(LearnerInput{rows, {}, seed, 1}, *solver);
    EXPECT_EQ(again.weights, robust.weights);
    EXPECT_EQ(again.robust->distrusted, robust.robust->distrusted);
  }
}

TEST(RobustEmLearner, JudgesAnAnswersRowsTogether) {
  // Answer 0 has two rows (one of them wrong); answers 1..6 are right. Grouped, the whole of answer 0 is flagged.
  const Matrix rows = (Matrix(8, 2) << 1.0, 0.2, -1.0, -0.1,  // answer 0: a right row and a wrong one
                       1.0, 0.5, 1.0, -0.5, 1.0, 0.3, 1.0, -0.3, 1.0, 0.0, 1.0, 0.8)
                          .finished();
  std::vector<LearnerRowSource> sources;
  for (std::size_t r = 0; r < 8; ++r) sources.push_back({r < 2 ? 0 : r - 1, Modality::Comparison});
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  const LearnerResult robust = learnRobustEm(LearnerInput{rows, sources, 1, 1}, *solver);
  ASSERT_TRUE(robust.robust.has_value());
  EXPECT_EQ(robust.robust->atoms.size(), 7u);
  EXPECT_EQ(robust.robust->distrusted, std::vector<std::size_t>{0});
  EXPECT_GT(robust.weights(0), 0.0);
}

TEST(RobustEmLearner, IsRegisteredAndRefusesBadSettings) {
  const LearnerEntry& entry = learnerNamed("robust-em");
  EXPECT_TRUE(entry.atomRows);
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  const Matrix rows = (Matrix(2, 2) << 1.0, 0.0, 0.0, 1.0).finished();
  LearnerOptions bad;
  bad.robustMistakeRate = 0.5;
  EXPECT_THROW((void)learnRobustEm(LearnerInput{rows, {}, 1, 1}, *solver, bad), std::invalid_argument);
  bad = {};
  bad.robustBeta = 0.0;
  EXPECT_THROW((void)learnRobustEm(LearnerInput{rows, {}, 1, 1}, *solver, bad), std::invalid_argument);
  bad = {};
  bad.robustIterations = 0;
  EXPECT_THROW((void)learnRobustEm(LearnerInput{rows, {}, 1, 1}, *solver, bad), std::invalid_argument);
  const std::vector<LearnerRowSource> tooFew{{0, Modality::Comparison}};
  EXPECT_THROW((void)learnRobustEm(LearnerInput{rows, tooFew, 1, 1}, *solver), std::invalid_argument);
  // No rows: nothing learnt, nothing distrusted.
  const LearnerResult empty = learnRobustEm(LearnerInput{Matrix(0, 3), {}, 1, 1}, *solver);
  EXPECT_EQ(empty.status, LearnerStatus::EmptyInput);
  EXPECT_EQ(empty.weights.size(), 3);
  EXPECT_TRUE(empty.robust->distrusted.empty());
}

}  // namespace
}  // namespace hscot
