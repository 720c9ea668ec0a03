#pragma once
// Tabular features (`environment.features = "state"`): one indicator per state, φ(s) = e_s, in a state space every
// member of a family shares, so that one linear reward w·φ(s) is one reward per state for all of them
// (docs/environments/your-own.md, "Tabular features").
//
// The shared space is a list of positions: grid cells (x, y), or (x, y, direction) in an oriented world, in row-major
// order (y, then x, then direction). A member's state s is the position of its label, so a cell is the same feature
// in every member. A generated kind declares its positions before any member is made (FamilyKind::stateFrame: every
// cell that is a state in some layout of the kind, e.g. all N² cells of GridWorld, the (N−2)² inside the walls of
// LavaWorld); a family read from files or built in memory takes the positions its members' states occupy (their
// union). Members without labels are matched by state index instead, which needs the same S in every member.
//
// The true reward in that space is the family's own: w*_j = w·φ(s) of the state s at position j in the first member
// that has one (member 0 for each of its states), 0 where no member has one, then scaled to the family's own ‖w*‖₂
// (a positive scale: member 0's order of its states by reward is kept).

#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

struct EnvironmentFamily;

/// How a family's features are made: its own (colours, lava features, the file's), or one indicator per state.
enum class FeatureKind { Family, State };

/// A feature kind's name in configs, result files and Python ("family", "state"), with one line of meaning.
struct FeatureKindEntry {
  FeatureKind kind;
  std::string_view name;
  std::string_view meaning;
};

/// Every feature kind, the default ("family") first.
[[nodiscard]] std::span<const FeatureKindEntry> featureKinds();
[[nodiscard]] std::string_view featureKindName(FeatureKind kind);
/// The kind called `name`. Throws std::invalid_argument "features: unknown feature kind 'x' (known: family, state)".
[[nodiscard]] FeatureKind featureKindFromName(std::string_view name);

/// The positions tabular features index. Empty positions: states matched by index, `states` of them.
struct StateFrame {
  std::vector<StateLabel> positions;
  int states = 0;

  [[nodiscard]] int dimension() const { return positions.empty() ? states : static_cast<int>(positions.size()); }
};

/// The cells of a width × height grid without its outer `ring` of cells (0: every cell, 1: inside the outer wall);
/// with `oriented`, each cell once per direction 0..3.
[[nodiscard]] StateFrame gridStateFrame(int width, int height, int ring, bool oriented);

/// The positions the members' states occupy (their labels' union, row-major), or, when no member has labels, their
/// indices. Throws std::invalid_argument "features: ..." when the members share no space: some have labels and some
/// not, or (without labels) their numbers of states differ.
[[nodiscard]] StateFrame memberStateFrame(std::span<const Mdp> mdps);

/// The family with tabular features in `frame`: each member's Φ replaced by its states' indicators (feature names
/// "x3y4", "x3y4d1" or "s7"), and w* the family's own reward in that space (above) unless `keepReward` is false, in
/// which case w* is left empty for the caller's override. Throws std::invalid_argument "features: ..." for a member
/// state outside the frame, two states at one position, or a family reward that is 0 in every state.
[[nodiscard]] EnvironmentFamily withStateFeatures(const EnvironmentFamily& family, const StateFrame& frame,
                                                  bool keepReward = true);

}  // namespace hscot
