// Tabular features (environment.features = "state"): d = the positions the members share, one-hot φ, w* in the
// family's own reward order, the config key's errors, a cell end to end (same bytes at one and two threads) and the
// result file's round trip.
#include "hscot/env/StateFeatures.hpp"

#include "hscot/config/CellConfig.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/MemoryFamily.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/results/ResultConfig.hpp"
#include "hscot/run/CellRun.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

namespace hscot {
namespace {

EnvironmentFamily tabularFamily(const std::string& name, const std::vector<std::pair<std::string, ParameterValue>>& set,
                                int members = 0) {
  FamilySpec spec = namedFamilySpec(name);
  for (const auto& [key, value] : set) spec.parameters.set(key, value);
  spec.features = FeatureKind::State;
  resolveFamilySpec(spec);
  return makeFamily(spec, 1337, members);
}

/// Every state's φ is one indicator, each member's states have distinct ones, and the indicator is the state's
/// position (y·width + x) in a grid `width` wide without a ring of `ring` cells.
void expectOneHotCells(const EnvironmentFamily& family, int width, int ring, int d) {
  ASSERT_EQ(family.spec.dimension, d);
  ASSERT_EQ(family.trueReward.size(), d);
  for (const Mdp& mdp : family.mdps) {
    ASSERT_EQ(mdp.featureDim(), d);
    std::set<Eigen::Index> columns;
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      Eigen::Index column = 0;
      EXPECT_DOUBLE_EQ(mdp.features().row(s).maxCoeff(&column), 1.0);
      EXPECT_DOUBLE_EQ(mdp.features().row(s).sum(), 1.0);
      EXPECT_TRUE(columns.insert(column).second) << mdp.name() << " state " << s;
      const StateLabel& label = mdp.label(s);
      const int inner = width - 2 * ring;
      EXPECT_EQ(column, (label.y - ring) * inner + (label.x - ring)) << mdp.name() << " state " << s;
    }
  }
}

/// w*_tab orders member 0's states as the family's own reward does, and has the family's ‖w*‖₂.
void expectFamilyRewardOrder(const EnvironmentFamily& own, const EnvironmentFamily& tabular) {
  const Vector r = own.mdps.front().stateRewards(own.trueReward);
  const Vector t = tabular.mdps.front().stateRewards(tabular.trueReward);
  ASSERT_EQ(r.size(), t.size());
  for (Eigen::Index s = 0; s < r.size(); ++s)
    for (Eigen::Index u = 0; u < r.size(); ++u) EXPECT_EQ(r(s) < r(u), t(s) < t(u)) << s << " " << u;
  EXPECT_NEAR(tabular.trueReward.norm(), own.trueReward.norm(), 1e-12);
}

TEST(StateFeatures, GridWorldHasOneIndicatorPerCell) {
  const EnvironmentFamily family = tabularFamily("gridworld", {{"size", std::int64_t{5}}, {"layouts", std::int64_t{6}}});
  expectOneHotCells(family, 5, 0, 25);
  EXPECT_EQ(family.mdps.front().featureNames()[7], "x2y1");
  FamilySpec own = namedFamilySpec("gridworld");
  own.parameters.set("size", std::int64_t{5});
  own.parameters.set("layouts", std::int64_t{6});
  resolveFamilySpec(own);
  expectFamilyRewardOrder(makeFamily(own, 1337), family);
}

TEST(StateFeatures, LavaWorldIndexesTheCellsInsideItsWalls) {
  const EnvironmentFamily walled = tabularFamily("lavaworld", {{"layouts", std::int64_t{4}}});
  expectOneHotCells(walled, 8, 1, 36);
  expectFamilyRewardOrder(makeEnvironmentFamily("lavaworld"), walled);
  expectOneHotCells(tabularFamily("lavaworld-open", {{"layouts", std::int64_t{2}}}), 8, 0, 64);
  // The first members of the family, alone, have the same feature space and w*.
  const EnvironmentFamily first = tabularFamily("lavaworld", {{"layouts", std::int64_t{4}}}, 1);
  EXPECT_EQ(first.size(), 1U);
  EXPECT_EQ(first.trueReward, walled.trueReward);
}

TEST(StateFeatures, MinigridIndexesCellAndDirection) {
  const EnvironmentFamily family = tabularFamily("lavagap-s5", {{"layouts", std::int64_t{3}}});
  ASSERT_EQ(family.spec.dimension, 4 * 3 * 3);
  for (const Mdp& mdp : family.mdps)
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      Eigen::Index column = 0;
      mdp.features().row(s).maxCoeff(&column);
      const StateLabel& l = mdp.label(s);
      EXPECT_EQ(column, ((l.y - 1) * 3 + (l.x - 1)) * 4 + l.direction);
    }
}

TEST(StateFeatures, BuiltInMemberFamiliesUseTheirStatesPositions) {
  const EnvironmentFamily two = tabularFamily("two-mdp", {});
  expectOneHotCells(two, 3, 0, 6);
  expectFamilyRewardOrder(makeEnvironmentFamily("two-mdp"), two);
  // Unlabelled members are matched by index.
  MdpSpec spec;
  spec.numStates = 2;
  spec.numActions = 1;
  spec.transitions = {{{1, 1.0}}, {{1, 1.0}}};
  spec.features = Matrix::Identity(2, 2);
  spec.terminals = {1};
  const Mdp mdp(spec);
  const EnvironmentFamily byIndex = familyFromMdps({mdp, mdp}, Vector::Ones(2), "pair", FeatureKind::State);
  EXPECT_EQ(byIndex.spec.dimension, 2);
  EXPECT_EQ(byIndex.mdps[1].featureNames()[1], "s1");
  spec.numStates = 3;
  spec.transitions = {{{2, 1.0}}, {{2, 1.0}}, {{2, 1.0}}};
  spec.features = Matrix::Identity(3, 2);
  spec.terminals = {2};
  try {
    (void)familyFromMdps({mdp, Mdp(spec)}, Vector::Ones(2), "pair", FeatureKind::State);
    ADD_FAILURE() << "members of 2 and 3 states share no state space";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "features: \"state\" matches unlabelled members' states by index, but member 1 has 3 states and "
                 "member 0 has 2");
  }
}

std::string configError(const std::string& text) {
  try {
    (void)parseCellConfig(text, "cell.toml");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(StateFeatures, TheConfigKeyNamesItsFileAndKey) {
  EXPECT_EQ(configError("[environment]\nfeatures = \"cells\"\n"),
            "cell.toml: environment.features: unknown feature kind 'cells' (known: family, state)");
  EXPECT_EQ(configError("[environment]\nfeatures = 3\n"),
            "cell.toml: environment.features: expected a string, got an integer");
  EXPECT_EQ(configError("[environment]\nfeatures = \"state\"\ntrue_reward = [1, 2]\n"),
            "cell.toml: environment.true_reward: 2 entries, expected d = 36 (the family's feature dimension)");
  const CellConfig config = parseCellConfig("[environment]\nfeatures = \"state\"\nsize = 10\n", "cell.toml");
  EXPECT_EQ(config.base.environment.dimension, 100);
  EXPECT_EQ(config.base.environment.features, FeatureKind::State);
}

constexpr const char* kTabularCell = R"(
[environment]
family = "gridworld"
size = 4
count = 8
features = "state"
[feedback]
modalities = ["comparison"]
trajs_per_state = 6
max_horizon = 30
total_budget = 200
[teaching]
methods = ["hscot", "uniform", "hscot-implication", "scot-largest", "scot-random"]
uniform_trials = 2
)";

TEST(StateFeatures, ACellRunsEndToEndWithTheSameBytesAtAnyThreadCount) {
  CellConfig config = parseCellConfig(kTabularCell, "tabular.toml");
  config.base.threads = 1;
  const nlohmann::ordered_json one = toJson(runCell(config));
  config.base.threads = 2;
  const std::string two = toJson(runCell(config)).dump();
  EXPECT_EQ(one.dump(), two);
  EXPECT_EQ(one["config"]["environment"]["features"], "state");
  EXPECT_EQ(one["true_reward"].size(), 16U);
  // The result file's config is the config it ran: the same hash, tabular features again.
  const CellConfig back = cellConfigFromResult(nlohmann::json::parse(two), "tabular.json", {});
  EXPECT_EQ(back.base.environment.features, FeatureKind::State);
  EXPECT_EQ(cellConfigHash(back), cellConfigHash(config));
}

}  // namespace
}  // namespace hscot
