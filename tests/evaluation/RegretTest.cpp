#include "hscot/evaluation/Regret.hpp"

#include "TestSeed.hpp"
#include "feedback/FeedbackFixtures.hpp"
#include "mdp/RandomMdp.hpp"
#include "mdp/SmallMdps.hpp"

#include "hscot/core/Rng.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hscot {
namespace {

// First-index ties within kOptimalActionTie = 1e-8 can cost up to 1e-8/(1 − γ) per state (γ = 0.99: 1e-6).
constexpr double kOptimalRegret = 1e-6;
constexpr double kExact = 1e-8;  // policy iteration stops within kPolicyImprovement/(1 − γ)

SolvedEnvironment solve(const Mdp& mdp, const Vector& w) { return {solveValueIteration(mdp, w), {}}; }

Vector randomWeights(Rng& rng, int d) {
  Vector w(d);
  for (int j = 0; j < d; ++j) w(j) = rng.normal();
  return w;
}

/// Brute force: every deterministic policy with π(s) ∈ T̂(s) (ŵ's tied actions), evaluated exactly under w*. Returns
/// the per-state maximum of V* − V^π and the maximum of the μ-average (uniform over non-terminal states).
struct BruteForce {
  Vector worstPerState;
  double worstAverage = 0.0;
  std::size_t policies = 0;
};

BruteForce bruteForceWorst(const Mdp& mdp, const Vector& optimal, const Vector& wStar, const Vector& wHat) {
  const ValueIterationResult learned = solveValueIteration(mdp, wHat);
  std::vector<StateId> decisions;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) decisions.push_back(s);
  std::vector<std::size_t> choice(decisions.size(), 0);
  BruteForce result;
  result.worstPerState = Vector::Zero(mdp.numStates());
  result.worstAverage = -1.0;
  while (true) {
    std::vector<ActionId> actions(static_cast<std::size_t>(mdp.numStates()), 0);
    for (std::size_t k = 0; k < decisions.size(); ++k)
      actions[static_cast<std::size_t>(decisions[k])] =
          learned.optimalActions[static_cast<std::size_t>(decisions[k])][choice[k]];
    const Vector v = evaluatePolicy(mdp, Policy::deterministic(mdp, actions), wStar).values;
    double average = 0.0;
    for (const StateId s : decisions) {
      result.worstPerState(s) = std::max(result.worstPerState(s), optimal(s) - v(s));
      average += (optimal(s) - v(s)) / static_cast<double>(decisions.size());
    }
    result.worstAverage = std::max(result.worstAverage, average);
    ++result.policies;
    std::size_t k = 0;
    for (; k < decisions.size(); ++k) {
      const auto size = learned.optimalActions[static_cast<std::size_t>(decisions[k])].size();
      if (++choice[k] < size) break;
      choice[k] = 0;
    }
    if (k == decisions.size()) break;
  }
  return result;
}

void expectMatchesBruteForce(const Mdp& mdp, const Vector& wStar, const Vector& wHat) {
  const SolvedEnvironment solved = solve(mdp, wStar);
  const RegretResult result = evaluateRegret(mdp, solved, wStar, wHat);
  const BruteForce brute = bruteForceWorst(mdp, solved.optimal.values, wStar, wHat);
  EXPECT_NEAR(result.worstTieRegret, brute.worstAverage, kExact) << brute.policies << " policies";
  for (StateId s = 0; s < mdp.numStates(); ++s)
    EXPECT_NEAR(result.worstStateRegret(s), std::max(brute.worstPerState(s), 0.0), kExact) << "state " << s;
  EXPECT_GE(result.worstTieRegret, result.regret);
  EXPECT_GE(result.regret, 0.0);
}

TEST(Regret, ZeroForTheTrueRewardAndItsPositiveMultiples) {
  for (const char* name : {"gridworld", "lavaworld"}) {
    SCOPED_TRACE(name);
    const auto& fixture = testing::registryFixture(name);
    const Vector& wStar = fixture.family.trueReward;
    for (const double c : {1.0, 3.7, 0.05}) {
      const RegretSummary summary =
          evaluateRegrets(fixture.family, fixture.solved, fixture.allEnvironments, c * wStar, {}, 2);
      ASSERT_EQ(summary.results.size(), fixture.family.size());
      for (std::size_t k = 0; k < summary.results.size(); ++k) {
        EXPECT_LE(summary.results[k].regret, kOptimalRegret) << "environment " << k;
        // ŵ's ties are w*'s ties: every tied action is optimal, so even the worst choice costs nothing.
        EXPECT_LE(summary.results[k].worstTieRegret, kOptimalRegret) << "environment " << k;
        EXPECT_GE(summary.results[k].regret, 0.0);
      }
      EXPECT_LE(summary.meanRegret, kOptimalRegret);
    }
  }
}

TEST(Regret, NonNegativeAndWorstTieAtLeastFirstIndexOnRandomMdps) {
  for (const auto seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("regret-random");
    for (int trial = 0; trial < 10; ++trial) {
      Rng mdpRng = rng.child("mdp", {static_cast<std::uint64_t>(trial)});
      const Mdp mdp = testing::randomMdp(mdpRng);
      const Vector wStar = randomWeights(rng, mdp.featureDim());
      const SolvedEnvironment solved = solve(mdp, wStar);
      // A generic ŵ, a sparse ŵ (ties more often) and ŵ = 0 (everything tied).
      Vector sparse = Vector::Zero(mdp.featureDim());
      sparse(static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(mdp.featureDim())))) = 1.0;
      for (const Vector& wHat : {randomWeights(rng, mdp.featureDim()), sparse, Vector(Vector::Zero(mdp.featureDim()))}) {
        const RegretResult result = evaluateRegret(mdp, solved, wStar, wHat);
        EXPECT_GE(result.regret, 0.0);
        EXPECT_GE(result.worstTieRegret, result.regret);
        EXPECT_TRUE((result.stateRegret.array() >= 0.0).all());
        EXPECT_TRUE((result.worstStateRegret.array() >= result.stateRegret.array()).all());
        EXPECT_EQ(result.worstCaseStatus, SolveStatus::Converged);
        if (!result.learnedHasTies) {
          EXPECT_EQ(result.worstTieRegret, result.regret);
        }
      }
    }
  }
}

TEST(Regret, WarmStartGivesTheColdStartsPoliciesAndRegretsInFewerSweeps) {
  // ŵ = w* (π* is ŵ-optimal: the warm start is the answer), ŵ near w*, and far from it.
  for (const char* name : {"gridworld", "lavaworld"}) {
    SCOPED_TRACE(name);
    const auto& fixture = testing::registryFixture(name);
    const Vector& wStar = fixture.family.trueReward;
    Rng rng = Rng(7).child("warm-start", {static_cast<std::uint64_t>(name[0])});
    const Vector noise = randomWeights(rng, static_cast<int>(wStar.size()));
    RegretOptions cold;
    cold.warmStart = false;
    long warmSweeps = 0;
    long coldSweeps = 0;
    for (const Vector& wHat : {Vector(wStar), Vector(wStar + 0.05 * noise), Vector(noise)}) {
      const RegretSummary warm = evaluateRegrets(fixture.family, fixture.solved, fixture.allEnvironments, wHat, {}, 1);
      const RegretSummary plain =
          evaluateRegrets(fixture.family, fixture.solved, fixture.allEnvironments, wHat, cold, 1);
      for (std::size_t k = 0; k < warm.results.size(); ++k) {
        EXPECT_EQ(warm.results[k].policy, plain.results[k].policy) << "environment " << k;
        EXPECT_EQ(warm.results[k].worstPolicy, plain.results[k].worstPolicy) << "environment " << k;
        EXPECT_EQ(warm.results[k].regret, plain.results[k].regret) << "environment " << k;
        EXPECT_EQ(warm.results[k].worstTieRegret, plain.results[k].worstTieRegret) << "environment " << k;
        warmSweeps += warm.results[k].learnedSolveSweeps;
        coldSweeps += plain.results[k].learnedSolveSweeps;
      }
    }
    EXPECT_LE(warmSweeps, coldSweeps);
  }
}

TEST(Regret, FirstIndexRegretIsThatOfTheGreedyPolicy) {
  Rng rng = Rng(testing::testSeeds(1).front()).child("regret-greedy");
  const Mdp mdp = testing::randomMdp(rng);
  const Vector wStar = randomWeights(rng, mdp.featureDim());
  const Vector wHat = randomWeights(rng, mdp.featureDim());
  const SolvedEnvironment solved = solve(mdp, wStar);
  const RegretResult result = evaluateRegret(mdp, solved, wStar, wHat);
  const Vector v = evaluatePolicy(mdp, Policy::greedy(mdp, solveValueIteration(mdp, wHat)), wStar).values;
  double expected = 0.0;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) expected += (solved.optimal.values(s) - v(s)) / mdp.numNonTerminal();
  EXPECT_NEAR(result.regret, expected, kExact);
}

TEST(Regret, WorstTieMatchesBruteForceOnSmallMdps) {
  // The two-MDP example: 5 decision states × 4 actions; ŵ = 0 ties all 4^5 = 1024 policies.
  const EnvironmentFamily two = makeTwoMdpExample();
  for (const Mdp& mdp : two.mdps) {
    SCOPED_TRACE(mdp.name());
    expectMatchesBruteForce(mdp, two.trueReward, Vector::Zero(2));
    expectMatchesBruteForce(mdp, two.trueReward, Vector::Unit(2, 0) * -1.0);  // "avoid red" only: ties on blue
    expectMatchesBruteForce(mdp, two.trueReward, Vector::Unit(2, 1));
    expectMatchesBruteForce(mdp, two.trueReward, two.trueReward);
  }
  // Chain and fork with every ŵ of a small grid.
  const Mdp chain = testing::chainMdp();
  const Mdp fork = testing::forkMdp(0.9, 0.5, -0.5);
  for (const double a : {-1.0, 0.0, 1.0}) {
    expectMatchesBruteForce(chain, Vector::Constant(1, 1.0), Vector::Constant(1, a));
    for (const double b : {-1.0, 0.0, 1.0}) {
      Vector wHat(2);
      wHat << a, b;
      expectMatchesBruteForce(fork, Vector(Vector::Constant(2, 1.0) - Vector::Unit(2, 1) * 0.3), wHat);
    }
  }
  // Small random MDPs.
  for (const auto seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("regret-brute");
    for (int trial = 0; trial < 4; ++trial) {
      Rng mdpRng = rng.child("mdp", {static_cast<std::uint64_t>(trial)});
      const Mdp mdp = testing::randomMdp(mdpRng, 5, 6);
      const Vector wStar = randomWeights(rng, mdp.featureDim());
      double policies = 1.0;
      for (int s = 0; s < mdp.numNonTerminal(); ++s) policies *= mdp.numActions();
      if (policies <= 4096.0) expectMatchesBruteForce(mdp, wStar, Vector::Zero(mdp.featureDim()));
      Vector sparse = Vector::Zero(mdp.featureDim());
      sparse(0) = 1.0;
      expectMatchesBruteForce(mdp, wStar, sparse);
    }
  }
}

TEST(Regret, ZeroRewardTiesEverythingAndItsWorstCaseIsTheWorstPolicy) {
  const EnvironmentFamily two = makeTwoMdpExample();
  const Mdp& mdp = two.mdps[0];
  const SolvedEnvironment solved = solve(mdp, two.trueReward);
  const RegretResult result = evaluateRegret(mdp, solved, two.trueReward, Vector::Zero(2));
  EXPECT_TRUE(result.learnedHasTies);
  EXPECT_EQ(result.tiedStates, mdp.numNonTerminal());
  for (StateId s = 0; s < mdp.numStates(); ++s) EXPECT_EQ(result.policy[static_cast<std::size_t>(s)], 0);  // "UP"
  // Every action is tied, so the worst ŵ-greedy policy is the worst policy of the MDP: min_π V^π(w*) = −V*(−w*).
  const Vector worstValues = -solveValueIteration(mdp, -two.trueReward).values;
  double expected = 0.0;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) expected += (solved.optimal.values(s) - worstValues(s)) / mdp.numNonTerminal();
  EXPECT_NEAR(result.worstTieRegret, expected, 1e-7);
  EXPECT_GT(result.worstTieRegret, result.regret);
}

TEST(Regret, StartDistributionOptions) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Vector wHat = Vector::Unit(fixture.family.trueReward.size(), 0);
  RegretOptions options;
  const RegretResult uniform = evaluateRegret(mdp, fixture.solved[0], fixture.family.trueReward, wHat, options);
  options.start = RegretStart::AllStates;
  const RegretResult all = evaluateRegret(mdp, fixture.solved[0], fixture.family.trueReward, wHat, options);
  EXPECT_NEAR(all.regret, uniform.regret * mdp.numNonTerminal() / mdp.numStates(), 1e-12);
  EXPECT_NEAR(all.worstTieRegret, uniform.worstTieRegret * mdp.numNonTerminal() / mdp.numStates(), 1e-12);
  options.start = RegretStart::MdpStart;  // the default start distribution is uniform over non-terminal states
  const RegretResult start = evaluateRegret(mdp, fixture.solved[0], fixture.family.trueReward, wHat, options);
  EXPECT_NEAR(start.regret, uniform.regret, 1e-12);
}

TEST(Regret, FamilyEvaluationIsDeterministicAcrossThreadCounts) {
  const auto& fixture = testing::registryFixture("lavaworld");
  Rng rng = Rng(testing::testSeeds(1).front()).child("regret-family");
  const Vector wHat = randomWeights(rng, static_cast<int>(fixture.family.trueReward.size()));
  const std::vector<int> heldOut = {9, 2, 40, 2};
  const RegretSummary one = evaluateRegrets(fixture.family, fixture.solved, heldOut, wHat, {}, 1);
  const RegretSummary four = evaluateRegrets(fixture.family, fixture.solved, heldOut, wHat, {}, 4);
  EXPECT_EQ(one.regrets, four.regrets);
  EXPECT_EQ(one.worstTieRegrets, four.worstTieRegrets);
  EXPECT_EQ(one.environments, heldOut);
  double mean = 0.0;
  for (const double r : one.regrets) mean += r / static_cast<double>(one.regrets.size());
  EXPECT_NEAR(one.meanRegret, mean, 1e-12);
  EXPECT_EQ(one.regrets[1], one.regrets[3]);
  for (std::size_t i = 0; i < heldOut.size(); ++i) {
    const auto k = static_cast<std::size_t>(heldOut[i]);
    EXPECT_EQ(one.regrets[i],
              evaluateRegret(fixture.family.mdps[k], fixture.solved[k], fixture.family.trueReward, wHat).regret);
  }
  const RegretSummary none = evaluateRegrets(fixture.family, fixture.solved, {}, wHat);
  EXPECT_TRUE(std::isnan(none.meanRegret));
}

TEST(Regret, BadInputThrows) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Vector& wStar = fixture.family.trueReward;
  EXPECT_THROW((void)evaluateRegret(mdp, fixture.solved[0], wStar, Vector::Zero(wStar.size() + 1)),
               std::invalid_argument);
  Vector nan = wStar;
  nan(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)evaluateRegret(mdp, fixture.solved[0], wStar, nan), std::invalid_argument);
  // A solution whose V* lies below what a policy achieves is not this MDP's solution under w*.
  SolvedEnvironment wrong = fixture.solved[0];
  wrong.optimal.values.array() -= 1.0;
  EXPECT_THROW((void)evaluateRegret(mdp, wrong, wStar, wStar), std::invalid_argument);
  EXPECT_THROW((void)evaluateRegrets(fixture.family, fixture.solved, {0, 50}, wStar), std::invalid_argument);
  EXPECT_THROW((void)evaluateRegrets(fixture.family, {}, {0}, wStar), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
