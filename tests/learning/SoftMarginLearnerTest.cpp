// The soft-margin learner: it gives up a wrong row that the max-margin learner must obey, equals the max-margin fit
// when no row may be given up, and rejects bad settings.
#include "hscot/learning/SoftMarginLearner.hpp"

#include "TestMatrices.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hscot {
namespace {

double angleTo(const Vector& w, const Vector& truth) { return std::acos(w.normalized().dot(truth.normalized())); }

TEST(SoftMarginLearner, GivesUpAWrongRowTheMaxMarginLearnerObeys) {
  // w* = e1; three right rows and one wrong one (w*·v = −0.2 < 0) that the others can still satisfy.
  const Matrix rows = testing::rowsOf({{1.0, 0.3}, {1.0, -0.3}, {1.0, 0.1}, {-0.2, 1.0}});
  const Vector truth = Vector::Unit(2, 0);
  auto clp = makeDefaultLpSolver();
  const LearnerResult hard = learnReward(rows, *clp);
  ASSERT_EQ(hard.status, LearnerStatus::Separated);  // it obeys the wrong row
  LearnerOptions options;
  options.softMarginPenalty = 2.0;  // at most half of the rows inside the margin
  const LearnerResult soft = learnSoftMargin(rows, *clp, options);
  EXPECT_EQ(soft.status, LearnerStatus::SoftMargin);
  EXPECT_NEAR(soft.weights.lpNorm<1>(), 1.0, 1e-9);
  EXPECT_LT(angleTo(soft.weights, truth), angleTo(hard.weights, truth) - 0.1);
  // The right rows hold with a margin the wrong one does not get.
  const Vector margins = rows.rowwise().normalized() * soft.weights;
  EXPECT_GT(margins.head(3).minCoeff(), margins(3));
}

TEST(SoftMarginLearner, WithoutRoomToGiveUpItIsTheMaxMarginFit) {
  // C ≥ n: no row may lie inside the margin while the rows are separable, so t is the max-margin t*.
  const Matrix rows = testing::rowsOf({{2.0, 0.0}, {0.6, 0.8}});
  auto clp = makeDefaultLpSolver();
  LearnerOptions options;
  options.softMarginPenalty = 10.0;
  const LearnerResult soft = learnSoftMargin(rows, *clp, options);
  EXPECT_EQ(soft.status, LearnerStatus::Separated);
  EXPECT_NEAR(soft.margin, 2.0 / 3.0, 1e-9);
  // Through the registry, with the key it reads.
  const LearnerEntry& entry = learnerNamed("soft-margin");
  EXPECT_EQ(entry.options.front().name, "penalty");
  EXPECT_NEAR(entry.learn(LearnerInput{rows, {}, 0, 1}, *clp, options).margin, 2.0 / 3.0, 1e-9);
}

TEST(SoftMarginLearner, BadInputThrows) {
  auto clp = makeDefaultLpSolver();
  LearnerOptions options;
  options.softMarginPenalty = 0.5;
  EXPECT_THROW((void)learnSoftMargin(testing::rowsOf({{1.0, 0.0}}), *clp, options), std::invalid_argument);
  EXPECT_THROW((void)learnSoftMargin(Matrix(2, 0), *clp), std::invalid_argument);
  EXPECT_EQ(learnSoftMargin(Matrix::Zero(2, 3), *clp).status, LearnerStatus::EmptyInput);
}

}  // namespace
}  // namespace hscot
