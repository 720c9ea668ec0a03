#include "hscot/mdp/SuccessorFeatures.hpp"

namespace hscot {

SuccessorFeatures computeSuccessorFeatures(const Mdp& mdp, const Policy& policy, const LinearSolveOptions& options) {
  DiscountedSums sums = computeDiscountedSums(mdp, policy, mdp.features(), options);
  SuccessorFeatures result;
  result.state = std::move(sums.perState);
  result.action = std::move(sums.perStateAction);
  result.numActions = mdp.numActions();
  result.methodUsed = sums.methodUsed;
  result.residual = sums.residual;
  result.iterations = sums.iterations;
  result.status = sums.status;
  return result;
}

SuccessorFeatures computeOptimalSuccessorFeatures(const Mdp& mdp, const ValueIterationResult& solution,
                                                  const LinearSolveOptions& options) {
  return computeSuccessorFeatures(mdp, Policy::tieAveraged(mdp, solution), options);
}

}  // namespace hscot
