#include "hscot/env/GridWorld.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FourMoveGrid.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hscot {

namespace {

/// The kind's resolved parameters as the family's parameter struct.
GridWorldParams gridWorldParams(const FamilyParameters& p) {
  return {.size = p.integer("size"), .numColors = p.integer("colors"), .shareMin = p.number("share_min"),
          .shareMax = p.number("share_max"), .slip = p.number("slip"), .gamma = p.number("gamma"),
          .numLayouts = p.integer("layouts")};
}

}  // namespace

void GridWorldParams::validate() const {
  if (size < 1) throwInvalid("GridWorld: size must be at least 1, got {}", size);
  if (numColors < 1) throwInvalid("GridWorld: colors (numColors) must be at least 1, got {}", numColors);
  if (!(shareMin > 0.0 && shareMin <= shareMax) || !std::isfinite(shareMax))
    throwInvalid("GridWorld: colour shares need 0 < share_min ≤ share_max (finite), got [{}, {}]", shareMin, shareMax);
  if (!(slip >= 0.0 && slip < 0.5)) throwInvalid("GridWorld: slip must be in [0, 0.5), got {}", slip);
  if (!(gamma >= 0.0 && gamma < 1.0)) throwInvalid("GridWorld: gamma must be in [0, 1), got {}", gamma);
  if (numLayouts < 1) throwInvalid("GridWorld: layouts (numLayouts) must be at least 1, got {}", numLayouts);
}

std::vector<double> sampleColourShares(std::size_t count, double shareMin, double shareMax, Rng& rng) {
  std::vector<double> shares(count);
  double total = 0.0;
  for (auto& share : shares) {
    share = rng.uniform(shareMin, shareMax);
    total += share;
  }
  for (auto& share : shares) share /= total;
  return shares;
}

GridLayout sampleGridWorldLayout(const GridWorldParams& params, Rng& rng) {
  params.validate();
  const std::vector<double> shares =
      sampleColourShares(static_cast<std::size_t>(params.numColors), params.shareMin, params.shareMax, rng);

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
    if (layout.cells[cell] == Cell::Wall) continue;  // not a state (env/FourMoveGrid.hpp): it has no colour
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

EnvironmentFamily makeColourGridFamily(const GridWorldParams& params, std::uint64_t seed, const std::string& name,
                                       const std::function<GridLayout(Rng&)>& sampleLayout, int members) {
  params.validate();
  const Rng root(seed);
  EnvironmentFamily family;
  family.name = name;
  family.seed = seed;
  Rng rewardRng = root.child("true-reward");
  family.trueReward = sampleUnitGaussianReward(params.numColors, rewardRng);
  for (int i = 0; i < membersToMake(params.numLayouts, members); ++i) {
    Rng layoutRng = root.child("layout", {static_cast<std::uint64_t>(i)});
    family.layouts.push_back(sampleLayout(layoutRng));
    family.mdps.push_back(buildGridWorldMdp(family.layouts.back(), params, fmt::format("{}[{}]", name, i)));
  }
  return family;
}

EnvironmentFamily makeGridWorldFamily(const GridWorldParams& params, std::uint64_t seed, const std::string& name,
                                      int members) {
  return makeColourGridFamily(params, seed, name, [&](Rng& rng) { return sampleGridWorldLayout(params, rng); },
                              members);
}

FamilyKind gridWorldFamilyKind() {
  const GridWorldParams defaults;
  FamilyKind kind;
  kind.name = "gridworld";
  kind.description = "N×N grids of one-hot colour cells, one absorbing terminal, four moves; w* ~ N(0, I) normalised";
  kind.parameters = {
      {"size", std::int64_t{defaults.size}, "grid side N (S = N²)", 2, 100, {}},
      {"colors", std::int64_t{defaults.numColors}, "number of colours: the feature dimension d", 1, 64, {}},
      layoutsParameter(defaults.numLayouts),
      {"share_min", defaults.shareMin, "colour shares are drawn from U(share_min, share_max), then normalised", 0, 1e6,
       {}},
      {"share_max", defaults.shareMax, "upper end of the colour-share range", 0, 1e6, {}},
      slipParameter(),
      gammaParameter(),
  };
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    const GridWorldParams params = gridWorldParams(spec.parameters);
    params.validate();
    requireFamilyStates(params.numLayouts, static_cast<double>(params.size) * params.size);
    // Four moves; with slip, the intended cell and the two perpendicular ones.
    spec.shape = {.members = params.numLayouts, .states = params.size * params.size, .actions = 4,
                  .successors = params.slip > 0.0 ? 3 : 1, .gamma = params.gamma};
    spec.dimension = params.numColors;
  };
  kind.stateFrame = [](const FamilySpec& spec) {  // tabular features: every cell (any may be a state)
    const int n = spec.parameters.integer("size");
    return gridStateFrame(n, n, 0, false);
  };
  kind.make = [](const FamilySpec& spec, std::uint64_t seed, int members) {
    return makeGridWorldFamily(gridWorldParams(spec.parameters), seed, spec.name, members);
  };
  return kind;
}

}  // namespace hscot
