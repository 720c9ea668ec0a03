#pragma once
// Every numerical tolerance of the library, named once. Algorithms take these as defaults of their options;
// nothing else in the code base writes a bare 1e-8.

namespace hscot::tolerance {

/// |Σ_s' T(s'|s,a) − 1| and |Σ_s start(s) − 1| allowed when an Mdp is validated.
inline constexpr double kProbabilitySum = 1e-9;

// --- Values, ties and rows: relative to the scale of what they compare ---
// Rewards and features come in any unit (a user's MDP may have φ ~ 1e−6 or w ~ 1e6), so no cut on a value or on a
// feature sum is absolute. Values are compared against the value scale of the reward,
//     ρ(w) = max_s |w·φ(s)| / (1 − γ)   (mdp/ValueIteration.hpp valueScale: |V^π(s)|, |Q^π(s,a)| ≤ ρ for every π),
// and a row formed as a difference v = a − b of two feature sums against max(‖a‖₂, ‖b‖₂). Scaling φ or w by c > 0
// then scales every cut by c, and the decisions (ties, rows kept) do not change
// (tests/run/ScaleInvarianceTest.cpp). The paper's GridWorld has ρ(w*) = 96.4 at seed 1338, so the relative values below equal the
// absolute ones the library used before to within a factor of 1.1 there.

/// ε of value iteration, relative to ρ(w): it stops when ‖V_{k+1} − V_k‖∞ ≤ ε·ρ·(1−γ)/γ, which guarantees
/// ‖V_{k+1} − V*‖∞ ≤ ε·ρ. Rounding in one sweep is a few ulp of ρ (2.2e-16·ρ each), so the residual can always
/// reach the threshold for γ ≤ 0.999 (1e-15·ρ there).
inline constexpr double kValueIteration = 1e-12;

/// An action a is optimal at s when Q(s,a) ≥ max_b Q(s,b) − kOptimalActionTie·ρ(w): the values of value iteration
/// are within kValueIteration·ρ of Q*, so two actions whose Q* are equal land within 2·kValueIteration·ρ of each
/// other; the cut is 50 times that, and far below any difference a reward means (a tie-broken action costs at most
/// kOptimalActionTie·ρ/(1 − γ) per state).
inline constexpr double kOptimalActionTie = 1e-10;

/// A row formed as a difference v = a − b of two discounted feature sums (ψ(s,a) − ψ(s,b), Φ(τ+) − Φ(τ−),
/// Φ(ξ_corr) − Φ(ξ_R), Φ(halted) − Φ(ξ_R)) is rounding noise, not a direction, when
///     ‖v‖₂ ≤ kCancellation · max(‖a‖₂, ‖b‖₂),
/// and is dropped where it is formed (core/Cancellation.hpp). ψ comes from an LU solve of (I − γP_π)ψ = PΦ, whose
/// relative error is about κ·ε_mach with κ ≤ (1 + γ)/(1 − γ) (≤ 2e3 for γ ≤ 0.999: 4.4e-13); a sum of L ≤ 1e4
/// discounted terms rounds at ≤ L·ε_mach (2.2e-12). Noise therefore stays below 1e-10 relative, while two feature sums
/// that really differ, differ by at least γ^L·min|φ_j − φ'_j| (γ = 0.99, L = 150: 0.2 of a feature). The paper's
/// reference GridWorld cell has tied-action rows of norm up to 1.8e-12 beside ‖ψ‖ of 95–100 (at most 1.8e-14 relative,
/// seeds 1337–1346): noise, whose largest an absolute cut of 1e-12 used to keep as constraints that w* violates.
inline constexpr double kCancellation = 1e-10;

/// A row v with ‖v‖₂ below this has no direction that can be computed and is dropped (it constrains nothing):
/// Eigen's ‖v‖₂ squares the entries, which underflow below 1e-154. Whether a row is rounding noise is decided where
/// it is formed, relative to its operands (kCancellation), not here.
inline constexpr double kZeroRow = 1e-150;

/// Relative residual at which iterative linear solves (policy evaluation on large MDPs) stop.
inline constexpr double kIterativeSolve = 1e-12;

// --- LP facade, cone implication and redundancy removal (lp/, constraints/) ---
// Constraint rows are unit vectors and cone LPs carry the box −1 ≤ w_j ≤ 1, so the quantities below are absolute.

/// Primal and dual feasibility tolerance handed to every LP backend (CLP's and GLPK's defaults are 1e-7).
inline constexpr double kLpFeasibility = 1e-9;

/// u is implied by the cone {w : V w ≥ 0} when min { u·w/‖u‖₂ : V w ≥ 0, −1 ≤ w ≤ 1 } ≥ −kConeImplication, i.e.
/// dropping the row u loosens the box-truncated cone by at most this depth.
inline constexpr double kConeImplication = 1e-9;

/// A witness w of "u is not implied" (V w ≥ 0, u·w < 0), scaled to ‖w‖∞ = 1, may violate a row v_i·w ≥ 0 by at most
/// this; an LP answer that does not scale to such a witness is re-solved from scratch (see ConeImplication.hpp).
inline constexpr double kConeWitness = 1e-8;

/// A cone whose largest margin max { t : v̂_i·w ≥ t ∀i, −1 ≤ w ≤ 1 } is at most this is treated as having an empty
/// interior (redundancy removal then looks for implicit equalities). Must exceed kConeImplication.
inline constexpr double kConeInterior = 1e-8;

/// Rank decisions on unit rows: singular values below kRank·σ_max are zero, and a unit row whose projection onto
/// the cone's linear hull is shorter than kRank lies in the span of the equality rows.
inline constexpr double kRank = 1e-9;

/// Rows whose multiplier in a Gordan certificate (y ≥ 0, Σ y = 1, Σ y_i v̂_i = 0) exceeds this are implicit
/// equalities of the cone.
inline constexpr double kEqualitySupport = 1e-9;

/// |a·r| at most this means the unit extreme ray r lies on the hyperplane of the unit row a (the double-description
/// prefilter of redundancy removal; every decision it suggests is verified, so this only affects speed).
inline constexpr double kExtremeRayZero = 1e-10;

// --- Reward learning and regret (learning/, evaluation/) ---
// Learner LPs see unit rows v̂ and the ball ‖w‖₁ ≤ 1, so every margin v̂·w lies in [−1, 1] and these are absolute.

/// The max-margin optimum t* = max { t : v̂_i·w ≥ t ∀i, ‖w‖₁ ≤ 1 } counts as positive (the rows are strictly
/// separable) when t* > kLearnerMargin; at or below it the cone of the rows is treated as having an empty interior.
inline constexpr double kLearnerMargin = 1e-8;

/// The learned ŵ violates the unit row v̂ when v̂·ŵ < −kLearnerViolation·‖ŵ‖₁ (rows ŵ satisfies with equality, e.g.
/// implicit equalities, sit at ±1e-12 after the LP and must not count).
inline constexpr double kLearnerViolation = 1e-8;

/// A vector of unit-scale quantities (an LP's w on the ball ‖w‖₁ ≤ 1, a mean of unit vectors) whose norm is below
/// this is zero: it has no direction (the LPs' own rounding is ~1e-15 here).
inline constexpr double kUnitScaleZero = 1e-12;

/// Target margin τ of the soft-margin fallback: maximise t − Σ ξ_i with v̂_i·w ≥ t − ξ_i, t ≥ τ, ‖w‖₁ ≤ 1
/// (learning/MaxMarginLearner.hpp). Rows with margin below τ pay the hinge τ − v̂·w.
inline constexpr double kSoftMarginTarget = 1e-3;

/// The max-margin learner's optimal face is searched as {w : every margin ≥ (1 − kOptimalFaceSlack)·t*, ‖w‖₁ ≤ 1}
/// (learning/OptimalFace.hpp): a little wider than the optimum, relative to t*, so that the rounding in t* cannot
/// make it empty; ten times the LPs' tolerance, so that the slab this leaves around a face that is a point is
/// seldom one that the backend calls infeasible (where CLP still does, in a few of the identifiability sweep's
/// learner runs, the search is repeated with a slab ten times wider: learning/OptimalFace.cpp).
inline constexpr double kOptimalFaceSlack = 1e-8;

/// A row of the max-margin optimal face (a margin row in units of t*, a sign of w = p − q, the ball;
/// learning/OptimalFace.hpp) is tight when its slack cannot exceed this anywhere on the face. Tight rows become
/// equalities of the face's affine hull, so the search never slices a slab as thin as kOptimalFaceSlack; a face
/// thinner than this in some direction is centred as if it were flat there (ŵ moves by at most about this much).
inline constexpr double kFaceTight = 1e-6;

/// The max-margin LP's optimum is certified unique (lp/UniqueOptimum.hpp) when 2d + 1 of its constraints are active
/// with a multiplier above max(kUniqueOptimumMultiplier·t*, kUniqueOptimumFloor); a constraint is active within
/// kUniqueOptimumActive. The floor is a hundred times the backends' dual tolerance (kLpFeasibility), so a multiplier
/// above it is not rounding of a zero one; its relative part keeps the certificate meaningful when t* is large.
inline constexpr double kUniqueOptimumMultiplier = 1e-6;
inline constexpr double kUniqueOptimumFloor = 1e-7;
inline constexpr double kUniqueOptimumActive = 1e-8;

/// Per-state regret V*(s) − V^π(s) in [−kRegretNegative·ρ(w*), 0) is rounding (V* from value iteration is within
/// kValueIteration·ρ of the optimum) and is clamped to 0; anything more negative means the solution passed in does
/// not belong to the MDP and reward (the evaluation rejects it).
inline constexpr double kRegretNegative = 1e-9;

/// Worst-case tie evaluation switches an action only when it lowers Q^π(s,·) by more than kPolicyImprovement·ρ(w*)
/// (policy iteration for the minimising player; exact evaluation rounds at ~1e-15·ρ).
inline constexpr double kPolicyImprovement = 1e-12;

// --- reward-ambiguity analysis (analysis/) ---

/// An arc of the unit circle (or of a great circle) shorter than this (radians) has measure zero: exact cone volumes
/// treat it as empty, and a row whose arc is this short is not a facet.
inline constexpr double kVolumeArc = 1e-12;

/// Two unit rows with a·b ≤ −1 + kAntiparallelRows are an equality pair (a and −a): the cone lies in a hyperplane.
inline constexpr double kAntiparallelRows = 1e-12;

/// A hit-and-run chord shorter than this is a step that could not move (the walk counts it as stuck).
inline constexpr double kHitAndRunChord = 1e-14;

}  // namespace hscot::tolerance
