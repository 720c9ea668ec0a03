// findBlindSpots and coneShape: the lineality space is the rows' null space, the cone dimension agrees with
// redundancy removal, the extremes are consistent rewards on the slice, pinning needs equalities; and the three
// facts docs/feedback.md and docs/analysis.md state: E-stop rows with one-hot features never see a constant shift,
// demonstrations of a full-rank environment leave no blind direction, and the two-MDP example's MDP 1 leaves open a
// direction that MDP 2 closes.
#include "hscot/constraints/BlindSpots.hpp"

#include "TestSeed.hpp"
#include "hscot/analysis/Gbec.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

Vector randomUnitVector(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v.normalized();
}

/// The rows of the atoms of `modality` in every environment of `candidates`, per environment.
std::vector<Matrix> rowsPerEnvironment(const CandidateAtoms& candidates, Modality modality, Eigen::Index d) {
  std::vector<Matrix> out;
  for (const EnvironmentCandidates& env : candidates.environments) {
    std::vector<Vector> rows;
    for (const Atom& atom : env.atoms)
      if (atom.modality() == modality) rows.insert(rows.end(), atom.rows.begin(), atom.rows.end());
    Matrix m(static_cast<Eigen::Index>(rows.size()), d);
    for (std::size_t i = 0; i < rows.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
    out.push_back(std::move(m));
  }
  return out;
}

/// Four paper GridWorld layouts (d = 4) of `seed`.
EnvironmentFamily fourLayouts(std::uint64_t seed) {
  GridWorldParams params;
  params.numLayouts = 4;
  return makeGridWorldFamily(params, seed);
}

CandidateAtoms smallCandidates(const EnvironmentFamily& family, Modality modality, std::uint64_t seed) {
  FeedbackSettings settings;
  settings.modalities = {modality};
  settings.trajsPerState = 10;
  settings.maxHorizon = 40;
  settings.totalBudget = 60 * static_cast<int>(family.size());
  std::vector<int> all(family.size());
  std::iota(all.begin(), all.end(), 0);
  return generateCandidateAtoms(family, solveFamily(family, 1), all, settings, seed, 1);
}

TEST(BlindSpots, NoRowsSeeNothing) {
  const auto solver = makeDefaultLpSolver();
  const Vector truth = Vector::Unit(3, 0);
  const BlindSpots spots = findBlindSpots(Matrix(0, 3), *solver, &truth);
  EXPECT_EQ(spots.linealityDimension, 3);
  EXPECT_EQ(spots.coneDimension, 3);
  EXPECT_TRUE(spots.constantShiftInvisible);
  EXPECT_TRUE(spots.truthFeasible);
  EXPECT_FALSE(spots.pinned);
  ASSERT_GE(spots.largest, 0);
  EXPECT_TRUE(spots.extremes[static_cast<std::size_t>(spots.largest)].capped);
}

TEST(BlindSpots, EqualitiesPinTheTrueReward) {
  // ±e1, ±e2 and e3 ≥ 0: C is the ray of e3.
  Matrix V(5, 3);
  V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  const auto solver = makeDefaultLpSolver();
  const Vector truth = Vector::Unit(3, 2) * 2.0;
  const BlindSpots spots = findBlindSpots(V, *solver, &truth);
  EXPECT_EQ(spots.linealityDimension, 0);
  EXPECT_EQ(spots.coneDimension, 1);
  EXPECT_TRUE(spots.pinned);
  EXPECT_TRUE(spots.extremes.empty());
  EXPECT_EQ(spots.largest, -1);
  // The same rows without e3 ≥ 0: the line of e3, whose sign no row fixes.
  const BlindSpots line = findBlindSpots(V.topRows(4), *solver, &truth);
  EXPECT_EQ(line.linealityDimension, 1);
  EXPECT_FALSE(line.pinned);
}

TEST(BlindSpots, ContradictionsLeaveOnlyZeroAndNoSlice) {
  Matrix contradictory(3, 2);
  contradictory << 1, 0, -1, 1, -1, -1;  // w1 ≥ 0, w2 ≥ w1, w2 ≤ −w1: only w = 0
  const auto solver = makeDefaultLpSolver();
  const Vector truth = Vector::Unit(2, 0);
  const BlindSpots spots = findBlindSpots(contradictory, *solver, &truth);
  EXPECT_TRUE(spots.onlyZero);
  EXPECT_EQ(spots.coneDimension, 0);
  EXPECT_FALSE(spots.truthFeasible);
  EXPECT_FALSE(spots.pinned);
  EXPECT_TRUE(spots.extremes.empty());
}

TEST(BlindSpots, LinealityIsTheNullSpaceAndExtremesAreConsistentRewardsOnTheSlice) {
  const auto solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("blind-spots-random");
    for (int trial = 0; trial < 40; ++trial) {
      const auto d = static_cast<Eigen::Index>(2 + rng.below(5));
      const auto n = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(2 * d)));
      const Vector truth = randomUnitVector(rng, d);
      Matrix V(n, d);
      for (Eigen::Index i = 0; i < n; ++i) {
        Vector v = randomUnitVector(rng, d);
        if (v.dot(truth) < 0.0) v = -v;  // rows of a rational teacher: w*·v ≥ 0
        V.row(i) = v.transpose();
      }
      SCOPED_TRACE("trial " + std::to_string(trial) + ", d = " + std::to_string(d) + ", n = " + std::to_string(n));
      const BlindSpots spots = findBlindSpots(V, *solver, &truth);
      ASSERT_TRUE(spots.complete);
      // Random rows in general position: rank min(n, d).
      EXPECT_EQ(spots.linealityDimension, d - std::min(n, d));
      if (n > 0 && spots.lineality.cols() > 0) {
        EXPECT_LT((V * spots.lineality).cwiseAbs().maxCoeff(), 1e-9);
      }
      // dim C agrees with redundancy removal's.
      const RedundancyResult reduced = removeRedundantRows(V, *solver);
      EXPECT_EQ(spots.coneDimension, reduced.coneDimension);
      EXPECT_EQ(spots.linealityDimension, reduced.linealityDimension);
      EXPECT_TRUE(spots.truthFeasible);
      EXPECT_FALSE(spots.pinned);  // inequalities alone never pin
      for (const AmbiguousReward& e : spots.extremes) {
        if (n > 0) {
          EXPECT_GE((V.rowwise().normalized() * e.weights).minCoeff(), -1e-7);
        }
        EXPECT_NEAR(truth.dot(e.weights), 1.0, 1e-7);
        EXPECT_NEAR(truth.dot(e.direction), 0.0, 1e-7);
        EXPECT_NEAR(std::cos(e.angleDegrees * std::numbers::pi / 180.0), 1.0 / e.weights.norm(), 1e-7);
        EXPECT_LE((e.weights - truth).cwiseAbs().maxCoeff(), 1.0 + 1e-7);
      }
      if (!spots.extremes.empty()) {
        EXPECT_GE(spots.largest, 0);
      }
    }
  }
}

TEST(BlindSpots, EStopRowsWithOneHotFeaturesNeverSeeAConstantShift) {
  // Under the halt-and-stay rule every E-stop row is Σ_{k≥t} γ^k (φ(s_t) − φ(s_{k+1})); with one-hot features each
  // term sums to zero against 1 (docs/feedback.md "What E-stops cannot see").
  const auto solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    const EnvironmentFamily family = fourLayouts(seed);
    const int d = static_cast<int>(family.trueReward.size());
    const CandidateAtoms candidates = smallCandidates(family, Modality::EStop, seed);
    int checked = 0;
    for (const Matrix& rows : rowsPerEnvironment(candidates, Modality::EStop, d)) {
      if (rows.rows() == 0) continue;
      EXPECT_LT((rows * Vector::Ones(d)).cwiseAbs().maxCoeff(), 1e-9);
      const BlindSpots spots = findBlindSpots(rows, *solver, &family.trueReward);
      EXPECT_TRUE(spots.constantShiftInvisible);
      EXPECT_GE(spots.linealityDimension, 1);
      EXPECT_FALSE(spots.pinned);
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

TEST(BlindSpots, DemonstrationsOfAFullRankEnvironmentLeaveNoBlindDirection) {
  const auto solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    const EnvironmentFamily family = fourLayouts(seed);
    const int d = static_cast<int>(family.trueReward.size());
    const CandidateAtoms candidates = smallCandidates(family, Modality::Demonstration, seed);
    const std::vector<Matrix> rows = rowsPerEnvironment(candidates, Modality::Demonstration, d);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      // Full rank: every colour appears on a non-terminal cell of the layout.
      const Matrix& features = family.mdps[k].features();
      bool full = true;
      for (Eigen::Index c = 0; c < features.cols(); ++c) full = full && features.col(c).sum() >= 2.0;
      if (!full) continue;
      SCOPED_TRACE("layout " + std::to_string(k));
      const BlindSpots spots = findBlindSpots(rows[k], *solver, &family.trueReward);
      EXPECT_EQ(spots.linealityDimension, 0);
      EXPECT_FALSE(spots.constantShiftInvisible);
      EXPECT_TRUE(spots.truthFeasible);
    }
  }
}

TEST(BlindSpots, OneMdpOfTheTwoMdpExampleLeavesOpenADirectionTheOtherCloses) {
  // The optimal demonstrations of MDP 2 (terminal top left) admit rewards up to the cube's cap (≥ 45°) from w*;
  // those of MDP 1 exclude them (its feasible region is the smaller one: area 0.0424 against 0.2463,
  // docs/analysis.md), and together the ambiguity is MDP 1's.
  const EnvironmentFamily family = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  const auto solver = makeDefaultLpSolver();
  const Matrix first = optimalDemonstrationGbec(family.mdps[0], solved[0], family.trueReward, *solver).rows;
  const Matrix second = optimalDemonstrationGbec(family.mdps[1], solved[1], family.trueReward, *solver).rows;
  const auto largestAngle = [](const BlindSpots& spots) {
    return spots.largest < 0 ? 0.0 : spots.extremes[static_cast<std::size_t>(spots.largest)].angleDegrees;
  };
  const BlindSpots one = findBlindSpots(first, *solver, &family.trueReward);
  const BlindSpots two = findBlindSpots(second, *solver, &family.trueReward);
  ASSERT_GE(two.largest, 0);
  const AmbiguousReward& open = two.extremes[static_cast<std::size_t>(two.largest)];
  EXPECT_GT(open.angleDegrees, 45.0);
  EXPECT_LT(largestAngle(one), 20.0);
  EXPECT_EQ(one.linealityDimension, 0);
  EXPECT_EQ(two.linealityDimension, 0);
  // MDP 1's demonstrations exclude the reward MDP 2 leaves open ...
  EXPECT_LT((first.rowwise().normalized() * open.weights).minCoeff(), -1e-3);
  // ... and together the largest ambiguity is MDP 1's.
  Matrix both(first.rows() + second.rows(), 2);
  both << first, second;
  EXPECT_NEAR(largestAngle(findBlindSpots(both, *solver, &family.trueReward)), largestAngle(one), 1e-6);
}

TEST(BlindSpots, BadInputIsAnError) {
  const auto solver = makeDefaultLpSolver();
  const Vector wrongSize = Vector::Ones(2);
  EXPECT_THROW((void)findBlindSpots(Matrix::Ones(2, 3), *solver, &wrongSize), std::invalid_argument);
  const Vector zero = Vector::Zero(3);
  EXPECT_THROW((void)findBlindSpots(Matrix::Ones(2, 3), *solver, &zero), std::invalid_argument);
  Matrix bad = Matrix::Ones(2, 3);
  bad(1, 1) = std::nan("");
  EXPECT_THROW((void)findBlindSpots(bad, *solver), std::invalid_argument);
  EXPECT_THROW((void)findBlindSpots(Matrix(2, 0), *solver), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
