#include "hscot/env/GridWorld.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FourMoveGrid.hpp"

#include <fmt/format.h>

namespace hscot {

void GridWorldParams::validate() const {
  if (size < 1) throwInvalid("GridWorld: size must be at least 1, got {}", size);
  if (numColors < 1) throwInvalid("GridWorld: numColors must be at least 1, got {}", numColors);
  if (!(shareMin > 0.0 && shareMin <= shareMax))
    throwInvalid("GridWorld: colour shares need 0 < shareMin ≤ shareMax, got [{}, {}]", shareMin, shareMax);
  if (numLayouts < 1) throwInvalid("GridWorld: numLayouts must be at least 1, got {}", numLayouts);
}

GridLayout sampleGridWorldLayout(const GridWorldParams& params, Rng& rng) {
  params.validate();
  std::vector<double> shares(static_cast<std::size_t>(params.numColors));
  double total = 0.0;
  for (auto& share : shares) {
    share = rng.uniform(params.shareMin, params.shareMax);
    total += share;
  }
  for (auto& share : shares) share /= total;

  GridLayout layout = GridLayout::filled(params.size, params.size);
  layout.colors.resize(layout.cells.size());
  for (auto& color : layout.colors) color = static_cast<int>(rng.categorical(shares));
  const auto terminal = rng.below(layout.cells.size());
  layout.cells[terminal] = Cell::Goal;
  return layout;
}

Mdp buildGridWorldMdp(const GridLayout& layout, const GridWorldParams& params, std::string name) {
  params.validate();
  if (layout.colors.size() != layout.cells.size())
    throwInvalid("GridWorld: the layout has {} colours, expected one per cell ({})", layout.colors.size(),
                 layout.cells.size());
  Matrix cellFeatures = Matrix::Zero(static_cast<Eigen::Index>(layout.cells.size()), params.numColors);
  for (std::size_t cell = 0; cell < layout.cells.size(); ++cell) {
    const int color = layout.colors[cell];
    if (color < 0 || color >= params.numColors)
      throwInvalid("GridWorld: cell {} has colour {}, expected 0..{}", cell, color, params.numColors - 1);
    cellFeatures(static_cast<Eigen::Index>(cell), color) = 1.0;
  }
  FourMoveGridOptions options;
  options.gamma = params.gamma;
  options.slip = params.slip;
  options.name = std::move(name);
  for (int c = 0; c < params.numColors; ++c) options.featureNames.push_back(fmt::format("color{}", c));
  return buildFourMoveGridMdp(layout, cellFeatures, options);
}

Vector sampleUnitGaussianReward(int dimension, Rng& rng) {
  if (dimension < 1) throwInvalid("sampleUnitGaussianReward: dimension must be at least 1, got {}", dimension);
  Vector w(dimension);
  do {
    for (Eigen::Index k = 0; k < w.size(); ++k) w(k) = rng.normal();
  } while (w.norm() == 0.0);
  return w / w.norm();
}

EnvironmentFamily makeGridWorldFamily(const GridWorldParams& params, std::uint64_t seed) {
  params.validate();
  const Rng root(seed);
  EnvironmentFamily family;
  family.name = "gridworld";
  family.seed = seed;
  Rng rewardRng = root.child("true-reward");
  family.trueReward = sampleUnitGaussianReward(params.numColors, rewardRng);
  for (int i = 0; i < params.numLayouts; ++i) {
    Rng layoutRng = root.child("layout", {static_cast<std::uint64_t>(i)});
    family.layouts.push_back(sampleGridWorldLayout(params, layoutRng));
    family.mdps.push_back(buildGridWorldMdp(family.layouts.back(), params, fmt::format("gridworld[{}]", i)));
  }
  return family;
}

}  // namespace hscot
