// Value iteration: hand-solved MDPs under the entering-reward convention (r = w·φ(s'), V(terminal) = 0), the
// stopping rule and its error bound, the iteration cap, tie detection, γ = 0, terminal rows and option checks.

#include "hscot/mdp/ValueIteration.hpp"

#include "SmallMdps.hpp"

#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

using testing::chainMdp;
using testing::forkMdp;


// One state whose only action re-enters it: V = r + γV, so V = r/(1−γ).
Mdp selfLoopMdp(double reward, double gamma) {
  MdpSpec spec;
  spec.numStates = 1;
  spec.numActions = 1;
  spec.transitions = {{{0, 1.0}}};
  spec.features = Matrix::Constant(1, 1, reward);
  spec.gamma = gamma;
  return Mdp(std::move(spec));
}

// Two states that alternate, φ = [1, 3]: V(0) = 3 + γV(1), V(1) = 1 + γV(0), so
// V(0) = (3 + γ)/(1 − γ²), V(1) = (1 + 3γ)/(1 − γ²).
Mdp cycleMdp(double gamma) {
  MdpSpec spec;
  spec.numStates = 2;
  spec.numActions = 1;
  spec.transitions = {{{1, 1.0}}, {{0, 1.0}}};
  spec.features = Matrix(2, 1);
  spec.features << 1.0, 3.0;
  spec.gamma = gamma;
  return Mdp(std::move(spec));
}

const Vector kOne = Vector::Constant(1, 1.0);

TEST(ValueIteration, SolvesTheChainByHand) {
  const Mdp mdp = chainMdp();
  const auto result = solveValueIteration(mdp, kOne);
  EXPECT_EQ(result.status, SolveStatus::Converged);
  ASSERT_EQ(result.values.size(), 3);
  EXPECT_NEAR(result.values(0), 8.0, 1e-9);
  EXPECT_NEAR(result.values(1), 10.0, 1e-9);
  EXPECT_EQ(result.values(2), 0.0);
  ASSERT_EQ(result.q.rows(), 3);
  ASSERT_EQ(result.q.cols(), 2);
  EXPECT_NEAR(result.q(0, 0), 8.0, 1e-9);
  EXPECT_NEAR(result.q(0, 1), 7.2, 1e-9);
  EXPECT_NEAR(result.q(1, 0), 10.0, 1e-9);
  EXPECT_NEAR(result.q(1, 1), 8.0, 1e-9);
  EXPECT_EQ(result.optimalActions[0], std::vector<ActionId>{0});
  EXPECT_EQ(result.optimalActions[1], std::vector<ActionId>{0});
}

// Negating the reward (r = [0, 1, −10]): at s1 staying (worth 1/(1−γ) = 10) beats entering the terminal (−10), so
// "stay" becomes optimal there; at s0 going right is worth r(s1) + γ·10 = 10 and staying γ·10 = 9.
TEST(ValueIteration, SolvesTheNegatedChainByHand) {
  const auto result = solveValueIteration(chainMdp(), -kOne);
  EXPECT_NEAR(result.values(1), 10.0, 1e-8);
  EXPECT_NEAR(result.values(0), 10.0, 1e-8);
  EXPECT_NEAR(result.q(1, 0), -10.0, 1e-8);
  EXPECT_NEAR(result.q(1, 1), 10.0, 1e-8);
  EXPECT_NEAR(result.q(0, 0), 10.0, 1e-8);
  EXPECT_NEAR(result.q(0, 1), 9.0, 1e-8);
  EXPECT_EQ(result.optimalActions[0], std::vector<ActionId>{0});
  EXPECT_EQ(result.optimalActions[1], std::vector<ActionId>{1});
}

// A rewarded self-loop is worth r/(1−γ), to within ε·ρ (re-entering a state earns its reward again; ρ = |r|/(1−γ)).
TEST(ValueIteration, SelfLoopIsWorthRewardOverOneMinusGamma) {
  for (const double gamma : {0.5, 0.9, 0.99}) {
    SCOPED_TRACE("gamma " + std::to_string(gamma));
    const double epsilon = 1e-8;
    const auto result = solveValueIteration(selfLoopMdp(2.0, gamma), kOne, {.epsilon = epsilon});
    EXPECT_EQ(result.status, SolveStatus::Converged);
    EXPECT_DOUBLE_EQ(result.valueScale, 2.0 / (1.0 - gamma));
    EXPECT_NEAR(result.values(0), 2.0 / (1.0 - gamma), epsilon * result.valueScale);
    EXPECT_NEAR(result.q(0, 0), 2.0 / (1.0 - gamma), epsilon * result.valueScale);
  }
}

// On the self-loop V_k = r(1 − γ^k)/(1 − γ), so sweep k changes V by r·γ^(k−1): the stopping rule
// ‖V_k − V_{k−1}‖ ≤ ε·ρ·(1−γ)/γ (ρ = r/(1−γ)) is first met at a sweep count we can compute, and the solver must stop
// exactly there.
TEST(ValueIteration, StopsAtTheFirstSweepMeetingTheRule) {
  const double r = 2.0;
  const double gamma = 0.9;
  const double epsilon = 1e-6;
  const double rho = r / (1.0 - gamma);
  int expectedSweeps = 1;
  while (r * std::pow(gamma, expectedSweeps - 1) > epsilon * rho * (1.0 - gamma) / gamma) ++expectedSweeps;
  const auto result = solveValueIteration(selfLoopMdp(r, gamma), kOne, {.epsilon = epsilon});
  EXPECT_EQ(result.iterations, expectedSweeps);
  EXPECT_NEAR(result.residual, r * std::pow(gamma, expectedSweeps - 1), 1e-12);
}

// When converged: residual ≤ ε·ρ·(1−γ)/γ, and the returned V is within ε·ρ of the closed-form V* (a loose ε, so the
// bound is actually exercised, on two MDPs with slow convergence).
TEST(ValueIteration, ConvergedResultIsWithinEpsilonOfTheClosedForm) {
  for (const double gamma : {0.9, 0.99}) {
    for (const double epsilon : {1e-4, 1e-7}) {
      SCOPED_TRACE("gamma " + std::to_string(gamma) + ", epsilon " + std::to_string(epsilon));
      const auto cycle = solveValueIteration(cycleMdp(gamma), kOne, {.epsilon = epsilon});
      ASSERT_EQ(cycle.status, SolveStatus::Converged);
      const double bound = epsilon * cycle.valueScale;
      EXPECT_LE(cycle.residual, bound * (1.0 - gamma) / gamma);
      EXPECT_NEAR(cycle.values(0), (3.0 + gamma) / (1.0 - gamma * gamma), bound);
      EXPECT_NEAR(cycle.values(1), (1.0 + 3.0 * gamma) / (1.0 - gamma * gamma), bound);

      const auto loop = solveValueIteration(selfLoopMdp(-3.0, gamma), kOne, {.epsilon = epsilon});
      ASSERT_EQ(loop.status, SolveStatus::Converged);
      EXPECT_DOUBLE_EQ(loop.valueScale, 3.0 / (1.0 - gamma));
      EXPECT_LE(loop.residual, epsilon * loop.valueScale * (1.0 - gamma) / gamma);
      EXPECT_NEAR(loop.values(0), -3.0 / (1.0 - gamma), epsilon * loop.valueScale);
    }
  }
}

// Scaling the reward by c > 0 scales V and Q by c and changes no tie (relative tolerances). A power of two scales
// every number exactly, so even the sweeps are the same; another c rounds differently near the stopping threshold.
TEST(ValueIteration, ScalingTheRewardChangesNoDecision) {
  const auto base = solveValueIteration(cycleMdp(0.99), kOne);
  for (const double c : {0x1p-40, 0x1p40})
    EXPECT_EQ(solveValueIteration(cycleMdp(0.99), Vector(c * kOne)).iterations, base.iterations);
  for (const double c : {1e-6, 1e-3, 1e3, 1e6}) {
    SCOPED_TRACE("scale " + std::to_string(c));
    const auto scaled = solveValueIteration(cycleMdp(0.99), Vector(c * kOne));
    EXPECT_NEAR(scaled.iterations, base.iterations, 0.01 * base.iterations);
    EXPECT_EQ(scaled.optimalActions, base.optimalActions);
    EXPECT_NEAR(scaled.valueScale, c * base.valueScale, 1e-12 * c * base.valueScale);
    EXPECT_LE((scaled.values - c * base.values).cwiseAbs().maxCoeff(), 1e-11 * c * base.valueScale);
  }
}

// maxIterations = 1 stops after one sweep from V_0 = 0: V_1 = max immediate reward, status IterationLimit.
TEST(ValueIteration, IterationCapGivesIterationLimit) {
  const auto result = solveValueIteration(chainMdp(), kOne, {.maxIterations = 1});
  EXPECT_EQ(result.status, SolveStatus::IterationLimit);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_DOUBLE_EQ(result.values(0), 0.0);   // max(r(s1) = −1, r(s0) = 0)
  EXPECT_DOUBLE_EQ(result.values(1), 10.0);  // max(r(s2) = 10, r(s1) = −1)
  EXPECT_DOUBLE_EQ(result.residual, 10.0);
  EXPECT_EQ(toString(result.status), "iteration-limit");
  // Where the optimum must be converged (a family's V*), the cap is an error naming the MDP and the sweeps needed.
  try {
    requireConverged(result, chainMdp(), {.maxIterations = 1});
    ADD_FAILURE() << "an unconverged V* was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("value iteration did not converge in 1 sweeps (γ = 0.9"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(requireConverged(solveValueIteration(chainMdp(), kOne), chainMdp(), {}));
}

// Two actions leading to symmetric states are both optimal; a gap larger than tieTolerance breaks the tie, a gap
// smaller than it does not. Lists are ascending.
TEST(ValueIteration, DetectsTies) {
  const Mdp mdp = forkMdp();
  const auto tied = solveValueIteration(mdp, Vector{{1.0, 1.0}});
  EXPECT_EQ(tied.optimalActions[0], (std::vector<ActionId>{0, 1}));
  EXPECT_EQ(tied.optimalActions[1], (std::vector<ActionId>{0, 1}));  // both actions of s1 go to the terminal

  const Vector w{{1.0, 1.0 - 1e-6}};
  const auto strict = solveValueIteration(mdp, w);
  EXPECT_EQ(strict.optimalActions[0], std::vector<ActionId>{0});
  const auto loose = solveValueIteration(mdp, w, {.tieTolerance = 1e-5});
  EXPECT_EQ(loose.optimalActions[0], (std::vector<ActionId>{0, 1}));

  const auto flipped = solveValueIteration(mdp, Vector{{1.0 - 1e-6, 1.0}});
  EXPECT_EQ(flipped.optimalActions[0], std::vector<ActionId>{1});
}

// γ = 0: the future is worthless, V(s) = max_a Σ p r(s'), after one sweep.
TEST(ValueIteration, GammaZeroGivesMaxImmediateReward) {
  const auto result = solveValueIteration(chainMdp(0.0), kOne);
  EXPECT_EQ(result.status, SolveStatus::Converged);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_DOUBLE_EQ(result.values(0), 0.0);
  EXPECT_DOUBLE_EQ(result.values(1), 10.0);
  EXPECT_DOUBLE_EQ(result.q(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(result.q(1, 1), -1.0);
  EXPECT_EQ(result.optimalActions[0], std::vector<ActionId>{1});
}

// Terminal states: V = 0, Q rows 0 and no optimal actions, however rewarding the terminal itself is.
TEST(ValueIteration, TerminalsHaveZeroValueAndNoActions) {
  for (const double sign : {1.0, -1.0}) {
    const auto result = solveValueIteration(chainMdp(), sign * kOne);
    EXPECT_EQ(result.values(2), 0.0);
    EXPECT_EQ(result.q(2, 0), 0.0);
    EXPECT_EQ(result.q(2, 1), 0.0);
    ASSERT_EQ(result.optimalActions.size(), 3U);
    EXPECT_TRUE(result.optimalActions[2].empty());
  }
}

// optimalActionsFromQ on a given Q: ties within the tolerance, nothing at terminals.
TEST(ValueIteration, OptimalActionsFromQ) {
  const Mdp mdp = chainMdp();
  Matrix q(3, 2);
  q << 1.0, 1.0 - 1e-9,  //
      -2.0, 5.0,         //
      7.0, 7.0;          // terminal: ignored
  const auto actions = optimalActionsFromQ(mdp, q, 1e-8);
  EXPECT_EQ(actions[0], (std::vector<ActionId>{0, 1}));
  EXPECT_EQ(actions[1], std::vector<ActionId>{1});
  EXPECT_TRUE(actions[2].empty());
  EXPECT_EQ(optimalActionsFromQ(mdp, q, 0.0)[0], std::vector<ActionId>{0});
}

TEST(ValueIteration, RejectsBadOptionsAndWeights) {
  const Mdp mdp = chainMdp();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.epsilon = 0.0}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.epsilon = -1e-6}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.epsilon = nan}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.tieTolerance = -1e-9}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.tieTolerance = nan}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, kOne, {.maxIterations = 0}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, Vector::Zero(2), {}), std::invalid_argument);
  EXPECT_THROW((void)solveValueIteration(mdp, Vector::Constant(1, nan), {}), std::invalid_argument);
  EXPECT_NO_THROW((void)solveValueIteration(mdp, kOne, {.tieTolerance = 0.0}));
}

TEST(ValueIteration, OverflowIsAnErrorNeverAConvergedInfinity) {
  // Finite weights times finite features beyond a double: the reward itself overflows.
  EXPECT_THROW((void)solveValueIteration(chainMdp(), Vector::Constant(1, 1e308), {}), std::invalid_argument);
  try {
    (void)chainMdp().stateRewards(Vector::Constant(1, 1e308));
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("the reward Φw of state 2 is inf"), std::string::npos) << error.what();
  }
  // Finite rewards whose values overflow: s0 ↔ s1 loop at r = 1.7e308 / 10 per step, γ = 0.99 → |V| ≈ 1.7e309.
  const Mdp mdp = chainMdp(0.99);
  EXPECT_THROW((void)solveValueIteration(mdp, Vector::Constant(1, -1.7e307), {}), std::invalid_argument);
  EXPECT_THROW((void)evaluatePolicy(mdp, Policy::deterministic(mdp, {0, 1, 0}), Vector::Constant(1, -1.7e307)),
               std::invalid_argument);
  // Large but representable values are fine.
  const auto fine = solveValueIteration(mdp, Vector::Constant(1, 1e300), {});
  EXPECT_TRUE(fine.values.allFinite());
}

}  // namespace
}  // namespace hscot
