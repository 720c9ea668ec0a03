// Rng: reproducibility of root and child streams, ranges and rough distributions of every draw, and argument checks.

#include "hscot/core/Rng.hpp"

#include "TestSeed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

std::vector<std::uint64_t> draw(Rng rng, std::size_t count) {
  std::vector<std::uint64_t> values(count);
  for (auto& v : values) v = rng.nextU64();
  return values;
}

// Pearson's chi-square statistic of observed counts against equal expected counts.
double chiSquareUniform(const std::vector<std::size_t>& counts) {
  const double total = static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::size_t{0}));
  const double expected = total / static_cast<double>(counts.size());
  double chi2 = 0.0;
  for (const std::size_t c : counts) {
    const double deviation = static_cast<double>(c) - expected;
    chi2 += deviation * deviation / expected;
  }
  return chi2;
}

// --- Streams -------------------------------------------------------------------------------------------------------

// The same root seed must give the same sequence (results are reproducible from the recorded seed); another seed
// must not.
TEST(Rng, SameRootSeedGivesSameSequence) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    EXPECT_EQ(draw(Rng(seed), 1000), draw(Rng(seed), 1000));
    EXPECT_NE(draw(Rng(seed), 4), draw(Rng(seed + 1), 4));
    EXPECT_EQ(Rng(seed).rootSeed(), seed);
  }
}

// Regression pin: the generator (xoshiro256** seeded through SplitMix64) is implemented in Rng.cpp, not by
// <random>, so these values must be the same with every compiler and standard library. They were computed by a
// separate Python transcription of Rng.cpp's seeding and generator. If this fails, every seeded result recorded so
// far changes.
TEST(Rng, SequenceIsPinned) {
  Rng rng(1337);
  EXPECT_EQ(rng.nextU64(), 0xb84b1f0073bc61acULL);
  EXPECT_EQ(rng.nextU64(), 0xb4509b63447c76d9ULL);
  EXPECT_EQ(rng.nextU64(), 0xe983e966a003339eULL);
}

// child("layout", {3}) depends only on the parent's identity: not on how many numbers the parent drew, nor on which
// other children were created before it.
TEST(Rng, ChildIsIndependentOfParentDrawsAndSiblings) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    const Rng fresh(seed);
    const auto expected = draw(fresh.child("layout", {3}), 100);

    Rng used(seed);
    for (int i = 0; i < 137; ++i) (void)used.nextU64();
    (void)used.normal();  // leaves a spare normal in the parent
    EXPECT_EQ(draw(used.child("layout", {3}), 100), expected);

    Rng busy(seed);
    for (std::uint64_t i = 0; i < 10; ++i) {
      Rng sibling = busy.child("layout", {i == 3 ? 4 : i});
      (void)sibling.nextU64();
      (void)busy.child("other", {3}).nextU64();
    }
    EXPECT_EQ(draw(busy.child("layout", {3}), 100), expected);
  }
}

// Creating a child is const: it must not advance the parent's own sequence.
TEST(Rng, CreatingAChildDoesNotAdvanceTheParent) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng withChildren(seed);
    (void)withChildren.child("a", {1, 2});
    (void)withChildren.child("b");
    EXPECT_EQ(draw(withChildren, 50), draw(Rng(seed), 50));
  }
}

// Different names, indices, index counts or index orders are different streams, and a child differs from its parent.
TEST(Rng, DifferentChildrenGiveDifferentStreams) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    const Rng root(seed);
    const std::vector<Rng> streams = {
        root,
        root.child("layout", {3}),
        root.child("layout", {4}),
        root.child("layouts", {3}),
        root.child("start", {3}),
        root.child("layout", {3, 0}),
        root.child("layout", {0, 3}),
        root.child("a"),
        root.child("a", {0}),
        root.child("a", {0, 0}),
        root.child("b"),
        root.child("layout", {3}).child("layout", {3}),
        Rng(seed + 1).child("layout", {3}),
    };
    std::set<std::vector<std::uint64_t>> distinct;
    for (const auto& stream : streams) distinct.insert(draw(stream, 4));
    EXPECT_EQ(distinct.size(), streams.size());
  }
}

// ("a", {}) and ("a", {0}) are explicitly documented as different streams.
TEST(Rng, EmptyIndicesDifferFromIndexZero) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    const Rng root(seed);
    EXPECT_NE(draw(root.child("a", {}), 4), draw(root.child("a", {0}), 4));
  }
}

// The path names the stream for messages: root seed, then "/name[indices]" per generation.
TEST(Rng, PathNamesTheStream) {
  const Rng root(1337);
  EXPECT_EQ(root.path(), "1337");
  EXPECT_EQ(root.child("layout", {3}).path(), "1337/layout[3]");
  EXPECT_EQ(root.child("a", {1, 2}).child("b").path(), "1337/a[1,2]/b");
  EXPECT_EQ(root.child("a", {1, 2}).rootSeed(), 1337U);
}

// --- Integers ------------------------------------------------------------------------------------------------------

// below(n) stays in [0, n) and is roughly uniform: chi-square over 10 cells (9 degrees of freedom, mean 9) with a
// generous bound (P(χ²₉ > 40) < 1e-5).
TEST(Rng, BelowIsInRangeAndRoughlyUniform) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    for (const std::uint64_t n : {1ULL, 2ULL, 7ULL, 1000ULL, (1ULL << 63) + 1}) {
      for (int i = 0; i < 1000; ++i) EXPECT_LT(rng.below(n), n);
    }
    std::vector<std::size_t> counts(10, 0);
    for (int i = 0; i < 100'000; ++i) ++counts[static_cast<std::size_t>(rng.below(10))];
    EXPECT_LT(chiSquareUniform(counts), 40.0);
    for (const std::size_t c : counts) EXPECT_GT(c, 0U);
  }
}

// below(n) must reject the low 2^64 mod n raw values: for n = 3·2^62 a plain "r mod n" would put half of the mass
// below 2^62 instead of a third.
TEST(Rng, BelowIsUnbiasedForHugeN) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    const std::uint64_t n = 3ULL << 62;
    const int draws = 30'000;
    int low = 0;
    for (int i = 0; i < draws; ++i) low += rng.below(n) < (1ULL << 62) ? 1 : 0;
    EXPECT_NEAR(static_cast<double>(low) / draws, 1.0 / 3.0, 0.02);
  }
}

// integer(lo, hi) covers [lo, hi) exactly, including negative and extreme bounds.
TEST(Rng, IntegerCoversHalfOpenRangeIncludingNegative) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    std::set<std::int64_t> seen;
    for (int i = 0; i < 2000; ++i) {
      const std::int64_t x = rng.integer(-5, 3);
      EXPECT_GE(x, -5);
      EXPECT_LT(x, 3);
      seen.insert(x);
    }
    EXPECT_EQ(seen.size(), 8U);  // every value of [-5, 3) appears
    for (int i = 0; i < 100; ++i) EXPECT_EQ(rng.integer(-3, -2), -3);
    constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
    constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
    bool sawNegative = false;
    bool sawPositive = false;
    for (int i = 0; i < 200; ++i) {
      const std::int64_t x = rng.integer(kMin, kMax);
      EXPECT_LT(x, kMax);
      sawNegative = sawNegative || x < 0;
      sawPositive = sawPositive || x > 0;
    }
    EXPECT_TRUE(sawNegative && sawPositive);
  }
}

// --- Reals ---------------------------------------------------------------------------------------------------------

// uniform() is in [0, 1) with mean 1/2 and variance 1/12; uniform(lo, hi) is in [lo, hi).
TEST(Rng, UniformIsInUnitIntervalWithRightMoments) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    const int draws = 100'000;
    double sum = 0.0;
    double sumSq = 0.0;
    std::vector<std::size_t> counts(10, 0);
    for (int i = 0; i < draws; ++i) {
      const double u = rng.uniform();
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      sum += u;
      sumSq += u * u;
      ++counts[static_cast<std::size_t>(u * 10.0)];
    }
    const double mean = sum / draws;
    EXPECT_NEAR(mean, 0.5, 0.01);
    EXPECT_NEAR(sumSq / draws - mean * mean, 1.0 / 12.0, 0.005);
    EXPECT_LT(chiSquareUniform(counts), 40.0);
    for (int i = 0; i < 1000; ++i) {
      const double x = rng.uniform(-2.5, 4.0);
      EXPECT_GE(x, -2.5);
      EXPECT_LT(x, 4.0);
    }
  }
}

// normal(): mean ≈ 0, variance ≈ 1 and P(|x| < 1) ≈ 0.6827 over 200k draws, and consecutive draws (the two values
// of one polar-method pair) are uncorrelated. The bounds are ~9 standard errors wide.
TEST(Rng, NormalHasStandardMoments) {
  for (const auto seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    const int draws = 200'000;
    double sum = 0.0;
    double sumSq = 0.0;
    double sumPairProducts = 0.0;
    int withinOne = 0;
    double previous = 0.0;
    for (int i = 0; i < draws; ++i) {
      const double x = rng.normal();
      ASSERT_TRUE(std::isfinite(x));
      sum += x;
      sumSq += x * x;
      withinOne += std::abs(x) < 1.0 ? 1 : 0;
      if (i % 2 == 1) sumPairProducts += previous * x;
      previous = x;
    }
    EXPECT_NEAR(sumPairProducts / (draws / 2), 0.0, 0.03);
    const double mean = sum / draws;
    EXPECT_NEAR(mean, 0.0, 0.02);
    EXPECT_NEAR(sumSq / draws - mean * mean, 1.0, 0.03);
    EXPECT_NEAR(static_cast<double>(withinOne) / draws, 0.6827, 0.01);
  }
}

// --- Discrete choices ----------------------------------------------------------------------------------------------

// categorical never picks a zero weight (wherever it sits, including first and last) and follows the proportions.
TEST(Rng, CategoricalRespectsZeroWeightsAndProportions) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    const std::vector<double> weights = {0.0, 1.0, 0.0, 3.0, 0.0};
    std::vector<int> counts(weights.size(), 0);
    const int draws = 40'000;
    for (int i = 0; i < draws; ++i) {
      const std::size_t k = rng.categorical(weights);
      ASSERT_LT(k, weights.size());
      ++counts[k];
    }
    EXPECT_EQ(counts[0], 0);
    EXPECT_EQ(counts[2], 0);
    EXPECT_EQ(counts[4], 0);
    EXPECT_NEAR(static_cast<double>(counts[1]) / draws, 0.25, 0.015);
    EXPECT_NEAR(static_cast<double>(counts[3]) / draws, 0.75, 0.015);

    const std::vector<double> single = {0.0, 0.0, 2.5};
    for (int i = 0; i < 100; ++i) EXPECT_EQ(rng.categorical(single), 2U);
    const std::vector<double> tiny = {1e-300, 1.0, 0.0};
    for (int i = 0; i < 100; ++i) EXPECT_LT(rng.categorical(tiny), 2U);
  }
}

// sampleWithoutReplacement: k distinct indices of [0, n); k = n is a permutation; k = 0 is empty; each index is
// included with probability k/n.
TEST(Rng, SampleWithoutReplacementGivesDistinctIndices) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    for (const auto& [n, k] : std::vector<std::pair<std::size_t, std::size_t>>{{10, 3}, {50, 49}, {1, 1}, {7, 0}}) {
      const auto sample = rng.sampleWithoutReplacement(n, k);
      ASSERT_EQ(sample.size(), k);
      EXPECT_EQ(std::set<std::size_t>(sample.begin(), sample.end()).size(), k);
      for (const std::size_t i : sample) EXPECT_LT(i, n);
    }
    auto all = rng.sampleWithoutReplacement(20, 20);
    std::sort(all.begin(), all.end());
    std::vector<std::size_t> identity(20);
    std::iota(identity.begin(), identity.end(), std::size_t{0});
    EXPECT_EQ(all, identity);

    std::vector<int> included(10, 0);
    const int draws = 20'000;
    for (int i = 0; i < draws; ++i)
      for (const std::size_t j : rng.sampleWithoutReplacement(10, 3)) ++included[j];
    for (const int c : included) EXPECT_NEAR(static_cast<double>(c) / draws, 0.3, 0.02);
  }
}

// shuffle permutes: same multiset, and (for 100 elements) not the identity; trivial sizes are fine.
TEST(Rng, ShuffleIsAPermutation) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    std::vector<int> values(100);
    std::iota(values.begin(), values.end(), 0);
    const std::vector<int> original = values;
    rng.shuffle(std::span<int>(values));
    EXPECT_NE(values, original);
    std::vector<int> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, original);

    // Position 0 receives every value with probability 1/5.
    std::vector<std::size_t> firstCounts(5, 0);
    for (int i = 0; i < 20'000; ++i) {
      std::vector<int> small = {0, 1, 2, 3, 4};
      rng.shuffle(std::span<int>(small));
      ++firstCounts[static_cast<std::size_t>(small[0])];
    }
    EXPECT_LT(chiSquareUniform(firstCounts), 30.0);

    std::vector<int> empty;
    rng.shuffle(std::span<int>(empty));
    std::vector<int> one = {42};
    rng.shuffle(std::span<int>(one));
    EXPECT_EQ(one, std::vector<int>{42});
  }
}

// --- Argument checks -----------------------------------------------------------------------------------------------

// Huge finite weights whose sum overflows still give both outcomes in proportion.
TEST(Rng, CategoricalSurvivesWeightsWhoseSumOverflows) {
  Rng rng(31);
  const std::vector<double> weights{1e308, 1e308};
  int first = 0;
  for (int i = 0; i < 2000; ++i) first += rng.categorical(weights) == 0 ? 1 : 0;
  EXPECT_GT(first, 850);
  EXPECT_LT(first, 1150);
}

// A degenerate interval returns its point; results stay below hi even for intervals where lo + (hi − lo)·u rounds up.
TEST(Rng, UniformIntervalEdgeCases) {
  Rng rng(32);
  EXPECT_EQ(rng.uniform(0.25, 0.25), 0.25);
  for (int i = 0; i < 100000; ++i) {
    const double x = rng.uniform(1.0, std::nextafter(1.0, 2.0));
    ASSERT_GE(x, 1.0);
    ASSERT_LT(x, std::nextafter(1.0, 2.0));
  }
}

TEST(Rng, InvalidArgumentsThrow) {
  Rng rng(1337);
  EXPECT_THROW((void)rng.below(0), std::invalid_argument);
  EXPECT_THROW((void)rng.integer(5, 5), std::invalid_argument);
  EXPECT_THROW((void)rng.integer(6, 5), std::invalid_argument);
  EXPECT_THROW((void)rng.uniform(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)rng.uniform(std::nan(""), 1.0), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& weights : std::vector<std::vector<double>>{
           {}, {0.0, 0.0}, {1.0, -0.5}, {-1.0}, {1.0, nan}, {nan}, {1.0, inf}}) {
    EXPECT_THROW((void)rng.categorical(weights), std::invalid_argument) << "weights of size " << weights.size();
  }
  EXPECT_THROW((void)rng.sampleWithoutReplacement(3, 4), std::invalid_argument);
  EXPECT_THROW((void)rng.sampleWithoutReplacement(0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
