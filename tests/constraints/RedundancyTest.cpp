// removeRedundantRows: the output cone equals the input cone and is irredundant (checked by independent GLPK LPs)
// on thousands of random cones of every kind; agreement between backends, with and without the extreme-ray
// prefilter, and with cddlib's exact GMP canonical form; the §12.9 counterexample; known answers; solver failures.
#include "hscot/constraints/Redundancy.hpp"

#include "TestMatrices.hpp"
#include "TestSeed.hpp"
#include "constraints/CddOracle.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

using testing::rowsOf;

using testing::seedTrace;
using testing::testSeeds;

Matrix selectRows(const Matrix& V, const std::vector<std::size_t>& rows) {
  Matrix out(static_cast<Eigen::Index>(rows.size()), V.cols());
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = V.row(static_cast<Eigen::Index>(rows[k])).normalized();
  return out;
}

Vector randomUnit(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v.normalized();
}

/// d × k with orthonormal columns.
Matrix randomOrthonormal(Rng& rng, Eigen::Index d, Eigen::Index k) {
  Eigen::MatrixXd g(d, k);
  for (Eigen::Index i = 0; i < d; ++i)
    for (Eigen::Index j = 0; j < k; ++j) g(i, j) = rng.normal();
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ() * Eigen::MatrixXd::Identity(d, k);
  return q;
}

Vector inHemisphere(Rng& rng, const Vector& axis) {
  Vector v = randomUnit(rng, axis.size());
  return v.dot(axis) < 0.0 ? Vector(-v) : v;
}

enum class Kind { Pointed, Lineality, EqualityPairs, Pinned, Sphere };
constexpr int kKinds = 5;

std::string name(Kind kind) {
  switch (kind) {
    case Kind::Pointed: return "pointed";
    case Kind::Lineality: return "lineality";
    case Kind::EqualityPairs: return "equality-pairs";
    case Kind::Pinned: return "pinned";
    case Kind::Sphere: return "sphere";
  }
  return "?";
}

struct RandomCone {
  Matrix V;
  Kind kind = Kind::Pointed;
  bool extras = false;          ///< duplicates or zero rows were added
  int expectedHull = -1;        ///< known dimension of the linear hull, −1 if not known
  int expectedLineality = -1;   ///< known lineality dimension, −1 if not known
  std::vector<std::size_t> expectedEqualities;  ///< known when expectedHull ≥ 0 and !extras
};

/// Random cones in R^d of every kind, rows shuffled; sometimes with duplicates (scaled copies) and zero rows.
RandomCone randomCone(Rng& rng, Eigen::Index d, Kind kind) {
  RandomCone cone;
  cone.kind = kind;
  std::vector<Vector> rows;
  std::vector<bool> isEquality;
  const auto add = [&](const Vector& v, bool equality) {
    rows.push_back(v);
    isEquality.push_back(equality);
  };
  const auto di = static_cast<int>(d);
  switch (kind) {
    case Kind::Pointed: {
      const Vector axis = randomUnit(rng, d);
      const auto n = d + static_cast<Eigen::Index>(rng.below(20));
      for (Eigen::Index i = 0; i < n; ++i) add(inHemisphere(rng, axis), false);
      cone.expectedHull = di;
      cone.expectedLineality = 0;
      break;
    }
    case Kind::Lineality: {  // rows in a k-dimensional subspace S: C ⊇ S^⊥
      const auto k = 1 + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(d - 1)));
      const Matrix basis = randomOrthonormal(rng, d, k);
      const Vector axis = randomUnit(rng, k);
      const auto n = k + static_cast<Eigen::Index>(rng.below(15));
      for (Eigen::Index i = 0; i < n; ++i) add(basis * inHemisphere(rng, axis), false);
      cone.expectedHull = di;
      cone.expectedLineality = static_cast<int>(d - k);
      break;
    }
    case Kind::EqualityPairs: {  // a pointed cone cut by some equalities v·w = 0 given as v and −v
      const Vector axis = randomUnit(rng, d);
      const auto n = d + static_cast<Eigen::Index>(rng.below(12));
      for (Eigen::Index i = 0; i < n; ++i) add(inHemisphere(rng, axis), false);
      const auto pairs = 1 + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(d - 1)));
      for (Eigen::Index p = 0; p < pairs; ++p) {
        const Vector v = randomUnit(rng, d);
        add(v, true);
        add(-v, true);
      }
      break;
    }
    case Kind::Pinned: {  // equalities spanning W (k + 1 + extra rows with a positive dependency) + a cone in W^⊥
      const auto k = 1 + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(d - 1)));
      const Matrix full = randomOrthonormal(rng, d, d);
      const Matrix w = full.leftCols(k), complement = full.rightCols(d - k);
      Vector sum = Vector::Zero(d);
      for (Eigen::Index g = 0; g < k; ++g) {
        const Vector v = w * randomUnit(rng, k);
        const double weight = rng.uniform(0.5, 2.0);
        sum += weight * v;
        add(v, true);
      }
      add(-sum, true);
      if (k > 1)  // (in one dimension every further row would be parallel to one of the two above)
        for (std::uint64_t extra = rng.below(3); extra > 0; --extra) add(w * randomUnit(rng, k), true);
      const Vector axis = complement * randomUnit(rng, d - k);
      const auto n = (d - k) + static_cast<Eigen::Index>(rng.below(15));
      for (Eigen::Index i = 0; i < n; ++i) add(inHemisphere(rng, axis), false);
      cone.expectedHull = static_cast<int>(d - k);
      break;
    }
    case Kind::Sphere: {  // directions all around: usually C = {0}
      const auto n = d + 1 + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(2 * d)));
      for (Eigen::Index i = 0; i < n; ++i) add(randomUnit(rng, d), false);
      break;
    }
  }
  if (rng.uniform() < 0.3) {  // duplicates: scaled copies of random rows
    cone.extras = true;
    for (std::uint64_t copies = 1 + rng.below(4); copies > 0; --copies) {
      const std::size_t source = rng.below(rows.size());
      const double scales[] = {1.0, 2.5, 1e-3};
      add(rows[source] * scales[rng.below(3)], isEquality[source]);
    }
  }
  if (rng.uniform() < 0.1) {
    cone.extras = true;
    add(Vector::Zero(d), false);
  }
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  rng.shuffle(std::span<std::size_t>(order));
  cone.V.resize(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t i = 0; i < order.size(); ++i) {
    cone.V.row(static_cast<Eigen::Index>(i)) = rows[order[i]].transpose();
    if (isEquality[order[i]]) cone.expectedEqualities.push_back(i);
  }
  return cone;
}

/// The checks every result must pass, made with an independent solver: (a) each removed row is implied by the kept
/// rows, (b) no kept row is implied by the other kept rows, plus the bookkeeping.
void expectSameIrredundantCone(const Matrix& V, const RedundancyResult& result, LpSolver& checker) {
  const auto n = static_cast<std::size_t>(V.rows());
  ASSERT_EQ(result.inputRows, n);
  ASSERT_TRUE(std::is_sorted(result.kept.begin(), result.kept.end()));
  ASSERT_TRUE(std::adjacent_find(result.kept.begin(), result.kept.end()) == result.kept.end());
  ASSERT_TRUE(result.kept.empty() || result.kept.back() < n);
  EXPECT_TRUE(result.complete());
  EXPECT_EQ(result.keptRows, result.kept.size());
  EXPECT_EQ(result.removedRows, n - result.kept.size());
  EXPECT_EQ(result.equalityRows, result.equalities.size());
  EXPECT_TRUE(std::is_sorted(result.equalities.begin(), result.equalities.end()));
  const Matrix kept = selectRows(V, result.kept);
  std::vector<bool> isKept(n, false);
  for (const std::size_t k : result.kept) isKept[k] = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector v = V.row(static_cast<Eigen::Index>(i)).transpose();
    if (isKept[i] || v.norm() < tolerance::kZeroRow) continue;
    const ConeImplicationResult implied = coneImplies(kept, v.normalized(), checker, {1e-7});
    EXPECT_TRUE(implied.implied()) << "removed row " << i << " is not implied by the kept rows (min "
                                   << implied.minimum << ")";
  }
  for (std::size_t p = 0; p < result.kept.size(); ++p) {
    std::vector<std::size_t> others = result.kept;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(p));
    const ConeImplicationResult implied =
        coneImplies(selectRows(V, others), kept.row(static_cast<Eigen::Index>(p)).transpose(), checker, {1e-10});
    EXPECT_EQ(implied.status, ImplicationStatus::NotImplied)
        << "kept row " << result.kept[p] << " is implied by the other kept rows (min " << implied.minimum << ")";
  }
}

TEST(Redundancy, RandomConesKeepTheSameConeIrredundantly) {
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  std::map<std::string, int> seen;
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-random");
    for (int c = 0; c < 300; ++c) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(5));
      const auto kind = static_cast<Kind>(rng.below(kKinds));
      const RandomCone cone = randomCone(rng, d, kind);
      SCOPED_TRACE("cone " + std::to_string(c) + ": " + name(kind) + ", d = " + std::to_string(d) + ", n = " +
                   std::to_string(cone.V.rows()));
      const RedundancyResult result = removeRedundantRows(cone.V, *clp);
      expectSameIrredundantCone(cone.V, result, *glpk);
      if (cone.expectedHull >= 0) {
        EXPECT_EQ(result.coneDimension, cone.expectedHull);
      }
      if (cone.expectedLineality >= 0) {
        EXPECT_EQ(result.linealityDimension, cone.expectedLineality);
      }
      if (kind == Kind::Pinned && !cone.extras) {
        EXPECT_EQ(result.equalities, cone.expectedEqualities);
      }
      if (kind == Kind::EqualityPairs && !cone.extras) {  // every ±v pair is an equality (maybe not only those)
        for (const std::size_t e : cone.expectedEqualities)
          EXPECT_TRUE(std::binary_search(result.equalities.begin(), result.equalities.end(), e)) << "row " << e;
      }
      if (kind == Kind::Pointed && !cone.extras) {
        EXPECT_TRUE(result.equalities.empty());
      }
      ++seen[name(kind)];
      if (result.coneDimension == 0) ++seen[name(kind) + "/zero"];
    }
  }
  const auto seeds = static_cast<int>(testSeeds().size());
  for (int k = 0; k < kKinds; ++k) EXPECT_GT(seen[name(static_cast<Kind>(k))], 40 * seeds) << name(static_cast<Kind>(k));
  EXPECT_GT(seen["sphere/zero"], 10 * seeds);  // the empty-interior case w = 0 is well covered
}

TEST(Redundancy, ClpAndGlpkBackendsKeepTheSameRows) {
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-backends");
    for (int c = 0; c < 60; ++c) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(5));
      const auto kind = static_cast<Kind>(rng.below(kKinds));
      const RandomCone cone = randomCone(rng, d, kind);
      SCOPED_TRACE("cone " + std::to_string(c) + ": " + name(kind));
      const RedundancyResult a = removeRedundantRows(cone.V, *clp), b = removeRedundantRows(cone.V, *glpk);
      EXPECT_EQ(a.kept, b.kept);
      EXPECT_EQ(a.equalities, b.equalities);
      EXPECT_EQ(a.coneDimension, b.coneDimension);
      EXPECT_TRUE(a.complete() && b.complete());
    }
  }
}

TEST(Redundancy, ExtremeRayPrefilterOnlyChangesTheWork) {
  const auto clp = makeDefaultLpSolver();
  RedundancyOptions lpOnly;
  lpOnly.useExtremeRays = false;
  std::size_t rayDecisions = 0, lpsWith = 0, lpsWithout = 0;
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-rays");
    for (int c = 0; c < 40; ++c) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(5));
      RandomCone cone = randomCone(rng, d, static_cast<Kind>(rng.below(kKinds)));
      if (c % 5 == 0) {  // some larger, highly redundant inputs
        const Vector axis = randomUnit(rng, d);
        cone.V.resize(150, d);
        for (Eigen::Index i = 0; i < 150; ++i) cone.V.row(i) = inHemisphere(rng, axis).transpose();
      }
      const RedundancyResult with = removeRedundantRows(cone.V, *clp);
      const RedundancyResult without = removeRedundantRows(cone.V, *clp, lpOnly);
      EXPECT_EQ(with.kept, without.kept) << "cone " << c;
      EXPECT_EQ(without.rayDecisions, 0U);
      rayDecisions += with.rayDecisions;
      lpsWith += with.lpsSolved;
      lpsWithout += without.lpsSolved;
    }
  }
  EXPECT_GT(rayDecisions, 100 * testSeeds().size());
  EXPECT_LT(lpsWith * 3, lpsWithout);  // the prefilter saves most LPs
}

/// True when b is a positive multiple of a (exact, integers).
bool positivelyParallel(const std::vector<long>& a, const std::vector<long>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < a.size(); ++j)
      if (a[i] * b[j] != a[j] * b[i]) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] * b[i] < 0) return false;
  return true;
}

TEST(Redundancy, AgreesWithCddlibExactCanonicalForm) {
  const auto clp = makeDefaultLpSolver();
  int withEqualities = 0, fullDimensional = 0;
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-cdd");
    for (int c = 0; c < 80; ++c) {
      const auto d = static_cast<std::size_t>(2 + rng.below(4));
      std::vector<std::vector<long>> rows;
      const auto tryAdd = [&](const std::vector<long>& row) {
        if (std::all_of(row.begin(), row.end(), [](long x) { return x == 0; })) return;
        for (const auto& existing : rows)
          if (positivelyParallel(existing, row)) return;
        rows.push_back(row);
      };
      const auto n = 3 + rng.below(10);
      const bool halfSpace = rng.uniform() < 0.5;  // bias towards pointed cones with many redundant rows
      while (rows.size() < n) {
        std::vector<long> row(d);
        for (long& x : row) x = rng.integer(-3, 4);
        if (halfSpace && row[0] < 0) row[0] = -row[0];
        if (halfSpace && row[0] == 0) row[0] = 1;
        tryAdd(row);
      }
      if (rng.uniform() < 0.4) {  // an equality pair ±v
        std::vector<long> v = rows[rng.below(rows.size())];
        for (long& x : v) x = -x;
        tryAdd(v);
      }
      if (rng.uniform() < 0.2) {  // pin a coordinate: ±e_j
        const std::size_t j = rng.below(d);
        std::vector<long> e(d, 0);
        e[j] = 1;
        tryAdd(e);
        e[j] = -1;
        tryAdd(e);
      }
      Matrix V(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(d));
      for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < d; ++j) V(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = static_cast<double>(rows[i][j]);
      SCOPED_TRACE("cone " + std::to_string(c));
      const testing::CddCanonical exact = testing::cddCanonicalize(rows);
      const RedundancyResult ours = removeRedundantRows(V, *clp);
      EXPECT_EQ(ours.equalities, exact.implicitEqualities);
      std::vector<std::size_t> keptEqualities, keptInequalities;
      for (const std::size_t k : ours.kept)
        (std::binary_search(ours.equalities.begin(), ours.equalities.end(), k) ? keptEqualities : keptInequalities).push_back(k);
      EXPECT_EQ(keptInequalities.size(), exact.inequalities);  // one row per facet
      const Matrix keptE = selectRows(V, keptEqualities);
      const auto rank = keptE.rows() == 0 ? 0 : Eigen::FullPivLU<Eigen::MatrixXd>(keptE).rank();
      EXPECT_EQ(static_cast<std::size_t>(rank), exact.equations);  // the kept equalities span all of them
      EXPECT_EQ(ours.coneDimension, static_cast<int>(d - exact.equations));
      if (exact.implicitEqualities.empty()) {  // full-dimensional, no parallel rows: the facets are unique
        ++fullDimensional;
        std::vector<std::size_t> nonRedundant;
        for (std::size_t i = 0; i < rows.size(); ++i)
          if (!std::binary_search(exact.redundant.begin(), exact.redundant.end(), i)) nonRedundant.push_back(i);
        EXPECT_EQ(ours.kept, nonRedundant);
      } else {
        ++withEqualities;
      }
    }
  }
  EXPECT_GT(fullDimensional, 12 * static_cast<int>(testSeeds().size()));
  EXPECT_GT(withEqualities, 12 * static_cast<int>(testSeeds().size()));
}

TEST(Redundancy, Section129CounterexampleKeepsOneOfTheTwoRows) {
  // docs/reference-behaviour.md §12.9: ±e₂, ±e₃ pin w to the x-axis; x+y ≥ 0 and x−y ≥ 0 then both reduce to x ≥ 0.
  const Matrix V = rowsOf({{0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 0}, {1, -1, 0}});
  const auto clp = makeDefaultLpSolver();
  // The trap: each of rows 4 and 5 is implied by all the other rows, so testing each against "all the others"
  // (the reference's second pass) drops both.
  for (const Eigen::Index r : {4, 5}) {
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < 6; ++i)
      if (static_cast<Eigen::Index>(i) != r) others.push_back(i);
    EXPECT_TRUE(coneImplies(selectRows(V, others), V.row(r).transpose(), *clp).implied());
  }
  const RedundancyResult result = removeRedundantRows(V, *clp);
  EXPECT_EQ(result.kept, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(result.equalities, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(result.coneDimension, 1);
  EXPECT_EQ(result.linealityDimension, 0);
  const Matrix kept = selectRows(V, result.kept);
  EXPECT_TRUE(coneImplies(kept, Vector{{1.0, 0.0, 0.0}}, *clp).implied());  // x ≥ 0 still holds
  EXPECT_FALSE(coneImplies(selectRows(V, {0, 1, 2, 3}), Vector{{1.0, 0.0, 0.0}}, *clp).implied());
  const auto glpk = testing::makeGlpkSolver();
  expectSameIrredundantCone(V, result, *glpk);
  // In the other order the first of the two is kept again; with three pinning rows all three are needed.
  const Matrix reversed = rowsOf({{1, -1, 0}, {1, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}});
  EXPECT_EQ(removeRedundantRows(reversed, *clp).kept, (std::vector<std::size_t>{0, 2, 3, 4, 5}));
  const Matrix three = rowsOf({{0, 1, 0}, {0, 0, 1}, {0, -1, -1}, {1, 1, 0}, {1, -1, 0}, {2, 0, 0}});
  const RedundancyResult r3 = removeRedundantRows(three, *clp);
  EXPECT_EQ(r3.kept, (std::vector<std::size_t>{0, 1, 2, 3}));
  expectSameIrredundantCone(three, r3, *glpk);
}

TEST(Redundancy, HalfPlaneRowsInTwoDimensionsKeepTheTwoExtremeDirections) {
  const auto clp = makeDefaultLpSolver();
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-halfplane");
    for (int c = 0; c < 20; ++c) {
      const double centre = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const double spread = rng.uniform(0.1, std::numbers::pi - 0.05);  // all rows strictly inside a half-plane
      const auto n = static_cast<Eigen::Index>(3 + rng.below(60));
      Matrix V(n, 2);
      std::vector<double> angle(static_cast<std::size_t>(n));
      for (Eigen::Index i = 0; i < n; ++i) {
        const double a = centre + rng.uniform(-spread / 2, spread / 2);
        angle[static_cast<std::size_t>(i)] = a;
        const double length = rng.uniform(0.5, 2.0);
        V(i, 0) = length * std::cos(a);
        V(i, 1) = length * std::sin(a);
      }
      const auto lo = static_cast<std::size_t>(std::min_element(angle.begin(), angle.end()) - angle.begin());
      const auto hi = static_cast<std::size_t>(std::max_element(angle.begin(), angle.end()) - angle.begin());
      std::vector<std::size_t> expected{std::min(lo, hi), std::max(lo, hi)};
      const RedundancyResult result = removeRedundantRows(V, *clp);
      EXPECT_EQ(result.kept, expected) << "case " << c;
      EXPECT_EQ(result.coneDimension, 2);
      EXPECT_EQ(result.linealityDimension, 0);
    }
  }
}

TEST(Redundancy, EqualityPairsAreBothKept) {
  // C = {x = 0, y ≥ 0, y + z ≥ 0}; (0, 2, 1) and (1, 1, 0) are implied; −e₁ and e₁ both stay.
  const Matrix V = rowsOf({{1, 0, 0}, {0, 2, 1}, {-1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 1, 1}});
  const auto clp = makeDefaultLpSolver();
  const RedundancyResult result = removeRedundantRows(V, *clp);
  EXPECT_EQ(result.kept, (std::vector<std::size_t>{0, 2, 3, 5}));
  EXPECT_EQ(result.equalities, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(result.coneDimension, 2);
  const auto glpk = testing::makeGlpkSolver();
  expectSameIrredundantCone(V, result, *glpk);
}

TEST(Redundancy, EmptyInteriorWhereOnlyZeroIsFeasible) {
  // Rows all around R^3: C = {0}. Every row is an equality; the kept rows positively span R^3 irredundantly.
  const Matrix V = rowsOf({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 1}, {-1, -1, -1}});
  const auto clp = makeDefaultLpSolver();
  const RedundancyResult result = removeRedundantRows(V, *clp);
  EXPECT_EQ(result.coneDimension, 0);
  EXPECT_EQ(result.equalityRows, 8U);
  EXPECT_GE(result.kept.size(), 4U);
  EXPECT_LE(result.kept.size(), 6U);
  const auto glpk = testing::makeGlpkSolver();
  expectSameIrredundantCone(V, result, *glpk);
  // Only w = 0 remains: every direction is implied by the kept rows.
  for (const Vector& u : {Vector{{1.0, 0.0, 0.0}}, Vector{{0.0, -1.0, 0.0}}, Vector{{-0.3, 0.2, 0.9}}})
    EXPECT_TRUE(coneImplies(selectRows(V, result.kept), u, *glpk).implied());
}

TEST(Redundancy, OneDimensionAndThinCones) {
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  // d = 1: 2w ≥ 0, −3w ≥ 0 pin w = 0; 5w ≥ 0 has the direction of the first row.
  const RedundancyResult line = removeRedundantRows(rowsOf({{2}, {-3}, {5}}), *clp);
  EXPECT_EQ(line.kept, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(line.coneDimension, 0);
  EXPECT_EQ(removeRedundantRows(rowsOf({{2}, {5}}), *clp).kept, (std::vector<std::size_t>{0}));
  // Two rows δ away from being opposite: a wedge of half-angle ≈ δ around +y. Both rows are needed, and the third
  // row (+y) is implied — down to a wedge thinner than kConeInterior (δ = 3e-9) whose Gordan system is infeasible.
  // (δ near the LP feasibility tolerance, 1e-9, is genuinely ambiguous and not tested.)
  for (const double delta : {1e-3, 1e-5, 1e-7, 3e-9}) {
    SCOPED_TRACE("delta " + fmt::format("{:g}", delta));
    const Matrix V = rowsOf({{1, delta}, {-1, delta}, {0, 1}});
    const RedundancyResult result = removeRedundantRows(V, *clp);
    EXPECT_EQ(result.kept, (std::vector<std::size_t>{0, 1}));
    EXPECT_TRUE(result.complete());
    if (delta >= 1e-7) expectSameIrredundantCone(V, result, *glpk);  // (the checker's own LPs need δ ≫ 1e-9)
  }
  // Below the tolerances (δ = 1e-12) the two rows are the equality pair ±e₁ up to rounding: the cone is the ray
  // {w₁ = 0, w₂ ≥ 0} and all three rows are needed.
  const RedundancyResult flat = removeRedundantRows(rowsOf({{1, 1e-12}, {-1, 1e-12}, {0, 1}}), *clp);
  EXPECT_EQ(flat.kept, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(flat.equalities, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(flat.coneDimension, 1);
}

TEST(Redundancy, DuplicatesParallelRowsAndZeroRows) {
  const auto clp = makeDefaultLpSolver();
  const Matrix V = rowsOf({{1, 0}, {2, 0}, {0, 0}, {0, 1}, {1.0 + 1e-14, 0}, {0, 3}, {1, 1}});
  const RedundancyResult result = removeRedundantRows(V, *clp);
  EXPECT_EQ(result.kept, (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(result.zeroRows, 1U);
  EXPECT_EQ(result.duplicateRows, 3U);
  EXPECT_EQ(result.removedRows, 5U);
  // No rows, only zero rows: nothing constrains w.
  const RedundancyResult none = removeRedundantRows(Matrix(0, 3), *clp);
  EXPECT_TRUE(none.kept.empty());
  EXPECT_EQ(none.coneDimension, 3);
  const RedundancyResult zeros = removeRedundantRows(Matrix::Zero(4, 2), *clp);
  EXPECT_TRUE(zeros.kept.empty());
  EXPECT_EQ(zeros.zeroRows, 4U);
  EXPECT_EQ(zeros.lpsSolved, 0U);
  // A single row is kept; a lineality space (rows only in x) is reported.
  const RedundancyResult single = removeRedundantRows(rowsOf({{2, 0, 0}}), *clp);
  EXPECT_EQ(single.kept, (std::vector<std::size_t>{0}));
  EXPECT_EQ(single.linealityDimension, 2);
}

TEST(Redundancy, RejectsBadInput) {
  const auto clp = makeDefaultLpSolver();
  EXPECT_THROW((void)removeRedundantRows(rowsOf({{1, std::nan("")}}), *clp), std::invalid_argument);
  EXPECT_THROW((void)removeRedundantRows(rowsOf({{1, INFINITY}}), *clp), std::invalid_argument);
  EXPECT_THROW((void)removeRedundantRows(Matrix(3, 0), *clp), std::invalid_argument);
}

TEST(Redundancy, DeterministicAcrossRunsAndSolverObjects) {
  Rng rng = Rng(testSeeds().front()).child("redundancy-determinism");
  const RandomCone cone = randomCone(rng, 4, Kind::Pinned);
  const auto clp = makeDefaultLpSolver();
  const RedundancyResult a = removeRedundantRows(cone.V, *clp);
  const RedundancyResult b = removeRedundantRows(cone.V, *clp);
  const auto fresh = makeDefaultLpSolver();
  const RedundancyResult c = removeRedundantRows(cone.V, *fresh);
  EXPECT_EQ(a.kept, b.kept);
  EXPECT_EQ(a.kept, c.kept);
  EXPECT_EQ(a.lpsSolved, c.lpsSolved);
  EXPECT_EQ(a.equalities, c.equalities);
}

/// Returns Failed for every LP.
class AlwaysFails final : public LpSolver {
 public:
  LpResult solve(const LpProblem&) override {
    ++calls;
    return {};
  }
  std::size_t calls = 0;
};

/// CLP, except that every `period`-th LP fails (a transient failure: a retry can succeed) and so does every LP whose
/// objective starts with a coefficient above 0.6 (a persistent one: retries fail too).
class Flaky final : public LpSolver {
 public:
  explicit Flaky(std::size_t period) : period_(period) {}
  LpResult solve(const LpProblem& problem) override {
    if (++calls % period_ == 0 || problem.objective(0) > 0.6) {
      ++failures;
      return {};
    }
    return inner_->solve(problem);
  }
  void reset() override { inner_->reset(); }
  std::size_t calls = 0, failures = 0;

 private:
  std::size_t period_;
  std::unique_ptr<LpSolver> inner_ = makeDefaultLpSolver();
};

TEST(Redundancy, FailingSolverKeepsEveryRowAndReportsIt) {
  Rng rng = Rng(testSeeds().front()).child("redundancy-failing");
  RandomCone cone = randomCone(rng, 3, Kind::Pointed);
  while (cone.extras) cone = randomCone(rng, 3, Kind::Pointed);  // no duplicates: those need no LP
  AlwaysFails failing;
  const RedundancyResult result = removeRedundantRows(cone.V, failing);
  std::vector<std::size_t> all(static_cast<std::size_t>(cone.V.rows()));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  EXPECT_EQ(result.kept, all);
  EXPECT_EQ(result.keptBecauseLpFailed, all);
  EXPECT_FALSE(result.complete());
  EXPECT_EQ(result.coneDimension, -1);
  EXPECT_GT(failing.calls, 0U);
  EXPECT_EQ(result.lpsSolved, failing.calls);
}

TEST(Redundancy, FlakySolverNeverDropsARowBecauseOfAFailure) {
  const auto glpk = testing::makeGlpkSolver();
  std::size_t failures = 0, reported = 0, dropped = 0;
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("redundancy-flaky");
    for (int c = 0; c < 40; ++c) {
      const Eigen::Index d = 2 + static_cast<Eigen::Index>(rng.below(4));
      const RandomCone cone = randomCone(rng, d, static_cast<Kind>(rng.below(kKinds)));
      Flaky flaky(3 + static_cast<std::size_t>(rng.below(5)));
      RedundancyOptions options;
      options.useExtremeRays = rng.uniform() < 0.5;  // LPs for every row half of the time
      const RedundancyResult result = removeRedundantRows(cone.V, flaky, options);
      failures += flaky.failures;
      reported += result.keptBecauseLpFailed.size();
      dropped += result.removedRows;
      EXPECT_TRUE(std::includes(result.kept.begin(), result.kept.end(), result.keptBecauseLpFailed.begin(),
                                result.keptBecauseLpFailed.end()));
      EXPECT_EQ(result.complete(), result.keptBecauseLpFailed.empty());
      // (a) still holds: every removed row is implied by the kept rows.
      const Matrix kept = selectRows(cone.V, result.kept);
      for (Eigen::Index i = 0; i < cone.V.rows(); ++i) {
        if (std::binary_search(result.kept.begin(), result.kept.end(), static_cast<std::size_t>(i))) continue;
        if (cone.V.row(i).norm() < tolerance::kZeroRow) continue;
        EXPECT_TRUE(coneImplies(kept, cone.V.row(i).transpose().normalized(), *glpk, {1e-7}).implied())
            << "cone " << c << " row " << i;
      }
    }
  }
  EXPECT_GT(failures, 20 * testSeeds().size());
  EXPECT_GT(reported, 10 * testSeeds().size());
  EXPECT_GT(dropped, 100 * testSeeds().size());
}

TEST(Redundancy, ManyRedundantRowsAreDecidedWithoutLps) {
  Rng rng = Rng(testSeeds().front()).child("redundancy-large");
  const Eigen::Index n = 2500, d = 4;
  const Vector axis = randomUnit(rng, d);
  Matrix V(n, d);
  for (Eigen::Index i = 0; i < n; ++i) V.row(i) = inHemisphere(rng, axis).transpose();
  const auto clp = makeDefaultLpSolver();
  const RedundancyResult result = removeRedundantRows(V, *clp);
  EXPECT_GT(result.rayDecisions, 2200U);
  EXPECT_LT(result.lpsSolved, 300U);
  EXPECT_EQ(result.coneDimension, 4);
  const auto glpk = testing::makeGlpkSolver();
  expectSameIrredundantCone(V, result, *glpk);
}

}  // namespace
}  // namespace hscot
