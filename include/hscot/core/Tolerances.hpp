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

/// Relative residual at which iterative linear solves (policy evaluation on large MDPs) stop.
inline constexpr double kIterativeSolve = 1e-12;

}  // namespace hscot::tolerance
