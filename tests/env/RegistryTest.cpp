// The registry: every entry builds and is deterministic in its seed; unknown names are reported with the known ones.
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hscot {
namespace {

TEST(Registry, NamesAreUniqueAndIncludeThePapersFamilies) {
  std::set<std::string> names;
  for (const RegistryEntry& entry : environmentRegistry()) {
    EXPECT_TRUE(names.insert(entry.name).second) << entry.name;
    EXPECT_FALSE(entry.description.empty());
  }
  for (const char* name : {"gridworld", "lavaworld", "lavaworld-open", "lavagap-s5", "lavagap-s6", "lavagap-s7",
                           "lavacrossing-s9n1", "lavacrossing-s9n2", "lavacrossing-s9n3", "lavacrossing-s11n5",
                           "two-mdp"})
    EXPECT_TRUE(names.count(name)) << name;
}

TEST(Registry, EveryEntryBuildsWithLayoutsAndASharedReward) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    SCOPED_TRACE(entry.name);
    const EnvironmentFamily family = entry.make(42);
    EXPECT_EQ(family.name, entry.name);
    EXPECT_EQ(family.seed, 42U);
    ASSERT_GT(family.size(), 0U);
    EXPECT_EQ(family.layouts.size(), family.size());
    for (const Mdp& mdp : family.mdps) EXPECT_EQ(mdp.featureDim(), family.trueReward.size());
  }
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  try {
    (void)makeEnvironmentFamily("gridwrld");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("unknown environment 'gridwrld'"), std::string::npos);
    EXPECT_NE(message.find("gridworld"), std::string::npos);
  }
}

TEST(Registry, SameSeedGivesByteIdenticalExports) {
  for (const char* name : {"gridworld", "lavaworld", "lavacrossing-s9n2"}) {
    SCOPED_TRACE(name);
    const EnvironmentFamily a = makeEnvironmentFamily(name, 1340);
    const EnvironmentFamily b = makeEnvironmentFamily(name, 1340);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const MdpDocument da{a.mdps[i], a.trueReward, a.seed, a.name, static_cast<int>(i), a.layouts[i]};
      const MdpDocument db{b.mdps[i], b.trueReward, b.seed, b.name, static_cast<int>(i), b.layouts[i]};
      ASSERT_EQ(toJson(da).dump(), toJson(db).dump());
    }
  }
}

TEST(Registry, SolutionsDoNotDependOnTheThreadCount) {
  const EnvironmentFamily family = makeEnvironmentFamily("gridworld", 1337);
  const auto one = solveFamily(family, 1);
  const auto many = solveFamily(family, 3);
  for (std::size_t i = 0; i < family.size(); ++i) {
    EXPECT_EQ(one[i].optimal.values, many[i].optimal.values);
    EXPECT_EQ(one[i].optimal.q, many[i].optimal.q);
    EXPECT_EQ(one[i].successorFeatures.action, many[i].successorFeatures.action);
  }
}

}  // namespace
}  // namespace hscot
