#pragma once
// Solving every member of a family under its true reward w*: value iteration, then the successor features of the
// tie-averaged optimal policy. Members are solved in parallel; each result depends only on its own MDP.

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/mdp/SuccessorFeatures.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <vector>

namespace hscot {

struct SolvedEnvironment {
  ValueIterationResult optimal;         ///< V*, Q*, optimal actions under w*
  SuccessorFeatures successorFeatures;  ///< ψ of the tie-averaged optimal policy: Q*(s,a) = w*·ψ(s,a)
};

/// threads = 0 uses every core.
[[nodiscard]] std::vector<SolvedEnvironment> solveFamily(const EnvironmentFamily& family, unsigned threads = 0,
                                                         const ValueIterationOptions& options = {});

}  // namespace hscot
