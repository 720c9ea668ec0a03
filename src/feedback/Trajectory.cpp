#include "hscot/feedback/Trajectory.hpp"

#include "FeatureSum.hpp"
#include "hscot/core/Error.hpp"

namespace hscot {

Trajectory::Trajectory(std::vector<StateId> states, std::vector<ActionId> actions, bool endedInTerminal)
    : states_(std::move(states)), actions_(std::move(actions)), endedInTerminal_(endedInTerminal) {
  if (states_.empty()) throwInvalid("Trajectory: states is empty, expected at least the start state");
  if (states_.size() != actions_.size() + 1)
    throwInvalid("Trajectory: states has {} entries, expected actions + 1 = {}", states_.size(), actions_.size() + 1);
  for (std::size_t t = 0; t < states_.size(); ++t)
    if (states_[t] < 0) throwInvalid("Trajectory: state s_{} = {} is negative", t, states_[t]);
  for (std::size_t t = 0; t < actions_.size(); ++t)
    if (actions_[t] < 0) throwInvalid("Trajectory: action a_{} = {} is negative", t, actions_[t]);
}

void Trajectory::validate(const Mdp& mdp) const {
  const std::string& name = mdp.name();
  for (std::size_t t = 0; t < states_.size(); ++t)
    if (states_[t] >= mdp.numStates())
      throwInvalid("Trajectory in Mdp '{}': state s_{} = {} is out of range, expected < S = {}", name, t, states_[t],
                   mdp.numStates());
  for (std::size_t t = 0; t < actions_.size(); ++t) {
    const StateId s = states_[t];
    const ActionId a = actions_[t];
    const StateId next = states_[t + 1];
    if (a >= mdp.numActions())
      throwInvalid("Trajectory in Mdp '{}': action a_{} = {} is out of range, expected < A = {}", name, t, a,
                   mdp.numActions());
    if (mdp.isTerminal(s))
      throwInvalid("Trajectory in Mdp '{}': step {} leaves terminal state {}, expected the trajectory to end there",
                   name, t, s);
    double probability = 0.0;
    for (const Transition& tr : mdp.transitions(s, a))
      if (tr.next == next) probability = tr.probability;
    if (!(probability > 0.0))
      throwInvalid(
          "Trajectory in Mdp '{}': step {} is {} --{}--> {} with probability {}, expected a possible "
          "transition",
          name, t, s, a, next, probability);
  }
  if (endedInTerminal_ != mdp.isTerminal(states_.back()))
    throwInvalid("Trajectory in Mdp '{}': endedInTerminal is {}, but the last state {} is {}", name, endedInTerminal_,
                 states_.back(), mdp.isTerminal(states_.back()) ? "terminal" : "not terminal");
}

Vector discountedFeatureCount(const Mdp& mdp, std::span<const StateId> states) {
  if (states.empty()) throwInvalid("discountedFeatureCount: the state sequence is empty, expected s_0..s_L");
  for (std::size_t t = 0; t < states.size(); ++t)
    if (states[t] < 0 || states[t] >= mdp.numStates())
      throwInvalid("discountedFeatureCount in Mdp '{}': state s_{} = {} is out of range [0, {})", mdp.name(), t,
                   states[t], mdp.numStates());
  Vector phi(mdp.featureDim());
  detail::accumulateFeatureCount(mdp, states, phi.data());
  return phi;
}

Vector discountedFeatureCount(const Mdp& mdp, const Trajectory& trajectory) {
  return discountedFeatureCount(mdp, std::span<const StateId>(trajectory.states()));
}

double trajectoryReturn(const Mdp& mdp, const Trajectory& trajectory, const Vector& w) {
  requireRewardWeights(mdp, w, "trajectoryReturn");
  const Vector phi = discountedFeatureCount(mdp, trajectory);
  return detail::orderedDot(w, phi.data());
}

}  // namespace hscot
