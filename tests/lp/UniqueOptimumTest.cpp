// The unique-optimum certificate (lp/UniqueOptimum.hpp): it holds on LPs whose optimum is a single point, never
// on LPs with a whole optimal edge, and where it holds both backends find the same optimum.
#include "hscot/lp/UniqueOptimum.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/ClpSolver.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

namespace hscot {
namespace {
namespace unique_optimum_test {  // named: a unity batch may hold other tests' helpers of the same names

using testing::makeGlpkSolver;

std::vector<std::unique_ptr<LpSolver>> bothBackends() {
  std::vector<std::unique_ptr<LpSolver>> solvers;
  solvers.push_back(makeClpSolver());
  solvers.push_back(makeGlpkSolver());
  return solvers;
}

/// min c·x s.t. rows·x ≥ 1 (each row), x ≥ 0.
LpProblem coveringLp(const Vector& c, const Matrix& rows) {
  LpProblem lp = LpProblem::withVariables(c.size(), 0.0);
  lp.objective = c;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) lp.addRow(rows.row(i).transpose(), 1.0, kLpInfinity);
  return lp;
}

TEST(UniqueOptimum, APointOptimumIsCertifiedAndAnEdgeIsNot) {
  // min x + y s.t. x + 2y ≥ 1, 2x + y ≥ 1: the optimum (1/3, 1/3) alone, both rows priced (duals 1/3 each).
  const LpProblem point = coveringLp(Vector::Ones(2), testing::rowsOf({{1, 2}, {2, 1}}));
  // min x + y s.t. x + y ≥ 1: every point of the edge from (1, 0) to (0, 1) is optimal.
  const LpProblem edge = coveringLp(Vector::Ones(2), testing::rowsOf({{1, 1}}));
  for (const auto& solver : bothBackends()) {
    const LpResult a = solver->solve(point);
    ASSERT_EQ(a.status, LpStatus::Optimal);
    const UniqueOptimumCertificate unique = certifyUniqueOptimum(point, a, 1e-7, 1e-8);
    EXPECT_TRUE(unique.unique);
    EXPECT_EQ(unique.priced, 2);
    EXPECT_NEAR(unique.smallestPriced, 1.0 / 3.0, 1e-9);
    const LpResult b = solver->solve(edge);
    ASSERT_EQ(b.status, LpStatus::Optimal);
    EXPECT_FALSE(certifyUniqueOptimum(edge, b, 1e-7, 1e-8).unique);
  }
  // Without duals, or when not optimal, nothing is certified.
  LpResult noDuals = makeClpSolver()->solve(point);
  noDuals.duals.resize(0);
  EXPECT_FALSE(certifyUniqueOptimum(point, noDuals, 1e-7, 1e-8).unique);
  EXPECT_FALSE(certifyUniqueOptimum(point, LpResult{}, 1e-7, 1e-8).unique);
}

TEST(UniqueOptimum, AFloorAboveTheSmallestMultiplierWithdrawsTheCertificate) {
  // min x + 1e-3·y s.t. x + y ≥ 1: the optimum (0, 1) is unique, with reduced cost 1 − 1e-3 on x and dual 1e-3.
  Vector c(2);
  c << 1.0, 1e-3;
  const LpProblem lp = coveringLp(c, testing::rowsOf({{1, 1}}));
  const LpResult result = makeClpSolver()->solve(lp);
  ASSERT_EQ(result.status, LpStatus::Optimal);
  EXPECT_TRUE(certifyUniqueOptimum(lp, result, 1e-4, 1e-8).unique);
  EXPECT_FALSE(certifyUniqueOptimum(lp, result, 1e-2, 1e-8).unique);
}

TEST(UniqueOptimum, WhereCertifiedBothBackendsFindTheSameOptimum) {
  for (const std::uint64_t seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("unique-optimum");
    const auto clp = makeClpSolver();
    const auto glpk = makeGlpkSolver();
    int certified = 0;
    for (int k = 0; k < 40; ++k) {
      const Eigen::Index n = 3 + static_cast<Eigen::Index>(rng.below(6));
      const Eigen::Index m = 2 + static_cast<Eigen::Index>(rng.below(8));
      Vector c(n);
      Matrix rows(m, n);
      for (Eigen::Index j = 0; j < n; ++j) c(j) = 0.1 + rng.uniform();
      for (Eigen::Index i = 0; i < m; ++i)
        for (Eigen::Index j = 0; j < n; ++j) rows(i, j) = rng.uniform();
      const LpProblem lp = coveringLp(c, rows);
      const LpResult a = clp->solve(lp);
      const LpResult b = glpk->solve(lp);
      ASSERT_EQ(a.status, LpStatus::Optimal);
      ASSERT_EQ(b.status, LpStatus::Optimal);
      const bool uniqueA = certifyUniqueOptimum(lp, a, 1e-7, 1e-8).unique;
      const bool uniqueB = certifyUniqueOptimum(lp, b, 1e-7, 1e-8).unique;
      EXPECT_EQ(uniqueA, uniqueB) << "LP " << k;
      if (uniqueA) {
        ++certified;
        EXPECT_LE((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-9) << "LP " << k;
      }
    }
    EXPECT_GT(certified, 30);  // random costs make ties rare: the certificate is the rule
  }
}

}  // namespace unique_optimum_test
}  // namespace
}  // namespace hscot
