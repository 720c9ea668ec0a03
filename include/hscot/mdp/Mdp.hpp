#pragma once
// Mdp: a finite MDP with sparse transitions and linear state features.
//
// Reward convention (the one used everywhere in hscot): the reward of a transition s --a--> s' is
//     r(s, a, s') = w·φ(s'),
// the reward of the state *entered*. A bump into a wall re-enters the same state and earns its reward again.
// Terminal states are absorbing and worth nothing afterwards: V(t) = 0 and Q(t, ·) = 0; entering a terminal t
// earns w·φ(t) once. Hence for a policy π, V^π(s) = Σ_a π(a|s) Σ_s' T(s'|s,a) (w·φ(s') + γ V^π(s')).

#include "hscot/core/Types.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// One successor of a state–action pair.
struct Transition {
  StateId next = 0;
  double probability = 0.0;
  bool operator==(const Transition&) const = default;
};

/// Where a state sits, for rendering: grid column x, grid row y (origin top left), and for oriented worlds the
/// facing direction (0 right, 1 down, 2 left, 3 up, as in Minigrid; -1 for none). Checked when an Mdp is built:
/// 0 ≤ x, y ≤ kMaxLabelCoordinate and direction ∈ {−1, 0, 1, 2, 3}.
inline constexpr int kMaxLabelCoordinate = 65'535;

struct StateLabel {
  int x = 0;
  int y = 0;
  int direction = -1;
  bool operator==(const StateLabel&) const = default;
};

/// What a state's cell is, for pictures and for a person reading them: an ordinary cell (drawn by its features), a
/// goal (a terminal the task is about reaching), a failure terminal (lava, a hole: a terminal that ends the episode
/// badly), or a hazard (a passable cell to avoid, such as LavaWorld's lava). Unspecified: not said; a picture then
/// draws a terminal as a plain "end" and any other state as an ordinary cell. Goals and failures must be terminal, and
/// floors and hazards must not (checked when an Mdp is built).
enum class StateKind : unsigned char { Unspecified, Floor, Goal, Failure, Hazard };

/// The file spelling of a kind ("unspecified", "floor", "goal", "failure", "hazard") and back (nullopt if unknown).
[[nodiscard]] std::string_view toString(StateKind kind);
[[nodiscard]] std::optional<StateKind> stateKindFromString(std::string_view name);
/// "floor, goal, failure, hazard": the kinds a file may name.
[[nodiscard]] std::string stateKindNames();

/// The plain data an Mdp is built from. Optional fields may be left empty.
struct MdpSpec {
  std::string name;                                ///< optional, e.g. "gridworld[3]"
  int numStates = 0;                               ///< S
  int numActions = 0;                              ///< A
  std::vector<std::string> actionNames;            ///< A names; empty → "a0", "a1", ...
  std::vector<std::vector<Transition>> transitions;  ///< S·A lists, list s·A + a holds T(·|s,a)
  Matrix features;                                 ///< S × d, row s = φ(s)
  std::vector<std::string> featureNames;           ///< d names; empty → "f0", "f1", ...
  double gamma = 0.99;                             ///< discount, in [0, 1)
  std::vector<StateId> terminals;                  ///< absorbing states (each action a self-loop with p = 1)
  Vector startDistribution;                        ///< S entries; empty → uniform over non-terminal states
  std::vector<StateLabel> labels;                  ///< empty or S labels
  std::vector<StateKind> kinds{};                  ///< empty or S kinds (what each state's cell is)
};

class Mdp {
 public:
  /// Validates the spec and throws std::invalid_argument naming the first problem: probabilities in [0, 1] that sum
  /// to 1 per (s, a), successor and terminal indices in range, no repeated successor, terminals absorbing, finite
  /// features, γ ∈ [0, 1), a start distribution that sums to 1, names and labels of the right sizes.
  explicit Mdp(MdpSpec spec);

  [[nodiscard]] int numStates() const { return spec_.numStates; }
  [[nodiscard]] int numActions() const { return spec_.numActions; }
  [[nodiscard]] int featureDim() const { return static_cast<int>(spec_.features.cols()); }
  [[nodiscard]] double gamma() const { return spec_.gamma; }
  [[nodiscard]] const std::string& name() const { return spec_.name; }

  /// T(·|s,a) as a short list of (s', p).
  [[nodiscard]] std::span<const Transition> transitions(StateId s, ActionId a) const {
    return spec_.transitions[static_cast<std::size_t>(s) * static_cast<std::size_t>(spec_.numActions) +
                             static_cast<std::size_t>(a)];
  }
  /// Φ: S × d, row s = φ(s).
  [[nodiscard]] const Matrix& features() const { return spec_.features; }
  [[nodiscard]] bool isTerminal(StateId s) const { return terminal_[static_cast<std::size_t>(s)] != 0; }
  [[nodiscard]] const std::vector<StateId>& terminals() const { return spec_.terminals; }
  [[nodiscard]] int numNonTerminal() const { return spec_.numStates - static_cast<int>(spec_.terminals.size()); }
  [[nodiscard]] const Vector& startDistribution() const { return spec_.startDistribution; }
  [[nodiscard]] bool hasLabels() const { return !spec_.labels.empty(); }
  [[nodiscard]] const StateLabel& label(StateId s) const { return spec_.labels[static_cast<std::size_t>(s)]; }
  /// The kind of state s's cell (Unspecified when the MDP does not say).
  [[nodiscard]] StateKind kind(StateId s) const {
    return spec_.kinds.empty() ? StateKind::Unspecified : spec_.kinds[static_cast<std::size_t>(s)];
  }
  [[nodiscard]] const std::vector<std::string>& actionNames() const { return spec_.actionNames; }
  [[nodiscard]] const std::vector<std::string>& featureNames() const { return spec_.featureNames; }

  /// r = Φ w: the reward of entering each state. Throws if w has the wrong size or is not finite.
  [[nodiscard]] Vector stateRewards(const Vector& w) const;

  /// The validated data (with defaults filled in), e.g. for export.
  [[nodiscard]] const MdpSpec& spec() const { return spec_; }

  bool operator==(const Mdp& other) const;

 private:
  MdpSpec spec_;
  std::vector<unsigned char> terminal_;  ///< S flags
};

/// The same MDP with discount γ (e.g. the one a myopic teacher judges with). Throws for γ outside [0, 1).
[[nodiscard]] Mdp withDiscount(const Mdp& mdp, double gamma);

/// "Mdp 'name': ", or "" when it has no name (its caller names it then): how errors about an MDP begin.
[[nodiscard]] std::string mdpPrefix(const Mdp& mdp);

/// Throws unless w is a finite vector of the MDP's feature dimension; `what` names the caller.
void requireRewardWeights(const Mdp& mdp, const Vector& w, std::string_view what);

}  // namespace hscot
