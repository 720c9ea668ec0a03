// Successor features: ψ^π is the value of the features, so w·ψ^π(s,a) = Q^π(s,a) and w·ψ^π(s) = V^π(s) for
// every w; for the tie-averaged optimal policy w*·ψ = Q*; ψ = 0 at terminals; exact and iterative solves agree.

#include "hscot/mdp/SuccessorFeatures.hpp"

#include "hscot/core/Rng.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include "RandomMdp.hpp"
#include "SmallMdps.hpp"
#include "TestSeed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace {

using testing::randomMdp;
using testing::randomPolicy;
using testing::randomWeights;
using testing::seedTrace;
using testing::testSeeds;

constexpr std::size_t kRandomSuccessorCases = 10;

double scaleOf(const Matrix& m) { return std::max(1.0, m.lpNorm<Eigen::Infinity>()); }

// Shapes, and at(s, a) is row s·A + a of the action matrix.
TEST(SuccessorFeatures, HaveTheDocumentedShapes) {
  Rng rng = Rng(1337).child("successor-features", {0});
  const Mdp mdp = randomMdp(rng);
  const auto psi = computeSuccessorFeatures(mdp, randomPolicy(rng, mdp));
  EXPECT_EQ(psi.state.rows(), mdp.numStates());
  EXPECT_EQ(psi.state.cols(), mdp.featureDim());
  EXPECT_EQ(psi.action.rows(), mdp.numStates() * mdp.numActions());
  EXPECT_EQ(psi.action.cols(), mdp.featureDim());
  EXPECT_EQ(psi.numActions, mdp.numActions());
  const StateId s = mdp.numStates() - 1;
  const ActionId a = mdp.numActions() - 1;
  EXPECT_EQ(Matrix(psi.at(s, a)), Matrix(psi.action.row(static_cast<Eigen::Index>(s) * mdp.numActions() + a)));
}

// For a random policy and random weights, w·ψ^π reproduces policy evaluation's V^π and Q^π.
TEST(SuccessorFeatures, LinearInWeightsGiveValuesOfThePolicy) {
  for (const auto seed : testSeeds(kRandomSuccessorCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("successor-features", {1});
    const Mdp mdp = randomMdp(rng);
    const Policy policy = randomPolicy(rng, mdp);
    const auto psi = computeSuccessorFeatures(mdp, policy);
    EXPECT_LE(psi.residual, 1e-12);
    for (int trial = 0; trial < 3; ++trial) {
      const Vector w = randomWeights(rng, mdp);
      const auto evaluation = evaluatePolicy(mdp, policy, w);
      const double tol = 1e-9 * scaleOf(evaluation.q);
      EXPECT_LE((psi.state * w - evaluation.values).lpNorm<Eigen::Infinity>(), tol);
      for (StateId s = 0; s < mdp.numStates(); ++s)
        for (ActionId a = 0; a < mdp.numActions(); ++a)
          EXPECT_NEAR(psi.at(s, a).dot(w), evaluation.q(s, a), tol) << "s " << s << ", a " << a;
    }
  }
}

// For the tie-averaged optimal policy of value iteration, w*·ψ(s,a) = Q*(s,a) on non-terminal states.
TEST(SuccessorFeatures, OptimalSuccessorFeaturesGiveQStar) {
  for (const auto seed : testSeeds(kRandomSuccessorCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("successor-features", {2});
    const Mdp mdp = randomMdp(rng);
    const Vector w = randomWeights(rng, mdp);
    const auto solution = solveValueIteration(mdp, w);
    ASSERT_EQ(solution.status, SolveStatus::Converged);
    const auto psi = computeOptimalSuccessorFeatures(mdp, solution);
    const double tol = 1e-8 * scaleOf(solution.q);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      if (mdp.isTerminal(s)) continue;
      EXPECT_NEAR(psi.state.row(s).dot(w), solution.values(s), tol) << "s " << s;
      for (ActionId a = 0; a < mdp.numActions(); ++a)
        EXPECT_NEAR(psi.at(s, a).dot(w), solution.q(s, a), tol) << "s " << s << ", a " << a;
    }
    // Same thing as asking for the tie-averaged policy explicitly.
    const auto explicitPsi = computeSuccessorFeatures(mdp, Policy::tieAveraged(mdp, solution));
    EXPECT_EQ(psi.state, explicitPsi.state);
    EXPECT_EQ(psi.action, explicitPsi.action);
  }
}

// ψ(t) = 0 and ψ(t, ·) = 0 at every terminal, even though terminals' features are non-zero.
TEST(SuccessorFeatures, AreZeroAtTerminals) {
  for (const auto seed : testSeeds(kRandomSuccessorCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("successor-features", {3});
    const Mdp mdp = randomMdp(rng);
    const auto psi = computeSuccessorFeatures(mdp, randomPolicy(rng, mdp));
    for (const StateId t : mdp.terminals()) {
      EXPECT_TRUE(psi.state.row(t).isZero(0.0)) << "terminal " << t;
      for (ActionId a = 0; a < mdp.numActions(); ++a) EXPECT_TRUE(psi.at(t, a).isZero(0.0)) << "terminal " << t;
    }
  }
}

TEST(SuccessorFeatures, ExactAndIterativeAgree) {
  for (const auto seed : testSeeds(kRandomSuccessorCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("successor-features", {4});
    const Mdp mdp = randomMdp(rng);
    const Policy policy = randomPolicy(rng, mdp);
    const auto exact = computeSuccessorFeatures(mdp, policy, {.method = LinearSolveMethod::Exact});
    const auto iterative = computeSuccessorFeatures(mdp, policy, {.method = LinearSolveMethod::Iterative});
    EXPECT_EQ(exact.methodUsed, LinearSolveMethod::Exact);
    EXPECT_EQ(iterative.methodUsed, LinearSolveMethod::Iterative);
    const double tol = 1e-8 * scaleOf(exact.action);
    EXPECT_LE((exact.state - iterative.state).lpNorm<Eigen::Infinity>(), tol);
    EXPECT_LE((exact.action - iterative.action).lpNorm<Eigen::Infinity>(), tol);
  }
}

// An iterative solve stopped by its iteration cap says so in its status instead of passing for a result.
TEST(SuccessorFeatures, IterationCapIsReportedInTheStatus) {
  Rng rng = Rng(1337).child("successor-features", {5});
  const Mdp mdp = randomMdp(rng, 40, 60);
  const Policy policy = randomPolicy(rng, mdp);
  const auto capped = computeSuccessorFeatures(
      mdp, policy, {.method = LinearSolveMethod::Iterative, .tolerance = 1e-15, .maxIterations = 1});
  EXPECT_EQ(capped.status, SolveStatus::IterationLimit);
  EXPECT_GT(capped.residual, 1e-15);
  const auto full = computeSuccessorFeatures(mdp, policy, {.method = LinearSolveMethod::Iterative});
  EXPECT_EQ(full.status, SolveStatus::Converged);
  EXPECT_GT(full.iterations, 0);
}

// By hand: s0 chooses s1 (a0, φ = [1, 0]) or s2 (a1, φ = [0, 1]); both then enter terminal s3, γ = 0.5.
// With φ(s3) = 0 and w* = [1, 1] both choices are optimal, so the tie-averaged ψ(s0) is [½, ½], while
// ψ(s0, a0) = [1, 0] and ψ(s0, a1) = [0, 1]. With φ(s3) = [2, 3] instead: ψ(s1) = ψ(s2) = φ(s3) = [2, 3] and
// ψ(s0, a) = φ(successor) + γ [2, 3].
TEST(SuccessorFeatures, TieAveragingByHand) {
  {
    const Mdp mdp = testing::forkMdp(0.5);
    const auto psi = computeOptimalSuccessorFeatures(mdp, solveValueIteration(mdp, Vector{{1.0, 1.0}}));
    EXPECT_NEAR(psi.state(0, 0), 0.5, 1e-12);
    EXPECT_NEAR(psi.state(0, 1), 0.5, 1e-12);
    EXPECT_NEAR(psi.at(0, 0)(0), 1.0, 1e-12);
    EXPECT_NEAR(psi.at(0, 1)(1), 1.0, 1e-12);
  }
  const Mdp mdp = testing::forkMdp(0.5, 2.0, 3.0);
  const auto psi = computeSuccessorFeatures(mdp, Policy::deterministic(mdp, {0, 0, 0, 0}));
  EXPECT_NEAR(psi.state(1, 0), 2.0, 1e-12);
  EXPECT_NEAR(psi.state(1, 1), 3.0, 1e-12);
  EXPECT_NEAR(psi.at(0, 0)(0), 1.0 + 0.5 * 2.0, 1e-12);
  EXPECT_NEAR(psi.at(0, 0)(1), 0.0 + 0.5 * 3.0, 1e-12);
  EXPECT_NEAR(psi.at(0, 1)(0), 0.0 + 0.5 * 2.0, 1e-12);  // via s2, ψ(s2) = φ(s3) as well
  EXPECT_TRUE(psi.state.row(3).isZero(0.0));
}

}  // namespace
}  // namespace hscot
