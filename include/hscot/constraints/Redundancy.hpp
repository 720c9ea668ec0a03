#pragma once
// Redundancy removal for homogeneous cones C = { w ∈ R^d : V w ≥ 0 }   (V: n × d, row i = v_i, any length).
//
// removeRedundantRows returns indices K (ascending, into V) such that
//   (a) C(V_K) = C(V): every removed row is implied by the kept rows (up to tolerance::kConeImplication on the
//       box-truncated cone; see ConeImplication.hpp), and
//   (b) V_K is irredundant: no kept row is implied by the other kept rows,
// in every case: full-dimensional or not, pointed or with a lineality space, with duplicate and parallel rows, with
// equality pairs (v and −v: both are kept, together they are the equality v·w = 0), and when the only solution is
// w = 0. For a full-dimensional cone K is one row per facet (the first of parallel rows). For a lower-dimensional
// cone, K = (one row per facet of C inside its linear hull) ∪ (an irredundant subset of the implicit-equality rows
// whose non-negative combinations span the equalities). The method and its maths are written above the code in
// src/constraints/Redundancy.cpp: Clarkson's output-sensitive algorithm (LPs only against the current irredundant
// set, ray shooting from a relative-interior point), with cheap prefilters (deduplication; in low dimension an
// extreme-ray description of the current cone, whose every decision is verified by an explicit certificate).
//
// A row is never dropped because a solver failed: a row whose LP fails is kept, counted and reported in
// keptBecauseLpFailed (then (b) is not guaranteed for the kept set; (a) still is). If the first LPs (finding the
// cone's implicit equalities and a relative-interior point) fail, a plain sequential method (one LP per row, no
// interior point needed) is used instead; the dimensions and equalities are then reported as unknown (−1, empty).
//
// Deterministic: the same V gives the same result (rows are visited in input order; ties go to the lower index).

#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstddef>
#include <vector>

namespace hscot {

struct RedundancyOptions {
  /// A row is implied when min { v̂·w : kept rows ≥ 0, −1 ≤ w ≤ 1 } ≥ −implicationTolerance (v̂ = v/‖v‖₂).
  double implicationTolerance = tolerance::kConeImplication;
  /// Largest margin at or below which the cone is treated as having an empty interior (see Tolerances.hpp).
  double interiorTolerance = tolerance::kConeInterior;
  /// Use the extreme rays of the current cone (in higher dimension: non-negative combinations of the kept rows) to
  /// decide most rows without an LP (verified; only affects speed).
  bool useExtremeRays = true;
  /// The extreme-ray prefilter switches itself off (falling back to LPs) when the current cone has more rays.
  std::size_t maxExtremeRays = 20000;
  /// Above this dimension (of the cone's pointed part) the extreme rays are not kept (in d ≥ 10 they number tens of
  /// thousands after a few dozen facets and their updates cost more than the LPs they save); a row is then first
  /// tried with a non-negative combination of the kept rows (NNLS, verified), and the LP decides the rest.
  Eigen::Index maxExtremeRayDimension = 8;
};

struct RedundancyResult {
  std::vector<std::size_t> kept;                 ///< ascending row indices into V: the irredundant description
  std::vector<std::size_t> keptBecauseLpFailed;  ///< ascending, ⊆ kept: rows kept only because an LP failed
  /// Ascending: the non-zero, non-duplicate rows that are implicit equalities (v·w = 0 on all of C), kept or not.
  std::vector<std::size_t> equalities;

  std::size_t inputRows = 0;      ///< n
  std::size_t keptRows = 0;       ///< kept.size()
  std::size_t removedRows = 0;    ///< n − keptRows (zero rows, duplicates and implied rows)
  std::size_t zeroRows = 0;       ///< removed because ‖v‖₂ < tolerance::kZeroRow (they constrain nothing)
  std::size_t duplicateRows = 0;  ///< removed because an earlier row has the same direction
  std::size_t equalityRows = 0;   ///< equalities.size()
  std::size_t lpsSolved = 0;      ///< LPs handed to the solver
  std::size_t rayDecisions = 0;   ///< rows decided by the extreme-ray prefilter without an LP
  int coneDimension = -1;         ///< dimension of the linear hull of C (−1 when an LP failure left it unknown)
  int linealityDimension = -1;    ///< dimension of the largest linear subspace inside C (−1 when unknown)

  /// True when no row was kept merely because an LP failed, so (a) and (b) both hold.
  [[nodiscard]] bool complete() const { return keptBecauseLpFailed.empty(); }
};

/// The shape of C = { w : V w ≥ 0 } without removing any row: phases 0 and A only (unit rows, duplicates, the
/// implicit equalities and the linear hull). Dimensions are −1 and ok = false when an LP failed.
struct ConeShape {
  bool ok = false;
  int coneDimension = -1;       ///< dim of the linear hull of C = d − rank(implicit-equality rows)
  int linealityDimension = -1;  ///< dim of the largest linear subspace in C = d − rank(V)
  std::vector<std::size_t> equalities;  ///< ascending rows of V that hold with equality on all of C
  std::size_t lpsSolved = 0;
};
[[nodiscard]] ConeShape coneShape(const Matrix& V, LpSolver& solver, const RedundancyOptions& options = {});

/// Removes redundant rows of V (see the header comment). Throws std::invalid_argument when V has no columns or a
/// non-finite entry. An empty V gives an empty result.
[[nodiscard]] RedundancyResult removeRedundantRows(const Matrix& V, LpSolver& solver,
                                                   const RedundancyOptions& options = {});

}  // namespace hscot
