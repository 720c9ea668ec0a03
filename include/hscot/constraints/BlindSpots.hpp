#pragma once
// Blind spots of a constraint set: the directions of the reward that a set of rows V (n × d, row v_i meaning
// w·v_i ≥ 0) cannot see, for any set: a modality's candidates in one environment, a U_k, U, a teaching set
// (docs/analysis.md "Blind spots").
//
// C = { w : V w ≥ 0 } is the set of rewards consistent with the rows.
//   lineality space  L = { u : v_i·u = 0 ∀i } = null(V): directions the rows ignore entirely; w ± t·u is feasible
//                    whenever w is, for every t. dim L = d − rank V (singular values above tolerance::kRank·σ_max).
//                    These are the set's blind directions: no amount of such feedback can tell w from w + t·u.
//   cone dimension   dim C = d − rank(V_E), E the implicit equalities (constraints/Redundancy.hpp coneShape).
//                    w* is pinned up to scale iff C is the ray of w*: dim C = 1, dim L = 0 and w* ∈ C (only
//                    equality rows pin; finitely many strict inequalities leave a cone of dimension d around w*,
//                    whose width the ambiguity below measures).
//   constant shift   whether 1 ∈ L, so that w and w + t·1 are indistinguishable: true for every E-stop row with
//                    one-hot features under the paper's halt-and-stay rule (docs/feedback.md "What E-stops cannot
//                    see").
//
// Ambiguity around w* (given a unit w* ∈ C). On the slice S = { w ∈ C : ŵ*·w = 1, ‖w − ŵ*‖∞ ≤ 1 } every point is
// w = ŵ* + u with u ⊥ ŵ*, at the angle atan ‖u‖₂ from w*. For each vector ±b_j of an orthonormal basis of w*^⊥
// (2(d − 1) LPs):   maximise ±b_j·w   s.t.  v̂_i·w ≥ 0 ∀i,  ŵ*·w = 1,  ŵ* − 1 ≤ w ≤ ŵ* + 1.
// The optima that move (‖u‖₂ > kAmbiguityMove) are the extreme consistent rewards a learner could return; the one
// with the largest angle is the direction of largest ambiguity. The cube caps the angle (at most atan √(d − 1)): an
// extreme on the cube's boundary (`capped`) means the cone reaches at least that far (along a lineality direction,
// arbitrarily far). With w* pinned
// every optimum is ŵ* itself. When w* violates a row (a noisy teacher, or the wrong w*) the slice is empty and no
// ambiguity is reported (truthFeasible = false).

#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace hscot {

/// An extreme consistent reward on the slice (see the header comment).
struct AmbiguousReward {
  Vector weights;       ///< w = ŵ* + u, ŵ*·w = 1
  Vector direction;     ///< u/‖u‖₂ (⊥ w*)
  double angleDegrees;  ///< atan ‖u‖₂ in degrees: the angle between w and w*
  bool capped;          ///< on the boundary of the cube ‖u‖∞ ≤ 1: the cone reaches further
};

struct BlindSpots {
  int dimension = 0;             ///< d
  std::size_t rows = 0;          ///< non-zero rows considered
  bool complete = true;          ///< no LP failed (else the dimensions are −1 and the ambiguity is a lower bound)
  int coneDimension = -1;        ///< dim C
  int linealityDimension = -1;   ///< dim L: the blind directions
  Matrix lineality;              ///< d × dim L, orthonormal columns
  bool onlyZero = false;         ///< C = {0}: the rows contradict each other
  /// 1 = (1, …, 1) ∈ L: adding c·1 to w changes no row. That shifts every reward by c when every state has exactly
  /// one feature equal to 1 (one-hot features); with a bias feature the constant shift is that coordinate's e_j.
  bool constantShiftInvisible = false;
  // Relative to w* (when given):
  bool truthKnown = false;
  bool truthFeasible = false;   ///< min_i v̂_i·ŵ* ≥ −tolerance::kConeImplication
  bool pinned = false;          ///< truthFeasible, dim C = 1 and dim L = 0
  std::vector<AmbiguousReward> extremes;  ///< distinct moving optima, in LP order
  int largest = -1;             ///< index into extremes of the largest angle, −1 when none moves
};

/// Blind spots of the rows of V (n × d; n = 0 is allowed: nothing is seen). `trueReward` (d entries, not zero):
/// also whether it is consistent and pinned, and with `ambiguity` the extreme consistent rewards around it (the
/// 2(d − 1) slice LPs). Throws std::invalid_argument for no columns, a non-finite entry or a w* of the wrong size.
[[nodiscard]] BlindSpots findBlindSpots(const Matrix& V, LpSolver& solver, const Vector* trueReward = nullptr,
                                        bool ambiguity = true);

/// The lineality direction in its canonical form (‖·‖₁ = 1, first clear entry positive) when dim L = 1.
[[nodiscard]] std::optional<Vector> singleBlindDirection(const BlindSpots& spots);

}  // namespace hscot
