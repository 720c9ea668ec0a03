// Policy: validation of π as an S × A row-stochastic matrix (terminal rows ignored and zeroed), and the named
// constructors deterministic / greedy / tieAveraged / uniformRandom.

#include "hscot/mdp/Policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot {
namespace {

// 3 states (state 2 terminal), 3 actions; every action of s0 and s1 goes to the terminal.
Mdp smallMdp() {
  MdpSpec spec;
  spec.numStates = 3;
  spec.numActions = 3;
  spec.transitions.assign(9, {{2, 1.0}});
  spec.features = Matrix::Identity(3, 3);
  spec.gamma = 0.9;
  spec.terminals = {2};
  return Mdp(std::move(spec));
}

void expectInvalidPolicy(const Mdp& mdp, const Matrix& p, const std::string& expected) {
  try {
    const Policy policy(mdp, p);
    ADD_FAILURE() << "no exception; expected one mentioning \"" << expected << "\"";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

TEST(Policy, AcceptsRowStochasticMatrixAndZeroesTerminalRows) {
  const Mdp mdp = smallMdp();
  Matrix p(3, 3);
  p << 0.2, 0.3, 0.5,  //
      0.0, 1.0, 0.0,   //
      7.0, std::nan(""), -1.0;  // terminal row: ignored
  const Policy policy(mdp, p);
  EXPECT_DOUBLE_EQ(policy(0, 2), 0.5);
  EXPECT_DOUBLE_EQ(policy(1, 1), 1.0);
  EXPECT_TRUE(policy.probabilities().row(2).isZero(0.0));
}

TEST(Policy, RejectsRowsNotSummingToOne) {
  const Mdp mdp = smallMdp();
  Matrix p = Matrix::Zero(3, 3);
  p.row(0) << 0.2, 0.3, 0.4;
  p(1, 0) = 1.0;
  expectInvalidPolicy(mdp, p, "probabilities of state 0 sum to 0.9");
  p.row(0) << 0.0, 0.0, 0.0;
  expectInvalidPolicy(mdp, p, "sum to 0");
}

TEST(Policy, RejectsEntriesOutsideUnitInterval) {
  const Mdp mdp = smallMdp();
  Matrix p = Matrix::Zero(3, 3);
  p.row(0) << -0.5, 1.0, 0.5;
  p(1, 0) = 1.0;
  expectInvalidPolicy(mdp, p, "expected a probability in [0, 1]");
  p.row(0) << std::nan(""), 1.0, 0.0;
  expectInvalidPolicy(mdp, p, "expected a probability in [0, 1]");
}

TEST(Policy, RejectsWrongShape) {
  const Mdp mdp = smallMdp();
  expectInvalidPolicy(mdp, Matrix::Constant(2, 3, 1.0 / 3.0), "expected S×A = 3×3");
  expectInvalidPolicy(mdp, Matrix::Constant(3, 2, 0.5), "expected S×A = 3×3");
}

// deterministic: π(a_s|s) = 1; out-of-range actions and wrong lengths throw; terminal entries are ignored.
TEST(Policy, Deterministic) {
  const Mdp mdp = smallMdp();
  const Policy policy = Policy::deterministic(mdp, {2, 0, -7});
  EXPECT_EQ(policy(0, 2), 1.0);
  EXPECT_EQ(policy(0, 0), 0.0);
  EXPECT_EQ(policy(1, 0), 1.0);
  EXPECT_TRUE(policy.probabilities().row(2).isZero(0.0));
  EXPECT_THROW((void)Policy::deterministic(mdp, {3, 0, 0}), std::invalid_argument);
  EXPECT_THROW((void)Policy::deterministic(mdp, {0, -1, 0}), std::invalid_argument);
  EXPECT_THROW((void)Policy::deterministic(mdp, {0, 0}), std::invalid_argument);
}

// greedy takes the lowest-index optimal action, tieAveraged spreads uniformly over the optimal actions (tie sets of a
// hand-made solution first, then of a real one, where every action enters the terminal and so all are tied).
TEST(Policy, GreedyAndTieAveragedFollowTheOptimalActions) {
  const Mdp mdp = smallMdp();
  ValueIterationResult solution;
  solution.optimalActions = {{1, 2}, {0, 1, 2}, {}};
  const Policy greedy = Policy::greedy(mdp, solution);
  EXPECT_EQ(greedy(0, 1), 1.0);
  EXPECT_EQ(greedy(1, 0), 1.0);
  EXPECT_EQ(greedy.probabilities().sum(), 2.0);
  const Policy averaged = Policy::tieAveraged(mdp, solution);
  EXPECT_EQ(averaged(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(averaged(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(averaged(0, 2), 0.5);
  for (ActionId a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(averaged(1, a), 1.0 / 3.0);
  EXPECT_TRUE(averaged.probabilities().row(2).isZero(0.0));

  const auto solved = solveValueIteration(mdp, Vector::Ones(3));
  EXPECT_EQ(solved.optimalActions[0], (std::vector<ActionId>{0, 1, 2}));
  EXPECT_EQ(Policy::greedy(mdp, solved)(0, 0), 1.0);

  ValueIterationResult wrongSize;
  wrongSize.optimalActions = {{0}};
  EXPECT_THROW((void)Policy::tieAveraged(mdp, wrongSize), std::invalid_argument);
}

// A solution that does not fit the MDP is bad input, not undefined behaviour.
TEST(Policy, GreedyAndTieAveragedRejectMismatchedSolutions) {
  const Mdp mdp = smallMdp();
  ValueIterationResult wrongSize;
  EXPECT_THROW((void)Policy::greedy(mdp, wrongSize), std::invalid_argument);
  EXPECT_THROW((void)Policy::tieAveraged(mdp, wrongSize), std::invalid_argument);
  ValueIterationResult empty;
  empty.optimalActions.assign(static_cast<std::size_t>(mdp.numStates()), {});
  EXPECT_THROW((void)Policy::greedy(mdp, empty), std::invalid_argument);
  EXPECT_THROW((void)Policy::tieAveraged(mdp, empty), std::invalid_argument);
  ValueIterationResult outOfRange;
  outOfRange.optimalActions.assign(static_cast<std::size_t>(mdp.numStates()), {mdp.numActions()});
  EXPECT_THROW((void)Policy::greedy(mdp, outOfRange), std::invalid_argument);
}

TEST(Policy, UniformRandom) {
  const Mdp mdp = smallMdp();
  const Policy policy = Policy::uniformRandom(mdp);
  for (ActionId a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(policy(0, a), 1.0 / 3.0);
    EXPECT_EQ(policy(2, a), 0.0);
  }
}

}  // namespace
}  // namespace hscot
