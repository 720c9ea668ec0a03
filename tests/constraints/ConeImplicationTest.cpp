// coneImplies: Farkas-consistent answers with witnesses, trivial cases, solver failure visible, bad input rejected.
#include "hscot/constraints/ConeImplication.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hscot {
namespace {

using testing::rowsOf;

using testing::seedTrace;
using testing::testSeeds;

class AlwaysFailingLp final : public LpSolver {
 public:
  LpResult solve(const LpProblem&) override { return {}; }
};

TEST(ConeImplication, QuadrantImpliesItsPositiveCombinationsOnly) {
  const auto solver = makeDefaultLpSolver();
  const Matrix quadrant = rowsOf({{1.0, 0.0}, {0.0, 1.0}});
  const ConeImplicationResult sum = coneImplies(quadrant, Vector{{1.0, 1.0}}, *solver);
  EXPECT_EQ(sum.status, ImplicationStatus::Implied);
  EXPECT_TRUE(sum.implied());
  EXPECT_NEAR(sum.minimum, 0.0, 1e-12);
  const Vector u = Vector::Unit(2, 0) - Vector::Unit(2, 1);
  const ConeImplicationResult difference = coneImplies(quadrant, u, *solver);
  ASSERT_EQ(difference.status, ImplicationStatus::NotImplied) << toString(difference.status);
  EXPECT_NEAR(difference.minimum, -1.0, 1e-9);  // w = (0, 1)
  ASSERT_EQ(difference.witness.size(), 2);
  EXPECT_GE((quadrant * difference.witness).minCoeff(), -1e-9);
  EXPECT_LT(u.dot(difference.witness), -0.5);
  EXPECT_EQ(toString(ImplicationStatus::NotImplied), "not-implied");
}

TEST(ConeImplication, EqualitiesEmptySetsAndZero) {
  const auto solver = makeDefaultLpSolver();
  // x ≥ 0 and −x ≥ 0 pin w to the y-axis and y ≥ 0 halves it: C = {(0, y) : y ≥ 0}.
  const Matrix pinned = rowsOf({{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}});
  EXPECT_TRUE(coneImplies(pinned, Vector{{-3.0, 0.5}}, *solver).implied());
  EXPECT_TRUE(coneImplies(pinned, Vector{{7.0, 0.0}}, *solver).implied());
  EXPECT_FALSE(coneImplies(pinned, Vector{{0.0, -1.0}}, *solver).implied());
  // No rows: C = R^d, only u = 0 is implied.
  const Matrix none(0, 3);
  EXPECT_FALSE(coneImplies(none, Vector{{0.0, 1.0, 0.0}}, *solver).implied());
  EXPECT_TRUE(coneImplies(none, Vector::Zero(3), *solver).implied());
  // The tolerance is relative to ‖u‖₂: a tiny u is decided like a unit one.
  EXPECT_FALSE(coneImplies(pinned, Vector{{0.0, -1e-6}}, *solver).implied());
}

TEST(ConeImplication, MatchesFarkasOnRandomCones) {
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("implication");
    for (int k = 0; k < 60; ++k) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(5));
      const Eigen::Index n = 1 + static_cast<Eigen::Index>(rng.below(8));
      Matrix V(n, d);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < d; ++j) V(i, j) = rng.normal();
      // A non-negative combination of the rows is implied (Farkas, easy direction).
      Vector lambda(n);
      for (Eigen::Index i = 0; i < n; ++i) lambda(i) = rng.uniform();
      const Vector inside = V.transpose() * lambda;
      EXPECT_TRUE(coneImplies(V, inside, *clp).implied());
      EXPECT_TRUE(coneImplies(V, inside, *glpk).implied());
      // A vector with a witness w (V w > 0 but u·w < 0) is not implied, and both backends say so.
      Vector w(d);
      for (Eigen::Index j = 0; j < d; ++j) w(j) = rng.normal();
      for (Eigen::Index i = 0; i < n; ++i)
        if (V.row(i).dot(w) < 0) V.row(i) *= -1.0;
      Vector u(d);
      for (Eigen::Index j = 0; j < d; ++j) u(j) = rng.normal();
      if (u.dot(w) > 0) u = -u;
      const ConeImplicationResult a = coneImplies(V, u, *clp), b = coneImplies(V, u, *glpk);
      EXPECT_EQ(a.status, ImplicationStatus::NotImplied);
      EXPECT_EQ(b.status, ImplicationStatus::NotImplied);
      EXPECT_NEAR(a.minimum, b.minimum, 1e-7);
      EXPECT_GE((V * a.witness).minCoeff(), -1e-8);
    }
  }
}

TEST(ConeImplication, SolverFailureIsVisible) {
  AlwaysFailingLp failing;
  const ConeImplicationResult result = coneImplies(rowsOf({{1.0, 0.0}}), Vector{{0.0, 1.0}}, failing);
  EXPECT_EQ(result.status, ImplicationStatus::SolverFailed);
  EXPECT_EQ(result.lpStatus, LpStatus::Failed);
  EXPECT_FALSE(result.implied());
}

/// Answers like a simplex code on a nearly degenerate cone: "optimal" with a tiny point whose negative objective is an
/// artefact (scaled to the box it violates the rows), until reset() — then it answers like CLP. `persistent`: never.
class ArtefactThenTruth final : public LpSolver {
 public:
  explicit ArtefactThenTruth(bool persistent) : persistent_(persistent) {}
  LpResult solve(const LpProblem& problem) override {
    ++calls;
    if (persistent_ || resets == 0) {
      LpResult fake;
      fake.status = LpStatus::Optimal;
      fake.x = -1e-8 * problem.objective;  // violates the rows once scaled to ‖x‖∞ = 1
      fake.objective = problem.objective.dot(fake.x);
      return fake;
    }
    return clp_->solve(problem);
  }
  void reset() override { ++resets; }
  int calls = 0, resets = 0;

 private:
  bool persistent_;
  std::unique_ptr<LpSolver> clp_ = makeDefaultLpSolver();
};

TEST(ConeImplication, InconsistentAnswersAreCheckedFromScratch) {
  // C = {w₁ ≥ 0, w₂ ≥ 0} implies u = (1, 1); the artefact claims u·x = −2e-8 < −tol at a point outside C.
  const Matrix quadrant = rowsOf({{1.0, 0.0}, {0.0, 1.0}});
  const Vector u{{1.0, 1.0}};
  ArtefactThenTruth once(false);
  const ConeImplicationResult result = coneImplies(quadrant, u, once);
  EXPECT_EQ(result.status, ImplicationStatus::Implied);
  EXPECT_EQ(once.resets, 1);
  EXPECT_EQ(once.calls, 2);
  ArtefactThenTruth always(true);
  EXPECT_EQ(coneImplies(quadrant, u, always).status, ImplicationStatus::SolverFailed);
  // A genuine witness is accepted at once: u = (1, −1) is violated at w = (0, 1).
  ArtefactThenTruth honest(false);
  honest.reset();
  EXPECT_EQ(coneImplies(quadrant, Vector{{1.0, -1.0}}, honest).status, ImplicationStatus::NotImplied);
  EXPECT_EQ(honest.calls, 1);
}

TEST(ConeImplication, DecideImplicationLpChecksTheShape) {
  const auto solver = makeDefaultLpSolver();
  LpProblem lp = LpProblem::withVariables(2, -1.0, 1.0);
  lp.objective = Vector{{1.0, -1.0}};
  lp.addRow(Vector{{1.0, 0.0}}, 0.0, kLpInfinity);
  lp.addRow(Vector{{0.0, 1.0}}, -kLpInfinity, kLpInfinity);  // switched off
  const ConeImplicationResult result = decideImplicationLp(lp, *solver);
  EXPECT_EQ(result.status, ImplicationStatus::NotImplied);  // only w₁ ≥ 0 is active
  EXPECT_NEAR(result.minimum, -1.0, 1e-9);                     // min w₁ − w₂ over w₁ ≥ 0 in the box: w = (0, 1)
  LpProblem wrongBox = lp;
  wrongBox.columnUpper(1) = 2.0;
  EXPECT_THROW((void)decideImplicationLp(wrongBox, *solver), std::invalid_argument);
  LpProblem wrongRow = lp;
  wrongRow.rowLower(0) = 0.5;
  EXPECT_THROW((void)decideImplicationLp(wrongRow, *solver), std::invalid_argument);
  LpProblem maximise = lp;
  maximise.sense = LpSense::Maximise;
  EXPECT_THROW((void)decideImplicationLp(maximise, *solver), std::invalid_argument);
}

TEST(ConeImplication, RejectsBadInput) {
  const auto solver = makeDefaultLpSolver();
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, 0.0}}), Vector::Ones(3), *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, std::nan("")}}), Vector::Ones(2), *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, 0.0}}), Vector{{1.0, INFINITY}}, *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(Matrix(2, 0), Vector(0), *solver), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
