#include "hscot/env/SolvedFamily.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"

#include <stdexcept>

namespace hscot {

SolvedEnvironment solveEnvironment(const Mdp& mdp, const Vector& w, const ValueIterationOptions& options) {
  SolvedEnvironment solved;
  solved.optimal = solveValueIteration(mdp, w, options);
  requireConverged(solved.optimal, mdp, options);
  solved.successorFeatures = computeOptimalSuccessorFeatures(mdp, solved.optimal);
  return solved;
}

std::vector<SolvedEnvironment> solveFamily(const EnvironmentFamily& family, unsigned threads,
                                           const ValueIterationOptions& options) {
  std::vector<SolvedEnvironment> solved(family.size());
  parallelFor(family.size(), threads, [&](std::size_t i) {
    try {
      solved[i] = solveEnvironment(family.mdps[i], family.trueReward, options);
    } catch (const std::invalid_argument& error) {
      throwInvalid("member {}[{}]: {}", family.name, i, error.what());  // the member as results name it
    }
  });
  return solved;
}

}  // namespace hscot
