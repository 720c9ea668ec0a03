#pragma once
// Internal to src/learning: the centre of the max-margin optimal face, found in the face's own coordinates.
//
// The face. With t* the optimum of  max { t : v̂_i·w ≥ t (i ∈ I), v̂_e·w = 0 (e ∈ E), ‖w‖₁ ≤ 1 }  and t* > 0,
//     O = { w : v̂_i·w ≥ t* (i ∈ I),  v̂_e·w = 0 (e ∈ E),  ‖w‖₁ ≤ 1 }.
// Every w ∈ O has ‖w‖₁ = 1 (else w/‖w‖₁ would have a margin above t*), so O lies in one face of the cross-polytope
// and the split w = p − q, p, q ≥ 0, Σ(p + q) ≤ 1 is unique on it (p = w⁺, q = w⁻): the lifted polytope
//     P = { x = (p, q) ∈ R^{2d} : g_r·x ≥ h_r (r ∈ R),  [v̂_e, −v̂_e]·x = 0 (e ∈ E) },
//     R = the margin rows [v̂_i, −v̂_i]·x ≥ t*, the signs x_k ≥ 0 and the ball −1·x ≥ −1,
// maps onto O by the linear map x ↦ p − q, one to one. t* is found again, to the LPs' relative accuracy, as 1/m*
// with m* = min { Σ x : [v̂_i, −v̂_i]·x ≥ 1 (i ∈ I), E rows, x ≥ 0 } (the same LP in the scale w/t*), and the margin
// rows are written in units of t*,
// [v̂_i, −v̂_i]·x / t* ≥ 1 − s (s = tolerance::kOptimalFaceSlack, relative), so that the rounding in t* cannot make
// P empty and the LPs' absolute tolerance is a relative one: with t* = 2e-4, an absolute 1e-9 below t* lets
// ‖w‖₁ shrink by 5e-6, and p_j, q_j > 0 together then look like room on the face.
//
// 1. Its affine hull. A row r of R is tight on the face (g_r·x = h_r on all of P, up to s) when its slack
//    g_r·x − h_r cannot exceed tolerance::kFaceTight anywhere on P. Rounds of one LP find them:
//        maximise Σ_{r ∈ C} ξ_r   s.t. g_r·x − h_r ≥ ξ_r, 0 ≤ ξ_r ≤ 1 (r ∈ C),  g_r·x ≥ h_r (r ∉ C),  E rows;
//    C starts as R; rows with ξ_r > kFaceTight can be slack and leave C; when none leaves, every row left in C is
//    tight (a row that could be slack would give a positive objective). Each round removes a row, or ends. With ξ
//    up to 1 a round's optimum is a vertex, which after the first round often frees one row only (a face of
//    dimension k took about k rounds), so after it cheaper evidence shrinks C (OptimalFace.cpp, findTightRows):
//    rows slack by more than kFaceTight at points of P (the 1/t* LP's optimum, and warm-started LPs like the
//    rounds' but smaller, with ξ capped just above kFaceTight, which free many rows at once) leave C, and rows whose
//    slack the 1/t* LP's duals bound by kFaceTight/2 on all of P stay. The rounds then go on from that C, each from
//    a fresh load, and the last one's point is x₀'s start, so that the face depends on the tight rows only.
//    H = { x : g_r·x = h_r (r tight, with h at t* itself), E rows } = x₀ + span N (N: an orthonormal basis of the
//    null space of the tight rows, constraints/ConeGeometry.hpp splitSpace), and P is full-dimensional in H.
// 2. The centre, in H's coordinates x = x₀ + N z. For j = 1..d in turn: c_j = the midpoint of [min w_j, max w_j]
//    over the current slice (the LPs see only the rows that are not tight: everything else holds on H exactly);
//    the new origin is the midpoint of the two optimal points (it has w_j = c_j, and lies in P by convexity); the
//    slice w_j = c_j becomes the new coordinates (N ← N·null(m_j), m_j the row w_j in z). A w_j that is constant
//    on the slice (‖m_j‖ ≤ kRank) is already fixed. When no coordinate is left, x₀ is the centre.
//    c is the lexicographic centre of O: every c_j is a unique number (the ends of a coordinate's range over a
//    set that does not depend on the LP's vertex), so c is the same whatever optimal vertex a backend returns.
//    No slice is a thin slab of width s (the directions in which O is thin are equalities of H), which is where
//    fixing coordinates inside the slab {margin ≥ t* − s} used to fail.

#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace hscot::detail {

struct FaceCentre {
  std::optional<Vector> centre;  ///< w = p − q of the centre; nullopt when an LP of the search was not optimal
  int dimension = -1;            ///< dim O (0: the optimum is unique), −1 when not found
};

/// How step 1 starts its rounds: from the C that the cheaper evidence leaves (`Shortcuts`, what the learner uses), or
/// from C = R (`RoundsOnly`, the straightforward search; tests check that both give the same face).
enum class TightRowSearch { Shortcuts, RoundsOnly };

/// The centre of O for unit rows `unit` (n × d), rows with inequality[i] ≠ 0 in I and the others in E, when t* > 0.
[[nodiscard]] FaceCentre optimalFaceCentre(const Matrix& unit, const std::vector<char>& inequality, LpSolver& solve,
                                           TightRowSearch search = TightRowSearch::Shortcuts);

}  // namespace hscot::detail
