#pragma once
// Internal to src/learning: a unique max-margin optimum, recomputed from the rows active at it.
//
// When the margin LP's duals certify that its optimum is unique (lp/UniqueOptimum.hpp), the centre of the optimal
// face is that point, w*. The backend's vertex carries its tolerance (entries of 1e-12 where w* has zeros,
// ‖w‖₁ = 1 + 2e-12), so w* is solved again from what holds with equality there: with S = {j : |w_j| > kActive},
// σ_j = sign w_j and A = {i ∈ I : v̂_i·w − t ≤ kActive} the active margin rows,
//     v̂_{i,S}·w_S − t = 0 (i ∈ A),   v̂_{e,S}·w_S = 0 (e ∈ E),   Σ_{j ∈ S} σ_j w_j = 1,   w_j = 0 (j ∉ S),
// |S| + 1 unknowns (w_S, t). The optimum being a vertex, these rows determine it: the least-squares solution (a
// column-pivoting QR) is w* to rounding. It is kept only when the system has full column rank, its residual is
// rounding, and every row still holds at the new point (the inactive margins above t, the signs σ unchanged);
// otherwise the backend's vertex stays.

#include "hscot/core/Types.hpp"

#include <vector>

namespace hscot::detail {

/// The unique optimum (w, t) of the margin LP for unit rows `unit` (inequality[i] ≠ 0: a margin row, else an
/// equality), recomputed from the backend's vertex `w` with margin `t`; `w` itself when it cannot be (header).
[[nodiscard]] Vector polishedUniqueVertex(const Matrix& unit, const std::vector<char>& inequality, const Vector& w,
                                          double t);

}  // namespace hscot::detail
