#include "hscot/env/LayoutMdp.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaFeatures.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/MinigridLava.hpp"

#include <array>
#include <utility>

namespace hscot {
namespace {

constexpr std::array<std::pair<LayoutFormat, std::string_view>, 3> kFormatNames{
    {{LayoutFormat::Auto, "auto"}, {LayoutFormat::Ascii, "ascii"}, {LayoutFormat::Minigrid, "minigrid"}}};
constexpr std::array<std::pair<LayoutRules, std::string_view>, 4> kRulesNames{{{LayoutRules::Auto, "auto"},
                                                                               {LayoutRules::GridWorld, "gridworld"},
                                                                               {LayoutRules::LavaWorld, "lavaworld"},
                                                                               {LayoutRules::MinigridLava, "minigrid-lava"}}};

/// Makes the agent's cell the only start state of an MDP over labelled (x, y[, direction]) states.
Mdp startAtAgent(const Mdp& mdp, const AgentPose& agent, bool oriented) {
  MdpSpec spec = mdp.spec();
  spec.startDistribution = Vector::Zero(spec.numStates);
  for (StateId s = 0; s < spec.numStates; ++s) {
    const StateLabel& label = spec.labels[static_cast<std::size_t>(s)];
    if (label.x == agent.x && label.y == agent.y && (!oriented || label.direction == agent.direction))
      spec.startDistribution(s) = 1.0;
  }
  if (spec.startDistribution.sum() != 1.0)
    throwInvalid("the agent's cell ({}, {}) is not a single walkable state", agent.x, agent.y);
  for (const StateId t : spec.terminals)
    if (spec.startDistribution(t) > 0.0) throwInvalid("the agent starts on a terminal cell ({}, {})", agent.x, agent.y);
  return Mdp(std::move(spec));
}

}  // namespace

std::string_view toString(LayoutFormat format) {
  for (const auto& [f, name] : kFormatNames)
    if (f == format) return name;
  return "unknown";
}

std::string_view toString(LayoutRules rules) {
  for (const auto& [r, name] : kRulesNames)
    if (r == rules) return name;
  return "unknown";
}

std::optional<LayoutFormat> layoutFormatFromString(std::string_view name) {
  for (const auto& [f, text] : kFormatNames)
    if (text == name) return f;
  return std::nullopt;
}

std::optional<LayoutRules> layoutRulesFromString(std::string_view name) {
  for (const auto& [r, text] : kRulesNames)
    if (text == name) return r;
  return std::nullopt;
}

LayoutFormat detectLayoutFormat(std::string_view text) {
  const std::size_t start = text.find_first_not_of("\r\n");
  if (start != std::string_view::npos && text.substr(start, 2) == "WG") return LayoutFormat::Minigrid;
  return LayoutFormat::Ascii;
}

LayoutMdp mdpFromLayoutText(std::string_view text, const LayoutMdpOptions& options) {
  const LayoutFormat format = options.format == LayoutFormat::Auto ? detectLayoutFormat(text) : options.format;
  GridLayout layout = format == LayoutFormat::Minigrid ? parseMinigridLayout(text) : parseAsciiLayout(text);
  LayoutRules rules = options.rules;
  if (rules == LayoutRules::Auto)
    rules = format == LayoutFormat::Minigrid ? LayoutRules::MinigridLava
            : layout.colors.empty()          ? LayoutRules::LavaWorld
                                             : LayoutRules::GridWorld;
  const int goals = layout.count(Cell::Goal);
  if (goals == 0) throwInvalid("the layout has no goal cell (G, or A-J under gridworld rules)");

  std::optional<Vector> trueReward;
  std::optional<Mdp> mdp;
  switch (rules) {
    case LayoutRules::GridWorld: {
      if (layout.count(Cell::Lava) > 0) throwInvalid("gridworld rules: the layout has lava cells (L), which GridWorld has not");
      for (int y = 0; y < layout.height; ++y)
        for (int x = 0; x < layout.width; ++x)
          if (layout.at(x, y) != Cell::Wall && layout.colorAt(x, y) < 0)
            throwInvalid("gridworld rules: cell ({}, {}) (line {}, column {}) has no colour (expected 0-9 or A-J)", x, y,
                         y + 1, x + 1);
      GridWorldParams params;
      params.numColors = options.colors;
      params.gamma = options.gamma;
      params.slip = options.slip;
      mdp = buildGridWorldMdp(layout, params, options.name);
      break;
    }
    case LayoutRules::LavaWorld: {
      if (!layout.colors.empty()) throwInvalid("lavaworld rules: the layout has colour cells, which LavaWorld has not");
      if (goals != 1) throwInvalid("lavaworld rules: the layout has {} goal cells, expected exactly 1", goals);
      LavaWorldParams params;
      params.gamma = options.gamma;
      params.slip = options.slip;
      if (!(params.slip >= 0.0 && params.slip < 0.5)) throwInvalid("slip must be in [0, 0.5), got {}", params.slip);
      mdp = buildLavaWorldMdp(layout, params, options.name);
      trueReward = lavaTrueReward();
      break;
    }
    case LayoutRules::MinigridLava:
    case LayoutRules::Auto: {
      if (!layout.colors.empty())
        throwInvalid("minigrid-lava rules: the layout has colour cells, which Minigrid's lava rooms have not");
      if (goals != 1) throwInvalid("minigrid-lava rules: the layout has {} goal cells, expected exactly 1", goals);
      MinigridLavaParams params;
      params.gamma = options.gamma;
      mdp = buildMinigridLavaMdp(layout, params, options.name);
      trueReward = minigridTaskTrueReward();
      break;
    }
  }
  if (layout.agent && rules != LayoutRules::MinigridLava) *mdp = startAtAgent(*mdp, *layout.agent, false);
  if (!options.featureNames.empty()) {
    if (static_cast<int>(options.featureNames.size()) != mdp->featureDim())
      throwInvalid("feature_names: {} names, expected d = {} ({} rules)", options.featureNames.size(),
                   mdp->featureDim(), toString(rules));
    MdpSpec spec = mdp->spec();
    spec.featureNames = options.featureNames;
    *mdp = Mdp(std::move(spec));
  }
  return LayoutMdp{std::move(*mdp), std::move(layout), format, rules, std::move(trueReward)};
}

}  // namespace hscot
