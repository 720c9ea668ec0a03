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

}  // namespace hscot::tolerance
