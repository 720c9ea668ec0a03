#include "hscot/env/FeatureSparseGridWorld.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hscot {

namespace {

/// The kind's parameters as the family's parameter struct.
FeatureSparseGridWorldParams featureSparseParams(const FamilyParameters& p) {
  return {.size = p.integer("size"), .numColors = p.integer("colors"), .colorsMin = p.integer("colors_min"),
          .colorsMax = p.integer("colors_max"), .shareMin = p.number("share_min"), .shareMax = p.number("share_max"),
          .slip = p.number("slip"), .gamma = p.number("gamma"), .numLayouts = p.integer("layouts")};
}

}  // namespace

void FeatureSparseGridWorldParams::validate() const {
  if (size < 2) throwInvalid("size: {} is less than 2 (the terminal and at least one other cell)", size);
  if (numColors < 1) throwInvalid("colors: {} is less than 1", numColors);
  if (colorsMin < 1) throwInvalid("colors_min: {} is less than 1", colorsMin);
  if (colorsMin > colorsMax) throwInvalid("colors_min: {} is more than colors_max = {}", colorsMin, colorsMax);
  if (colorsMax > numColors)
    throwInvalid("colors_max: {} is more than colors = {} (a layout draws at most all d colours)", colorsMax, numColors);
  if (!(shareMin > 0.0 && shareMin <= shareMax) || !std::isfinite(shareMax))
    throwInvalid("share_min: colour shares need 0 < share_min ≤ share_max (finite), got [{}, {}]", shareMin, shareMax);
  if (!(slip >= 0.0 && slip < 0.5)) throwInvalid("slip: {} is not in [0, 0.5)", slip);
  if (!(gamma >= 0.0 && gamma < 1.0)) throwInvalid("gamma: {} is not in [0, 1)", gamma);
  if (numLayouts < 1) throwInvalid("layouts: {} is less than 1", numLayouts);
}

GridWorldParams FeatureSparseGridWorldParams::gridWorld() const {
  return {.size = size, .numColors = numColors, .shareMin = shareMin, .shareMax = shareMax, .slip = slip,
          .gamma = gamma, .numLayouts = numLayouts};
}

FeatureSparseLayout sampleFeatureSparseLayout(const FeatureSparseGridWorldParams& params, Rng& rng) {
  params.validate();
  FeatureSparseLayout out;
  const auto m = static_cast<std::size_t>(rng.integer(params.colorsMin, std::int64_t{params.colorsMax} + 1));
  for (const std::size_t color : rng.sampleWithoutReplacement(static_cast<std::size_t>(params.numColors), m))
    out.palette.push_back(static_cast<int>(color));
  std::sort(out.palette.begin(), out.palette.end());

  const std::vector<double> shares = sampleColourShares(out.palette.size(), params.shareMin, params.shareMax, rng);

  out.layout = GridLayout::filled(params.size, params.size);
  out.layout.colors.resize(out.layout.cells.size());
  for (auto& color : out.layout.colors) color = out.palette[rng.categorical(shares)];
  out.layout.cells[rng.below(out.layout.cells.size())] = Cell::Goal;
  return out;
}

EnvironmentFamily makeFeatureSparseGridWorldFamily(const FeatureSparseGridWorldParams& params, std::uint64_t seed,
                                                   const std::string& name, int members) {
  params.validate();
  return makeColourGridFamily(params.gridWorld(), seed, name,
                              [&](Rng& rng) { return sampleFeatureSparseLayout(params, rng).layout; }, members);
}

FamilyKind featureSparseGridWorldFamilyKind() {
  const FeatureSparseGridWorldParams defaults;
  FamilyKind kind;
  kind.name = "feature-sparse-gridworld";
  kind.description =
      "GridWorld whose layouts each use only colors_min..colors_max of the d colours: no layout spans R^d, the family does";
  kind.parameters = {
      {"size", std::int64_t{defaults.size}, "grid side N (S = N²)", 2, 100, {}},
      {"colors", std::int64_t{defaults.numColors}, "number of colours: the feature dimension d", 1, 64, {}},
      {"colors_min", std::int64_t{defaults.colorsMin}, "fewest colours a layout draws (of the d)", 1, 64, {}},
      {"colors_max", std::int64_t{defaults.colorsMax}, "most colours a layout draws (colors_min ≤ colors_max ≤ colors)",
       1, 64, {}},
      layoutsParameter(defaults.numLayouts),
      {"share_min", defaults.shareMin,
       "the drawn colours' shares are drawn from U(share_min, share_max), then normalised", 0, 1e6, {}},
      {"share_max", defaults.shareMax, "upper end of the colour-share range", 0, 1e6, {}},
      slipParameter(),
      gammaParameter(),
  };
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    const FeatureSparseGridWorldParams params = featureSparseParams(spec.parameters);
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
    return makeFeatureSparseGridWorldFamily(featureSparseParams(spec.parameters), seed, spec.name, members);
  };
  return kind;
}

}  // namespace hscot
