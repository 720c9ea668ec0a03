#include "hscot/env/SolvedFamily.hpp"

#include "hscot/core/Parallel.hpp"

namespace hscot {

std::vector<SolvedEnvironment> solveFamily(const EnvironmentFamily& family, unsigned threads,
                                           const ValueIterationOptions& options) {
  std::vector<SolvedEnvironment> solved(family.size());
  parallelFor(family.size(), threads, [&](std::size_t i) {
    SolvedEnvironment& out = solved[i];
    out.optimal = solveValueIteration(family.mdps[i], family.trueReward, options);
    out.successorFeatures = computeOptimalSuccessorFeatures(family.mdps[i], out.optimal);
  });
  return solved;
}

}  // namespace hscot
