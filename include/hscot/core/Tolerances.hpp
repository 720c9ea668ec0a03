#pragma once
// Every numerical tolerance of the library, named once. Algorithms take these as defaults of their options;
// nothing else in the code base writes a bare 1e-8.

namespace hscot::tolerance {

/// |Σ_s' T(s'|s,a) − 1| and |Σ_s start(s) − 1| allowed when an Mdp is validated.
inline constexpr double kProbabilitySum = 1e-9;

/// ε of value iteration: it stops when ‖V_{k+1} − V_k‖∞ ≤ ε(1−γ)/γ, which guarantees ‖V_{k+1} − V*‖∞ ≤ ε.
inline constexpr double kValueIteration = 1e-10;

/// An action a is optimal at s when Q(s,a) ≥ max_b Q(s,b) − kOptimalActionTie (absolute; Q is O(1/(1−γ))).
inline constexpr double kOptimalActionTie = 1e-8;

/// A constraint row v with ‖v‖₂ below this is treated as zero (it constrains nothing) and dropped.
inline constexpr double kZeroRow = 1e-12;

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

/// Target margin τ of the soft-margin fallback: maximise t − Σ ξ_i with v̂_i·w ≥ t − ξ_i, t ≥ τ, ‖w‖₁ ≤ 1
/// (learning/MaxMarginLearner.hpp). Rows with margin below τ pay the hinge τ − v̂·w.
inline constexpr double kSoftMarginTarget = 1e-3;

/// The max-margin learner's optimal face is {w : every margin ≥ t* − kOptimalFaceSlack}: a little wider than the
/// optimum, so that the rounding in t* cannot make it empty, and narrow enough that a unique optimum moves by about
/// this much (when the face is empty to the backend, ŵ stays the backend's optimum).
inline constexpr double kOptimalFaceSlack = 1e-9;

/// Per-state regret V*(s) − V^π(s) in [−kRegretNegative, 0) is rounding (V* from value iteration is within
/// kValueIteration of the optimum) and is clamped to 0; anything more negative means the solution passed in does
/// not belong to the MDP and reward (the evaluation rejects it).
inline constexpr double kRegretNegative = 1e-7;

/// Worst-case tie evaluation switches an action only when it lowers Q^π(s,·) by more than this (policy iteration for
/// the minimising player; exact evaluation rounds at ~1e-13·|V|).
inline constexpr double kPolicyImprovement = 1e-10;

// --- reward-ambiguity analysis (analysis/) ---

/// An arc of the unit circle (or of a great circle) shorter than this (radians) has measure zero: exact cone volumes
/// treat it as empty, and a row whose arc is this short is not a facet.
inline constexpr double kVolumeArc = 1e-12;

/// Two unit rows with a·b ≤ −1 + kAntiparallelRows are an equality pair (a and −a): the cone lies in a hyperplane.
inline constexpr double kAntiparallelRows = 1e-12;

/// A hit-and-run chord shorter than this is a step that could not move (the walk counts it as stuck).
inline constexpr double kHitAndRunChord = 1e-14;

}  // namespace hscot::tolerance
