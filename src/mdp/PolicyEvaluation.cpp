#include "hscot/mdp/PolicyEvaluation.hpp"

namespace hscot {

PolicyEvaluationResult evaluatePolicy(const Mdp& mdp, const Policy& policy, const Vector& w,
                                      const LinearSolveOptions& options) {
  const Matrix reward = mdp.stateRewards(w);  // S × 1: what entering each state earns
  DiscountedSums sums = computeDiscountedSums(mdp, policy, reward, options);
  PolicyEvaluationResult result;
  result.values = sums.perState.col(0);
  result.q = sums.perStateAction.reshaped<Eigen::RowMajor>(mdp.numStates(), mdp.numActions());
  result.methodUsed = sums.methodUsed;
  result.residual = sums.residual;
  result.iterations = sums.iterations;
  result.status = sums.status;
  return result;
}

}  // namespace hscot
