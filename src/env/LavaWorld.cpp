#include "hscot/env/LavaWorld.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/LavaFeatures.hpp"

#include <cmath>

namespace hscot {

namespace {

/// The kind's resolved parameters as the family's parameter struct.
LavaWorldParams lavaWorldParams(const FamilyParameters& p) {
  return {.size = p.integer("size"), .walls = p.boolean("walls"), .gamma = p.number("gamma"),
          .slip = p.number("slip"), .numLayouts = p.integer("layouts"),
          .lavaWallShare = p.number("lava_wall_share"), .lavaShare = p.number("lava_share")};
}

}  // namespace

void LavaWorldParams::validate() const {
  if (size < 4) throwInvalid("LavaWorld: size must be at least 4, got {}", size);
  if (numLayouts < 1) throwInvalid("LavaWorld: layouts (numLayouts) must be at least 1, got {}", numLayouts);
  if (!(lavaWallShare >= 0.0 && lavaWallShare <= 1.0))
    throwInvalid("LavaWorld: lava_wall_share must be in [0, 1], got {}", lavaWallShare);
  if (!(lavaShare >= 0.0 && lavaShare <= 0.9))
    throwInvalid("LavaWorld: lava_share must be in [0, 0.9], got {}", lavaShare);
  if (!(slip >= 0.0 && slip < 0.5)) throwInvalid("LavaWorld: slip must be in [0, 0.5), got {}", slip);
  if (!(gamma >= 0.0 && gamma < 1.0)) throwInvalid("LavaWorld: gamma must be in [0, 1), got {}", gamma);
}

GridLayout sampleLavaWorldLayout(const LavaWorldParams& params, LavaLayoutKind kind, Rng& rng) {
  params.validate();
  const int n = params.size;
  GridLayout layout = GridLayout::filled(n, n);
  if (params.walls) layout.addOuterWall();
  const int interiorSpan = n - 2;  // interior indices are 1..n−2

  if (kind == LavaLayoutKind::LavaWall) {
    const bool vertical = rng.uniform() < 0.5;
    const int line = static_cast<int>(rng.integer(1, n - 1));
    const int holes = static_cast<int>(rng.integer(1, 3));
    std::vector<bool> isHole(static_cast<std::size_t>(interiorSpan), false);
    for (const std::size_t h : rng.sampleWithoutReplacement(static_cast<std::size_t>(interiorSpan),
                                                           static_cast<std::size_t>(holes)))
      isHole[h] = true;
    for (int k = 0; k < interiorSpan; ++k) {
      if (isHole[static_cast<std::size_t>(k)]) continue;
      if (vertical) layout.set(line, 1 + k, Cell::Lava);
      else layout.set(1 + k, line, Cell::Lava);
    }
    std::vector<int> goalRows;
    for (int y = 1; y <= n - 2; ++y)
      if (layout.at(n - 2, y) != Cell::Lava) goalRows.push_back(y);
    layout.set(n - 2, goalRows[static_cast<std::size_t>(rng.below(goalRows.size()))], Cell::Goal);
  } else {
    std::vector<std::pair<int, int>> candidates;
    for (int y = 1; y <= n - 2; ++y)
      for (int x = 1; x <= n - 2; ++x)
        if (!(x == 1 && y == 1)) candidates.emplace_back(x, y);
    // ⌊n·share⌋; the 1e-9 keeps the default share 1/3 at exactly ⌊n/3⌋ despite rounding of 1/3.
    const auto lavaCount = static_cast<std::size_t>(std::floor(static_cast<double>(candidates.size()) * params.lavaShare + 1e-9));
    const auto order = rng.sampleWithoutReplacement(candidates.size(), lavaCount);
    std::vector<bool> isLava(candidates.size(), false);
    for (const std::size_t i : order) {
      isLava[i] = true;
      layout.set(candidates[i].first, candidates[i].second, Cell::Lava);
    }
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (!isLava[i]) rest.push_back(i);
    const auto goal = candidates[rest[static_cast<std::size_t>(rng.below(rest.size()))]];
    layout.set(goal.first, goal.second, Cell::Goal);
  }
  return layout;
}

Mdp buildLavaWorldMdp(const GridLayout& layout, const LavaWorldParams& params, std::string name) {
  FourMoveGridOptions options;
  options.gamma = params.gamma;
  options.slip = params.slip;
  options.name = std::move(name);
  options.featureNames = lavaFeatureNames();
  return buildFourMoveGridMdp(layout, lavaCellFeatures(layout), options);
}

EnvironmentFamily makeLavaWorldFamily(const LavaWorldParams& params, std::uint64_t seed, const std::string& name,
                                      int members) {
  params.validate();
  const Rng root(seed);
  EnvironmentFamily family;
  family.name = !name.empty() ? name : params.walls ? "lavaworld" : "lavaworld-open";
  family.seed = seed;
  family.trueReward = lavaTrueReward();
  const auto wallLayouts = static_cast<int>(std::floor(params.numLayouts * params.lavaWallShare));
  for (int i = 0; i < membersToMake(params.numLayouts, members); ++i) {
    Rng layoutRng = root.child("layout", {static_cast<std::uint64_t>(i)});
    const auto kind = i < wallLayouts ? LavaLayoutKind::LavaWall : LavaLayoutKind::RandomLava;
    family.layouts.push_back(sampleLavaWorldLayout(params, kind, layoutRng));
    family.mdps.push_back(buildLavaWorldMdp(family.layouts.back(), params, fmt::format("{}[{}]", family.name, i)));
  }
  return family;
}

FamilyKind lavaWorldFamilyKind() {
  const LavaWorldParams defaults;
  FamilyKind kind;
  kind.name = "lavaworld";
  kind.description = "N×N boards with passable, costly lava and one goal, four moves, the four lava features";
  kind.parameters = {
      {"size", std::int64_t{defaults.size}, "board side N, outer ring included", 4, 100, {}},
      {"walls", defaults.walls, "the outer ring is wall (S = (N−2)²); false: floor (S = N², the authors' as-run board)",
       -1, 1, {}},
      layoutsParameter(defaults.numLayouts),
      {"lava_wall_share", defaults.lavaWallShare, "fraction of the layouts (the first ones) with a lava wall", 0, 1, {}},
      {"lava_share", defaults.lavaShare, "random-lava layouts: fraction of the interior cells that are lava", 0, 0.9,
       {}},
      slipParameter(),
      gammaParameter(),
  };
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    const LavaWorldParams params = lavaWorldParams(spec.parameters);
    params.validate();
    requireFamilyStates(params.numLayouts, static_cast<double>(params.size) * params.size);
    // Four moves; with slip, the intended cell and the two perpendicular ones.
    spec.shape = {.members = params.numLayouts, .states = params.size * params.size, .actions = 4,
                  .successors = params.slip > 0.0 ? 3 : 1, .gamma = params.gamma};
    spec.dimension = kLavaFeatureDim;
  };
  kind.stateFrame = [](const FamilySpec& spec) {  // tabular features: the cells inside the walls, if any
    const int n = spec.parameters.integer("size");
    return gridStateFrame(n, n, spec.parameters.boolean("walls") ? 1 : 0, false);
  };
  kind.make = [](const FamilySpec& spec, std::uint64_t seed, int members) {
    return makeLavaWorldFamily(lavaWorldParams(spec.parameters), seed, spec.name, members);
  };
  return kind;
}

}  // namespace hscot
