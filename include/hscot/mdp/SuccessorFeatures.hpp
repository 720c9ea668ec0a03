#pragma once
// Successor features under the entering-reward convention (shapes: ψ(s) is S × d, ψ(s,a) is (S·A) × d):
//   ψ^π(s)   = E[Σ_{t≥0} γ^t φ(s_{t+1}) | s_0 = s, π]                = Σ_a π(a|s) Σ_s' T(s'|s,a) (φ(s') + γ ψ^π(s'))
//   ψ^π(s,a) = E[Σ_{t≥0} γ^t φ(s_{t+1}) | s_0 = s, a_0 = a, then π]  = Σ_s' T(s'|s,a) (φ(s') + γ ψ^π(s'))
// with ψ = 0 at terminals, so that V^π(s) = w·ψ^π(s) and Q^π(s,a) = w·ψ^π(s,a) for every w. Solved exactly.

#include "hscot/mdp/DiscountedSums.hpp"

namespace hscot {

struct SuccessorFeatures {
  Matrix state;   ///< ψ^π(s): S × d
  Matrix action;  ///< ψ^π(s,a): (S·A) × d, row s·A + a
  int numActions = 0;
  LinearSolveMethod methodUsed = LinearSolveMethod::Exact;
  double residual = 0.0;  ///< relative residual of the linear solve
  int iterations = 0;     ///< 0 for exact solves
  SolveStatus status = SolveStatus::Converged;

  /// ψ^π(s,a) as a row.
  [[nodiscard]] auto at(StateId s, ActionId a) const {
    return action.row(static_cast<Eigen::Index>(s) * numActions + a);
  }
};

/// ψ^π for any policy.
[[nodiscard]] SuccessorFeatures computeSuccessorFeatures(const Mdp& mdp, const Policy& policy,
                                                         const LinearSolveOptions& options = {});

/// ψ for the tie-averaged optimal policy of a value-iteration solution (uniform over tied optimal actions).
[[nodiscard]] SuccessorFeatures computeOptimalSuccessorFeatures(const Mdp& mdp, const ValueIterationResult& solution,
                                                                const LinearSolveOptions& options = {});

}  // namespace hscot
