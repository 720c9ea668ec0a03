#pragma once
// Policy: π(a|s) as an S × A row-stochastic matrix. Rows of terminal states are ignored (and kept at 0).

#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <vector>

namespace hscot {

class Policy {
 public:
  /// Validates: S × A, entries in [0, 1], each non-terminal row sums to 1.
  Policy(const Mdp& mdp, Matrix probabilities);

  /// π(a_s|s) = 1 for the given action of each state (entries of terminal states are ignored).
  [[nodiscard]] static Policy deterministic(const Mdp& mdp, const std::vector<ActionId>& actions);
  /// The greedy policy: the first (lowest-index) optimal action of each state.
  [[nodiscard]] static Policy greedy(const Mdp& mdp, const ValueIterationResult& solution);
  /// Uniform over the tied optimal actions of each state (the policy behind ψ in the paper and SCOT).
  [[nodiscard]] static Policy tieAveraged(const Mdp& mdp, const ValueIterationResult& solution);
  /// Uniform over all actions.
  [[nodiscard]] static Policy uniformRandom(const Mdp& mdp);

  [[nodiscard]] const Matrix& probabilities() const { return probabilities_; }
  [[nodiscard]] double operator()(StateId s, ActionId a) const { return probabilities_(s, a); }

 private:
  Matrix probabilities_;
};

}  // namespace hscot
