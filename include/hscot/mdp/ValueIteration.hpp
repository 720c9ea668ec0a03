#pragma once
// Value iteration for the entering-reward convention (mdp/Mdp.hpp):
//   Q_k(s,a)  = Σ_s' T(s'|s,a) (w·φ(s') + γ V_k(s'))      for non-terminal s;  Q(t,·) = 0, V(t) = 0
//   V_{k+1}(s) = max_a Q_k(s,a)
// Synchronous (Jacobi) sweeps from V_0 = 0 (or a given V_0), stopped at the first k with ‖V_{k+1} − V_k‖∞ ≤
// ε·ρ·(1−γ)/γ, which bounds ‖V_{k+1} − V*‖∞ ≤ γ/(1−γ)·‖V_{k+1} − V_k‖∞ ≤ ε·ρ whatever V_0 was (the Bellman operator
// is a γ-contraction). The returned Q is formed from the returned V.
//
// Both tolerances are relative to the value scale of the reward (core/Tolerances.hpp),
//   ρ(w) = max_s |w·φ(s)| / (1 − γ),      which bounds |V^π(s)| and |Q^π(s,a)| for every policy π,
// so that scaling w or φ by c > 0 scales V and Q by c and changes none of the ties found (nor, for a power of two c,
// which scales every number exactly, the sweeps made).

#include "hscot/core/Status.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <vector>

namespace hscot {

struct ValueIterationOptions {
  double epsilon = tolerance::kValueIteration;  ///< ε of the stopping rule, relative: ‖V − V*‖∞ ≤ ε·ρ(w)
  /// a is optimal when Q(s,a) ≥ max Q(s,·) − tieTolerance·ρ(w) (relative to the value scale)
  double tieTolerance = tolerance::kOptimalActionTie;
  int maxIterations = 1'000'000;
};

struct ValueIterationResult {
  Vector values;                                     ///< V*, S entries (0 at terminals)
  Matrix q;                                          ///< Q*, S × A (0 rows at terminals)
  std::vector<std::vector<ActionId>> optimalActions;  ///< per state, ascending; empty at terminals
  double residual = 0.0;                             ///< ‖V_{k+1} − V_k‖∞ of the last sweep
  double valueScale = 0.0;                           ///< ρ(w) = max_s |w·φ(s)| / (1 − γ), the tolerances' unit
  int iterations = 0;                                ///< sweeps performed
  SolveStatus status = SolveStatus::Converged;
};

/// Solves the MDP for reward weights w (d entries). Throws std::invalid_argument on bad w or options.
[[nodiscard]] ValueIterationResult solveValueIteration(const Mdp& mdp, const Vector& w,
                                                       const ValueIterationOptions& options = {});
/// The same from V_0 = `initialValues` (S finite entries; those of terminal states are ignored, V(t) = 0). A V_0
/// near the answer saves sweeps: regret evaluation starts from the values of the w*-optimal policy under ŵ.
[[nodiscard]] ValueIterationResult solveValueIteration(const Mdp& mdp, const Vector& w,
                                                       const ValueIterationOptions& options,
                                                       const Vector& initialValues);

/// Throws std::invalid_argument naming the MDP when `result` stopped at the iteration cap: V* (and every regret,
/// successor feature and optimal action read from it) would be the last iterate, not the optimum. The message says
/// how many sweeps the stopping rule needs at this γ, about ln(ε(1 − γ)/γ) / ln γ from V₀ = 0.
void requireConverged(const ValueIterationResult& result, const Mdp& mdp, const ValueIterationOptions& options);

/// ρ(w) = max_s |w·φ(s)| / (1 − γ): a bound on |V^π| and |Q^π| for every policy, the unit of the relative
/// tolerances above (0 for a zero reward).
[[nodiscard]] double valueScale(const Mdp& mdp, const Vector& w);

/// The optimal actions of every state given Q (ties within the absolute `tieTolerance`); empty lists at terminals.
[[nodiscard]] std::vector<std::vector<ActionId>> optimalActionsFromQ(const Mdp& mdp, const Matrix& q,
                                                                     double tieTolerance);

}  // namespace hscot
