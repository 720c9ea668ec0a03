// Redundancy removal for homogeneous cones C = { w ∈ R^d : v_i·w ≥ 0, i = 1..n }.
//
// ── What is computed, and why it equals the input cone ────────────────────────────────────────────────────────────
// Farkas: a row h is implied by a set S of rows (C(S) ⊆ {w : h·w ≥ 0}) iff h ∈ cone(S), the non-negative
// combinations of S. Removing rows one at a time, each implied by the rows that remain, never changes the cone; the
// danger (docs/reference-behaviour.md §12.9) is testing several rows against sets that contain each other and removing them
// all. Everything below either tests a row against rows that are kept for good, or removes one row at a time.
//
// Structure of C. Let E = { i : v_i·w = 0 for every w ∈ C } (implicit equalities) and I = the other rows.
//   (S1) There is z ∈ C with v_i·z > 0 for all i ∈ I (add up one witness per row of I).
//   (S2) The linear hull of C is N = { w : v_i·w = 0, i ∈ E }; write W = N^⊥ = span{ v_i : i ∈ E }.
//   (S3) An equality row is implied only by equality rows: if ±v_e = Σ λ_j v_j (λ ≥ 0) then 0 = ±v_e·z =
//        Σ_{j∈I} λ_j v_j·z, so λ_j = 0 on I.
//   (S4) cone(V_E) = W. For e ∈ E, −v_e·w ≥ 0 holds on C, so by Farkas −v_e ∈ cone(V), and by (S3) even
//        −v_e ∈ cone(V_E). A cone containing ±v_e for every generator is the linear span W.
//   (S5) For an inequality row h, a set S ⊆ I and P ⊆ E with cone(P) = W:  h ∈ cone(S ∪ P)  ⇔  π(h) ∈ cone(π(S)),
//        π = orthogonal projection onto N. (⇒ project; ⇐ h − Σ λ_j v_j = π⊥(h) − Σ λ_j π⊥(v_j) ∈ W = cone(P).)
// Hence an irredundant description is K = P ∪ F where
//   P ⊆ E is an irredundant set with cone(P) = W (it forces w ∈ N and nothing else), and
//   F ⊆ I is an irredundant set of rows whose projections describe C inside N (one row per facet of C),
// and the two parts are computed separately: by (S3) no inequality row can help imply an equality row, and by (S5)
// once P spans W the inequality rows can be treated in the coordinates of N. Kept rows of F are irredundant in K
// because their projections are irredundant (S5); kept rows of P because P is (S3). By (S4) such a P exists.
// Example (§12.9): rows ±e₂, ±e₃ pin w to the x-axis, so E = {±e₂, ±e₃}, N = span{e₁}; x+y ≥ 0 and x−y ≥ 0 both
// project to x ≥ 0 — one of them is kept (the first), the other is implied by it together with P. The authors'
// second pass tested each against all the others at once and dropped both, leaving the whole x-axis.
//
// ── Phase 0: zero rows and duplicates (no LP) ─────────────────────────────────────────────────────────────────────
// Rows are normalised; rows with ‖v‖₂ < kZeroRow constrain nothing and are dropped. A row whose canonical key
// (CanonicalKey.hpp) equals an earlier row's and which differs from it by ‖v̂ − ĝ‖₁ ≤ tol is implied by it
// (v̂·w ≥ ĝ·w − ‖v̂ − ĝ‖₁ on the box) and dropped; key collisions with a larger difference stay candidates.
//
// ── Phase A: the linear hull N and a relative-interior point z ───────────────────────────────────────────────────
// In orthonormal coordinates B of the current hull guess (initially R^d) with reduced unit rows r_i = B^T v_i/‖·‖:
//   (A1) max { t : r_i·u ≥ t ∀i, −1 ≤ u ≤ 1, t ≤ 1 }, by constraint generation (solve on a working set, add the
//        rows most violated by the solution, repeat; the optimum on a subset that every row satisfies is optimal).
//        t* > interiorTolerance: the cone is full-dimensional in N and z = u* (every row ≥ t* − tol > 0). Done.
//   (A2) Otherwise Gordan's alternative: y ≥ 0, Σ y = 1, Σ y_i r_i = 0. Every row with y_i > 0 is an implicit
//        equality (0 = Σ y_i r_i·w with every term ≥ 0 on C). Move them to E, replace N by N ∩ span(them)^⊥, move
//        rows whose projection onto the new N is shorter than kRank to E as well (they lie in W), and repeat.
//        Each round removes at least one dimension, so there are at most d rounds. When N = {0}, every row is in E.
//        (If A2 is infeasible although t* ≤ tol, the cone is thin but full-dimensional; z = u* is used if every row
//        is strictly positive there. Anything else counts as an LP failure.)
// The rows left, I, are projected to N and then to the span of their projections (removing the lineality space
// L = { w ∈ N : π(v_i)·w = 0 ∀ i ∈ I }): in those D coordinates the inequality rows x_i (unit) describe a pointed,
// full-dimensional cone with x_i·z > 0 for all i. When these coordinates differ from the original ones, rows that
// coincide in them (parallel modulo W) are deduplicated as in phase 0: the later one is implied by the earlier one
// together with P.
//
// ── Phase B: facets by Clarkson's algorithm (in the D coordinates) ───────────────────────────────────────────────
// K = the rows known to be facets (initially empty). For each row h in input order, until h is decided:
//   test h against K only:  μ = min { h·u : x_k·u ≥ 0 (k ∈ K), −1 ≤ u ≤ 1 }.
//   μ ≥ −tol  → h is implied by K ⊆ rows, hence by the final set: redundant.
//   μ <  −tol → the minimiser u* is a point of C(K) outside C. Shoot the segment z → u*: with a_j = x_j·z > 0 and
//               b_j = x_j·u*, undecided row j is crossed at s_j = a_j / (a_j − b_j) when b_j < 0; the first crossing
//               j* (lowest s, then lowest index) is where the segment leaves C. If only j* is tight there, j* is a
//               facet of C. Add j* to K and test h again (h itself may be j*).
// Every decision is a test against a subset of the final rows, so it stays valid as K grows. (LP answers go through
// decideImplicationLp, which accepts a witness only if it scales to a genuine point of C(K) ∩ box.) Each row causes at
// most one LP that ends "redundant", each shot adds a row to K: at most n + |K| tests, each with at most |K| rows.
// Ties at the exit point (several rows tight) can add a redundant row to K; the final pass removes it.
//
// Prefilter (in low dimension): the double description of C(K) (constraints/DoubleDescription.hpp: its lineality
// space and extreme rays, updated as each row joins K) is kept; once K has rank D, C(K) is pointed and generated by
// its extreme rays R alone. C(K)* = cone(K) = {x : x·r ≥ 0 ∀ r ∈ R}, so:
//   some ray r has h·r < −kExtremeRayZero  → r is a witness point of C(K) violating h: shoot towards it (no LP);
//   all h·r ≥ −kExtremeRayZero             → h is probably in cone(K); this is proved, not assumed, by an explicit
//      certificate: with c = Σ_K x_k (interior to cone(K)) and r* = argmin_r (h·r)/(c·r), μ = max(0, h·r*/c·r*),
//      the rest h − μc lies on the facet of cone(K) orthogonal to r*, so it is solved for as λ ≥ 0 on the rows of K
//      tight at r*; if ‖h − μc − Σ λ_k x_k‖₁ ≤ tol then h·u ≥ −tol on C(K) ∩ box: redundant.
//   If the certificate fails (degenerate facets, rounding), the LP decides. Rays are only ever hints: a wrong ray
//   costs an LP or a wasted shot, never a wrong decision.
// In higher dimension (D > options.maxExtremeRayDimension) C(K) has too many extreme rays to keep (d = 12, 30 facets:
// more than 16,000, and each double-description step costs more than the LPs it saves), so the prefilter is instead
// a non-negative combination found directly: λ ≥ 0 by non-negative least squares on the rows of K (trying the
// supports of the latest certificates first, as most rows lie in one of a few simplicial cones of K). If
// ‖h − Σ_K λ_k x_k‖₁ ≤ tol then h·u ≥ Σ λ_k x_k·u − tol ≥ −tol on C(K) ∩ box: redundant, the same proof as above. Rows
// it cannot certify go to the LP, so it decides nothing the LP would not.
//
// Final pass: each k ∈ K (ascending index) is tested against the other rows still in K and removed if implied —
// one at a time, so the cone is unchanged. A cheap witness proves most rows irredundant without an LP: the exit point
// e_k where k was found has x_k·e_k = 0 and x_j·e_k ≥ 0 for every other row; e_k − εx_k with
// ε = ½ min { x_j·e_k / x_j·x_k : x_j·x_k > 0 } violates only x_k. The witness is checked row by row before use.
//
// ── Phase C: the equality part P ─────────────────────────────────────────────────────────────────────────────────
// Forward (input order): a row e ∈ E is added to P unless e ∈ cone(P) (one LP). As soon as rank P = dim W and
// −Σ_P p ∈ cone(P) (a positive dependency with all coefficients ≥ 1), cone(P) = W and every later row of E is
// implied. Backward: each p ∈ P is removed if implied by the rest of P (one at a time). The result is irredundant
// and spans W; in the §12.9 example P = {±e₂, ±e₃}; for rows v, −v it is {v, −v}.
//
// ── Solver failures and cones thinner than the LP tolerance ──────────────────────────────────────────────────────
// When phase A cannot produce a relative-interior point (an LP failed, or the cone is so thin that the margin LP
// returns t* = 0 while Gordan's system is infeasible), the whole input goes through the plain sequential method of
// phase C without its shortcut — forward test against the rows kept so far, then leave-one-out one row at a time —
// which needs no interior point and is correct for every cone, at one LP per row. A failed test of a row in phase B
// or C: the row is kept and reported, and is not used to decide other rows in phase B (decisions are against K only,
// which stays sound). A failed LP in a leave-one-out test: the row stays and is reported (it may be redundant).

#include "hscot/constraints/Redundancy.hpp"

#include "GrowingLeastSquares.hpp"

#include "hscot/constraints/CanonicalKey.hpp"
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/constraints/DoubleDescription.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/lp/CountingLpSolver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>

namespace hscot {
namespace {

using Index = Eigen::Index;

/// The rank of a growing set of unit vectors, tracked by Gram–Schmidt (a vector adds a dimension when its residual
/// after projection onto the span so far is longer than kRank).
class SpanTracker {
 public:
  explicit SpanTracker(Index d) : basis_(0, d) {}
  void add(const Vector& v) {
    Vector residual = v;
    for (int pass = 0; pass < 2; ++pass)  // twice is enough for orthogonality to working precision
      for (Index b = 0; b < basis_.rows(); ++b) residual -= basis_.row(b).dot(residual) * basis_.row(b).transpose();
    const double norm = residual.norm();
    if (norm <= tolerance::kRank) return;
    basis_.conservativeResize(basis_.rows() + 1, basis_.cols());
    basis_.row(basis_.rows() - 1) = (residual / norm).transpose();
  }
  [[nodiscard]] Index rank() const { return basis_.rows(); }
  /// rank × d, orthonormal rows.
  [[nodiscard]] const Matrix& basis() const { return basis_; }

 private:
  Matrix basis_;
};

/// Duplicate flags among unit rows: rows[i] is a duplicate when an earlier row has the same canonical key
/// (CanonicalKey.hpp: round(u_k · 2^30); the rows are unit already) and lies within `tolerance` in ‖·‖₁. The keys
/// are hashed in place rather than built as CanonicalKey objects (this runs on every input row).
std::vector<bool> duplicateFlags(const Matrix& unitRows, double tolerance) {
  const Index n = unitRows.rows(), d = unitRows.cols();
  const double scale = std::ldexp(1.0, kCanonicalKeyBits);
  std::vector<std::int64_t> key(static_cast<std::size_t>(n * d));
  for (Index i = 0; i < n; ++i)
    for (Index k = 0; k < d; ++k) key[static_cast<std::size_t>(i * d + k)] = std::llround(unitRows(i, k) * scale);
  const auto keyOf = [&](Index i) { return key.data() + i * d; };
  std::unordered_map<std::uint64_t, Index> first;
  first.reserve(static_cast<std::size_t>(n));
  std::vector<bool> duplicate(static_cast<std::size_t>(n), false);
  for (Index i = 0; i < n; ++i) {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (Index k = 0; k < d; ++k) {
      std::uint64_t x = h ^ static_cast<std::uint64_t>(keyOf(i)[k]);
      x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
      x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
      h = x ^ (x >> 31);
    }
    const auto [it, inserted] = first.emplace(h, i);
    if (inserted) continue;
    const Index j = it->second;  // same hash: a duplicate only if the keys are equal and the rows close
    if (std::equal(keyOf(i), keyOf(i) + d, keyOf(j)) &&
        (unitRows.row(i) - unitRows.row(j)).lpNorm<1>() <= tolerance)
      duplicate[static_cast<std::size_t>(i)] = true;
  }
  return duplicate;
}

Matrix selectRows(const Matrix& A, const std::vector<Index>& rows) {
  Matrix out(static_cast<Index>(rows.size()), A.cols());
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Index>(k)) = A.row(rows[k]);
  return out;
}

// ── Phase A ──────────────────────────────────────────────────────────────────────────────────────────────────────

struct Margin {
  bool ok = false;
  double t = 0.0;
  Vector u;
};

/// (A1) max { t : R u ≥ t·1, −1 ≤ u ≤ 1, t ≤ 1 } by constraint generation. R: unit rows, ≥ 1 row.
Margin maxMargin(const Matrix& R, LpSolver& solver, double cutTolerance) {
  const Index n = R.rows(), m = R.cols();
  LpProblem lp = LpProblem::withVariables(m + 1, -1.0, 1.0);
  lp.sense = LpSense::Maximise;
  lp.columnLower(m) = -kLpInfinity;  // t
  lp.objective(m) = 1.0;
  std::vector<bool> inSet(static_cast<std::size_t>(n), false);
  Vector row(m + 1);
  const auto add = [&](Index i) {
    row.head(m) = R.row(i).transpose();
    row(m) = -1.0;
    lp.addRow(row, 0.0, kLpInfinity);
    inSet[static_cast<std::size_t>(i)] = true;
  };
  for (Index i = 0; i < std::min<Index>(n, 2 * m + 2); ++i) add(i);
  const auto batch = static_cast<std::size_t>(std::max<Index>(8, 2 * m));
  std::vector<std::pair<double, Index>> violated;
  while (true) {
    const LpResult solved = solver.solve(lp);
    if (solved.status != LpStatus::Optimal) return {};
    Margin margin{true, solved.x(m), solved.x.head(m)};
    const Vector slack = R * margin.u - Vector::Constant(n, margin.t);
    violated.clear();
    for (Index i = 0; i < n; ++i)
      if (!inSet[static_cast<std::size_t>(i)] && slack(i) < -cutTolerance) violated.emplace_back(slack(i), i);
    if (violated.empty()) return margin;
    const std::size_t take = std::min(batch, violated.size());
    std::partial_sort(violated.begin(), violated.begin() + static_cast<std::ptrdiff_t>(take), violated.end());
    for (std::size_t k = 0; k < take; ++k) add(violated[k].second);
  }
}

struct Face {
  bool ok = false;
  std::vector<Index> equality;    ///< rows of E (indices into the unit rows), ascending
  std::vector<Index> inequality;  ///< rows of I, ascending
  Index hullDimension = 0;        ///< d' = dim N
  Index coordinates = 0;          ///< D = dim of the span of the projected inequality rows (d' − lineality)
  bool projected = false;         ///< false when the D coordinates are the original ones (N = R^d, no lineality)
  Matrix rows;                    ///< x_i: the inequality rows in the D coordinates, unit
  Vector interior;                ///< z in those coordinates: x_i·z > 0 for every inequality row
};

/// Phase A on unit rows U (m × d).
Face findFace(const Matrix& U, LpSolver& solver, const RedundancyOptions& options) {
  const Index d = U.cols();
  Face face;
  Matrix basis = Matrix::Identity(d, d);  // columns: orthonormal basis of the current hull guess N
  std::vector<Index> undecided(static_cast<std::size_t>(U.rows()));
  for (Index i = 0; i < U.rows(); ++i) undecided[static_cast<std::size_t>(i)] = i;
  Matrix reduced;  // unit rows of `undecided` in the coordinates `basis`

  const auto reduce = [&]() {
    std::vector<Index> stay;
    Matrix projected = selectRows(U, undecided) * basis;
    std::vector<Index> keepRows;
    for (std::size_t k = 0; k < undecided.size(); ++k) {
      const double norm = projected.row(static_cast<Index>(k)).norm();
      if (basis.cols() == 0 || norm < tolerance::kRank) {
        face.equality.push_back(undecided[k]);
      } else {
        projected.row(static_cast<Index>(k)) /= norm;
        stay.push_back(undecided[k]);
        keepRows.push_back(static_cast<Index>(k));
      }
    }
    undecided = std::move(stay);
    reduced = selectRows(projected, keepRows);
  };
  reduce();

  Vector inHull;  // z in the coordinates `basis`
  while (true) {
    if (undecided.empty()) {
      inHull = Vector::Zero(basis.cols());
      break;
    }
    const Margin margin = maxMargin(reduced, solver, options.implicationTolerance);
    if (!margin.ok) return face;
    if (margin.t > options.interiorTolerance) {
      inHull = margin.u;
      break;
    }
    const GordanCertificate certificate =
        gordanCertificate(reduced, std::vector<char>(static_cast<std::size_t>(reduced.rows()), 1), solver);
    if (certificate.status == LpStatus::Infeasible && margin.t > 0.0) {  // thin but full-dimensional
      inHull = margin.u;
      break;
    }
    if (certificate.status != LpStatus::Optimal || certificate.support.empty()) return face;
    const SpaceSplit split = splitSpace(selectRows(reduced, certificate.support), basis.cols());
    if (split.rowSpace.cols() == 0) return face;
    basis = basis * split.nullSpace;
    std::vector<bool> inSupport(undecided.size(), false);
    for (const Index k : certificate.support) inSupport[static_cast<std::size_t>(k)] = true;
    std::vector<Index> stay;
    for (std::size_t k = 0; k < undecided.size(); ++k)
      (inSupport[k] ? face.equality : stay).push_back(undecided[k]);
    undecided = std::move(stay);
    reduce();
  }

  face.hullDimension = basis.cols();
  face.inequality = undecided;
  std::sort(face.equality.begin(), face.equality.end());
  // Remove the lineality space: coordinates of the span of the projected inequality rows (Gram–Schmidt over the
  // rows in order; usually they span N after a few rows and the coordinates stay as they are).
  SpanTracker span(basis.cols());
  for (Index i = 0; i < reduced.rows() && span.rank() < basis.cols(); ++i) span.add(reduced.row(i).transpose());
  face.coordinates = span.rank();
  face.projected = !face.equality.empty();
  if (span.rank() == basis.cols()) {
    face.rows = std::move(reduced);
    face.interior = inHull;
  } else {
    face.projected = true;
    const Matrix rowSpace = span.basis().transpose();  // d' × D
    face.rows = reduced * rowSpace;
    face.rows.rowwise().normalize();
    face.interior = rowSpace.transpose() * inHull;
  }
  if (face.rows.rows() > 0 && (face.rows * face.interior).minCoeff() <= 0.0)
    return face;  // no usable interior point: treated as a failure
  face.ok = true;
  return face;
}

// ── Phase B ──────────────────────────────────────────────────────────────────────────────────────────────────────

enum class RowState : unsigned char { Undecided, Facet, Redundant, Failed };

/// For certificates on one extreme ray's facet of cone(K): the rows of K tight on the ray as columns (D × k) and
/// their pseudo-inverse (k × D). Built on first use; all are dropped when K grows.
struct FacetCertificate {
  bool built = false;
  Eigen::MatrixXd tightColumns;
  Eigen::MatrixXd pseudoInverse;
};

class FacetSearch {
 public:
  /// x: unit rows, z: x z > 0. `deduplicate`: rows may coincide in these coordinates (parallel modulo W).
  FacetSearch(const Matrix& x, const Vector& z, bool deduplicate, LpSolver& solver, const RedundancyOptions& options)
      : x_(x), z_(z), solver_(solver), options_(options), dim_(x.cols()),
        state_(static_cast<std::size_t>(x.rows()), RowState::Undecided), atZ_(x * z),
        useCombinations_(options.useExtremeRays && x.cols() > options.maxExtremeRayDimension) {
    if (options.useExtremeRays && !useCombinations_) cone_.emplace(dim_, options.maxExtremeRays);
    lp_ = LpProblem::withVariables(dim_, -1.0, 1.0);
    csum_ = Vector::Zero(dim_);
    if (!deduplicate) return;
    const std::vector<bool> duplicate = duplicateFlags(x_, options_.implicationTolerance);
    for (std::size_t i = 0; i < duplicate.size(); ++i)
      if (duplicate[i]) state_[i] = RowState::Redundant;
  }

  void run() {
    for (Index i = 0; i < x_.rows(); ++i)
      while (state(i) == RowState::Undecided) step(i);
    finalPass();
  }

  /// Rows kept as facets, ascending.
  [[nodiscard]] std::vector<Index> facets() const { return rowsIn(RowState::Facet); }
  /// Rows kept because an LP failed, ascending.
  [[nodiscard]] std::vector<Index> failed() const { return rowsIn(RowState::Failed); }
  [[nodiscard]] std::size_t rayDecisions() const { return rayDecisions_; }

 private:
  RowState& state(Index i) { return state_[static_cast<std::size_t>(i)]; }

  std::vector<Index> rowsIn(RowState wanted) const {
    std::vector<Index> rows;
    for (std::size_t i = 0; i < state_.size(); ++i)
      if (state_[i] == wanted) rows.push_back(static_cast<Index>(i));
    return rows;
  }

  /// One test of row i against K; either decides i or adds a facet to K.
  void step(Index i) {
    const Vector h = x_.row(i).transpose();
    Vector witness;
    if (facetRows_.empty()) {
      witness = -h.cwiseSign();  // argmin of h·u over the box
    } else if (raysUsable()) {
      const Vector atH = cone_->rays() * h;
      const Index ray = mostViolatedRay(atH);
      if (ray >= 0) {
        witness = cone_->rays().row(ray).transpose();
      } else if (certifyImplied(h, atH)) {
        state(i) = RowState::Redundant;
        ++rayDecisions_;
        return;
      }
    } else if (useCombinations_ && combinationCertifies(h)) {
      state(i) = RowState::Redundant;
      ++rayDecisions_;
      return;
    }
    if (witness.size() == 0) {
      lp_.objective = h;
      ConeImplicationResult test = decideImplicationLp(lp_, solver_, {options_.implicationTolerance});
      if (test.status == ImplicationStatus::SolverFailed) {
        state(i) = RowState::Failed;
        return;
      }
      if (test.implied()) {
        state(i) = RowState::Redundant;
        return;
      }
      witness = std::move(test.witness);
    }
    Vector exit;
    const Index hit = shoot(witness, exit);
    if (hit < 0) {  // cannot happen for a genuine witness (h itself is violated); keep h, to be safe
      addFacet(i, z_);
      return;
    }
    addFacet(hit, exit);
  }

  /// First undecided row crossed by the segment z → w (lowest crossing, then lowest index); −1 if none.
  Index shoot(const Vector& w, Vector& exit) const {
    Index best = -1;
    double bestS = kLpInfinity;
    for (Index j = 0; j < x_.rows(); ++j) {
      if (state_[static_cast<std::size_t>(j)] != RowState::Undecided) continue;
      const double b = x_.row(j).dot(w);
      if (b >= 0.0) continue;
      const double a = atZ_(j);
      const double s = a / (a - b);
      if (s < bestS) {
        bestS = s;
        best = j;
      }
    }
    if (best >= 0) exit = z_ + bestS * (w - z_);
    return best;
  }

  void addFacet(Index row, const Vector& exit) {
    state(row) = RowState::Facet;
    facetRows_.push_back(row);
    exitPoints_.push_back(exit);
    csum_ += x_.row(row).transpose();
    lp_.addRow(x_.row(row).transpose(), 0.0, kLpInfinity);
    if (!cone_) return;
    cone_->addRow(x_.row(row).transpose());
    if (!cone_->active()) {
      cone_.reset();
      return;
    }
    certificates_.assign(cone_->rayCount(), FacetCertificate{});
    raysAtC_ = cone_->rays() * csum_;
  }

  /// The rays are used once K has rank D (C(K) pointed, a lineality space of {0}) and while C(K) ≠ {0}.
  [[nodiscard]] bool raysUsable() const {
    return cone_ && cone_->lineality().rows() == 0 && cone_->rayCount() > 0;
  }

  /// The ray with the most negative h·r (values = R h) if it is below −kExtremeRayZero; −1 otherwise.
  static Index mostViolatedRay(const Vector& values) {
    Index best = -1;
    double bestValue = -tolerance::kExtremeRayZero;
    for (Index r = 0; r < values.size(); ++r) {
      if (values(r) < bestValue) {
        bestValue = values(r);
        best = r;
      }
    }
    return best;
  }

  /// Proves h ∈ cone(K) (up to the tolerance) with explicit non-negative multipliers; false when that fails.
  /// (atH = R h.)
  bool certifyImplied(const Vector& h, const Vector& atH) const {
    Index best = -1;
    double bestRatio = kLpInfinity;
    for (Index r = 0; r < atH.size(); ++r) {
      if (!(raysAtC_(r) > 0.0)) return false;
      const double ratio = atH(r) / raysAtC_(r);
      if (ratio < bestRatio) {
        bestRatio = ratio;
        best = r;
      }
    }
    if (best < 0) return false;
    FacetCertificate& facet = certificates_[static_cast<std::size_t>(best)];
    if (!facet.built) {
      std::vector<Index> tightRows;
      for (std::size_t p = 0; p < facetRows_.size(); ++p)
        if (cone_->tight(static_cast<std::size_t>(best), p)) tightRows.push_back(facetRows_[p]);
      facet.tightColumns = selectRows(x_, tightRows).transpose();
      facet.pseudoInverse =
          tightRows.empty() ? Eigen::MatrixXd(0, dim_)
                            : Eigen::MatrixXd(facet.tightColumns.completeOrthogonalDecomposition().pseudoInverse());
      facet.built = true;
    }
    const Vector rest = h - std::max(bestRatio, 0.0) * csum_;
    const Eigen::VectorXd lambda = (facet.pseudoInverse * rest).cwiseMax(0.0);  // clamped: only λ ≥ 0 is a proof
    return (rest - facet.tightColumns * lambda).lpNorm<1>() <= options_.implicationTolerance;
  }

  /// Proves h ∈ cone(K) (up to the tolerance) without an LP and without rays: λ ≥ 0 from non-negative least squares
  /// on the rows of K (Lawson & Hanson, "Solving Least Squares Problems", 1974, ch. 23), accepted only if
  /// ‖h − Σ_K λ_k x_k‖₁ ≤ tol, which gives h·u ≥ −tol on C(K) ∩ box: redundant, as the LP would find. False when the
  /// residual is larger or the iterations run out (then the LP decides). For the dimensions where the extreme rays of
  /// C(K) are too many to keep (options.maxExtremeRayDimension).
  bool combinationCertifies(const Vector& h) const {
    const auto k = static_cast<Index>(facetRows_.size());
    if (k == 0) return false;
    if (!facetColumnsCached_ || facetColumns_.cols() != k) {
      facetColumns_.resize(dim_, k);
      for (Index p = 0; p < k; ++p) facetColumns_.col(p) = x_.row(facetRows_[static_cast<std::size_t>(p)]).transpose();
      facetColumnsCached_ = true;
    }
    const Eigen::MatrixXd& A = facetColumns_;
    // Most rows lie in one of a few simplicial cones of K: first the supports of the latest certificates.
    for (std::size_t c = 0; c < supports_.size(); ++c) {
      const SupportCache& support = supports_[c];
      const Eigen::VectorXd z = support.qr.solve(h).cwiseMax(0.0);
      Eigen::VectorXd rest = h;
      for (std::size_t q = 0; q < support.columns.size(); ++q)
        rest -= z(static_cast<Index>(q)) * A.col(support.columns[q]);
      if (rest.lpNorm<1>() <= options_.implicationTolerance) {
        if (c > 0) std::rotate(supports_.begin(), supports_.begin() + static_cast<std::ptrdiff_t>(c),
                               supports_.begin() + static_cast<std::ptrdiff_t>(c) + 1);
        return true;
      }
    }
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(k);
    std::vector<char> passive(static_cast<std::size_t>(k), 0);
    std::vector<Index> set;
    detail::GrowingLeastSquares leastSquares(h, std::min<Index>(k, dim_));  // A_set = Q R, grown with the set
    Eigen::VectorXd residual = h;
    const double stop = 1e-14;
    const auto remember = [&]() {
      SupportCache support;
      for (const Index p : set)
        if (lambda(p) > 0.0) support.columns.push_back(p);
      if (support.columns.empty()) return;
      Eigen::MatrixXd sub(dim_, static_cast<Index>(support.columns.size()));
      for (std::size_t q = 0; q < support.columns.size(); ++q)
        sub.col(static_cast<Index>(q)) = A.col(support.columns[q]);
      support.qr.compute(sub);
      supports_.insert(supports_.begin(), std::move(support));
      if (supports_.size() > kSupportCacheSize) supports_.pop_back();
    };
    for (int outer = 0; outer < 3 * static_cast<int>(dim_) + 10; ++outer) {
      if (residual.lpNorm<1>() <= options_.implicationTolerance) {
        remember();
        return true;
      }
      const Eigen::VectorXd gradient = A.transpose() * residual;
      Index best = -1;
      double bestValue = stop;
      for (Index p = 0; p < k; ++p)
        if (!passive[static_cast<std::size_t>(p)] && gradient(p) > bestValue) {
          bestValue = gradient(p);
          best = p;
        }
      if (best < 0) return false;  // optimal: h is farther from cone(K) than the tolerance
      if (!leastSquares.add(A.col(best))) return false;  // dependent on the set (or D columns): the LP decides
      passive[static_cast<std::size_t>(best)] = 1;
      set.push_back(best);
      for (int inner = 0; inner < 3 * static_cast<int>(dim_) + 10; ++inner) {
        const Eigen::VectorXd z = leastSquares.solve();
        double alpha = 1.0;
        for (std::size_t q = 0; q < set.size(); ++q) {
          const double zq = z(static_cast<Index>(q));
          if (zq <= stop) {
            const double lq = lambda(set[q]);
            alpha = std::min(alpha, lq / (lq - zq));
          }
        }
        for (std::size_t q = 0; q < set.size(); ++q)
          lambda(set[q]) += alpha * (z(static_cast<Index>(q)) - lambda(set[q]));
        if (alpha >= 1.0) break;
        std::vector<Index> stay;
        for (const Index p : set) {
          if (lambda(p) > stop) {
            stay.push_back(p);
          } else {
            lambda(p) = 0.0;
            passive[static_cast<std::size_t>(p)] = 0;
          }
        }
        set = std::move(stay);
        leastSquares.clear();  // columns left the set: factorise what stays afresh
        for (const Index p : set)
          if (!leastSquares.add(A.col(p))) return false;
        if (set.empty()) break;
      }
      residual = h - A * lambda;
    }
    if (residual.lpNorm<1>() > options_.implicationTolerance) return false;
    remember();
    return true;
  }

  // Final pass.

  /// Checks the witness e_p − ε x_p for "K[p] is not implied by the other active rows of K".
  bool witnessNotImplied(std::size_t p, const std::vector<bool>& active) const {
    const Vector& e = exitPoints_[p];
    const Vector k = x_.row(facetRows_[p]).transpose();
    double epsilon = 1.0;
    for (std::size_t q = 0; q < facetRows_.size(); ++q) {
      if (q == p || !active[q]) continue;
      const double along = x_.row(facetRows_[q]).dot(k);
      if (along > 0.0) epsilon = std::min(epsilon, 0.5 * x_.row(facetRows_[q]).dot(e) / along);
    }
    if (!(epsilon > 0.0)) return false;
    const Vector w = e - epsilon * k;
    const double scale = w.lpNorm<Eigen::Infinity>();
    if (!(scale > 0.0) || k.dot(w) / scale >= -options_.implicationTolerance) return false;
    for (std::size_t q = 0; q < facetRows_.size(); ++q)
      if (q != p && active[q] && x_.row(facetRows_[q]).dot(w) < 0.0) return false;
    return true;
  }

  void finalPass() {
    std::vector<std::size_t> order(facetRows_.size());
    for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return facetRows_[a] < facetRows_[b]; });
    std::vector<bool> active(facetRows_.size(), true);
    for (const std::size_t p : order) {
      if (witnessNotImplied(p, active)) continue;
      for (std::size_t q = 0; q < facetRows_.size(); ++q)
        lp_.rowLower(static_cast<Index>(q)) = active[q] && q != p ? 0.0 : -kLpInfinity;
      lp_.objective = x_.row(facetRows_[p]).transpose();
      const ConeImplicationResult test = decideImplicationLp(lp_, solver_, {options_.implicationTolerance});
      if (test.status == ImplicationStatus::SolverFailed) {
        state(facetRows_[p]) = RowState::Failed;
      } else if (test.implied()) {
        active[p] = false;
        state(facetRows_[p]) = RowState::Redundant;
      }
    }
  }

  const Matrix& x_;
  const Vector& z_;
  LpSolver& solver_;
  const RedundancyOptions& options_;
  Index dim_;
  std::vector<RowState> state_;
  Vector atZ_;                      ///< x_i·z
  std::vector<Index> facetRows_;    ///< K in insertion order (position p ↦ row)
  std::vector<Vector> exitPoints_;  ///< where the shot that found K[p] left C
  Vector csum_;                     ///< Σ_K x_k
  LpProblem lp_;                    ///< min h·u s.t. x_K u ≥ 0, −1 ≤ u ≤ 1 (rows appended as K grows)
  /// C(K) by its double description: the prefilter in low dimension; empty in higher dimension, without
  /// options.useExtremeRays, and once the rays exceeded options.maxExtremeRays.
  std::optional<DoubleDescription> cone_;
  mutable std::vector<FacetCertificate> certificates_;  ///< per ray of cone_
  Vector raysAtC_;                                      ///< R c, c = Σ_K x_k
  bool useCombinations_ = false;                        ///< NNLS certificates instead (higher dimension)
  std::size_t rayDecisions_ = 0;
  mutable Eigen::MatrixXd facetColumns_;  ///< the rows of K as columns (D × |K|), for combinationCertifies
  mutable bool facetColumnsCached_ = false;
  /// The supports (positions in K) of the latest NNLS certificates and their factorisations, latest first.
  struct SupportCache {
    std::vector<Index> columns;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  };
  static constexpr std::size_t kSupportCacheSize = 8;
  mutable std::vector<SupportCache> supports_;
};

// ── Phase C ──────────────────────────────────────────────────────────────────────────────────────────────────────

struct SequentialPart {
  std::vector<Index> kept;    ///< ascending, includes `failed`
  std::vector<Index> failed;  ///< rows kept because their LP failed, ascending
};

/// The plain sequential method on the given rows of U (input order): forward, a row is added unless the rows added
/// so far imply it; backward, each added row is removed if the other remaining ones imply it (one at a time). The
/// result describes the same cone and is irredundant. With spanDimension ≥ 0 the rows are known to span a subspace
/// W of that dimension with cone(rows) = W (phase C): once the added rows have rank dim W and −Σ p ∈ cone(them),
/// they span W positively and every later row is implied without an LP. A row whose LP fails is added (it is kept),
/// and reported unless a later LP shows it redundant or needed.
SequentialPart sequentialReduce(const Matrix& U, const std::vector<Index>& rows, Index spanDimension,
                                LpSolver& solver, double tol) {
  LpProblem lp = LpProblem::withVariables(U.cols(), -1.0, 1.0);  // min u·w s.t. (active) members w ≥ 0, box
  std::vector<Index> members;                                     // in insertion (= input) order
  std::vector<bool> active, failed;
  // 1: implied, 0: not implied, −1: failed.
  const auto implied = [&](const Vector& u, std::size_t skip) -> int {
    bool anyRow = false;
    for (std::size_t q = 0; q < members.size(); ++q) {
      const bool on = active[q] && q != skip;
      lp.rowLower(static_cast<Index>(q)) = on ? 0.0 : -kLpInfinity;
      anyRow = anyRow || on;
    }
    if (!anyRow) return u.norm() == 0.0 ? 1 : 0;  // min over the box alone is −‖u‖₁
    lp.objective = u;
    const ConeImplicationResult test = decideImplicationLp(lp, solver, {tol});
    if (test.status == ImplicationStatus::SolverFailed) return -1;
    return test.implied() ? 1 : 0;
  };

  bool spanning = false;
  SpanTracker span(U.cols());
  for (const Index e : rows) {
    if (spanning) break;  // cone(members) = W ∋ e
    const Vector u = U.row(e).transpose();
    const int verdict = implied(u, members.size());
    if (verdict == 1) continue;
    members.push_back(e);
    active.push_back(true);
    failed.push_back(verdict < 0);
    lp.addRow(u, 0.0, kLpInfinity);
    span.add(u);
    if (spanDimension >= 0 && span.rank() >= spanDimension) {
      Vector sum = Vector::Zero(U.cols());
      for (const Index q : members) sum += U.row(q).transpose();
      spanning = sum.norm() <= tolerance::kRank || implied(-sum, members.size()) == 1;
    }
  }
  for (std::size_t p = 0; p < members.size(); ++p) {
    const int verdict = implied(U.row(members[p]).transpose(), p);
    if (verdict == 1) active[p] = false;
    failed[p] = verdict < 0;  // a row whose leave-one-out LP fails stays (it is kept) and is reported
  }
  SequentialPart part;
  for (std::size_t p = 0; p < members.size(); ++p) {
    if (!active[p]) continue;
    part.kept.push_back(members[p]);
    if (failed[p]) part.failed.push_back(members[p]);
  }
  std::sort(part.kept.begin(), part.kept.end());
  std::sort(part.failed.begin(), part.failed.end());
  return part;
}

/// Phase 0: the unit rows of V without zero rows and duplicates, and the source row of each.
struct PhaseZero {
  Matrix unit;
  std::vector<std::size_t> original;
  std::size_t zeroRows = 0, duplicateRows = 0;
};

PhaseZero phaseZero(const Matrix& V, const RedundancyOptions& options, const char* caller) {
  const Index n = V.rows(), d = V.cols();
  if (d < 1) throwInvalid("{}: V ({} × {}) has no columns", caller, n, d);
  if (!V.allFinite()) throwInvalid("{}: V ({} × {}) has a non-finite entry", caller, n, d);
  PhaseZero out;
  out.unit.resize(n, d);
  for (Index i = 0; i < n; ++i) {
    const double norm = V.row(i).norm();
    if (norm < tolerance::kZeroRow) {
      ++out.zeroRows;
      continue;
    }
    out.unit.row(static_cast<Index>(out.original.size())) = V.row(i) / norm;
    out.original.push_back(static_cast<std::size_t>(i));
  }
  out.unit.conservativeResize(static_cast<Index>(out.original.size()), d);
  const std::vector<bool> duplicate = duplicateFlags(out.unit, options.implicationTolerance);
  std::vector<Index> stay;
  std::vector<std::size_t> stayOriginal;
  for (std::size_t k = 0; k < duplicate.size(); ++k) {
    if (duplicate[k]) {
      ++out.duplicateRows;
    } else {
      stay.push_back(static_cast<Index>(k));
      stayOriginal.push_back(out.original[k]);
    }
  }
  out.unit = selectRows(out.unit, stay);
  out.original = std::move(stayOriginal);
  return out;
}

}  // namespace

ConeShape coneShape(const Matrix& V, LpSolver& solver, const RedundancyOptions& options) {
  PhaseZero zero = phaseZero(V, options, "coneShape");
  const auto d = static_cast<int>(V.cols());
  ConeShape shape;
  if (zero.unit.rows() == 0) {  // no constraint at all: C = R^d
    shape.ok = true;
    shape.coneDimension = shape.linealityDimension = d;
    return shape;
  }
  CountingLpSolver counting(solver);
  const Face face = findFace(zero.unit, counting, options);
  shape.lpsSolved = counting.count();
  if (!face.ok) return shape;
  shape.ok = true;
  shape.coneDimension = static_cast<int>(face.hullDimension);
  shape.linealityDimension = static_cast<int>(face.hullDimension - face.coordinates);
  for (const Index e : face.equality) shape.equalities.push_back(zero.original[static_cast<std::size_t>(e)]);
  std::sort(shape.equalities.begin(), shape.equalities.end());
  return shape;
}

RedundancyResult removeRedundantRows(const Matrix& V, LpSolver& solver, const RedundancyOptions& options) {
  const Index d = V.cols();
  PhaseZero zero = phaseZero(V, options, "removeRedundantRows");
  RedundancyResult result;
  result.inputRows = static_cast<std::size_t>(V.rows());
  result.zeroRows = zero.zeroRows;
  result.duplicateRows = zero.duplicateRows;
  Matrix unit = std::move(zero.unit);
  std::vector<std::size_t> original = std::move(zero.original);

  const auto finish = [&](std::vector<std::size_t> kept, std::vector<std::size_t> failed, std::size_t lps) {
    std::sort(kept.begin(), kept.end());
    std::sort(failed.begin(), failed.end());
    result.kept = std::move(kept);
    result.keptBecauseLpFailed = std::move(failed);
    result.keptRows = result.kept.size();
    result.removedRows = result.inputRows - result.keptRows;
    result.lpsSolved = lps;
    return result;
  };

  if (unit.rows() == 0) {  // no constraint at all: C = R^d
    result.coneDimension = static_cast<int>(d);
    result.linealityDimension = static_cast<int>(d);
    return finish({}, {}, 0);
  }

  CountingLpSolver counting(solver);
  const Face face = findFace(unit, counting, options);
  std::vector<std::size_t> kept, failed;
  if (!face.ok) {  // no relative-interior point: the plain sequential method on all rows
    std::vector<Index> all(static_cast<std::size_t>(unit.rows()));
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<Index>(k);
    const SequentialPart part = sequentialReduce(unit, all, -1, counting, options.implicationTolerance);
    for (const Index e : part.kept) kept.push_back(original[static_cast<std::size_t>(e)]);
    for (const Index e : part.failed) failed.push_back(original[static_cast<std::size_t>(e)]);
    return finish(std::move(kept), std::move(failed), counting.count());
  }

  result.equalityRows = face.equality.size();
  for (const Index e : face.equality) result.equalities.push_back(original[static_cast<std::size_t>(e)]);
  std::sort(result.equalities.begin(), result.equalities.end());
  result.coneDimension = static_cast<int>(face.hullDimension);
  result.linealityDimension = static_cast<int>(face.hullDimension - face.coordinates);

  const auto mapTo = [&](const std::vector<Index>& local, const std::vector<Index>& rows,
                         std::vector<std::size_t>& out) {
    for (const Index k : local) out.push_back(original[static_cast<std::size_t>(rows[static_cast<std::size_t>(k)])]);
  };

  if (!face.inequality.empty()) {
    FacetSearch search(face.rows, face.interior, face.projected, counting, options);
    search.run();
    mapTo(search.facets(), face.inequality, kept);
    mapTo(search.failed(), face.inequality, failed);
    result.rayDecisions = search.rayDecisions();
  }
  kept.insert(kept.end(), failed.begin(), failed.end());  // phase B keeps its failed rows apart from the facets
  if (!face.equality.empty()) {
    const Index spanDimension = d - face.hullDimension;
    const SequentialPart part = sequentialReduce(unit, face.equality, spanDimension, counting,
                                                 options.implicationTolerance);
    for (const Index e : part.kept) kept.push_back(original[static_cast<std::size_t>(e)]);
    for (const Index e : part.failed) failed.push_back(original[static_cast<std::size_t>(e)]);
  }
  return finish(std::move(kept), std::move(failed), counting.count());
}

}  // namespace hscot
