#include "hscot/env/BlockedGridWorld.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/GridWorld.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hscot {

namespace {

/// The kind's parameters as the family's parameter struct.
BlockedGridWorldParams blockedGridParams(const FamilyParameters& p) {
  return {.size = p.integer("size"), .numColors = p.integer("colors"), .blockedMin = p.integer("blocked_min"),
          .blockedMax = p.integer("blocked_max"), .shareMin = p.number("share_min"), .shareMax = p.number("share_max"),
          .slip = p.number("slip"), .gamma = p.number("gamma"), .numLayouts = p.integer("layouts")};
}

/// Number of cells whose colour is none of `blocked`.
std::size_t passableCellCount(const std::vector<int>& colors, const std::vector<int>& blocked) {
  std::size_t count = 0;
  for (const int color : colors)
    if (std::find(blocked.begin(), blocked.end(), color) == blocked.end()) ++count;
  return count;
}

}  // namespace

void BlockedGridWorldParams::validate() const {
  if (size < 2) throwInvalid("size: {} is less than 2 (the terminal and at least one other cell)", size);
  if (numColors < 2) throwInvalid("colors: {} is less than 2 (one colour blocked, one passable)", numColors);
  if (blockedMin < 0) throwInvalid("blocked_min: {} is negative", blockedMin);
  if (blockedMin > blockedMax) throwInvalid("blocked_min: {} is more than blocked_max = {}", blockedMin, blockedMax);
  if (blockedMax >= numColors)
    throwInvalid("blocked_max: {} is not less than colors = {} (at least one colour must stay passable)", blockedMax,
                 numColors);
  if (!(shareMin > 0.0 && shareMin <= shareMax) || !std::isfinite(shareMax))
    throwInvalid("share_min: colour shares need 0 < share_min ≤ share_max (finite), got [{}, {}]", shareMin, shareMax);
  if (!(slip >= 0.0 && slip < 0.5)) throwInvalid("slip: {} is not in [0, 0.5)", slip);
  if (!(gamma >= 0.0 && gamma < 1.0)) throwInvalid("gamma: {} is not in [0, 1)", gamma);
  if (numLayouts < 1) throwInvalid("layouts: {} is less than 1", numLayouts);
}

BlockedLayout sampleBlockedLayout(const BlockedGridWorldParams& params, Rng& rng) {
  params.validate();
  const std::vector<double> shares =
      sampleColourShares(static_cast<std::size_t>(params.numColors), params.shareMin, params.shareMax, rng);

  BlockedLayout out;
  out.layout = GridLayout::filled(params.size, params.size);
  out.layout.colors.resize(out.layout.cells.size());
  for (auto& color : out.layout.colors) color = static_cast<int>(rng.categorical(shares));

  const auto b = static_cast<std::size_t>(rng.integer(params.blockedMin, std::int64_t{params.blockedMax} + 1));
  for (const std::size_t color : rng.sampleWithoutReplacement(static_cast<std::size_t>(params.numColors), b))
    out.blocked.push_back(static_cast<int>(color));
  // The longest prefix of the drawn order that leaves two passable cells, the terminal and one other state (the
  // whole draw unless the grid is tiny; size ≥ 2 leaves at least four cells with nothing blocked).
  while (!out.blocked.empty() && passableCellCount(out.layout.colors, out.blocked) < 2) out.blocked.pop_back();

  std::vector<std::size_t> passable;
  for (std::size_t cell = 0; cell < out.layout.cells.size(); ++cell) {
    int& color = out.layout.colors[cell];
    if (std::find(out.blocked.begin(), out.blocked.end(), color) != out.blocked.end()) {
      out.layout.cells[cell] = Cell::Wall;
      color = -1;
    } else {
      passable.push_back(cell);
    }
  }
  out.layout.cells[passable[rng.below(passable.size())]] = Cell::Goal;
  return out;
}

GridWorldParams BlockedGridWorldParams::gridWorld() const {
  return {.size = size, .numColors = numColors, .shareMin = shareMin, .shareMax = shareMax, .slip = slip,
          .gamma = gamma, .numLayouts = numLayouts};
}

Mdp buildBlockedGridWorldMdp(const GridLayout& layout, const BlockedGridWorldParams& params, std::string name) {
  params.validate();
  return buildGridWorldMdp(layout, params.gridWorld(), std::move(name));  // walls are not states
}

EnvironmentFamily makeBlockedGridWorldFamily(const BlockedGridWorldParams& params, std::uint64_t seed,
                                             const std::string& name, int members) {
  params.validate();
  return makeColourGridFamily(params.gridWorld(), seed, name,
                              [&](Rng& rng) { return sampleBlockedLayout(params, rng).layout; }, members);
}

FamilyKind blockedGridWorldFamilyKind() {
  const BlockedGridWorldParams defaults;
  FamilyKind kind;
  kind.name = "blocked-gridworld";
  kind.description =
      "GridWorld whose layouts each wall off every cell of blocked_min..blocked_max random colours: dynamics differ";
  kind.parameters = {
      {"size", std::int64_t{defaults.size}, "grid side N (S = N² minus the walls)", 2, 100, {}},
      {"colors", std::int64_t{defaults.numColors}, "number of colours: the feature dimension d", 2, 64, {}},
      {"blocked_min", std::int64_t{defaults.blockedMin}, "fewest colours a layout turns into wall", 0, 63, {}},
      {"blocked_max", std::int64_t{defaults.blockedMax},
       "most colours a layout turns into wall (blocked_min ≤ blocked_max < colors)", 0, 63, {}},
      layoutsParameter(defaults.numLayouts),
      {"share_min", defaults.shareMin, "colour shares are drawn from U(share_min, share_max), then normalised", 0, 1e6,
       {}},
      {"share_max", defaults.shareMax, "upper end of the colour-share range", 0, 1e6, {}},
      slipParameter(),
      gammaParameter(),
  };
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    const BlockedGridWorldParams params = blockedGridParams(spec.parameters);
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
    return makeBlockedGridWorldFamily(blockedGridParams(spec.parameters), seed, spec.name, members);
  };
  return kind;
}

}  // namespace hscot
