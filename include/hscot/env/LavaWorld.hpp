#pragma once
// LavaWorld, the paper's "LavaMiniGrid" (docs/environments/lavaworld.md): an N×N board (default 8) with four
// absolute moves, passable but costly lava, one absorbing goal and the four lava features (env/LavaFeatures.hpp).
//
// The first ⌊K·lavaWallShare⌋ layouts (default half) are "lava wall" layouts, the rest "random lava":
//   lava wall:   a full interior line (vertical or horizontal with probability ½, at an interior index c) of lava
//                with 1–2 distinct holes; goal in the last interior column x = N−2, on a uniformly drawn interior row
//                whose cell there is not lava.
//   random lava: ⌊n·lavaShare⌋ (default ⌊n/3⌋) of the n interior cells other than the start corner (1, 1) are lava,
//                chosen uniformly; the goal is uniform over the remaining ones.
// walls = true (default, as the paper intends): the outer ring is wall, S = (N−2)². walls = false reproduces the
// authors' as-run board, on which the outer ring is floor: S = N².

#include "hscot/core/Rng.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

enum class LavaLayoutKind { LavaWall, RandomLava };

struct LavaWorldParams {
  int size = 8;               ///< N
  bool walls = true;          ///< outer ring of walls
  double gamma = 0.99;
  double slip = 0.0;
  int numLayouts = 50;        ///< K
  double lavaWallShare = 0.5;  ///< fraction of layouts (the first ones) that are lava-wall layouts
  double lavaShare = 1.0 / 3.0;  ///< random-lava layouts: fraction of the candidate interior cells that are lava

  void validate() const;
};

[[nodiscard]] GridLayout sampleLavaWorldLayout(const LavaWorldParams& params, LavaLayoutKind kind, Rng& rng);
[[nodiscard]] Mdp buildLavaWorldMdp(const GridLayout& layout, const LavaWorldParams& params, std::string name = {});
/// K layouts from streams ("layout", i) of `seed`; w* is the paper's (lavaTrueReward()). Members "<name>[i]"; an
/// empty name is "lavaworld" (walls) or "lavaworld-open". The first ⌊K·lavaWallShare⌋ layouts have a lava wall, so
/// member i depends on K: `members` > 0 makes only the first min(members, K) of the K-layout family.
[[nodiscard]] EnvironmentFamily makeLavaWorldFamily(const LavaWorldParams& params, std::uint64_t seed,
                                                    const std::string& name = {}, int members = 0);

/// The family kind "lavaworld": parameters size, walls, layouts, lava_wall_share, lava_share, slip, gamma.
[[nodiscard]] FamilyKind lavaWorldFamilyKind();

}  // namespace hscot
