// The reward-rational teacher's likelihoods: exact values, stability for huge β·Δ, the rational limit, and
// sampling frequencies within binomial bounds.
#include "TestSeed.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Teacher, LogisticIsExactAndNeverOverflows) {
  EXPECT_DOUBLE_EQ(logistic(0.0), 0.5);
  EXPECT_NEAR(logistic(2.0), 1.0 / (1.0 + std::exp(-2.0)), 1e-16);
  EXPECT_NEAR(logistic(-2.0), std::exp(-2.0) / (1.0 + std::exp(-2.0)), 1e-16);
  for (const double x : {0.3, 5.0, 40.0, 700.0, 1e5, 1e300}) {
    EXPECT_NEAR(logistic(x) + logistic(-x), 1.0, 1e-15) << x;
    EXPECT_TRUE(std::isfinite(logistic(x)) && std::isfinite(logistic(-x))) << x;
  }
  EXPECT_GT(logistic(-700.0), 0.0);  // e^{-700} is representable: no premature underflow to 0
  EXPECT_EQ(logistic(kInf), 1.0);
  EXPECT_EQ(logistic(-kInf), 0.0);
}

TEST(Teacher, PreferenceProbabilityIsBradleyTerryAndRationalAtInfinity) {
  EXPECT_NEAR(preferenceProbability(2.0, 0.7), 1.0 / (1.0 + std::exp(-1.4)), 1e-15);
  EXPECT_NEAR(preferenceProbability(2.0, 0.7) + preferenceProbability(2.0, -0.7), 1.0, 1e-15);
  EXPECT_EQ(preferenceProbability(1e300, 1e300), 1.0);  // β·Δ = +∞: no NaN
  EXPECT_EQ(preferenceProbability(1e300, -1e300), 0.0);
  EXPECT_EQ(preferenceProbability(kInf, 1e-300), 1.0);
  EXPECT_EQ(preferenceProbability(kInf, -1e-300), 0.0);
  EXPECT_EQ(preferenceProbability(kInf, 0.0), 0.5);  // a tie, not ∞·0
  EXPECT_EQ(preferenceProbability(0.0, 5.0), 0.5);
  EXPECT_THROW((void)preferenceProbability(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)preferenceProbability(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW((void)preferenceProbability(1.0, std::nan("")), std::invalid_argument);
}

TEST(Teacher, BoltzmannProbabilitiesAreAStableSoftmax) {
  const std::vector<double> q{1.0, 2.0, 0.5, 2.0};
  const std::vector<double> p = boltzmannProbabilities(1.5, q);
  double z = 0.0;
  for (const double v : q) z += std::exp(1.5 * v);
  for (std::size_t a = 0; a < q.size(); ++a) EXPECT_NEAR(p[a], std::exp(1.5 * q[a]) / z, 1e-15);
  // Huge β·Δ: the softmax concentrates on the maxima, nothing overflows.
  const std::vector<double> sharp = boltzmannProbabilities(1e6, std::vector<double>{-3.0, 1000.0, 999.0});
  EXPECT_EQ(sharp[0], 0.0);
  EXPECT_EQ(sharp[1], 1.0);
  EXPECT_EQ(sharp[2], 0.0);
  const std::vector<double> rational = boltzmannProbabilities(kInf, q);
  EXPECT_EQ(rational, (std::vector<double>{0.0, 0.5, 0.0, 0.5}));
  const std::vector<double> flat = boltzmannProbabilities(0.0, q);
  for (const double v : flat) EXPECT_DOUBLE_EQ(v, 0.25);
  EXPECT_THROW((void)boltzmannProbabilities(1.0, std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW((void)boltzmannProbabilities(1.0, std::vector<double>{kInf}), std::invalid_argument);
}

TEST(Teacher, RationalChoicesDrawNoNumber) {
  Rng rng(5);
  Rng copy = rng;
  EXPECT_EQ(sampleBinaryChoice(kInf, 0.1, rng), BinaryChoice::First);
  EXPECT_EQ(sampleBinaryChoice(kInf, -0.1, rng), BinaryChoice::Second);
  EXPECT_EQ(sampleBinaryChoice(kInf, 0.0, rng), BinaryChoice::Indifferent);
  const std::vector<ActionId> single{2};
  EXPECT_EQ(sampleDemonstratorAction(kInf, std::vector<double>{0, 0, 1, 0}, single, rng), 2);
  EXPECT_EQ(rng.nextU64(), copy.nextU64());
}

TEST(Teacher, BoltzmannChoicesMatchTheirLikelihoods) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    constexpr int kDraws = 20'000;
    // Binary: P(first) = σ(β·gain).
    const double p = preferenceProbability(1.0, 0.8);
    int first = 0;
    for (int i = 0; i < kDraws; ++i) {
      const BinaryChoice c = sampleBinaryChoice(1.0, 0.8, rng);
      ASSERT_NE(c, BinaryChoice::Indifferent);
      first += c == BinaryChoice::First ? 1 : 0;
    }
    EXPECT_NEAR(first, kDraws * p, 4.0 * std::sqrt(kDraws * p * (1 - p)) + 1.0);
    // Demonstrator: softmax(β Q) over the actions.
    const std::vector<double> q{0.0, 1.0, -0.5, 0.9};
    const std::vector<ActionId> optimal{1};
    const std::vector<double> pa = boltzmannProbabilities(2.0, q);
    std::vector<int> count(4, 0);
    for (int i = 0; i < kDraws; ++i) ++count[static_cast<std::size_t>(sampleDemonstratorAction(2.0, q, optimal, rng))];
    for (std::size_t a = 0; a < 4; ++a)
      EXPECT_NEAR(count[a], kDraws * pa[a], 4.0 * std::sqrt(kDraws * pa[a] * (1 - pa[a])) + 1.0) << "action " << a;
    // Rational demonstrator: uniform over the tied optimal actions.
    const std::vector<ActionId> tied{0, 3};
    int zero = 0;
    for (int i = 0; i < kDraws; ++i) zero += sampleDemonstratorAction(kInf, q, tied, rng) == 0 ? 1 : 0;
    EXPECT_NEAR(zero, kDraws / 2.0, 4.0 * std::sqrt(kDraws * 0.25) + 1.0);
  }
}

}  // namespace
}  // namespace hscot
