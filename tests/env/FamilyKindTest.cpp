// Family kinds and their parameters: presets equal the generators they name, every parameter is checked, the
// record says how to make the family again, a true-reward override replaces w*.
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hscot {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(FamilyKind, PresetsMakeTheFamiliesOfTheirGenerators) {
  const EnvironmentFamily preset = makeEnvironmentFamily("gridworld", 1340);
  const EnvironmentFamily direct = makeGridWorldFamily(GridWorldParams{}, 1340);
  ASSERT_EQ(preset.size(), direct.size());
  for (std::size_t k = 0; k < preset.size(); ++k) EXPECT_EQ(preset.mdps[k], direct.mdps[k]) << k;
  EXPECT_EQ(preset.trueReward, direct.trueReward);
  EXPECT_EQ(preset.layouts, direct.layouts);

  LavaWorldParams open;
  open.walls = false;
  const EnvironmentFamily lava = makeEnvironmentFamily("lavaworld-open", 7);
  const EnvironmentFamily lavaDirect = makeLavaWorldFamily(open, 7);
  ASSERT_EQ(lava.size(), lavaDirect.size());
  for (std::size_t k = 0; k < lava.size(); ++k) EXPECT_EQ(lava.mdps[k], lavaDirect.mdps[k]) << k;
  EXPECT_EQ(lava.spec.kind, "lavaworld");
  EXPECT_FALSE(lava.spec.parameters.boolean("walls"));
}

TEST(FamilyKind, ParametersChangeTheFamily) {
  FamilySpec spec = namedFamilySpec("gridworld");
  spec.parameters.set("size", std::int64_t{10});
  spec.parameters.set("colors", std::int64_t{8});
  spec.parameters.set("layouts", std::int64_t{100});
  resolveFamilySpec(spec);
  EXPECT_EQ(spec.dimension, 8);
  const EnvironmentFamily family = makeFamily(spec, 5);
  ASSERT_EQ(family.size(), 100u);
  EXPECT_EQ(family.mdps[0].numStates(), 100);
  EXPECT_EQ(family.mdps[0].featureDim(), 8);
  EXPECT_EQ(family.trueReward.size(), 8);
  EXPECT_EQ(family.mdps[3].name(), "gridworld[3]");
}

TEST(FamilyKind, ParametersAreCheckedByTypeRangeAndName) {
  FamilySpec spec = namedFamilySpec("gridworld");
  EXPECT_NE(errorOf([&] { spec.parameters.set("size", std::int64_t{0}); }).find("size: 0 is out of range [2, 100]"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { spec.parameters.set("size", std::string("big")); }).find("size: expected an integer"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { spec.parameters.set("walls", true); }).find("walls: unknown parameter (known: size,"),
            std::string::npos);
  spec.parameters.set("share_min", std::int64_t{1});  // an integer is a number
  EXPECT_EQ(spec.parameters.number("share_min"), 1.0);
  spec.parameters.set("share_max", 0.5);
  EXPECT_NE(errorOf([&] { resolveFamilySpec(spec); }).find("share_min"), std::string::npos);

  FamilySpec huge = namedFamilySpec("gridworld");
  huge.parameters.set("size", std::int64_t{100});
  huge.parameters.set("layouts", std::int64_t{100'000});
  EXPECT_NE(errorOf([&] { resolveFamilySpec(huge); }).find("more than"), std::string::npos);

  FamilySpec crossing = namedFamilySpec("lavacrossing-s9n1");
  crossing.parameters.set("size", std::int64_t{10});
  EXPECT_NE(errorOf([&] { resolveFamilySpec(crossing); }).find("odd"), std::string::npos);
  EXPECT_NE(errorOf([&] { crossing.parameters.set("kind", std::string("lavamaze")); }).find("expected one of"),
            std::string::npos);
}

TEST(FamilyKind, TrueRewardOverride) {
  FamilySpec spec = namedFamilySpec("lavaworld");
  Vector w(4);
  w << 1, -2, 0.5, -0.25;
  spec.trueReward = w;
  resolveFamilySpec(spec);
  EXPECT_EQ(makeFamily(spec, 1).trueReward, w);
  Vector shortW(3);
  shortW << 1, 2, 3;
  spec.trueReward = shortW;
  EXPECT_NE(errorOf([&] { resolveFamilySpec(spec); }).find("true_reward: 3 entries, expected d = 4"), std::string::npos);
}

TEST(FamilyKind, RecordHoldsTheResolvedParameters) {
  FamilySpec spec = namedFamilySpec("lavagap-s6");
  spec.parameters.set("layouts", std::int64_t{3});
  resolveFamilySpec(spec);
  const nlohmann::ordered_json record = familyRecordJson(spec, 9);
  EXPECT_EQ(record["name"], "lavagap-s6");
  EXPECT_EQ(record["kind"], "minigrid-lava");
  EXPECT_EQ(record["seed"], 9);
  EXPECT_EQ(record["parameters"]["size"], 6);
  EXPECT_EQ(record["parameters"]["layouts"], 3);
  EXPECT_EQ(record["parameters"]["reward"], "minigrid-task");
  EXPECT_TRUE(record["true_reward"].is_null());
}

// Asked for its first members only, a generated kind makes just those, each the same as in the whole family (a
// LavaWorld's lava walls follow the whole family's K); the resolved shape bounds every member.
TEST(FamilyKind, TheFirstMembersAreThoseOfTheWholeFamily) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    FamilySpec spec = entry.spec();
    if (!spec.parameters.has("layouts")) continue;
    spec.parameters.set("layouts", std::int64_t{12});
    resolveFamilySpec(spec);
    const EnvironmentFamily whole = makeFamily(spec, 21);
    const EnvironmentFamily first = makeFamily(spec, 21, 5);
    ASSERT_EQ(first.size(), 5U) << entry.name;
    EXPECT_EQ(first.trueReward, whole.trueReward) << entry.name;
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(first.mdps[i], whole.mdps[i]) << entry.name << " member " << i;
      EXPECT_EQ(first.layouts[i].cells, whole.layouts[i].cells) << entry.name << " member " << i;
    }
    EXPECT_EQ(makeFamily(spec, 21, 40).size(), 12U) << entry.name;  // more than K: all K
    const FamilyShape shape = spec.shape;
    EXPECT_EQ(shape.members, 12) << entry.name;
    const FamilyShape made = familyShapeOf(whole);
    EXPECT_LE(made.states, shape.states) << entry.name;
    EXPECT_LE(made.actions, shape.actions) << entry.name;
    EXPECT_LE(made.successors, shape.successors) << entry.name;
    EXPECT_LE(made.gamma, shape.gamma) << entry.name;
  }
  // LavaWorld: the first ⌊K/2⌋ layouts have a lava wall, so the first 5 of 100 differ from a family of 5.
  FamilySpec lava = namedFamilySpec("lavaworld");
  lava.parameters.set("layouts", std::int64_t{100});
  resolveFamilySpec(lava);
  FamilySpec fiveLava = namedFamilySpec("lavaworld");
  fiveLava.parameters.set("layouts", std::int64_t{5});
  resolveFamilySpec(fiveLava);
  EXPECT_NE(makeFamily(lava, 3, 5).layouts[4].cells, makeFamily(fiveLava, 3).layouts[4].cells);
}

TEST(FamilyKind, EveryKindAndPresetResolves) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    const FamilySpec spec = entry.spec();
    EXPECT_GT(spec.dimension, 0) << entry.name;
    EXPECT_EQ(makeFamily(spec, 3).trueReward.size(), spec.dimension) << entry.name;
  }
  EXPECT_NE(errorOf([] { (void)namedFamilySpec("gridwrld"); }).find("unknown environment 'gridwrld' (known: gridworld,"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              FamilySpec files = namedFamilySpec("files");
              resolveFamilySpec(files);
            }).find("paths: is empty"),
            std::string::npos);
}

}  // namespace
}  // namespace hscot
