// Layout texts as MDPs: format and rule detection, each rule's MDP equals the family generator's, agents start,
// bad layouts are errors; and the MDP JSON layout field is checked against the transitions.
#include "hscot/env/LayoutConsistency.hpp"
#include "hscot/env/LayoutMdp.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/MinigridLava.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hscot {
namespace {

std::string errorOf(std::string_view text, LayoutMdpOptions options = {}) {
  try {
    (void)mdpFromLayoutText(text, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(LayoutMdp, EveryRegisteredLayoutRebuildsItsMdp) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    SCOPED_TRACE(entry.name);
    const EnvironmentFamily family = entry.make(11);
    for (std::size_t k = 0; k < 3 && k < family.size(); ++k) {
      LayoutMdpOptions options;
      options.name = family.mdps[k].name();
      options.colors = family.mdps[k].featureDim();
      const bool minigrid = entry.kind == "minigrid-lava";
      const std::string text = minigrid ? toMinigridLayout(family.layouts[k]) : toAsciiLayout(family.layouts[k]);
      const LayoutMdp built = mdpFromLayoutText(text, options);
      EXPECT_EQ(built.format, minigrid ? LayoutFormat::Minigrid : LayoutFormat::Ascii);
      if (entry.kind == "two-mdp") continue;  // red/blue features, not GridWorld's one-hot colour order
      EXPECT_EQ(built.mdp, family.mdps[k]) << k;
      EXPECT_NO_THROW(checkLayoutMatchesMdp(built.layout, built.mdp));
      if (entry.kind == "gridworld") {
        EXPECT_FALSE(built.trueReward.has_value());
      }
      if (minigrid) {
        EXPECT_EQ(*built.trueReward, minigridTaskTrueReward());
      }
    }
  }
}

TEST(LayoutMdp, TheAgentIsTheStart) {
  const LayoutMdp built = mdpFromLayoutText("#####\n#..v#\n#.L.#\n#..G#\n#####\n", {});
  EXPECT_EQ(built.rules, LayoutRules::LavaWorld);
  const Vector& start = built.mdp.startDistribution();
  EXPECT_EQ(start.sum(), 1.0);
  for (StateId s = 0; s < built.mdp.numStates(); ++s)
    if (start(s) > 0) {
      EXPECT_EQ(built.mdp.label(s), (StateLabel{3, 1, -1}));
    }
}

TEST(LayoutMdp, BadLayoutsAreErrors) {
  EXPECT_NE(errorOf("#####\n#>..#\n#####\n").find("no goal cell"), std::string::npos);
  EXPECT_NE(errorOf("#####\n#G.G#\n#####\n").find("2 goal cells, expected exactly 1"), std::string::npos);
  EXPECT_NE(errorOf("0123\n01A4\n").find("colour 4, expected 0..3"), std::string::npos);
  LayoutMdpOptions grid;
  grid.rules = LayoutRules::GridWorld;
  EXPECT_NE(errorOf("01L\n01A\n", grid).find("lava"), std::string::npos);
  EXPECT_NE(errorOf("01.\n01A\n", grid).find("cell (2, 0) (line 1, column 3) has no colour"), std::string::npos);
  EXPECT_NE(errorOf("WGWGWG\nWG??WG\nWGWGWG").find("row 2 cell 2: unsupported object"), std::string::npos);
  EXPECT_NE(errorOf("#####\n#>.G#\n####\n").find("line 3 has 4 cells"), std::string::npos);
}

TEST(LayoutMdp, FeatureNamesAndCellKindsComeFromTheText) {
  LayoutMdpOptions options;
  options.rules = LayoutRules::GridWorld;
  options.colors = 2;
  options.featureNames = {"grass", "mud"};
  const LayoutMdp grid = mdpFromLayoutText("0011\n01A1\n", options);
  EXPECT_EQ(grid.mdp.featureNames(), (std::vector<std::string>{"grass", "mud"}));
  for (StateId s = 0; s < grid.mdp.numStates(); ++s)
    EXPECT_EQ(grid.mdp.kind(s), grid.mdp.isTerminal(s) ? StateKind::Goal : StateKind::Floor) << s;
  options.featureNames = {"grass"};
  EXPECT_NE(errorOf("0011\n01A1\n", options).find("feature_names: 1 names, expected d = 2"), std::string::npos);
  // Passable lava is a hazard under lavaworld rules, terminal lava a failure under minigrid-lava rules.
  LayoutMdpOptions lava;
  lava.rules = LayoutRules::LavaWorld;
  const LayoutMdp passable = mdpFromLayoutText("#####\n#.LG#\n#####\n", lava);
  lava.rules = LayoutRules::MinigridLava;
  const LayoutMdp terminal = mdpFromLayoutText("#####\n#>LG#\n#####\n", lava);
  const auto kinds = [](const Mdp& mdp) {
    std::set<StateKind> out;
    for (StateId s = 0; s < mdp.numStates(); ++s) out.insert(mdp.kind(s));
    return out;
  };
  EXPECT_EQ(kinds(passable.mdp), (std::set<StateKind>{StateKind::Floor, StateKind::Hazard, StateKind::Goal}));
  EXPECT_EQ(kinds(terminal.mdp), (std::set<StateKind>{StateKind::Floor, StateKind::Failure, StateKind::Goal}));
}

TEST(LayoutConsistency, AJsonLayoutThatContradictsTheTransitionsIsRejected) {
  const EnvironmentFamily family = makeEnvironmentFamily("lavaworld", 3);
  MdpDocument document{family.mdps[0], family.trueReward, std::nullopt, std::nullopt, std::nullopt, family.layouts[0]};
  nlohmann::json json = nlohmann::json::parse(toJson(document).dump());
  EXPECT_NO_THROW((void)mdpDocumentFromJson(json));
  // Move the goal in the picture only.
  std::string row = json["layout"][3];
  const auto goalRow = [&] {
    for (std::size_t y = 0; y < json["layout"].size(); ++y)
      if (json["layout"][y].get<std::string>().find('G') != std::string::npos) return y;
    return std::size_t{0};
  }();
  std::string goalLine = json["layout"][goalRow];
  goalLine[goalLine.find('G')] = '.';
  json["layout"][goalRow] = goalLine;
  row = json["layout"][1];
  row[1] = 'G';
  json["layout"][1] = row;
  try {
    (void)mdpDocumentFromJson(json);
    ADD_FAILURE() << "a contradicting layout was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("layout: does not match the transitions"), std::string::npos) << error.what();
  }
  // A layout with a wall where a state stands.
  nlohmann::json walled = nlohmann::json::parse(toJson(document).dump());
  std::string inner = walled["layout"][2];
  inner[2] = '#';
  walled["layout"][2] = inner;
  EXPECT_THROW((void)mdpDocumentFromJson(walled), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
