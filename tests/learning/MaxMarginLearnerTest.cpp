#include "hscot/learning/MaxMarginLearner.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "feedback/FeedbackFixtures.hpp"
#include "learning/OptimalFace.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot {
namespace {

using testing::rowsOf;

// Feasibility slack of the LP answers (the backends work to tolerance::kLpFeasibility = 1e-9).
constexpr double kLpSlack = 1e-8;

Vector randomUnit(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v / v.norm();
}

/// n random rows v with v·w* > 0 (a random cone around w*), unnormalised (lengths in [0.5, 2]).
Matrix randomConeRows(Rng& rng, const Vector& wStar, Eigen::Index n) {
  Matrix rows(n, wStar.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    Vector v = randomUnit(rng, wStar.size());
    if (v.dot(wStar) < 0.0) v = -v;
    rows.row(i) = (v * rng.uniform(0.5, 2.0)).transpose();
  }
  return rows;
}

Matrix unitRows(const Matrix& rows) {
  Matrix unit = rows;
  for (Eigen::Index i = 0; i < unit.rows(); ++i) unit.row(i) /= unit.row(i).norm();
  return unit;
}

/// The invariants of a consistent fit: ‖ŵ‖₁ ≤ 1, every row holds, the reported margin is min_i v̂_i·ŵ.
void expectConsistentFit(const LearnerResult& result, const Matrix& rows) {
  ASSERT_TRUE(result.consistent()) << toString(result.status);
  ASSERT_EQ(result.weights.size(), rows.cols());
  EXPECT_LE(result.weights.lpNorm<1>(), 1.0 + kLpSlack);
  EXPECT_GT(result.weights.lpNorm<1>(), 0.5);
  const Vector margins = unitRows(rows) * result.weights;
  EXPECT_GE(margins.minCoeff(), -kLpSlack);
  EXPECT_NEAR(result.margin, margins.minCoeff(), 1e-12);
  EXPECT_EQ(result.violatedRows, 0U);
}

TEST(MaxMarginLearner, RandomConesAreSeparatedWithTheMaxMarginAndAgreeWithGlpk) {
  auto glpk = testing::makeGlpkSolver();
  auto clp = makeDefaultLpSolver();
  for (const auto seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("learner-cones");
    for (Eigen::Index d = 2; d <= 6; ++d) {
      SCOPED_TRACE("d = " + std::to_string(d));
      const Vector wStar = randomUnit(rng, d);
      const auto n = static_cast<Eigen::Index>(rng.integer(1, 40));
      const Matrix rows = randomConeRows(rng, wStar, n);
      const LearnerResult result = learnReward(rows, *clp);
      ASSERT_EQ(result.status, LearnerStatus::Separated);
      expectConsistentFit(result, rows);
      EXPECT_GT(result.margin, 0.0);
      // ŵ is the centre of the optimal face: its margin is within the face's relative slack of t*, and the ball is
      // tight (to the same slack) when t* > 0. The face lies on the ball's boundary, so dim O < d.
      EXPECT_TRUE(result.centred);
      EXPECT_GE(result.faceDimension, 0);
      EXPECT_LT(result.faceDimension, d);
      EXPECT_NEAR(result.margin, result.primaryObjective,
                  10.0 * tolerance::kOptimalFaceSlack * result.primaryObjective + kLpSlack);
      EXPECT_NEAR(result.weights.lpNorm<1>(), 1.0, 1e-6);
      EXPECT_EQ(result.primaryLpStatus, LpStatus::Optimal);
      // The margin LP alone when its duals certify a unique optimum; else also 1/t*, at least one round of the
      // tight rows, and two LPs per coordinate of the face at most.
      EXPECT_GE(result.lpsSolved, 1U);
      if (result.lpsSolved > 1) {
        EXPECT_GE(result.lpsSolved, 3U);
      }
      EXPECT_LE(result.lpsSolved, 2U + static_cast<std::size_t>(n + 2 * d + 1) + 2U * static_cast<std::size_t>(d));
      // w*/‖w*‖₁ is feasible, so the optimum is at least its margin.
      EXPECT_GE(result.margin, (unitRows(rows) * (wStar / wStar.lpNorm<1>())).minCoeff() - kLpSlack);

      const LearnerResult other = learnReward(rows, *glpk);
      ASSERT_EQ(other.status, LearnerStatus::Separated);
      EXPECT_NEAR(other.margin, result.margin, 1e-7);
      EXPECT_LT((other.weights - result.weights).lpNorm<Eigen::Infinity>(), 1e-6);  // the same ŵ, not just t*
    }
  }
}

TEST(MaxMarginLearner, RowsFromRationalFeedbackOnGridWorldAreFitWithoutViolations) {
  const auto& fixture = testing::registryFixture("gridworld");
  auto clp = makeDefaultLpSolver();
  auto glpk = testing::makeGlpkSolver();
  const FeedbackSettings settings = testing::smallSettings(24);
  for (const auto seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    for (const std::vector<int>& training : {std::vector<int>{0}, std::vector<int>{3, 7}, std::vector<int>{1, 2, 5}}) {
      const CandidateAtoms candidates =
          generateCandidateAtoms(fixture.family, fixture.solved, training, settings, seed, 2);
      std::vector<Vector> all;
      for (const auto& environment : candidates.environments)
        for (const Atom& atom : environment.atoms)
          if (atom.consistentWithTruth) all.insert(all.end(), atom.rows.begin(), atom.rows.end());
      ASSERT_FALSE(all.empty());
      Matrix rows(static_cast<Eigen::Index>(all.size()), fixture.family.trueReward.size());
      for (std::size_t i = 0; i < all.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = all[i].transpose();

      const LearnerResult result = learnReward(rows, *clp);
      // Demonstration rows include ties ψ(s,a*) − ψ(s,b) with b also optimal, which w* meets with equality, so the
      // rows may have no interior: Separated or ZeroMarginOnly, never a fallback.
      expectConsistentFit(result, rows);
      const LearnerResult other = learnReward(rows, *glpk);
      EXPECT_EQ(other.status, result.status);
      EXPECT_NEAR(other.primaryObjective, result.primaryObjective, 1e-7);
    }
  }
}

TEST(MaxMarginLearner, HandComputedExampleForAllThreeObjectives) {
  // v1 = (1, 0), v2 = (0.6, 0.8). On the ball with w ≥ 0, w = (a, 1 − a):
  //   max-margin / maximin:  min(a, 0.6a + 0.8(1 − a)) = min(a, 0.8 − 0.2a), maximal at a = 2/3, m = 2/3;
  //   mean margin:           ½ (1.6, 0.8)·w, maximal at the vertex (1, 0) with value 0.8 (and v2·w = 0.6 ≥ ε).
  const Matrix rows = rowsOf({{2.0, 0.0}, {0.6, 0.8}});
  auto clp = makeDefaultLpSolver();

  const LearnerResult maxMargin = learnReward(rows, *clp);
  ASSERT_EQ(maxMargin.status, LearnerStatus::Separated);
  // A unique optimum: the centre of the face {margin ≥ t* − s} is within a few s of it.
  EXPECT_NEAR(maxMargin.margin, 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(maxMargin.weights(0), 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(maxMargin.weights(1), 1.0 / 3.0, 1e-8);

  LearnerOptions maximin;
  maximin.objective = LearnerObjective::ReferenceMaximin;
  const LearnerResult reference = learnReward(rows, *clp, maximin);
  ASSERT_EQ(reference.status, LearnerStatus::Separated);
  EXPECT_NEAR(reference.primaryObjective, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(reference.weights(0), 2.0 / 3.0, 1e-9);

  LearnerOptions mean;
  mean.objective = LearnerObjective::ReferenceMeanMargin;
  const LearnerResult gridworld = learnReward(rows, *clp, mean);
  ASSERT_EQ(gridworld.status, LearnerStatus::Separated);
  EXPECT_NEAR(gridworld.primaryObjective, 0.8, 1e-9);
  EXPECT_NEAR(gridworld.weights(0), 1.0, 1e-9);
  EXPECT_NEAR(gridworld.weights(1), 0.0, 1e-9);
  EXPECT_NEAR(gridworld.margin, 0.6, 1e-9);
}

TEST(LearnerRegistry, EachEntryRunsItsObjectiveWhateverTheOptionsSay) {
  // The hand-computed example above, through the registry: an entry sets its own objective.
  const Matrix rows = rowsOf({{2.0, 0.0}, {0.6, 0.8}});
  auto clp = makeDefaultLpSolver();
  LearnerOptions misleading;
  misleading.objective = LearnerObjective::ReferenceMeanMargin;  // ignored: the entry decides
  ASSERT_EQ(learnerRegistry().front().name, "max-margin");
  const LearnerInput input{rows, {}, 0, 1};
  EXPECT_NEAR(learnerNamed("max-margin").learn(input, *clp, misleading).weights(0), 2.0 / 3.0, 1e-8);
  EXPECT_NEAR(learnerNamed("reference-maximin").learn(input, *clp, misleading).weights(0), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(learnerNamed("reference-mean-margin").learn(input, *clp, {}).weights(0), 1.0, 1e-9);
  EXPECT_TRUE(learnerNamed("reference-mean-margin").irredundantRows);
  EXPECT_TRUE(learnerNamed("reference-maximin").irredundantRows);
  EXPECT_FALSE(learnerNamed("max-margin").irredundantRows);
  EXPECT_EQ(learnerNamed("max-margin").options.size(), 1U);
  EXPECT_TRUE(learnerNamed("bayesian").atomRows);
  EXPECT_EQ(findLearner("birl"), nullptr);
  try {
    (void)learnerNamed("birl");
    ADD_FAILURE() << "an unknown learner was found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: max-margin, soft-margin, bayesian, reference-mean-margin, "
                                         "reference-maximin"),
              std::string::npos)
        << e.what();
  }
}

TEST(MaxMarginLearner, ReferenceEpsilonAboveTheMarginGivesTheAuthorsZeroOnlyWhenAsked) {
  // v1 = (1, 0), v2 ∝ (−1, 1e-5): the cone 0 ≤ w1 ≤ 1e-5 w2 is thin, its max margin (~5e-6) is below ε = 1e-3.
  const Matrix rows = rowsOf({{1.0, 0.0}, {-1.0, 1e-5}});
  auto clp = makeDefaultLpSolver();
  for (const auto objective : {LearnerObjective::ReferenceMeanMargin, LearnerObjective::ReferenceMaximin}) {
    SCOPED_TRACE(std::string(toString(objective)));
    LearnerOptions options;
    options.objective = objective;
    options.referenceEpsilon = kReferenceBaselineEpsilon;
    options.referenceZeroOnFailure = true;
    const LearnerResult authors = learnReward(rows, *clp, options);
    EXPECT_EQ(authors.status, LearnerStatus::ReferenceZero);
    EXPECT_EQ(authors.primaryLpStatus, LpStatus::Infeasible);
    EXPECT_TRUE(authors.weights.isZero());

    options.referenceZeroOnFailure = false;
    const LearnerResult ours = learnReward(rows, *clp, options);
    EXPECT_TRUE(ours.primaryFellBack);
    EXPECT_EQ(ours.status, LearnerStatus::Separated);
    expectConsistentFit(ours, rows);
    EXPECT_GT(ours.margin, 0.0);
  }
}

TEST(MaxMarginLearner, AConstantRewardIsNeverAConsistentFit) {
  // Rows whose entries sum to zero (E-stops of one-hot features: equal-length prefixes) that tie every pair: the cone
  // is the line of the constant reward (1, 1, 1, 1), its own lineality space. ŵ = ¼·1 meets every row with 0.
  auto clp = makeDefaultLpSolver();
  const Matrix rows = rowsOf({{1, -1, 0, 0}, {-1, 1, 0, 0}, {0, 0, 1, -1}, {0, 0, -1, 1}, {1, 0, -1, 0}, {-1, 0, 1, 0}});
  for (const char* objective : {"max-margin", "soft-margin", "bayesian"}) {
    SCOPED_TRACE(objective);
    const LearnerResult result = learnerNamed(objective).learn(LearnerInput{rows, {}, 7, 1}, *clp, LearnerOptions{});
    EXPECT_FALSE(result.consistent());
    if (std::string_view(objective) == "max-margin") {
      EXPECT_EQ(result.status, LearnerStatus::NotIdentified);
      EXPECT_TRUE(result.degenerate);
      EXPECT_NEAR(result.weights.cwiseAbs().minCoeff(), 0.25, 1e-9);
    }
    // Whatever a learner returns, a degenerate ŵ is one that no row sees.
    if (result.degenerate) {
      EXPECT_LE((rows * result.weights).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(MaxMarginLearner, EqualityRowsGiveARelativeInteriorFit) {
  auto clp = makeDefaultLpSolver();
  // ±e1 force w1 = 0; e2 then has margin 1 at ŵ = e2.
  const LearnerResult pinned = learnReward(rowsOf({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}}), *clp);
  ASSERT_EQ(pinned.status, LearnerStatus::ZeroMarginOnly);
  EXPECT_NEAR(pinned.weights(0), 0.0, 1e-12);
  EXPECT_NEAR(pinned.weights(1), 1.0, 1e-8);
  EXPECT_NEAR(pinned.margin, 0.0, 1e-12);
  EXPECT_EQ(pinned.equalityRows, 2U);
  EXPECT_EQ(pinned.violatedRows, 0U);
  EXPECT_NEAR(pinned.primaryObjective, 0.0, 1e-9);

  // Only ±e1 in d = 2: the cone is the line w1 = 0, its own lineality space; ŵ = +e2 (sign rule) sees no row, so it
  // is reported as not identified, never as a consistent fit.
  const LearnerResult line = learnReward(rowsOf({{1, 0}, {-1, 0}}), *clp);
  ASSERT_EQ(line.status, LearnerStatus::NotIdentified);
  EXPECT_TRUE(line.degenerate);
  EXPECT_FALSE(line.consistent());
  EXPECT_NEAR(line.weights(0), 0.0, 1e-12);
  EXPECT_NEAR(line.weights(1), 1.0, 1e-12);
  EXPECT_FALSE(pinned.degenerate);

  // Random: a cone around w* plus tie pairs ±u with u ⟂ w* (what demonstration ties produce).
  for (const auto seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("learner-ties");
    for (Eigen::Index d = 3; d <= 6; ++d) {
      const Vector wStar = randomUnit(rng, d);
      Matrix cone = randomConeRows(rng, wStar, 12);
      Vector u = randomUnit(rng, d);
      u -= u.dot(wStar) * wStar;
      u /= u.norm();
      Matrix rows(cone.rows() + 2, d);
      rows << cone, u.transpose(), -u.transpose();
      const LearnerResult result = learnReward(rows, *clp);
      ASSERT_EQ(result.status, LearnerStatus::ZeroMarginOnly);
      expectConsistentFit(result, rows);
      EXPECT_NEAR(u.dot(result.weights), 0.0, 1e-8);
      EXPECT_GE(result.equalityRows, 2U);
    }
  }
}

TEST(MaxMarginLearner, ContradictoryRowsGiveANonZeroSoftMarginFit) {
  auto clp = makeDefaultLpSolver();
  // w1 ≥ 0, w2 ≥ 0, w1 + w2 ≤ 0: only w = 0 satisfies all three.
  const Matrix triangle = rowsOf({{1, 0}, {0, 1}, {-1, -1}});
  const LearnerResult result = learnReward(triangle, *clp);
  ASSERT_EQ(result.status, LearnerStatus::SoftMargin);
  EXPECT_NEAR(result.weights.lpNorm<1>(), 1.0, 1e-12);
  EXPECT_GE(result.violatedRows, 1U);
  EXPECT_LT(result.margin, 0.0);
  EXPECT_FALSE(result.consistent());

  // A noisy teacher: a cone around w* plus d rows answered both ways (±v, spanning R^d) — only w = 0 is left.
  for (const auto seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("learner-noise");
    for (Eigen::Index d = 2; d <= 6; ++d) {
      const Vector wStar = randomUnit(rng, d);
      const Matrix cone = randomConeRows(rng, wStar, 20);
      Matrix rows(cone.rows() + 2 * d, d);
      rows.topRows(cone.rows()) = cone;
      for (Eigen::Index k = 0; k < d; ++k) {
        const Vector v = randomUnit(rng, d);
        rows.row(cone.rows() + 2 * k) = v.transpose();
        rows.row(cone.rows() + 2 * k + 1) = -v.transpose();
      }
      const LearnerResult noisy = learnReward(rows, *clp);
      ASSERT_EQ(noisy.status, LearnerStatus::SoftMargin);
      EXPECT_NEAR(noisy.weights.lpNorm<1>(), 1.0, 1e-12);
      EXPECT_GE(noisy.violatedRows, 1U);
      EXPECT_GE(noisy.equalityRows, 1U);  // implicit equalities were found before C = {0} was established
      EXPECT_EQ(noisy.primaryLpStatus, LpStatus::Optimal);
      EXPECT_NEAR(noisy.primaryObjective, 0.0, 1e-8);
    }
  }
}

TEST(MaxMarginLearner, EmptyAndZeroRowsGiveEmptyInput) {
  auto clp = makeDefaultLpSolver();
  const LearnerResult empty = learnReward(Matrix(0, 3), *clp);
  EXPECT_EQ(empty.status, LearnerStatus::EmptyInput);
  ASSERT_EQ(empty.weights.size(), 3);
  EXPECT_TRUE(empty.weights.isZero());
  EXPECT_TRUE(std::isnan(empty.margin));
  EXPECT_EQ(empty.lpsSolved, 0U);

  const LearnerResult zeros = learnReward(Matrix::Zero(4, 2), *clp);
  EXPECT_EQ(zeros.status, LearnerStatus::EmptyInput);
  EXPECT_EQ(zeros.zeroRows, 4U);
  EXPECT_EQ(zeros.usedRows, 0U);

  // Zero rows among real ones are dropped and counted.
  const LearnerResult mixed = learnReward(rowsOf({{0, 0}, {1, 1}}), *clp);
  EXPECT_EQ(mixed.status, LearnerStatus::Separated);
  EXPECT_EQ(mixed.zeroRows, 1U);
  EXPECT_EQ(mixed.usedRows, 1U);
}

TEST(MaxMarginLearner, BadInputThrowsNamingThePlace) {
  auto clp = makeDefaultLpSolver();
  Matrix rows = rowsOf({{1, 0}, {0, 1}});
  rows(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)learnReward(rows, *clp);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1"), std::string::npos) << e.what();
  }
  rows(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)learnReward(rows, *clp), std::invalid_argument);
  EXPECT_THROW((void)learnReward(Matrix(2, 0), *clp), std::invalid_argument);
  LearnerOptions options;
  options.objective = LearnerObjective::ReferenceMaximin;
  options.referenceEpsilon = 0.0;
  EXPECT_THROW((void)learnReward(rowsOf({{1, 0}}), *clp, options), std::invalid_argument);
  options = {};
  options.softMarginTarget = 0.0;
  EXPECT_THROW((void)learnReward(rowsOf({{1, 0}}), *clp, options), std::invalid_argument);
}

TEST(MaxMarginLearner, DeterministicAcrossSolverObjects) {
  Rng rng = Rng(testing::testSeeds(1).front()).child("learner-determinism");
  const Vector wStar = randomUnit(rng, 4);
  const Matrix rows = randomConeRows(rng, wStar, 25);
  auto first = makeDefaultLpSolver();
  auto second = makeDefaultLpSolver();
  (void)learnReward(randomConeRows(rng, wStar, 7), *second);  // a solver that has seen another problem
  const LearnerResult a = learnReward(rows, *first);
  const LearnerResult b = learnReward(rows, *second);
  EXPECT_EQ(a.status, b.status);
  EXPECT_TRUE(a.weights == b.weights);
}

TEST(MaxMarginLearner, RowsBeyondTheSquareRootOfTheLargestDoubleKeepTheirDirection) {
  // ‖v‖₂ of entries near 1e154 overflows; the rows are scaled before they are normalised, so ŵ satisfies them.
  for (const double scale : {1.0, 1e154, 1e300}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    Matrix rows(3, 3);
    rows << 1.0, -0.5, 0.2, 0.3, 1.0, -0.1, -0.2, 0.4, 1.0;
    const Matrix scaled = rows * scale;
    const auto solver = makeDefaultLpSolver();
    const LearnerResult learned = learnReward(scaled, *solver, {});
    ASSERT_EQ(learned.status, LearnerStatus::Separated);
    EXPECT_EQ(learned.violatedRows, 0u);
    EXPECT_TRUE(learned.weights.allFinite());
    for (Eigen::Index i = 0; i < rows.rows(); ++i) EXPECT_GT(rows.row(i).dot(learned.weights), 0.0) << "row " << i;
    const LearnerResult unscaled = learnReward(rows, *solver, {});
    EXPECT_LT((learned.weights - unscaled.weights).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

}  // namespace
}  // namespace hscot


namespace hscot {
namespace {

TEST(MaxMarginLearner, AUniqueOptimumWhateverTheBackend) {
  // One row (1, 1, 0): t = w1 + w2 is maximal (t* = 1) on the whole edge {w1 + w2 = 1, w ≥ 0, w3 = 0} of the L1
  // ball. Its centre (½, ½, 0) is ŵ for CLP and GLPK alike; without centring each returns some point of the edge.
  const Matrix rows = testing::rowsOf({{1.0, 1.0, 0.0}});
  auto clp = makeDefaultLpSolver();
  auto glpk = testing::makeGlpkSolver();
  for (LpSolver* solver : {clp.get(), glpk.get()}) {
    const LearnerResult centred = learnReward(rows, *solver);
    ASSERT_EQ(centred.status, LearnerStatus::Separated);
    EXPECT_TRUE(centred.centred);
    EXPECT_NEAR(centred.weights(0), 0.5, 1e-8);
    EXPECT_NEAR(centred.weights(1), 0.5, 1e-8);
    EXPECT_NEAR(centred.weights(2), 0.0, 1e-8);
    LearnerOptions vertex;
    vertex.uniqueOptimum = false;
    const LearnerResult plain = learnReward(rows, *solver, vertex);
    EXPECT_FALSE(plain.centred);
    EXPECT_NEAR(plain.weights(0) + plain.weights(1), 1.0, 1e-9);
  }
  // With an equality row the centre lies in the relative interior too: ±e3 pin w3 = 0, (1, 1, 0) as above.
  const LearnerResult pinned = learnReward(testing::rowsOf({{0, 0, 1}, {0, 0, -1}, {1, 1, 0}}), *clp);
  ASSERT_EQ(pinned.status, LearnerStatus::ZeroMarginOnly);
  EXPECT_TRUE(pinned.centred);
  EXPECT_NEAR(pinned.weights(0), 0.5, 1e-8);
  EXPECT_NEAR(pinned.weights(1), 0.5, 1e-8);
}

TEST(MaxMarginLearner, ACertifiedUniqueOptimumIsTheFaceSearchsCentreOnEitherBackend) {
  // Wide Gaussian rows: the optimum is a single point, which the margin LP's duals certify, so ŵ is the LP's vertex
  // solved again from its active rows (face dimension 0). The face search (the slab of relative width 1e-8 around
  // the optimum, centred at tolerance kFaceTight) finds a thin face around the same point: its centre lies within
  // 1e-5 of ŵ. GLPK's certified vertex is ŵ to rounding.
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("certified-vertex");
    for (const Eigen::Index n : {8, 30}) {
      Matrix rows(n, 2 * n);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < 2 * n; ++j) rows(i, j) = rng.normal();
      auto clp = makeDefaultLpSolver();
      auto glpk = testing::makeGlpkSolver();
      const LearnerResult a = learnReward(rows, *clp);
      const LearnerResult b = learnReward(rows, *glpk);
      ASSERT_EQ(a.status, LearnerStatus::Separated);
      EXPECT_TRUE(a.centred);
      EXPECT_EQ(a.faceDimension, 0);
      EXPECT_EQ(b.faceDimension, 0);
      EXPECT_LE((a.weights - b.weights).lpNorm<Eigen::Infinity>(), 1e-12) << n << " rows";
      EXPECT_NEAR(a.weights.lpNorm<1>(), 1.0, 1e-14);
      Matrix unit(n, 2 * n);
      for (Eigen::Index i = 0; i < n; ++i) unit.row(i) = rows.row(i).normalized();
      const detail::FaceCentre searched =
          detail::optimalFaceCentre(unit, std::vector<char>(static_cast<std::size_t>(n), 1), *clp);
      ASSERT_TRUE(searched.centre.has_value());
      EXPECT_LE((*searched.centre - a.weights).lpNorm<Eigen::Infinity>(), 1e-5) << n << " rows";
    }
  }
}

}  // namespace
}  // namespace hscot
