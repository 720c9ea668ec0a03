#pragma once
// Cross-solver checks shared by the environment tests.

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"

#include <gtest/gtest.h>

namespace hscot::testing {

/// For every member: value iteration converged, Q*(s,a) = w*·ψ(s,a) within `tolerance` on every non-terminal
/// state, and exact policy evaluation of the greedy policy reproduces V*.
inline void expectSolversAgree(const EnvironmentFamily& family, double tolerance = 1e-8) {
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 2);
  ASSERT_EQ(solved.size(), family.size());
  for (std::size_t i = 0; i < family.size(); ++i) {
    SCOPED_TRACE(family.mdps[i].name());
    const Mdp& mdp = family.mdps[i];
    const ValueIterationResult& vi = solved[i].optimal;
    EXPECT_EQ(vi.status, SolveStatus::Converged);
    const PolicyEvaluationResult greedy = evaluatePolicy(mdp, Policy::greedy(mdp, vi), family.trueReward);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      if (mdp.isTerminal(s)) continue;
      ASSERT_NEAR(greedy.values(s), vi.values(s), tolerance) << "state " << s;
      for (ActionId a = 0; a < mdp.numActions(); ++a)
        ASSERT_NEAR(vi.q(s, a), solved[i].successorFeatures.at(s, a).dot(family.trueReward), tolerance)
            << "state " << s << " action " << a;
    }
  }
}

}  // namespace hscot::testing
