#pragma once
// Blocked GridWorld (docs/environments/blocked-gridworld.md): the paper's GridWorld (env/GridWorld.hpp: an N×N grid,
// four moves, one-hot colour features over d colours, one absorbing terminal cell) in which each layout turns every
// cell of a few randomly chosen colours into wall. The members' dynamics differ, and a colour reachable in one
// member is absent from another, so no layout's features span R^d while the family's together do.
//
// Layout generation, per layout i from its own stream ("layout", i) of the root seed, in this order:
//   shares u_c ~ U(shareMin, shareMax) for each of the d colours, normalised; each cell's colour i.i.d. with those
//   shares (row-major): GridWorld's colouring over all d colours;
//   b ~ uniform integer in [blockedMin, blockedMax]                     (rng.integer)
//   the blocked colours: b distinct colours of 0..d−1, uniform, in the order drawn (rng.sampleWithoutReplacement);
//   every cell of a blocked colour becomes a wall (not a state; its colour is recorded as −1, none). When blocking
//   them all would leave fewer than two passable cells (the terminal and one other state), only the longest prefix
//   of the drawn order that leaves two is blocked (b is reduced, possibly below blockedMin; no further numbers are
//   drawn). That happens on tiny grids, essentially never on the 36 cells of the defaults;
//   the terminal cell uniform over the passable cells (row-major order), independent of colour.
// Moves into a wall or off the grid stay in place (env/FourMoveGrid.hpp). φ(s) = e_{colour(s)} ∈ R^d; a blocked
// colour is on no state, so its column is zero. w* = n/‖n‖₂, n ~ N(0, I_d), from stream "true-reward" (as GridWorld).
//
// Parameters (kind "blocked-gridworld"): size N 6, colors d 6, blocked_min 1, blocked_max 2, layouts K 50,
// share_min 0.3, share_max 0.8, slip 0, gamma 0.99; size ≥ 2, 0 ≤ blocked_min ≤ blocked_max < colors.

#include "hscot/core/Rng.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

struct BlockedGridWorldParams {
  int size = 6;             ///< N ≥ 2: the grid is N × N; S = N² minus the walls
  int numColors = 6;        ///< d, the feature dimension
  int blockedMin = 1;       ///< each layout blocks b ∈ [blockedMin, blockedMax] of the d colours
  int blockedMax = 2;
  double shareMin = 0.3;    ///< colour shares are drawn from U(shareMin, shareMax), then normalised
  double shareMax = 0.8;
  double slip = 0.0;        ///< probability of each perpendicular move (0: deterministic)
  double gamma = 0.99;
  int numLayouts = 50;      ///< K

  /// Throws std::invalid_argument whose message starts with the parameter's key ("blocked_max: 6 is not less ...").
  void validate() const;
  /// The GridWorld parameters its MDPs are built with (d = numColors; walls are not states).
  [[nodiscard]] GridWorldParams gridWorld() const;
};

struct BlockedLayout {
  GridLayout layout;        ///< walls on the blocked cells (colour −1), colours elsewhere, one Goal cell
  std::vector<int> blocked; ///< the colours made wall, in the order drawn (after any reduction, see above)
};

/// One random layout, drawn from `rng` as described above.
[[nodiscard]] BlockedLayout sampleBlockedLayout(const BlockedGridWorldParams& params, Rng& rng);
/// The MDP of a blocked layout: states on the non-wall cells (row-major), one-hot colour features over d colours.
[[nodiscard]] Mdp buildBlockedGridWorldMdp(const GridLayout& layout, const BlockedGridWorldParams& params,
                                           std::string name = {});
/// K layouts from streams ("layout", i) of `seed`, w* from stream "true-reward"; members "<name>[i]". `members` > 0
/// makes only the first min(members, K).
[[nodiscard]] EnvironmentFamily makeBlockedGridWorldFamily(const BlockedGridWorldParams& params, std::uint64_t seed,
                                                           const std::string& name = "blocked-gridworld",
                                                           int members = 0);

/// The family kind "blocked-gridworld": parameters size, colors, blocked_min, blocked_max, layouts, share_min,
/// share_max, slip, gamma.
[[nodiscard]] FamilyKind blockedGridWorldFamilyKind();

}  // namespace hscot
