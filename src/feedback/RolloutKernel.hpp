#pragma once
// Internal to src/feedback: the inner loop of randomRollout without storing the trajectory, for the pool and the
// correction search. It draws exactly the numbers randomRollout draws (sampleUniformAction, then sampleSuccessor,
// which draws nothing for a single successor — here read from a table) and accumulates Φ with the operations of
// detail::accumulateFeatureCount in the same order, so its Φ and length are those of
// randomRollout(mdp, start, horizon, rng) bit for bit (tests/feedback/TrajectoryPoolTest.cpp checks it).

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstddef>
#include <vector>

namespace hscot::detail {

class RolloutKernel {
 public:
  explicit RolloutKernel(const Mdp& mdp)
      : mdp_(mdp),
        actions_(static_cast<std::size_t>(mdp.numActions())),
        dimension_(static_cast<std::size_t>(mdp.featureDim())),
        features_(mdp.features().data()),
        gamma_(mdp.gamma()),
        next_(static_cast<std::size_t>(mdp.numStates()) * actions_, -1),
        terminal_(static_cast<std::size_t>(mdp.numStates()), 0) {
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      terminal_[static_cast<std::size_t>(s)] = mdp.isTerminal(s) ? 1 : 0;
      for (ActionId a = 0; a < mdp.numActions(); ++a) {
        const auto successors = mdp.transitions(s, a);
        if (successors.size() == 1)
          next_[static_cast<std::size_t>(s) * actions_ + static_cast<std::size_t>(a)] = successors.front().next;
      }
    }
  }

  struct Outcome {
    int length = 0;
    bool endedInTerminal = false;
  };

  /// Draws one random rollout; phi[0..d) receives Φ.
  Outcome run(StateId start, int horizon, Rng& rng, double* phi) const {
    for (std::size_t k = 0; k < dimension_; ++k) phi[k] = 0.0;
    double discount = 1.0;
    StateId current = start;
    int length = 0;
    while (length < horizon && terminal_[static_cast<std::size_t>(current)] == 0) {
      const ActionId a = sampleUniformAction(mdp_, rng);
      const StateId fixed = next_[static_cast<std::size_t>(current) * actions_ + static_cast<std::size_t>(a)];
      current = fixed >= 0 ? fixed : sampleSuccessor(mdp_, current, a, rng);
      const double* entered = features_ + static_cast<std::size_t>(current) * dimension_;
      for (std::size_t k = 0; k < dimension_; ++k) phi[k] += discount * entered[k];
      discount *= gamma_;
      ++length;
    }
    return {length, terminal_[static_cast<std::size_t>(current)] != 0};
  }

 private:
  const Mdp& mdp_;
  std::size_t actions_;
  std::size_t dimension_;
  const double* features_;
  double gamma_;
  std::vector<StateId> next_;  ///< the successor of (s, a) when it is unique, else −1
  std::vector<unsigned char> terminal_;
};

}  // namespace hscot::detail
