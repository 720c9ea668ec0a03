// Cone geometry: unit rows drop exactly the zero rows; the row and null spaces are orthonormal complements of the
// right rank; the canonical null vector is unique up to nothing; Gordan's certificate finds the implicit equalities
// (and only them) on CLP and GLPK alike.
#include "hscot/constraints/ConeGeometry.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hscot {
namespace {

using testing::rowsOf;

using Index = Eigen::Index;

TEST(ConeGeometry, UnitRowsDropExactlyTheZeroRows) {
  // A short row is still a direction (rounding noise is judged where a row is formed, core/Cancellation.hpp); only
  // rows too short to normalise (‖v‖₂ < kZeroRow = 1e-150) are dropped.
  const Matrix V = rowsOf({{3.0, 4.0}, {0.0, 0.0}, {1e-160, 0.0}, {0.0, -2.0}, {1e-13, 0.0}});
  const UnitRows unit = unitRows(V);
  EXPECT_EQ(unit.kept, (std::vector<Index>{0, 3, 4}));
  ASSERT_EQ(unit.rows.rows(), 3);
  EXPECT_NEAR(unit.rows(0, 0), 0.6, 1e-15);
  EXPECT_NEAR(unit.rows(1, 1), -1.0, 1e-15);
  EXPECT_NEAR(unit.rows(2, 0), 1.0, 1e-15);
  EXPECT_TRUE(isZeroRow(V.row(2).transpose()));
  EXPECT_FALSE(isZeroRow(V.row(3).transpose()));
  EXPECT_FALSE(isZeroRow(V.row(4).transpose()));
}

TEST(ConeGeometry, RowAndNullSpacesAreOrthonormalComplements) {
  for (const std::uint64_t seed : testing::testSeeds(5)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng(seed);
    const Index d = 6;
    const Index rank = 1 + static_cast<Index>(rng.below(5));
    Matrix basis(rank, d);
    for (Index i = 0; i < rank; ++i)
      for (Index j = 0; j < d; ++j) basis(i, j) = rng.uniform(-1.0, 1.0);
    Matrix A(9, d);  // rank `rank`: combinations of the basis rows
    for (Index i = 0; i < A.rows(); ++i) {
      A.row(i).setZero();
      for (Index k = 0; k < rank; ++k) A.row(i) += rng.uniform(-1.0, 1.0) * basis.row(k);
    }
    const SpaceSplit split = splitSpace(A, d);
    EXPECT_EQ(split.rank, rank);
    ASSERT_EQ(split.rowSpace.cols(), rank);
    ASSERT_EQ(split.nullSpace.cols(), d - rank);
    EXPECT_LT((A * split.nullSpace).norm(), 1e-10);
    Matrix both(d, d);
    both << split.rowSpace, split.nullSpace;
    EXPECT_LT((both.transpose() * both - Matrix::Identity(d, d)).norm(), 1e-10);
  }
  const SpaceSplit none = splitSpace(Matrix(0, 3), 3);
  EXPECT_EQ(none.rank, 0);
  EXPECT_EQ(none.nullSpace, Matrix::Identity(3, 3));
}

TEST(ConeGeometry, TheCanonicalNullVectorHasUnitL1NormAndAPositiveLead) {
  const SpaceSplit split = splitSpace(rowsOf({{1.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}), 3);
  ASSERT_EQ(split.nullSpace.cols(), 1);
  const Vector v = canonicalNullVector(split.nullSpace);
  EXPECT_NEAR(v.lpNorm<1>(), 1.0, 1e-12);
  EXPECT_NEAR(v(0), 0.5, 1e-12);  // ±(1, −1, 0)/2, the sign with a positive first entry
  EXPECT_NEAR(v(1), -0.5, 1e-12);
  EXPECT_EQ(canonicalNullVector(-split.nullSpace), v);
}

TEST(ConeGeometry, GordanFindsTheImplicitEqualitiesOnBothBackends) {
  // ±e₂ pin w₂ = 0: they are implicit equalities; e₁ and e₁ + e₃ are not (w = (1, 0, 0) satisfies them strictly).
  const UnitRows unit = unitRows(rowsOf({{0, 1, 0}, {1, 0, 0}, {0, -1, 0}, {1, 0, 1}}));
  const std::vector<char> inequality(4, 1);
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  for (LpSolver* solver : {clp.get(), glpk.get()}) {
    const GordanCertificate certificate = gordanCertificate(unit.rows, inequality, *solver);
    ASSERT_EQ(certificate.status, LpStatus::Optimal);
    EXPECT_EQ(certificate.support, (std::vector<Index>{0, 2}));
  }
  // A full-dimensional cone has no certificate.
  const UnitRows open = unitRows(rowsOf({{1, 0}, {0, 1}, {1, 1}}));
  EXPECT_EQ(gordanCertificate(open.rows, std::vector<char>(3, 1), *clp).status, LpStatus::Infeasible);
  // With e₂ already an equality, −e₂ alone is not a certificate over the inequality rows {e₁}: infeasible.
  const UnitRows split = unitRows(rowsOf({{0, 1}, {1, 0}}));
  EXPECT_EQ(gordanCertificate(split.rows, {0, 1}, *clp).status, LpStatus::Infeasible);
}

}  // namespace
}  // namespace hscot
