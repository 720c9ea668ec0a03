#pragma once
// Policy evaluation under the entering-reward convention: V^π and Q^π for reward weights w,
//   V^π(s) = Σ_a π(a|s) Σ_s' T(s'|s,a) (w·φ(s') + γ V^π(s')),   V^π(t) = 0 at terminals,
//   Q^π(s,a) = Σ_s' T(s'|s,a) (w·φ(s') + γ V^π(s')),            Q^π(t,·) = 0.
// Exact (LU) for the sizes of the paper, iterative (BiCGSTAB) for large S; see mdp/DiscountedSums.hpp.

#include "hscot/mdp/DiscountedSums.hpp"

namespace hscot {

struct PolicyEvaluationResult {
  Vector values;  ///< V^π, S entries
  Matrix q;       ///< Q^π, S × A
  LinearSolveMethod methodUsed = LinearSolveMethod::Exact;
  double residual = 0.0;
  int iterations = 0;
  SolveStatus status = SolveStatus::Converged;
};

[[nodiscard]] PolicyEvaluationResult evaluatePolicy(const Mdp& mdp, const Policy& policy, const Vector& w,
                                                    const LinearSolveOptions& options = {});

}  // namespace hscot
