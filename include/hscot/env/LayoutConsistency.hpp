#pragma once
// Whether a grid layout may be drawn for an MDP: the check an MDP JSON file's "layout" field must pass
// (docs/mdp-json.md), so that `hscot env show` and the teaching maps never draw a grid the transitions contradict.
//
// The layout and the MDP agree when
//   - the MDP has state labels, and every label (x, y) lies on a non-wall cell of the layout;
//   - every non-wall cell carries at least one state;
//   - every transition with positive probability stays in its cell or moves to one of the four neighbouring cells;
//   - the states on goal cells are terminal, and every terminal state lies on a goal or lava cell.
// Features are not compared with the cells (a layout does not say what φ is).

#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

namespace hscot {

/// Throws std::invalid_argument naming the first disagreement (state, cell, action).
void checkLayoutMatchesMdp(const GridLayout& layout, const Mdp& mdp);

}  // namespace hscot
