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

/// One MDP solved under w: value iteration, required to have converged (a V* left at the sweep cap is an error
/// naming the MDP: mdp/ValueIteration.hpp requireConverged), then the successor features.
[[nodiscard]] SolvedEnvironment solveEnvironment(const Mdp& mdp, const Vector& w,
                                                 const ValueIterationOptions& options = {});

/// Every member by solveEnvironment; threads = 0 uses every core.
[[nodiscard]] std::vector<SolvedEnvironment> solveFamily(const EnvironmentFamily& family, unsigned threads = 0,
                                                         const ValueIterationOptions& options = {});

}  // namespace hscot
