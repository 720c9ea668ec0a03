#pragma once
// An MDP from the tabular model of Gymnasium's toy-text environments (FrozenLake, Taxi, CliffWalking):
// P[s][a] = [(probability, next_state, reward, done), ...], with a feature matrix Φ (S × d) given beside it,
// since hscot's reward is linear in features (docs/environments/your-own.md).
//
// Rules:
//   - S = the number of states listed, A = the number of actions of state 0; every state lists actions 0..A−1.
//   - Outcomes of one (s, a) with the same next state are merged (their probabilities add, as Gymnasium lists the
//     same cell several times at edges); outcomes of probability 0 are dropped; the rest must sum to 1 (±1e-9).
//   - A state entered by an outcome with done = true is terminal: absorbing, worth 0 afterwards, its own P[t] not
//     used. A state entered both with done = true and with done = false is an error (hscot's terminals are states).
//   - The reward of an outcome entering s' is, in hscot, w·φ(s'). Given w, every listed reward (of a non-terminal
//     state's outcomes with positive probability) must equal w·φ(s') to 1e-9·max(1, |r|), or the error names the
//     outcome; without w the rewards are ignored.
//   - The start distribution is Gymnasium's initial_state_distrib when given, else uniform over non-terminals.

#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hscot {

struct TabularOutcome {
  double probability = 0.0;
  std::int64_t next = 0;
  double reward = 0.0;
  bool done = false;
};

/// outcomes[s][a] = P[s][a].
using TabularModel = std::vector<std::vector<std::vector<TabularOutcome>>>;

struct TabularMdpOptions {
  double gamma = 0.99;
  std::optional<Vector> rewardWeights;    ///< w: check the listed rewards against w·φ(s')
  std::optional<Vector> startDistribution;
  std::string name;
  std::vector<std::string> actionNames;
  std::vector<std::string> featureNames;
  std::vector<StateLabel> labels{};  ///< empty or S: where each state is drawn
  std::vector<StateKind> kinds{};    ///< empty or S: what each state's cell is (a hole is a failure)
};

/// Throws std::invalid_argument naming P[s][a][k] (or the state, or the shape) at fault.
[[nodiscard]] Mdp mdpFromTabularModel(const TabularModel& model, const Matrix& features, const TabularMdpOptions& options);

}  // namespace hscot
