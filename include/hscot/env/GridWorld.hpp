#pragma once
// GridWorld (the paper's §7; docs/environments/gridworld.md): an N×N grid of coloured cells with four absolute
// moves, one-hot colour features and one absorbing terminal cell; K layouts share w* ~ N(0, I), normalised.
//
// Layout generation, per layout from its own stream ("layout", i):
//   shares u_c ~ U(shareMin, shareMax) for each of the d colours, normalised to sum 1;
//   each cell's colour drawn i.i.d. with those probabilities (row-major);
//   the terminal cell uniform over all N² cells, independent of colour.
// φ(s) = e_{colour(s)} ∈ R^d; the terminal keeps its colour's feature (entering it earns w_colour once).

#include "hscot/core/Rng.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <functional>
#include <vector>

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

struct GridWorldParams {
  int size = 6;             ///< N: the grid is N × N, S = N²
  int numColors = 4;        ///< d
  double shareMin = 0.3;    ///< colour shares are drawn from U(shareMin, shareMax), then normalised
  double shareMax = 0.8;
  double slip = 0.0;        ///< probability of each perpendicular move (0: deterministic)
  double gamma = 0.99;
  int numLayouts = 50;      ///< K

  void validate() const;
};

/// `count` colour shares u_c ~ U(shareMin, shareMax), in order, normalised to sum 1.
[[nodiscard]] std::vector<double> sampleColourShares(std::size_t count, double shareMin, double shareMax, Rng& rng);
/// One random layout (colours and the terminal cell).
[[nodiscard]] GridLayout sampleGridWorldLayout(const GridWorldParams& params, Rng& rng);
/// The MDP of a GridWorld layout (colours on every cell, one Goal cell as the terminal).
[[nodiscard]] Mdp buildGridWorldMdp(const GridLayout& layout, const GridWorldParams& params, std::string name = {});
/// w* = n / ‖n‖₂ with n ~ N(0, I_d).
[[nodiscard]] Vector sampleUnitGaussianReward(int dimension, Rng& rng);
/// K layouts from streams ("layout", i) of `seed`, w* from stream "true-reward"; members "<name>[i]". `members` > 0
/// makes only the first min(members, K) of them, each the same as in the whole family (env/FamilyKind.hpp).
[[nodiscard]] EnvironmentFamily makeGridWorldFamily(const GridWorldParams& params, std::uint64_t seed,
                                                    const std::string& name = "gridworld", int members = 0);
/// The same family with another layout rule (the GridWorld variants): w* = sampleUnitGaussianReward(d) from stream
/// "true-reward", layout i = sampleLayout(stream ("layout", i)), built by buildGridWorldMdp with `params`.
[[nodiscard]] EnvironmentFamily makeColourGridFamily(const GridWorldParams& params, std::uint64_t seed,
                                                     const std::string& name,
                                                     const std::function<GridLayout(Rng&)>& sampleLayout,
                                                     int members = 0);

/// The family kind "gridworld": parameters size, colors, layouts, share_min, share_max, slip, gamma.
[[nodiscard]] FamilyKind gridWorldFamilyKind();

}  // namespace hscot
