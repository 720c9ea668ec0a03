// Policy evaluation: V^π and Q^π satisfy the Bellman equations of π (entering-reward convention), the optimal
// policy's value is V*, and the exact and iterative solvers agree — on random MDPs and on a hand-solved chain.

#include "hscot/mdp/PolicyEvaluation.hpp"

#include "hscot/core/Rng.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include "RandomMdp.hpp"
#include "SmallMdps.hpp"
#include "TestSeed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hscot {
namespace {

using testing::randomMdp;
using testing::randomPolicy;
using testing::randomWeights;
using testing::seedTrace;
using testing::testSeeds;

// Q(s,a) = Σ_s' T(s'|s,a) (r(s') + γ V(s')) computed directly from the transition lists; 0 rows at terminals.
Matrix backup(const Mdp& mdp, const Vector& r, const Vector& v) {
  Matrix q = Matrix::Zero(mdp.numStates(), mdp.numActions());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      for (const Transition& tr : mdp.transitions(s, a))
        q(s, a) += tr.probability * (r(tr.next) + mdp.gamma() * v(tr.next));
  }
  return q;
}

// max_s |V(s) − Σ_a π(a|s) backup(V)(s,a)|, with V(t) = 0 required at terminals.
double bellmanResidual(const Mdp& mdp, const Policy& policy, const Vector& r, const Vector& v) {
  const Matrix q = backup(mdp, r, v);
  double worst = 0.0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const double target = mdp.isTerminal(s) ? 0.0 : policy.probabilities().row(s).dot(q.row(s));
    worst = std::max(worst, std::abs(v(s) - target));
  }
  return worst;
}

// Scale of a value vector, so that tolerances are relative to the size of the numbers compared.
double scaleOf(const Vector& v) { return std::max(1.0, v.lpNorm<Eigen::Infinity>()); }

constexpr std::size_t kRandomCases = 10;

// The greedy policy of value iteration is optimal, so its exact value is V* (to VI's ε plus solver round-off).
TEST(PolicyEvaluation, GreedyPolicyOfValueIterationHasValueVStar) {
  for (const auto seed : testSeeds(kRandomCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("policy-evaluation", {0});
    const Mdp mdp = randomMdp(rng);
    const Vector w = randomWeights(rng, mdp);
    const auto solution = solveValueIteration(mdp, w);
    ASSERT_EQ(solution.status, SolveStatus::Converged);
    const auto evaluation = evaluatePolicy(mdp, Policy::greedy(mdp, solution), w, {.method = LinearSolveMethod::Exact});
    EXPECT_LE((evaluation.values - solution.values).lpNorm<Eigen::Infinity>(), 1e-7 * scaleOf(solution.values));
    EXPECT_LE((evaluation.q - solution.q).lpNorm<Eigen::Infinity>(), 1e-7 * scaleOf(solution.values));
  }
}

// Exact (LU) and Iterative (BiCGSTAB) evaluations agree, for random and greedy policies.
TEST(PolicyEvaluation, ExactAndIterativeAgree) {
  for (const auto seed : testSeeds(kRandomCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("policy-evaluation", {1});
    const Mdp mdp = randomMdp(rng);
    const Vector w = randomWeights(rng, mdp);
    for (const Policy& policy : {randomPolicy(rng, mdp), Policy::greedy(mdp, solveValueIteration(mdp, w))}) {
      const auto exact = evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Exact});
      const auto iterative = evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Iterative});
      EXPECT_EQ(exact.methodUsed, LinearSolveMethod::Exact);
      EXPECT_EQ(exact.iterations, 0);
      EXPECT_EQ(iterative.methodUsed, LinearSolveMethod::Iterative);
      EXPECT_EQ(iterative.status, SolveStatus::Converged);
      EXPECT_LE(iterative.residual, 1e-10);
      EXPECT_LE((exact.values - iterative.values).lpNorm<Eigen::Infinity>(), 1e-7 * scaleOf(exact.values));
      EXPECT_LE((exact.q - iterative.q).lpNorm<Eigen::Infinity>(), 1e-7 * scaleOf(exact.values));
    }
  }
}

// V^π of a random stochastic policy (and of the greedy one) satisfies V = Σ_a π Σ_s' T (r + γV), V(t) = 0, and the
// reported residual is small.
TEST(PolicyEvaluation, ValuesSatisfyTheBellmanEquationOfThePolicy) {
  for (const auto seed : testSeeds(kRandomCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("policy-evaluation", {2});
    const Mdp mdp = randomMdp(rng);
    const Vector w = randomWeights(rng, mdp);
    const Vector r = mdp.stateRewards(w);
    for (const Policy& policy : {randomPolicy(rng, mdp), Policy::uniformRandom(mdp),
                                 Policy::greedy(mdp, solveValueIteration(mdp, w))}) {
      const auto result = evaluatePolicy(mdp, policy, w);
      EXPECT_EQ(result.methodUsed, LinearSolveMethod::Exact);  // Auto on a small MDP
      EXPECT_EQ(result.status, SolveStatus::Converged);
      EXPECT_LE(result.residual, 1e-12);
      EXPECT_LE(bellmanResidual(mdp, policy, r, result.values), 1e-10 * scaleOf(result.values));
      for (const StateId t : mdp.terminals()) EXPECT_EQ(result.values(t), 0.0);
    }
  }
}

// Q^π(s,a) = Σ_s' T(s'|s,a) (r(s') + γ V^π(s')), Q^π(t,·) = 0, and V^π(s) = Σ_a π(a|s) Q^π(s,a).
TEST(PolicyEvaluation, QIsTheOneStepBackupOfV) {
  for (const auto seed : testSeeds(kRandomCases)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("policy-evaluation", {3});
    const Mdp mdp = randomMdp(rng);
    const Vector w = randomWeights(rng, mdp);
    const Policy policy = randomPolicy(rng, mdp);
    const auto result = evaluatePolicy(mdp, policy, w);
    ASSERT_EQ(result.q.rows(), mdp.numStates());
    ASSERT_EQ(result.q.cols(), mdp.numActions());
    const double tol = 1e-10 * scaleOf(result.values);
    EXPECT_LE((result.q - backup(mdp, mdp.stateRewards(w), result.values)).lpNorm<Eigen::Infinity>(), tol);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      if (mdp.isTerminal(s)) {
        EXPECT_TRUE(result.q.row(s).isZero(0.0)) << "terminal " << s;
      } else {
        EXPECT_NEAR(result.values(s), policy.probabilities().row(s).dot(result.q.row(s)), tol) << "state " << s;
      }
    }
  }
}

// Above 64 non-terminal states the exact solve is a sparse LU: it must satisfy the Bellman equation and agree
// with the iterative solver too.
TEST(PolicyEvaluation, SparseExactSolveOnLargerMdps) {
  for (const auto seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("policy-evaluation", {4});
    const Mdp mdp = randomMdp(rng, 400, 500);
    ASSERT_GT(mdp.numNonTerminal(), 300);
    const Vector w = randomWeights(rng, mdp);
    const Policy policy = randomPolicy(rng, mdp);
    const auto exact = evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Exact});
    const auto iterative = evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Iterative});
    EXPECT_LE(bellmanResidual(mdp, policy, mdp.stateRewards(w), exact.values), 1e-10 * scaleOf(exact.values));
    EXPECT_LE((exact.values - iterative.values).lpNorm<Eigen::Infinity>(), 1e-7 * scaleOf(exact.values));
  }
}

// The chain s0 → s1 → s2 (terminal), actions right / stay, φ = [0, −1, 10], γ = 0.9, under the uniform policy:
//   V(1) = ½·10 + ½(−1 + γV(1))            ⇒ V(1) = 4.5 / (1 − γ/2)
//   V(0) = ½(−1 + γV(1)) + ½(0 + γV(0))    ⇒ V(0) = ½(−1 + γV(1)) / (1 − γ/2)
TEST(PolicyEvaluation, UniformPolicyOnTheChainByHand) {
  const Mdp mdp = testing::chainMdp(0.9);
  const double g = 0.9;
  const double v1 = 4.5 / (1.0 - g / 2.0);
  const double v0 = 0.5 * (-1.0 + g * v1) / (1.0 - g / 2.0);
  for (const auto method : {LinearSolveMethod::Exact, LinearSolveMethod::Iterative}) {
    SCOPED_TRACE(std::string(toString(method)));
    const auto result = evaluatePolicy(mdp, Policy::uniformRandom(mdp), Vector::Constant(1, 1.0), {.method = method});
    EXPECT_NEAR(result.values(0), v0, 1e-10);
    EXPECT_NEAR(result.values(1), v1, 1e-10);
    EXPECT_EQ(result.values(2), 0.0);
    EXPECT_NEAR(result.q(1, 0), 10.0, 1e-10);
    EXPECT_NEAR(result.q(0, 1), g * v0, 1e-10);
  }
}

TEST(PolicyEvaluation, RejectsBadInput) {
  Rng rng(1337);
  const Mdp mdp = randomMdp(rng);
  const Policy policy = Policy::uniformRandom(mdp);
  EXPECT_THROW((void)evaluatePolicy(mdp, policy, Vector::Zero(mdp.featureDim() + 1)), std::invalid_argument);
  EXPECT_THROW((void)evaluatePolicy(mdp, policy, Vector::Constant(mdp.featureDim(), std::nan(""))),
               std::invalid_argument);
  // A policy of a differently shaped MDP.
  Rng other(7);
  Mdp different = randomMdp(other);
  while (different.numStates() == mdp.numStates()) different = randomMdp(other);
  EXPECT_THROW((void)evaluatePolicy(mdp, Policy::uniformRandom(different), Vector::Zero(mdp.featureDim())),
               std::invalid_argument);
  // Iterative options are checked when the iterative solver runs.
  const Vector w = Vector::Ones(mdp.featureDim());
  EXPECT_THROW((void)evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Iterative, .tolerance = 0.0}),
               std::invalid_argument);
  EXPECT_THROW((void)evaluatePolicy(mdp, policy, w, {.method = LinearSolveMethod::Iterative, .maxIterations = 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hscot
