// CanonicalKey: sign kept, noise collides, distinct directions do not, deduplication keeps first occurrences.
#include "hscot/constraints/CanonicalKey.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

/// A random unit vector none of whose components is within 1% of a grid cell boundary, so that perturbations far
/// below the grid step cannot split its key (the documented limit of any rounding key).
Vector unitAwayFromBoundaries(Rng& rng, Eigen::Index d) {
  while (true) {
    Vector v(d);
    for (Eigen::Index k = 0; k < d; ++k) v(k) = rng.normal();
    v.normalize();
    bool clear = true;
    for (Eigen::Index k = 0; k < d; ++k) {
      const double scaled = v(k) * std::ldexp(1.0, kCanonicalKeyBits);
      clear = clear && std::abs(scaled - std::floor(scaled) - 0.5) > 0.01;
    }
    if (clear) return v;
  }
}

TEST(CanonicalKey, OppositeDirectionsHaveDifferentKeys) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("key-sign");
    for (int k = 0; k < 200; ++k) {
      const Vector v = unitAwayFromBoundaries(rng, 1 + static_cast<Eigen::Index>(rng.below(6)));
      EXPECT_NE(canonicalKey(v), canonicalKey(-v));
      EXPECT_EQ(canonicalKey(-v).components.front(), -canonicalKey(v).components.front());
    }
  }
  EXPECT_NE(canonicalKey(Vector{{1.0, 0.0}}), canonicalKey(Vector{{-1.0, 0.0}}));
  EXPECT_NE(canonicalKey(Vector{{0.0, 0.0, 2.0}}), canonicalKey(Vector{{0.0, 0.0, -2.0}}));
}

TEST(CanonicalKey, NoiseAndScaleCollideDistinctDirectionsDoNot) {
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("key-noise");
    for (int k = 0; k < 200; ++k) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(5));
      const Vector v = unitAwayFromBoundaries(rng, d);
      const CanonicalKey key = canonicalKey(v);
      EXPECT_EQ(key, canonicalKey(v * (1.0 + 1e-12)));
      EXPECT_EQ(key, canonicalKey(v * 37.5));  // length does not matter
      Vector noisy = v;
      for (Eigen::Index j = 0; j < d; ++j) noisy(j) += 1e-13 * rng.uniform(-1.0, 1.0);
      EXPECT_EQ(key, canonicalKey(noisy));
      EXPECT_EQ(CanonicalKeyHash{}(key), CanonicalKeyHash{}(canonicalKey(noisy)));
      // A direction at an angle of 1e-7 (some component moves by ≥ 1e-7/√d, dozens of grid steps) is distinct.
      Vector orthogonal(d);
      for (Eigen::Index j = 0; j < d; ++j) orthogonal(j) = rng.normal();
      orthogonal = (orthogonal - orthogonal.dot(v) * v).normalized();
      EXPECT_NE(key, canonicalKey(v + 1e-7 * orthogonal));
    }
  }
}

TEST(CanonicalKey, GridIsTwoToThe30) {
  const CanonicalKey key = canonicalKey(Vector{{3.0, 4.0}});  // u = (0.6, 0.8)
  ASSERT_EQ(key.components.size(), 2U);
  EXPECT_EQ(key.components[0], std::llround(0.6 * 1073741824.0));
  EXPECT_EQ(key.components[1], std::llround(0.8 * 1073741824.0));
  EXPECT_EQ(canonicalKey(Vector{{0.0, -5.0}}).components[1], -(std::int64_t{1} << 30));
}

TEST(CanonicalKey, RejectsZeroAndNonFiniteRows) {
  EXPECT_THROW((void)canonicalKey(Vector::Zero(3)), std::invalid_argument);
  EXPECT_THROW((void)canonicalKey(Vector{{1e-160, 0.0}}), std::invalid_argument);
  EXPECT_EQ(canonicalKey(Vector{{1e-13, 0.0}}), canonicalKey(Vector{{1.0, 0.0}}));  // short, but a direction
  EXPECT_THROW((void)canonicalKey(Vector{{1.0, std::nan("")}}), std::invalid_argument);
  EXPECT_THROW((void)canonicalKey(Vector{{1.0, INFINITY}}), std::invalid_argument);
}

TEST(CanonicalKey, DeduplicateKeepsFirstOccurrencesInOrder) {
  ConstraintSet set(3);
  const Vector a{{1.0, 2.0, 2.0}}, b{{0.0, -1.0, 0.5}}, c{{-1.0, 0.0, 0.0}};
  set.add(b, {0, Modality::Demonstration, 0, 0});               // 0: b
  set.add(a, {0, Modality::Demonstration, 1, 0});               // 1: a
  set.add(a * 3.0, {1, Modality::Comparison, 0, 0});            // 2: a again (scaled)
  set.add(-a, {1, Modality::Comparison, 1, 0});                 // 3: −a is a different constraint
  set.add(b * (1.0 + 1e-13), {2, Modality::EStop, 0, 0});       // 4: b again (noise)
  set.add(c, {2, Modality::EStop, 1, 0});                       // 5: c
  set.add(a, {3, Modality::Correction, 0, 0});                  // 6: a again
  EXPECT_EQ(deduplicate(set), (std::vector<std::size_t>{0, 1, 3, 5}));
  EXPECT_EQ(deduplicateRows(set.rows()), (std::vector<std::size_t>{0, 1, 3, 5}));
  EXPECT_TRUE(deduplicate(ConstraintSet(2)).empty());
  Matrix withZero(2, 2);
  withZero << 1.0, 0.0, 0.0, 0.0;
  EXPECT_THROW((void)deduplicateRows(withZero), std::invalid_argument);
}

TEST(CanonicalKey, MergeOppositeIdentifiesVWithMinusVAndKeepsTheFirst) {
  // The authors' key (constraints.merge_opposite_rows, reproduction only): v and −v are one row.
  Vector v(3);
  v << -0.3, 0.5, 0.2;
  EXPECT_NE(canonicalKey(v), canonicalKey(-v));
  EXPECT_EQ(canonicalKey(v, KeySign::MergeOpposite), canonicalKey(-v, KeySign::MergeOpposite));
  EXPECT_EQ(canonicalKey(v, KeySign::MergeOpposite), canonicalKey(-v));  // the leading component made positive
  Matrix rows(4, 3);
  rows.row(0) = v.transpose();
  rows.row(1) = Vector::Unit(3, 1).transpose();
  rows.row(2) = -2.0 * v.transpose();
  rows.row(3) = -Vector::Unit(3, 1).transpose();
  EXPECT_EQ(deduplicateRows(rows), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(deduplicateRows(rows, KeySign::MergeOpposite), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace hscot
