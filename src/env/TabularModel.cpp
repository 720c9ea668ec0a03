#include "hscot/env/TabularModel.hpp"

#include "hscot/core/Error.hpp"

#include <cmath>
#include <map>

namespace hscot {

Mdp mdpFromTabularModel(const TabularModel& model, const Matrix& features, const TabularMdpOptions& options) {
  const auto S = static_cast<std::int64_t>(model.size());
  if (S == 0) throwInvalid("P: no states");
  if (features.rows() != S) throwInvalid("features: {} rows, expected one per state of P ({})", features.rows(), S);
  if (!features.allFinite()) throwInvalid("features: not all finite");
  const auto A = static_cast<std::int64_t>(model.front().size());
  if (A == 0) throwInvalid("P[0]: no actions");
  if (options.rewardWeights && options.rewardWeights->size() != features.cols())
    throwInvalid("true_reward: {} entries, expected d = {} (the columns of features)", options.rewardWeights->size(),
                 features.cols());

  // Terminals: the states some done outcome enters; none may also be entered by a non-done outcome.
  // enteredDone per state: bit 1 entered with done, bit 2 entered without (from a non-terminal state).
  std::vector<int> enteredDone(static_cast<std::size_t>(S), 0);
  for (std::int64_t s = 0; s < S; ++s) {
    if (static_cast<std::int64_t>(model[static_cast<std::size_t>(s)].size()) != A)
      throwInvalid("P[{}]: {} actions, expected {} like P[0]", s, model[static_cast<std::size_t>(s)].size(), A);
    for (std::int64_t a = 0; a < A; ++a) {
      const auto& outcomes = model[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)];
      for (std::size_t k = 0; k < outcomes.size(); ++k) {
        const TabularOutcome& o = outcomes[k];
        if (o.next < 0 || o.next >= S)
          throwInvalid("P[{}][{}][{}]: next state {} is out of range [0, {})", s, a, k, o.next, S);
        if (!std::isfinite(o.probability) || o.probability < 0.0 || o.probability > 1.0 + 1e-9)
          throwInvalid("P[{}][{}][{}]: probability {} is not in [0, 1]", s, a, k, o.probability);
        if (!std::isfinite(o.reward)) throwInvalid("P[{}][{}][{}]: reward {} is not finite", s, a, k, o.reward);
        if (o.probability > 0.0 && o.done) enteredDone[static_cast<std::size_t>(o.next)] |= 1;
      }
    }
  }
  // Entered without ending the episode, from a state that is not itself terminal (a terminal state's own P is not
  // used: Taxi lists moves out of its solved states).
  for (std::int64_t s = 0; s < S; ++s) {
    if (enteredDone[static_cast<std::size_t>(s)] & 1) continue;
    for (const auto& outcomes : model[static_cast<std::size_t>(s)])
      for (const TabularOutcome& o : outcomes)
        if (o.probability > 0.0 && !o.done) enteredDone[static_cast<std::size_t>(o.next)] |= 2;
  }
  MdpSpec spec;
  spec.name = options.name;
  spec.numStates = static_cast<int>(S);
  spec.numActions = static_cast<int>(A);
  spec.actionNames = options.actionNames;
  spec.featureNames = options.featureNames;
  spec.features = features;
  spec.gamma = options.gamma;
  for (std::int64_t s = 0; s < S; ++s)
    if (enteredDone[static_cast<std::size_t>(s)] & 1) spec.terminals.push_back(static_cast<StateId>(s));
  std::vector<bool> terminal(static_cast<std::size_t>(S), false);
  for (const StateId t : spec.terminals) terminal[static_cast<std::size_t>(t)] = true;

  spec.transitions.resize(static_cast<std::size_t>(S * A));
  for (std::int64_t s = 0; s < S; ++s) {
    for (std::int64_t a = 0; a < A; ++a) {
      auto& list = spec.transitions[static_cast<std::size_t>(s * A + a)];
      if (terminal[static_cast<std::size_t>(s)]) {
        list.push_back({static_cast<StateId>(s), 1.0});
        continue;
      }
      const auto& outcomes = model[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)];
      std::map<std::int64_t, double> merged;
      double total = 0.0;
      for (std::size_t k = 0; k < outcomes.size(); ++k) {
        const TabularOutcome& o = outcomes[k];
        if (o.probability == 0.0) continue;
        if (enteredDone[static_cast<std::size_t>(o.next)] == 3)
          throwInvalid("P[{}][{}][{}]: enters state {} with done = {}, but other outcomes enter it with done = {}; "
                       "hscot's terminal states end every episode that enters them",
                       s, a, k, o.next, o.done, !o.done);
        if (options.rewardWeights) {
          const double expected = features.row(o.next).dot(*options.rewardWeights);
          if (std::abs(o.reward - expected) > 1e-9 * std::max(1.0, std::abs(o.reward)))
            throwInvalid("P[{}][{}][{}]: reward {} differs from w·φ({}) = {} (hscot rewards the state entered)", s, a, k,
                         o.reward, o.next, expected);
        }
        merged[o.next] += o.probability;
        total += o.probability;
      }
      if (std::abs(total - 1.0) > 1e-9)
        throwInvalid("P[{}][{}]: probabilities sum to {}, expected 1", s, a, total);
      for (const auto& [next, p] : merged) list.push_back({static_cast<StateId>(next), p});
    }
  }
  if (options.startDistribution) spec.startDistribution = *options.startDistribution;
  spec.labels = options.labels;
  spec.kinds = options.kinds;
  try {
    return Mdp(std::move(spec));
  } catch (const std::invalid_argument& error) {
    throwInvalid("P: {}", error.what());
  }
}

}  // namespace hscot
