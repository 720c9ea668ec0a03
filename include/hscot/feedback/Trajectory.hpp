#pragma once
// Trajectory: a validated state–action sequence τ = s_0, a_0, s_1, …, a_{L−1}, s_L of length L ≥ 0.
//
// Invariants (checked on construction): at least one state, states.size() == actions.size() + 1, no negative
// index. Against an MDP (Trajectory::validate): every index in range, every step s_t --a_t--> s_{t+1} a possible
// transition (T(s_{t+1}|s_t,a_t) > 0), no step out of a terminal state, and endedInTerminal == "s_L is terminal".
//
// Entering-reward convention (docs/concepts.md): the discounted feature count and the return under w are
//   Φ(τ) = Σ_{t<L} γ^t φ(s_{t+1})        (d entries; the start state's features never count)
//   R_w(τ) = w·Φ(τ).
// A trajectory of length 0 has Φ = 0.

#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <span>
#include <vector>

namespace hscot {

class Trajectory {
 public:
  /// Throws std::invalid_argument when states is empty, states.size() != actions.size() + 1, or an index is
  /// negative.
  Trajectory(std::vector<StateId> states, std::vector<ActionId> actions, bool endedInTerminal);

  /// The states s_0..s_L (L + 1 entries).
  [[nodiscard]] const std::vector<StateId>& states() const { return states_; }
  /// The actions a_0..a_{L−1} (L entries).
  [[nodiscard]] const std::vector<ActionId>& actions() const { return actions_; }
  /// L, the number of steps.
  [[nodiscard]] int length() const { return static_cast<int>(actions_.size()); }
  [[nodiscard]] StateId start() const { return states_.front(); }
  [[nodiscard]] StateId last() const { return states_.back(); }
  /// Whether s_L is a terminal state of the MDP the trajectory was drawn in.
  [[nodiscard]] bool endedInTerminal() const { return endedInTerminal_; }

  /// Throws std::invalid_argument naming the step and both sides when the trajectory is not one of `mdp`: an index
  /// out of range, a transition of probability 0, a step out of a terminal, or a wrong endedInTerminal flag.
  void validate(const Mdp& mdp) const;

  bool operator==(const Trajectory&) const = default;

 private:
  std::vector<StateId> states_;
  std::vector<ActionId> actions_;
  bool endedInTerminal_ = false;
};

/// Φ(τ) = Σ_{t<L} γ^t φ(s_{t+1}) of a state sequence s_0..s_L (d entries). Accumulated in time order with
/// γ^t formed by repeated multiplication, so the trajectory pool's stored Φ are the same numbers. Throws when a
/// state index is out of range or `states` is empty.
[[nodiscard]] Vector discountedFeatureCount(const Mdp& mdp, std::span<const StateId> states);

/// Φ(τ) of a trajectory (see above). Does not re-validate the transitions; call Trajectory::validate for that.
[[nodiscard]] Vector discountedFeatureCount(const Mdp& mdp, const Trajectory& trajectory);

/// R_w(τ) = w·Φ(τ). Throws when w is not a finite vector of the MDP's feature dimension.
[[nodiscard]] double trajectoryReturn(const Mdp& mdp, const Trajectory& trajectory, const Vector& w);

}  // namespace hscot
