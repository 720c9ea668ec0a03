#include "hscot/feedback/Rollout.hpp"

#include "hscot/core/Error.hpp"

namespace hscot {

StateId sampleSuccessor(const Mdp& mdp, StateId s, ActionId a, Rng& rng) {
  const auto successors = mdp.transitions(s, a);
  if (successors.size() == 1) return successors.front().next;
  // Inversion: the first successor whose cumulative probability exceeds u ~ U[0, 1). A u that falls into the
  // rounding slack above Σp (which is 1 within kProbabilitySum) goes to the last successor of positive probability.
  const double u = rng.uniform();
  double cumulative = 0.0;
  StateId last = successors.front().next;
  for (const Transition& tr : successors) {
    if (tr.probability <= 0.0) continue;
    cumulative += tr.probability;
    last = tr.next;
    if (u < cumulative) return tr.next;
  }
  return last;
}

Trajectory policyRollout(const Mdp& mdp, StateId start, int horizon, Rng& rng, const ActionChooser& chooseAction) {
  if (start < 0 || start >= mdp.numStates())
    throwInvalid("rollout in Mdp '{}': start state {} is out of range [0, {})", mdp.name(), start, mdp.numStates());
  if (horizon < 0) throwInvalid("rollout in Mdp '{}': horizon is {}, expected ≥ 0", mdp.name(), horizon);
  std::vector<StateId> states{start};
  std::vector<ActionId> actions;
  StateId s = start;
  for (int t = 0; t < horizon && !mdp.isTerminal(s); ++t) {
    const ActionId a = chooseAction(s, rng);
    if (a < 0 || a >= mdp.numActions())
      throwInvalid("rollout in Mdp '{}': the policy chose action {} at state {}, expected < A = {}", mdp.name(), a, s,
                   mdp.numActions());
    s = sampleSuccessor(mdp, s, a, rng);
    actions.push_back(a);
    states.push_back(s);
  }
  const bool ended = mdp.isTerminal(s);
  return Trajectory(std::move(states), std::move(actions), ended);
}

Trajectory randomRollout(const Mdp& mdp, StateId start, int horizon, Rng& rng) {
  return policyRollout(mdp, start, horizon, rng, [&mdp](StateId, Rng& r) { return sampleUniformAction(mdp, r); });
}

Trajectory optimalRollout(const Mdp& mdp, const ValueIterationResult& solution, StateId start, int horizon, Rng& rng) {
  requireEqual(solution.optimalActions.size(), static_cast<std::size_t>(mdp.numStates()),
               fmt::format("optimalRollout in Mdp '{}': optimalActions lists", mdp.name()));
  return policyRollout(mdp, start, horizon, rng, [&solution, &mdp](StateId s, Rng& r) {
    const auto& optimal = solution.optimalActions[static_cast<std::size_t>(s)];
    if (optimal.empty())
      throwInvalid("optimalRollout in Mdp '{}': non-terminal state {} has no optimal action", mdp.name(), s);
    if (optimal.size() == 1) return optimal.front();
    return optimal[static_cast<std::size_t>(r.below(optimal.size()))];
  });
}

}  // namespace hscot
