#pragma once
// The MDP of a layout text (docs/layout-format.md) under the cell rules of one of hscot's grid families:
//   gridworld      colour digits 0-9 are floor of colour k, A-J terminal cells of colour k; one-hot features of
//                  `colors` colours (d = colors); walls block; lava and uncoloured cells are errors; w*: none (give one)
//   lavaworld      four moves, passable costly lava, the goal absorbing, the four lava features; w*: LavaWorld's
//   minigrid-lava  (x, y, direction) states, turn left / right / forward, lava and goal terminal, the four lava
//                  features; w*: the Minigrid task's (env/MinigridLava.hpp)
// Every layout needs at least one goal (exactly one for the lava rules, whose features measure the distance to it).
// An agent drawn in the text is the start state (facing its direction under minigrid-lava); without one the start
// is Minigrid's (1, 1) facing right under minigrid-lava, and uniform over the non-terminal states otherwise.
// Auto-detection: the format is Minigrid's pprint_grid when the first row starts with "WG" (its border wall), else
// ASCII; the rules are minigrid-lava for pprint_grid, gridworld for ASCII with colour digits, else lavaworld.

#include "hscot/core/Types.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <optional>
#include <string>
#include <vector>
#include <string_view>

namespace hscot {

enum class LayoutFormat { Auto, Ascii, Minigrid };
enum class LayoutRules { Auto, GridWorld, LavaWorld, MinigridLava };

[[nodiscard]] std::string_view toString(LayoutFormat format);
[[nodiscard]] std::string_view toString(LayoutRules rules);
/// "auto", "ascii", "minigrid"; nullopt otherwise.
[[nodiscard]] std::optional<LayoutFormat> layoutFormatFromString(std::string_view name);
/// "auto", "gridworld", "lavaworld", "minigrid-lava"; nullopt otherwise.
[[nodiscard]] std::optional<LayoutRules> layoutRulesFromString(std::string_view name);

struct LayoutMdpOptions {
  LayoutFormat format = LayoutFormat::Auto;
  LayoutRules rules = LayoutRules::Auto;
  int colors = 4;      ///< gridworld: d
  double gamma = 0.99;
  double slip = 0.0;   ///< gridworld, lavaworld: probability of each perpendicular move
  std::string name;    ///< the MDP's name
  std::vector<std::string> featureNames{};  ///< empty: the rules' names; else d names (e.g. what each colour means)
};

struct LayoutMdp {
  Mdp mdp;
  GridLayout layout;
  LayoutFormat format = LayoutFormat::Ascii;        ///< as detected or named
  LayoutRules rules = LayoutRules::LavaWorld;       ///< as detected or named
  std::optional<Vector> trueReward;                 ///< the rules' w* (none for gridworld)
};

/// The format of a layout text (Auto resolved as above).
[[nodiscard]] LayoutFormat detectLayoutFormat(std::string_view text);
/// Parses the text and builds its MDP. Throws std::invalid_argument naming the line and column, or the rule broken.
[[nodiscard]] LayoutMdp mdpFromLayoutText(std::string_view text, const LayoutMdpOptions& options);

}  // namespace hscot
