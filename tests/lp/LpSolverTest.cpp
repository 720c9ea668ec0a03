// The LP facade on both backends: known LPs (Chvátal's, infeasible, unbounded, free variables, equality rows), bad
// input, and CLP vs GLPK agreement on random bounded LPs — both as independent problems and as the sequences of
// related problems that exercise CLP's in-place updates and warm starts.
#include "hscot/lp/ClpSolver.hpp"

#include "TestSeed.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

using testing::makeGlpkSolver;
using testing::seedTrace;
using testing::testSeeds;

struct Backend {
  std::string name;
  std::function<std::unique_ptr<LpSolver>()> make;
};

std::vector<Backend> backends() { return {{"clp", makeClpSolver}, {"glpk", makeGlpkSolver}}; }

/// max 5x₁ + 4x₂ + 3x₃ s.t. 2x₁ + 3x₂ + x₃ ≤ 5, 4x₁ + x₂ + 2x₃ ≤ 11, 3x₁ + 4x₂ + 2x₃ ≤ 8, x ≥ 0  (Chvátal, ch. 2):
/// optimum 13 at x = (2, 0, 1).
LpProblem chvatal() {
  LpProblem lp = LpProblem::withVariables(3, 0.0, kLpInfinity);
  lp.sense = LpSense::Maximise;
  lp.objective = Vector{{5.0, 4.0, 3.0}};
  lp.addRow(Vector{{2.0, 3.0, 1.0}}, -kLpInfinity, 5.0);
  lp.addRow(Vector{{4.0, 1.0, 2.0}}, -kLpInfinity, 11.0);
  lp.addRow(Vector{{3.0, 4.0, 2.0}}, -kLpInfinity, 8.0);
  return lp;
}

TEST(LpSolver, ChvatalOptimumIs13OnBothBackends) {
  for (const Backend& backend : backends()) {
    SCOPED_TRACE(backend.name);
    const auto solver = backend.make();
    const LpResult result = solver->solve(chvatal());
    ASSERT_EQ(result.status, LpStatus::Optimal);
    EXPECT_NEAR(result.objective, 13.0, 1e-9);
    EXPECT_NEAR(result.x(0), 2.0, 1e-9);
    EXPECT_NEAR(result.x(1), 0.0, 1e-9);
    EXPECT_NEAR(result.x(2), 1.0, 1e-9);
    // Its dual min 5y₁ + 11y₂ + 8y₃ (Aᵀy ≥ c, y ≥ 0) has the optimum y = (1, 0, 1): c − Aᵀy = (0, −3, 0).
    ASSERT_EQ(result.duals.size(), 3);
    EXPECT_NEAR(result.duals(0), 1.0, 1e-9);
    EXPECT_NEAR(result.duals(1), 0.0, 1e-9);
    EXPECT_NEAR(result.duals(2), 1.0, 1e-9);
    // The same LP minimised: the optimum is x = 0.
    LpProblem minimise = chvatal();
    minimise.sense = LpSense::Minimise;
    const LpResult low = solver->solve(minimise);
    ASSERT_EQ(low.status, LpStatus::Optimal);
    EXPECT_NEAR(low.objective, 0.0, 1e-12);
  }
}

TEST(LpSolver, ReportsInfeasibleAndUnbounded) {
  for (const Backend& backend : backends()) {
    SCOPED_TRACE(backend.name);
    const auto solver = backend.make();
    // x₁ + x₂ ≤ 1 and x₁ + x₂ ≥ 2, x ≥ 0.
    LpProblem infeasible = LpProblem::withVariables(2, 0.0, kLpInfinity);
    infeasible.objective = Vector{{1.0, 1.0}};
    infeasible.addRow(Vector{{1.0, 1.0}}, -kLpInfinity, 1.0);
    infeasible.addRow(Vector{{1.0, 1.0}}, 2.0, kLpInfinity);
    const LpResult a = solver->solve(infeasible);
    EXPECT_EQ(a.status, LpStatus::Infeasible) << toString(a.status);
    EXPECT_TRUE(std::isnan(a.objective));
    EXPECT_EQ(a.x.size(), 0);
    // max x₁ s.t. x₁ − x₂ ≤ 1, x ≥ 0: x₂ and then x₁ grow without bound.
    LpProblem unbounded = LpProblem::withVariables(2, 0.0, kLpInfinity);
    unbounded.sense = LpSense::Maximise;
    unbounded.objective = Vector{{1.0, 0.0}};
    unbounded.addRow(Vector{{1.0, -1.0}}, -kLpInfinity, 1.0);
    EXPECT_EQ(solver->solve(unbounded).status, LpStatus::Unbounded);
    // A free variable with no rows at all, minimised: unbounded; crossed bounds: infeasible without a solve.
    LpProblem freeOnly = LpProblem::withVariables(1);
    freeOnly.objective(0) = 1.0;
    EXPECT_EQ(solver->solve(freeOnly).status, LpStatus::Unbounded);
    LpProblem crossed = LpProblem::withVariables(2, 0.0, 1.0);
    crossed.columnLower(1) = 2.0;
    EXPECT_EQ(solver->solve(crossed).status, LpStatus::Infeasible);
    // The solver is still usable afterwards.
    EXPECT_NEAR(solver->solve(chvatal()).objective, 13.0, 1e-9);
  }
}

TEST(LpSolver, FreeVariablesAndEqualityRows) {
  for (const Backend& backend : backends()) {
    SCOPED_TRACE(backend.name);
    const auto solver = backend.make();
    // min x + y s.t. x − y = 1, x + 2y ≥ −4, x, y free: x = 1 + y, 1 + 3y ≥ −4 ⇒ y = −5/3, x = −2/3, value −7/3.
    LpProblem lp = LpProblem::withVariables(2);
    lp.objective = Vector{{1.0, 1.0}};
    lp.addRow(Vector{{1.0, -1.0}}, 1.0, 1.0);
    lp.addRow(Vector{{1.0, 2.0}}, -4.0, kLpInfinity);
    const LpResult result = solver->solve(lp);
    ASSERT_EQ(result.status, LpStatus::Optimal);
    EXPECT_NEAR(result.objective, -7.0 / 3.0, 1e-9);
    EXPECT_NEAR(result.x(0), -2.0 / 3.0, 1e-9);
    EXPECT_NEAR(result.x(1), -5.0 / 3.0, 1e-9);
    // A ranged row and a fixed variable: max x + y s.t. 1 ≤ x + 2y ≤ 3, x = 1/2, y ∈ [−10, 10] ⇒ y = 5/4.
    LpProblem ranged = LpProblem::withVariables(2, -10.0, 10.0);
    ranged.sense = LpSense::Maximise;
    ranged.objective = Vector{{1.0, 1.0}};
    ranged.columnLower(0) = ranged.columnUpper(0) = 0.5;
    ranged.addRow(Vector{{1.0, 2.0}}, 1.0, 3.0);
    const LpResult r = solver->solve(ranged);
    ASSERT_EQ(r.status, LpStatus::Optimal);
    EXPECT_NEAR(r.objective, 0.5 + 1.25, 1e-9);
    // Bounds only (m = 0): min −x₁ + 2x₂ over [−1, 3]²  ⇒  −3 − 2 = −5.
    LpProblem box = LpProblem::withVariables(2, -1.0, 3.0);
    box.objective = Vector{{-1.0, 2.0}};
    const LpResult b = solver->solve(box);
    ASSERT_EQ(b.status, LpStatus::Optimal);
    EXPECT_NEAR(b.objective, -5.0, 1e-12);
  }
}

TEST(LpSolver, RoundingNoiseCoefficientsDoNotBreakFeasibility) {
  // Found by the redundancy tests: rows projected onto a subspace carry ~1e-17 noise entries. CLP's automatic
  // scaling then reported this LP — which u = 0 satisfies — infeasible. Optimum (GLPK): −0.737934305900568.
  LpProblem lp = LpProblem::withVariables(5, -1.0, 1.0);
  lp.objective = Vector{{1.0, 0.0, 2.7755575615628907e-17, -5.5511151231257815e-17, -2.7755575615628907e-17}};
  lp.addRow(Vector{{0.57719740359187077, -0.12041437785222198, 0.8076778657938235, 7.6327832942979512e-17,
                    -6.591949208711867e-17}},
            0.0, kLpInfinity);
  lp.addRow(Vector{{0.33502656640495698, 0.94220868166394267, 6.9388939039072271e-17, -2.0816681711721682e-17,
                    -5.2041704279304205e-18}},
            0.0, kLpInfinity);
  lp.addRow(Vector{{0.20673222047347278, 0.042008190914098173, -0.86004999543673299, 0.21907319010354823,
                    -0.40965600647538691}},
            0.0, kLpInfinity);
  for (const Backend& backend : backends()) {
    SCOPED_TRACE(backend.name);
    const LpResult result = backend.make()->solve(lp);
    ASSERT_EQ(result.status, LpStatus::Optimal) << toString(result.status);
    EXPECT_NEAR(result.objective, -0.737934305900568, 1e-9);
  }
}

TEST(LpSolver, RejectsMalformedProblems) {
  const auto solver = makeClpSolver();
  LpProblem good = chvatal();
  {
    LpProblem p = good;
    p.rowLower.resize(2);
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  {
    LpProblem p = good;
    p.columnUpper.resize(4);
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  {
    LpProblem p = good;
    p.rows(1, 2) = std::nan("");
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  {
    LpProblem p = good;
    p.objective(0) = std::nan("");
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  {
    LpProblem p = good;
    p.rowUpper(0) = std::nan("");
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  {
    LpProblem p = good;
    p.columnLower(0) = kLpInfinity;
    EXPECT_THROW((void)solver->solve(p), std::invalid_argument);
  }
  EXPECT_THROW((void)solver->solve(LpProblem{}), std::invalid_argument);
  EXPECT_THROW((void)LpProblem::withVariables(0), std::invalid_argument);
  EXPECT_THROW(good.addRow(Vector::Ones(2), 0.0, 1.0), std::invalid_argument);
  try {
    LpProblem p = good;
    p.rowUpper.resize(5);
    (void)solver->solve(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("got 5, expected 3"), std::string::npos) << error.what();
  }
  EXPECT_EQ(toString(LpStatus::Unbounded), "unbounded");
  EXPECT_NEAR(solver->solve(good).objective, 13.0, 1e-9);  // still fine after the exceptions
}

/// A random LP with every variable boxed (so never unbounded); rows are ≤, ≥, ranged or equality. Most rows hold
/// at a random point x₀ of the box, so most LPs are feasible; the others make some infeasible.
LpProblem randomBoundedLp(Rng& rng) {
  const auto n = static_cast<Eigen::Index>(rng.integer(1, 9));
  const auto m = static_cast<Eigen::Index>(rng.integer(0, 13));
  LpProblem lp = LpProblem::withVariables(n);
  lp.sense = rng.uniform() < 0.5 ? LpSense::Minimise : LpSense::Maximise;
  Vector x0(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    lp.objective(j) = rng.normal();
    lp.columnLower(j) = rng.uniform(-5.0, 0.0);
    lp.columnUpper(j) = lp.columnLower(j) + rng.uniform(0.0, 6.0);
    x0(j) = rng.uniform(lp.columnLower(j), lp.columnUpper(j));
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    Vector a(n);
    for (Eigen::Index j = 0; j < n; ++j) a(j) = rng.uniform() < 0.2 ? 0.0 : rng.normal();
    const double centre = rng.uniform() < 0.9 ? a.dot(x0) : rng.uniform(-2.0, 2.0);
    switch (rng.below(4)) {
      case 0: lp.addRow(a, -kLpInfinity, centre); break;
      case 1: lp.addRow(a, centre, kLpInfinity); break;
      case 2: lp.addRow(a, centre - rng.uniform(0.0, 2.0), centre); break;
      default: lp.addRow(a, centre, centre); break;
    }
  }
  return lp;
}

/// The row duals y of an optimum certify it: with d = c − Aᵀy and σ = +1 (minimise) or −1 (maximise), σ·d_j ≥ 0
/// where x_j can rise and ≤ 0 where it can fall, and σ·y_i ≥ 0 where row i is at its lower bound only, ≤ 0 where
/// at its upper bound only, 0 where neither (complementary slackness and dual feasibility, to the tolerance).
void expectDualsCertify(const LpProblem& lp, const LpResult& result) {
  ASSERT_EQ(result.duals.size(), lp.numRows());
  const double sigma = lp.sense == LpSense::Minimise ? 1.0 : -1.0;
  constexpr double kTol = 1e-7;
  const Vector reduced = lp.objective - lp.rows.transpose() * result.duals;
  for (Eigen::Index j = 0; j < lp.numVariables(); ++j) {
    if (result.x(j) < lp.columnUpper(j) - kTol) {
      EXPECT_GE(sigma * reduced(j), -kTol) << "column " << j;
    }
    if (result.x(j) > lp.columnLower(j) + kTol) {
      EXPECT_LE(sigma * reduced(j), kTol) << "column " << j;
    }
  }
  const Vector activity = lp.rows * result.x;
  for (Eigen::Index i = 0; i < lp.numRows(); ++i) {
    if (activity(i) > lp.rowLower(i) + kTol) {
      EXPECT_LE(sigma * result.duals(i), kTol) << "row " << i;
    }
    if (activity(i) < lp.rowUpper(i) - kTol) {
      EXPECT_GE(sigma * result.duals(i), -kTol) << "row " << i;
    }
  }
}

void expectAgree(const LpProblem& lp, const LpResult& clp, const LpResult& glpk) {
  ASSERT_EQ(clp.status, glpk.status) << "clp " << toString(clp.status) << ", glpk " << toString(glpk.status);
  if (clp.status != LpStatus::Optimal) return;
  expectDualsCertify(lp, clp);
  expectDualsCertify(lp, glpk);
  EXPECT_NEAR(clp.objective, glpk.objective, 1e-7 * (1.0 + std::abs(glpk.objective)));
  // CLP's point is feasible.
  for (Eigen::Index j = 0; j < lp.numVariables(); ++j) {
    EXPECT_GE(clp.x(j), lp.columnLower(j) - 1e-8);
    EXPECT_LE(clp.x(j), lp.columnUpper(j) + 1e-8);
  }
  const Vector activity = lp.rows * clp.x;
  for (Eigen::Index i = 0; i < lp.numRows(); ++i) {
    EXPECT_GE(activity(i), lp.rowLower(i) - 1e-7);
    EXPECT_LE(activity(i), lp.rowUpper(i) + 1e-7);
  }
}

TEST(LpSolver, ClpAgreesWithGlpkOnRandomBoundedLps) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("lp-random");
    const auto clp = makeClpSolver();  // one object for all: reloads between unrelated problems
    const auto glpk = makeGlpkSolver();
    int optimal = 0, infeasible = 0;
    for (int k = 0; k < 80; ++k) {
      const LpProblem lp = randomBoundedLp(rng);
      const LpResult a = clp->solve(lp), b = glpk->solve(lp);
      expectAgree(lp, a, b);
      optimal += a.status == LpStatus::Optimal;
      infeasible += a.status == LpStatus::Infeasible;
    }
    EXPECT_GT(optimal, 20);    // the sample covers both outcomes
    EXPECT_GT(infeasible, 5);
  }
}

TEST(LpSolver, WarmStartedSequencesAgreeWithFreshSolves) {
  // One CLP object walks through related problems (rows appended, objective changed, bounds relaxed and tightened,
  // then an unrelated problem); every answer must equal a fresh GLPK solve of the same problem.
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("lp-sequence");
    const auto clp = makeClpSolver();
    const auto glpk = makeGlpkSolver();
    for (int sequence = 0; sequence < 6; ++sequence) {
      LpProblem lp = randomBoundedLp(rng);
      for (int k = 0; k < 12; ++k) {
        SCOPED_TRACE("sequence " + std::to_string(sequence) + " step " + std::to_string(k));
        expectAgree(lp, clp->solve(lp), glpk->solve(lp));
        const Eigen::Index n = lp.numVariables();
        switch (rng.below(4)) {
          case 0: {  // append a row
            Vector a(n);
            for (Eigen::Index j = 0; j < n; ++j) a(j) = rng.normal();
            lp.addRow(a, -kLpInfinity, rng.uniform(-1.0, 2.0));
            break;
          }
          case 1:  // new objective
            for (Eigen::Index j = 0; j < n; ++j) lp.objective(j) = rng.normal();
            break;
          case 2:  // relax or tighten one row's bounds
            if (lp.numRows() > 0) {
              const auto i = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(lp.numRows())));
              if (rng.uniform() < 0.5) {
                lp.rowLower(i) = -kLpInfinity;
              } else {
                lp.rowUpper(i) = std::max(lp.rowLower(i), 0.0) + rng.uniform(0.0, 1.0);
              }
            }
            break;
          default:  // move one column's bounds
            const auto j = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
            lp.columnLower(j) = rng.uniform(-3.0, 0.0);
            lp.columnUpper(j) = lp.columnLower(j) + rng.uniform(0.0, 4.0);
            break;
        }
      }
    }
  }
}

TEST(LpBackends, NamesTheDefaultAndRejectsUnknownNames) {
  ASSERT_FALSE(lpBackends().empty());
  EXPECT_EQ(lpBackends().front().name, "clp");
  const auto clp = makeLpSolver("clp");
  EXPECT_EQ(clp->solve(chvatal()).status, LpStatus::Optimal);
  try {
    (void)makeLpSolver("simplex-by-hand");
    FAIL() << "an unknown backend was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simplex-by-hand"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("known: clp"), std::string::npos) << e.what();
  }
}

TEST(LpBackends, TheEnvironmentVariableChoosesTheDefault) {
  const char* before = std::getenv("HSCOT_LP_BACKEND");
  const std::string saved = before != nullptr ? before : "";
  ::setenv("HSCOT_LP_BACKEND", "no-such-backend", 1);
  EXPECT_EQ(defaultLpBackendName(), "no-such-backend");
  EXPECT_THROW((void)makeDefaultLpSolver(), std::invalid_argument);
  ::setenv("HSCOT_LP_BACKEND", "clp", 1);
  EXPECT_EQ(makeDefaultLpSolver()->solve(chvatal()).status, LpStatus::Optimal);
  if (before != nullptr) {
    ::setenv("HSCOT_LP_BACKEND", saved.c_str(), 1);
  } else {
    ::unsetenv("HSCOT_LP_BACKEND");
  }
}

}  // namespace
}  // namespace hscot
