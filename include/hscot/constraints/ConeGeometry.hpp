#pragma once
// Cone geometry shared by redundancy removal (constraints/Redundancy), the learner (learning/MaxMarginLearner) and
// the analyses: unit rows, the row space and null space of a set of rows, and Gordan's certificate of implicit
// equalities. Every threshold is a named tolerance of core/Tolerances.hpp.
//
// A cone is C = { w ∈ R^d : v_i·w ≥ 0 }. Only the rows' directions matter, so the algorithms work on unit rows
// v̂_i = v_i/‖v_i‖₂; a row with ‖v_i‖₂ < tolerance::kZeroRow has no direction, constrains nothing and is dropped.

#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <vector>

namespace hscot {

/// The rows of `top` above those of `bottom` (as many columns as the wider; an empty side may have none).
[[nodiscard]] Matrix stackRows(const Matrix& top, const Matrix& bottom);

/// Whether a row is too short to have a direction: ‖v‖₂ < tolerance::kZeroRow.
[[nodiscard]] bool isZeroRow(const Eigen::Ref<const Vector>& v);

/// v / ‖v‖₂ for a row that is not zero. When ‖v‖₂ overflows a double (entries from about 1e154 up), v is divided by
/// max_j |v_j| first, so the direction is still exact; otherwise the plain quotient (the same bits as always).
[[nodiscard]] Vector unitDirection(const Eigen::Ref<const Vector>& v);

/// The non-zero rows of V (n × d) scaled to unit length (unitDirection), and which rows they were.
struct UnitRows {
  Matrix rows;                      ///< k × d, ‖row‖₂ = 1
  std::vector<Eigen::Index> kept;   ///< ascending: the source row of each unit row
};
[[nodiscard]] UnitRows unitRows(const Matrix& V);

/// Orthonormal bases (columns) of the row space and the null space of A (k × m), split at the numerical rank:
/// the singular values σ_i > tolerance::kRank · σ_max count (none when σ_max = 0). With no rows the null space is
/// all of R^m (the identity).
struct SpaceSplit {
  Eigen::Index rank = 0;
  Matrix rowSpace;   ///< m × rank
  Matrix nullSpace;  ///< m × (m − rank); its last column is V's last right singular vector
};
[[nodiscard]] SpaceSplit splitSpace(const Matrix& A, Eigen::Index m);

/// A null-space direction in a canonical form: the last column of `nullSpace`, scaled to ‖·‖₁ = 1, with the sign
/// that makes its first entry larger than kRank (relative to its largest) positive. `nullSpace` must have a column.
[[nodiscard]] Vector canonicalNullVector(const Matrix& nullSpace);

/// Gordan's alternative for unit rows U (n × d) split into inequality rows I (inequality[i] ≠ 0) and equality rows E:
///   y_i ≥ 0 (i ∈ I), z_e free (e ∈ E),   Σ_I y_i v̂_i + Σ_E z_e v̂_e = 0,   Σ_I y_i = 1.
/// It is feasible iff the cone { w : v̂_i·w ≥ 0 (I), v̂_e·w = 0 (E) } lies in a hyperplane of some v̂_i, i ∈ I:
/// every i with y_i > tolerance::kEqualitySupport is then an implicit equality (0 = Σ y_i v̂_i·w, every term ≥ 0 on
/// the cone). One LP: variables are the rows in index order; d equality rows, then the normalising row.
struct GordanCertificate {
  LpStatus status = LpStatus::Failed;
  Vector multipliers;                ///< (y, z) by row when Optimal
  std::vector<Eigen::Index> support;  ///< ascending: inequality rows with y_i > kEqualitySupport
};
[[nodiscard]] GordanCertificate gordanCertificate(const Matrix& U, const std::vector<char>& inequality,
                                                  LpSolver& solver);

}  // namespace hscot
