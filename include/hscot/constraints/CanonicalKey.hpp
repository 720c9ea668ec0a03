#pragma once
// CanonicalKey: an exact, hashable identity for the direction of a constraint row, used to deduplicate rows.
//
// For a row v ≠ 0 let u = v / ‖v‖₂. The key is the integer vector
//
//     key(v)_k = round(u_k · 2^kCanonicalKeyBits)            (kCanonicalKeyBits = 30, stored as int64)
//
// i.e. every component of the unit direction on a grid of step 2^-30 ≈ 9.3e-10.
//
// Why this grid. Rows of the same constraint reached along different trajectories differ only by floating-point
// noise: sums of discounted feature counts in a different order, then a normalisation, move a unit component by a few
// ulps — around 1e-15, at most ~1e-12 after long sums. Such rows must collide. Genuinely different constraints
// differ by a whole discounted feature term somewhere (γ^t for a step t of a trajectory; 0.99^1000 ≈ 4e-5), far above
// 1e-9. The 2^-30 step sits between the two with orders of magnitude of room on each side, and |key_k| ≤ 2^30 fits
// easily in 64 bits.
//
// Sign. The key is not made sign-invariant: v and −v are different constraints (together they are the equality
// v·w = 0, and one alone is half of it), so key(−v) = −key(v) ≠ key(v). The reference implementation flipped every
// direction to a positive leading component, identifying v with −v (docs/reference-behaviour.md §12.8); this does not,
// except when asked to (KeySign::MergeOpposite, the config key constraints.merge_opposite_rows: a defect kept only
// to reproduce the authors' runs, where deduplication then keeps the first of v and −v and so drops an equality).
//
// Limits. Rounding is a partition of the line, so two rows that differ by noise can still straddle a grid boundary
// (u_k within noise of (j + ½)·2^-30) and get different keys. That costs only a redundant row that deduplication
// did not catch: redundancy removal (Redundancy.hpp), which follows, sees both and drops one. It never costs
// correctness, because rows with equal keys differ by less than 2^-30 per component and nothing is lost by keeping
// both. Conversely two rows with equal keys are within √d · 2^-30 of each other in direction; callers that need an
// exact guarantee (removeRedundantRows) also check the rows' difference before dropping one.

#include "hscot/constraints/ConstraintSet.hpp"
#include "hscot/core/Types.hpp"

#include <compare>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hscot {

/// Bits of the quantisation grid: a unit component u_k becomes round(u_k · 2^kCanonicalKeyBits).
inline constexpr int kCanonicalKeyBits = 30;

struct CanonicalKey {
  std::vector<std::int64_t> components;  ///< round(u_k · 2^30), u = v / ‖v‖₂

  bool operator==(const CanonicalKey&) const = default;
  auto operator<=>(const CanonicalKey&) const = default;
};

struct CanonicalKeyHash {
  [[nodiscard]] std::size_t operator()(const CanonicalKey& key) const noexcept;
};

/// Whether v and −v have different keys (Signed, the default) or one (MergeOpposite: the key is negated when its
/// first non-zero component is negative; the authors' key, reproduction only).
enum class KeySign { Signed, MergeOpposite };

/// The key of v. Throws std::invalid_argument when v has a non-finite entry or ‖v‖₂ < tolerance::kZeroRow (a zero
/// row has no direction).
[[nodiscard]] CanonicalKey canonicalKey(const Eigen::Ref<const Vector>& v, KeySign sign = KeySign::Signed);

/// Indices of the first row of each key, in input order (ascending): the rows that survive deduplication.
[[nodiscard]] std::vector<std::size_t> deduplicate(const ConstraintSet& constraints, KeySign sign = KeySign::Signed);

/// The same for the rows of a matrix (rows need not be unit; a zero or non-finite row throws).
[[nodiscard]] std::vector<std::size_t> deduplicateRows(const Matrix& rows, KeySign sign = KeySign::Signed);

}  // namespace hscot
