// The verify strategy: without a single-answer dependence it is volume removal; where the estimate hangs on one
// answer, its verifying slots (every second question) ask the pool question that best corroborates that answer, and
// only those slots; the same state and seed give the same questions.
#include "hscot/queries/ActiveQueries.hpp"

#include "TestSeed.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hscot {
namespace {

/// A comparison of value a against value b: the answers A (row a − b) and B (row b − a).
std::vector<AnswerOption> comparison(const Vector& a, const Vector& b) {
  return {{QueryAnswer{}, a, {Vector(a - b)}}, {QueryAnswer{}, b, {Vector(b - a)}}};
}

struct SyntheticPool {
  QuerySet set;
  std::vector<std::vector<AnswerOption>> options;
  std::vector<char> answered;
  Matrix rows;
  Vector estimate;
  std::vector<std::size_t> rowAnswer{0, 1}, answerQuery{0, 1};
};

/// Queries 0 and 1 answered (rows e1 and e2, w* = (1, 0.5, 0.2)); query 2 asks query 1's question again with other
/// trajectories of the same features; queries 3..13 are random comparisons.
SyntheticPool syntheticPool(std::uint64_t seed) {
  SyntheticPool p;
  const Vector zero = Vector::Zero(3);
  p.options.push_back(comparison(Vector::Unit(3, 0), zero));
  p.options.push_back(comparison(Vector::Unit(3, 1), zero));
  p.options.push_back(comparison(Vector::Unit(3, 1) * 2.0 + Vector::Ones(3), Vector::Unit(3, 1) + Vector::Ones(3)));
  Rng rng(seed);
  for (int q = 3; q < 14; ++q) {
    Vector a(3), b(3);
    for (int j = 0; j < 3; ++j) {
      a(j) = rng.uniform();
      b(j) = rng.uniform();
    }
    p.options.push_back(comparison(a, b));
  }
  p.answered.assign(p.options.size(), 0);
  p.answered[0] = p.answered[1] = 1;
  p.rows = (Matrix(2, 3) << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0).finished();
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  p.estimate = learnReward(p.rows, *solver).weights;
  return p;
}

std::vector<std::size_t> pick(const SyntheticPool& p, std::string_view strategy, std::size_t batch,
                              const std::vector<Vector>& withoutAnswer, std::uint64_t seed) {
  Rng rng(seed);
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  const ActiveState state{p.set, p.options, p.answered, p.rows, p.estimate, batch, rng, *solver,
                          p.rowAnswer, p.answerQuery, withoutAnswer};
  return queryStrategyNamed(strategy).pick(state);
}

TEST(VerifyQueries, WithoutADependenceItIsVolumeRemoval) {
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const SyntheticPool p = syntheticPool(seed);
    const std::vector<Vector> same{p.estimate, p.estimate};  // leaving any answer out changes nothing
    for (const std::size_t batch : {1, 2, 4})
      EXPECT_EQ(pick(p, "verify", batch, same, seed), pick(p, "volume-removal", batch, same, seed)) << batch;
  }
}

TEST(VerifyQueries, CorroboratesTheAnswerTheEstimateHangsOnInItsVerifyingSlots) {
  EXPECT_TRUE(queryStrategyNamed("verify").dependence);
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const SyntheticPool p = syntheticPool(seed);
    // Without answer 1 the estimate would be e1: ŵ hangs on answer 1 alone.
    const std::vector<Vector> dependent{p.estimate, Vector::Unit(3, 0)};
    // Two answers so far: slot 0 is volume removal's, slot 1 verifies.
    const std::vector<std::size_t> two = pick(p, "verify", 2, dependent, seed);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[1], 2u) << "the question that repeats answer 1's comparison";
    EXPECT_NE(two[0], 2u);
    EXPECT_FALSE(p.answered[two[0]]);
    // A batch of one after two answers has no verifying slot: volume removal's question.
    EXPECT_EQ(pick(p, "verify", 1, dependent, seed), pick(p, "volume-removal", 1, dependent, seed));
    // Deterministic from the seed.
    EXPECT_EQ(pick(p, "verify", 4, dependent, seed), pick(p, "verify", 4, dependent, seed));
    const std::vector<std::size_t> four = pick(p, "verify", 4, dependent, seed);
    ASSERT_EQ(four.size(), 4u);
    EXPECT_EQ(four[1], 2u);
    EXPECT_EQ(std::count(four.begin(), four.end(), 2u), 1);
    // A dependence on answer 0 instead: its corroboration, not query 2.
    const std::vector<Vector> onZero{Vector::Unit(3, 1), p.estimate};
    EXPECT_NE(pick(p, "verify", 2, onZero, seed)[1], 2u);
  }
}

}  // namespace
}  // namespace hscot
