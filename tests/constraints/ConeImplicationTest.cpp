// coneImplies: Farkas-consistent answers with witnesses, trivial cases, solver failure visible, bad input rejected.
#include "hscot/constraints/ConeImplication.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"
#include "lp/GlpkSolver.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

class AlwaysFails final : public LpSolver {
 public:
  LpResult solve(const LpProblem&) override { return {}; }
};

Matrix rowsOf(std::initializer_list<std::initializer_list<double>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (const double value : row) m(i, j++) = value;
    ++i;
  }
  return m;
}

TEST(ConeImplication, QuadrantImpliesItsPositiveCombinationsOnly) {
  const auto solver = makeClpSolver();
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
  const auto solver = makeClpSolver();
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
  const auto clp = makeClpSolver();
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
  AlwaysFails failing;
  const ConeImplicationResult result = coneImplies(rowsOf({{1.0, 0.0}}), Vector{{0.0, 1.0}}, failing);
  EXPECT_EQ(result.status, ImplicationStatus::SolverFailed);
  EXPECT_EQ(result.lpStatus, LpStatus::Failed);
  EXPECT_FALSE(result.implied());
}

TEST(ConeImplication, RejectsBadInput) {
  const auto solver = makeClpSolver();
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, 0.0}}), Vector::Ones(3), *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, std::nan("")}}), Vector::Ones(2), *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(rowsOf({{1.0, 0.0}}), Vector{{1.0, INFINITY}}, *solver), std::invalid_argument);
  EXPECT_THROW((void)coneImplies(Matrix(2, 0), Vector(0), *solver), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
