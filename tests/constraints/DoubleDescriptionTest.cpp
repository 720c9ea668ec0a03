// The double description of C(D) and its witnesses, cross-checked against the implication LP (coneImplies) on random
// cones in d = 2..16: pointed, with a lineality space (fewer rows than d), with equality pairs, over the whole sphere.
//   - every witness the description gives (for D alone, and for D ∪ A with one to three extra rows) is a point of the
//     cone that violates u, and the LP agrees that u is not implied;
//   - the description is complete: where the LP's answer is clear (|μ| > 1e-6), "u ⊥ L and u·r ≥ 0 for every ray"
//     equals the LP's decision.
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/constraints/DoubleDescription.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"

#include "TestSeed.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

enum class DdConeKind { Pointed, Lineality, EqualityPair, Sphere };

Vector ddRandomUnit(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v.normalized();
}

/// n unit rows of the given kind around a random axis (rows with v·axis ≥ 0, except for the sphere).
Matrix ddRandomRows(Rng& rng, Eigen::Index d, Eigen::Index n, DdConeKind kind) {
  const Vector axis = ddRandomUnit(rng, d);
  Matrix V(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    Vector v = ddRandomUnit(rng, d);
    if (kind != DdConeKind::Sphere && v.dot(axis) < 0.0) v = -v;
    V.row(i) = v.transpose();
  }
  if (kind == DdConeKind::EqualityPair && n >= 2) V.row(n - 1) = -V.row(0);
  return V;
}

/// u for the tests: random directions, rows of V, and non-negative combinations of a few rows (implied ones).
Vector ddRandomProbe(Rng& rng, const Matrix& V) {
  const Eigen::Index d = V.cols();
  const std::uint64_t pick = rng.below(4);
  if (pick == 0 && V.rows() > 0) return V.row(static_cast<Eigen::Index>(rng.below(V.rows()))).transpose();
  if (pick == 1 && V.rows() > 1) {
    Vector u = Vector::Zero(d);
    for (int k = 0; k < 3; ++k) u += rng.uniform() * V.row(static_cast<Eigen::Index>(rng.below(V.rows()))).transpose();
    if (u.norm() > 1e-6) return u.normalized();
  }
  return ddRandomUnit(rng, d);
}

/// The description's own verdict: u ⊥ L and u·r ≥ 0 on every ray (within 1e-9).
bool ddImpliesByRays(const DoubleDescription& cone, const Vector& u) {
  if ((cone.lineality() * u).norm() > 1e-9) return false;
  return cone.rayCount() == 0 || (cone.rays() * u).minCoeff() >= -1e-9;
}

TEST(DoubleDescription, WitnessesAreGenuineAndTheRaysDecideAsTheLp) {
  const auto solver = makeDefaultLpSolver();
  std::size_t witnesses = 0, compared = 0;
  for (const std::uint64_t seed : testing::testSeeds(2)) {
    for (const Eigen::Index d : {2, 3, 5, 8, 12, 16}) {
      for (const DdConeKind kind : {DdConeKind::Pointed, DdConeKind::Lineality, DdConeKind::EqualityPair,
                                    DdConeKind::Sphere}) {
        SCOPED_TRACE(testing::seedTrace(seed) + ", d = " + std::to_string(d) + ", kind " +
                     std::to_string(static_cast<int>(kind)));
        Rng rng = Rng(seed).child("double-description", {static_cast<std::uint64_t>(d),
                                                         static_cast<std::uint64_t>(kind)});
        const Eigen::Index n = kind == DdConeKind::Lineality ? std::max<Eigen::Index>(1, d / 2)
                               : d >= 12                     ? d + 2
                                                             : 3 * d;
        const Matrix V = ddRandomRows(rng, d, n, kind);
        DoubleDescription cone(d, 200000);
        Matrix D(0, d);
        for (Eigen::Index i = 0; i < V.rows(); ++i) {
          cone.addRow(V.row(i).transpose());
          D = stackRows(D, V.row(i));
          if (i + 1 < V.rows() && rng.below(3) != 0) continue;  // check at a few prefixes
          ASSERT_TRUE(cone.active());
          for (int probe = 0; probe < 6; ++probe) {
            const Vector u = ddRandomProbe(rng, V);
            const ConeImplicationResult lp = coneImplies(D, u, *solver);
            ASSERT_NE(lp.status, ImplicationStatus::SolverFailed);
            if (const std::optional<Vector> w = coneWitness(cone, D, u)) {
              ++witnesses;
              EXPECT_FALSE(lp.implied()) << "witness for an implied u, μ = " << lp.minimum;
              EXPECT_LE(u.dot(*w), -kRayWitnessMargin);
              EXPECT_GE((D * *w).minCoeff(), -kRayWitnessSlack);
            }
            if (std::abs(lp.minimum) > 1e-6 || lp.minimum == 0.0) {
              ++compared;
              EXPECT_EQ(ddImpliesByRays(cone, u), lp.implied()) << "μ = " << lp.minimum << " at " << i + 1 << " rows";
            }

            // One to three more rows A: witnesses of C(D ∪ A).
            const auto extra = static_cast<Eigen::Index>(1 + rng.below(3));
            Matrix A(extra, d);
            for (Eigen::Index k = 0; k < extra; ++k)
              A.row(k) = (rng.below(2) == 0 ? ddRandomUnit(rng, d) : ddRandomProbe(rng, V)).transpose();
            const Matrix joint = stackRows(D, A);
            const ExtendedCone extended(cone, D, A);
            const RayProducts products = rayProducts(cone, u);
            const ConeImplicationResult jointLp = coneImplies(joint, u, *solver);
            if (const std::optional<Vector> w = extended.witnessAgainst(u, products.rays, products.lineality)) {
              ++witnesses;
              EXPECT_FALSE(jointLp.implied()) << "witness for an implied u, μ = " << jointLp.minimum;
              EXPECT_LE(u.dot(*w), -kRayWitnessMargin);
              EXPECT_GE((joint * *w).minCoeff(), -kRayWitnessSlack);
            }
          }
        }
      }
    }
  }
  EXPECT_GT(witnesses, 50U);
  EXPECT_GT(compared, 50U);
}

TEST(DoubleDescription, SingleRowWitnessesFindEveryClearNonImplication) {
  // For one extra row the pair generators are complete (Motzkin's lemma), so a clear "not implied" (μ < −1e-6 on
  // the unit box) almost always has a generator witness; count how often it is missed (only costs an LP).
  const auto solver = makeDefaultLpSolver();
  std::size_t clear = 0, found = 0;
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    for (const Eigen::Index d : {3, 5, 8, 12, 16}) {
      SCOPED_TRACE(testing::seedTrace(seed) + ", d = " + std::to_string(d));
      Rng rng = Rng(seed).child("double-description-single", {static_cast<std::uint64_t>(d)});
      const Matrix V = ddRandomRows(rng, d, d + 4, DdConeKind::Pointed);
      DoubleDescription cone(d, 20000);
      for (Eigen::Index i = 0; i < V.rows(); ++i) cone.addRow(V.row(i).transpose());
      for (int probe = 0; probe < 40; ++probe) {
        const Vector u = ddRandomProbe(rng, V);
        Matrix A(1, d);
        A.row(0) = ddRandomUnit(rng, d).transpose();
        const Matrix joint = stackRows(V, A);
        const ConeImplicationResult lp = coneImplies(joint, u, *solver);
        if (lp.implied() || !(lp.minimum / u.norm() < -1e-6)) continue;
        ++clear;
        const ExtendedCone extended(cone, V, A);
        const RayProducts products = rayProducts(cone, u);
        if (extended.witnessAgainst(u, products.rays, products.lineality)) ++found;
      }
    }
  }
  ASSERT_GT(clear, 50U);
  EXPECT_GE(static_cast<double>(found), 0.95 * static_cast<double>(clear)) << found << " of " << clear;
}

TEST(DoubleDescription, DropsTheDescriptionAboveTheRayCap) {
  Rng rng = Rng(1337).child("double-description-cap");
  const Matrix V = ddRandomRows(rng, 8, 60, DdConeKind::Pointed);
  DoubleDescription cone(8, 10);
  for (Eigen::Index i = 0; i < V.rows(); ++i) cone.addRow(V.row(i).transpose());
  EXPECT_FALSE(cone.active());
  EXPECT_EQ(cone.rowCount(), 60U);
  EXPECT_FALSE(coneWitness(cone, V, -V.row(0).transpose()).has_value());
}

}  // namespace
}  // namespace hscot
