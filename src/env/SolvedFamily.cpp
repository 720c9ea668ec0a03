#include "hscot/env/SolvedFamily.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"

#include <stdexcept>

namespace hscot {

std::vector<SolvedEnvironment> solveFamily(const EnvironmentFamily& family, unsigned threads,
                                           const ValueIterationOptions& options) {
  std::vector<SolvedEnvironment> solved(family.size());
  parallelFor(family.size(), threads, [&](std::size_t i) {
    SolvedEnvironment& out = solved[i];
    try {
      out.optimal = solveValueIteration(family.mdps[i], family.trueReward, options);
      requireConverged(out.optimal, family.mdps[i], options);
      out.successorFeatures = computeOptimalSuccessorFeatures(family.mdps[i], out.optimal);
    } catch (const std::invalid_argument& error) {
      throwInvalid("member {}[{}]: {}", family.name, i, error.what());  // the member as results name it
    }
  });
  return solved;
}

}  // namespace hscot
