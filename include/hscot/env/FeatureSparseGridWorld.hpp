#pragma once
// Feature-sparse GridWorld (docs/environments/feature-sparse-gridworld.md): the paper's GridWorld (env/GridWorld.hpp:
// an N×N grid, four moves, one-hot colour features over d colours, one absorbing terminal cell) in which each layout
// paints its cells with only a few of the d colours. φ stays d-dimensional, the absent colours being zero columns,
// so no layout's features span R^d while the family's together do: no single member identifies w*.
//
// Layout generation, per layout i from its own stream ("layout", i) of the root seed, in this order:
//   m ~ uniform integer in [colorsMin, colorsMax]                  (rng.integer)
//   the palette: m distinct colours of 0..d−1, uniform             (rng.sampleWithoutReplacement(d, m)), sorted
//   shares u_c ~ U(shareMin, shareMax) for the palette colours only, in ascending colour order, normalised to sum 1;
//   each cell's colour i.i.d. with those shares (row-major), so a palette colour may, rarely, paint no cell;
//   the terminal cell uniform over all N² cells, independent of colour.
// w* = n/‖n‖₂, n ~ N(0, I_d), from stream "true-reward" (as GridWorld). The MDP of a layout is GridWorld's
// (buildGridWorldMdp): φ(s) = e_{colour(s)} ∈ R^d, the terminal keeping its colour's feature.
//
// Parameters (kind "feature-sparse-gridworld"): size N 6, colors d 8, colors_min 2, colors_max 4, layouts K 50,
// share_min 0.3, share_max 0.8, slip 0, gamma 0.99; size ≥ 2, 1 ≤ colors_min ≤ colors_max ≤ colors.

#include "hscot/core/Rng.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/env/GridWorld.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

struct FeatureSparseGridWorldParams {
  int size = 6;             ///< N ≥ 2: the grid is N × N, S = N²
  int numColors = 8;        ///< d, the feature dimension
  int colorsMin = 2;        ///< each layout draws m ∈ [colorsMin, colorsMax] of the d colours
  int colorsMax = 4;
  double shareMin = 0.3;    ///< shares of the drawn colours ~ U(shareMin, shareMax), then normalised
  double shareMax = 0.8;
  double slip = 0.0;        ///< probability of each perpendicular move (0: deterministic)
  double gamma = 0.99;
  int numLayouts = 50;      ///< K

  /// Throws std::invalid_argument whose message starts with the parameter's key ("colors_max: 9 is more than ...").
  void validate() const;
  /// The GridWorld parameters its MDPs are built with (d = numColors).
  [[nodiscard]] GridWorldParams gridWorld() const;
};

struct FeatureSparseLayout {
  GridLayout layout;        ///< colours on every cell, one Goal cell (the terminal)
  std::vector<int> palette; ///< the m colours drawn for this layout, ascending; every cell's colour is one of them
};

/// One random layout (palette, colours and the terminal cell), drawn from `rng` as described above.
[[nodiscard]] FeatureSparseLayout sampleFeatureSparseLayout(const FeatureSparseGridWorldParams& params, Rng& rng);
/// K layouts from streams ("layout", i) of `seed`, w* from stream "true-reward"; members "<name>[i]". `members` > 0
/// makes only the first min(members, K).
[[nodiscard]] EnvironmentFamily makeFeatureSparseGridWorldFamily(const FeatureSparseGridWorldParams& params,
                                                                 std::uint64_t seed,
                                                                 const std::string& name = "feature-sparse-gridworld",
                                                                 int members = 0);

/// The family kind "feature-sparse-gridworld": parameters size, colors, colors_min, colors_max, layouts, share_min,
/// share_max, slip, gamma.
[[nodiscard]] FamilyKind featureSparseGridWorldFamilyKind();

}  // namespace hscot
