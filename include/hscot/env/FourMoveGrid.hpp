#pragma once
// The MDP of a grid world with four absolute moves, shared by GridWorld and LavaWorld.
//
// States: the non-wall cells, in row-major order (y, then x), labelled (x, y).
// Actions: 0 UP (y−1), 1 DOWN (y+1), 2 LEFT (x−1), 3 RIGHT (x+1) — the order of the paper's code.
// Transitions: the intended move with probability 1 − 2·slip, each perpendicular move with probability slip; a move
// that would leave the grid or enter a wall stays in place. Goal cells are absorbing terminals.
// Features: φ(s) = the row of `cellFeatures` of the state's cell (width·height × d, indexed y·width + x).

#include "hscot/core/Types.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <string>
#include <vector>

namespace hscot {

inline constexpr ActionId kUp = 0;
inline constexpr ActionId kDown = 1;
inline constexpr ActionId kLeft = 2;
inline constexpr ActionId kRight = 3;

struct FourMoveGridOptions {
  double gamma = 0.99;
  double slip = 0.0;  ///< probability of each perpendicular move, in [0, 0.5)
  std::string name;
  std::vector<std::string> featureNames;
};

[[nodiscard]] Mdp buildFourMoveGridMdp(const GridLayout& layout, const Matrix& cellFeatures,
                                       const FourMoveGridOptions& options);

}  // namespace hscot
