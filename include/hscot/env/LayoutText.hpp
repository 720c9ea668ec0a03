#pragma once
// Text forms of a GridLayout.
//
// ASCII, one character per cell, one line per row (docs/layout-format.md):
//   '#' wall   '.' floor   'L' lava   'G' goal / absorbing terminal
//   '0'..'9' floor of colour k (GridWorld)      'A'..'J' terminal cell of colour k (GridWorld)
//   '>' 'v' '<' '^' the agent's start on a floor cell, facing right / down / left / up
// Minigrid pprint_grid, two characters per cell: "WG" wall, "VR" lava, "GG" goal, "  " empty, "F?" floor,
//   ">>" "VV" "<<" "^^" the agent (on an empty cell) facing right / down / left / up.

#include "hscot/env/GridLayout.hpp"

#include <string>
#include <string_view>

namespace hscot {

/// Parses the ASCII form. Throws std::invalid_argument naming the line and column of a bad character.
[[nodiscard]] GridLayout parseAsciiLayout(std::string_view text);
/// Writes the ASCII form (rows joined by '\n', with a final '\n'). Throws if a colour is above 9.
[[nodiscard]] std::string toAsciiLayout(const GridLayout& layout);
/// Whether the layout is a real grid (width > 0) whose colours the ASCII form can write (0..9).
[[nodiscard]] bool hasAsciiForm(const GridLayout& layout);

/// Parses Minigrid's pprint_grid text. Throws std::invalid_argument naming the row and column of a bad cell.
[[nodiscard]] GridLayout parseMinigridLayout(std::string_view text);
/// Writes Minigrid's pprint_grid text (rows joined by '\n', no final newline, as Minigrid prints it). Colours
/// cannot be represented and are dropped. A last row of empty cells is written as floor tiles ("FB"), since a blank
/// last line would not read back as a row.
[[nodiscard]] std::string toMinigridLayout(const GridLayout& layout);

}  // namespace hscot
