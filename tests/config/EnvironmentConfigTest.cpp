// The [environment] table: a family's parameters by name, checked and recorded; the config hash covers them and the
// member files' digests; families from files resolved against the config's folder.
#include "hscot/config/CellConfig.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace hscot {
namespace {

std::string environmentConfigError(const std::string& text) {
  try {
    (void)parseCellConfig(text, "cell.toml");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(EnvironmentConfig, ParametersAreReadByName) {
  const CellConfig config = parseCellConfig(R"(
[environment]
family = "lavacrossing-s9n2"
layouts = 200
reward = "lavaworld"
true_reward = [-1, -8, -2, -0.05]
)", "cell.toml");
  const FamilySpec& spec = config.base.environment;
  EXPECT_EQ(spec.name, "lavacrossing-s9n2");
  EXPECT_EQ(spec.kind, "minigrid-lava");
  EXPECT_EQ(spec.parameters.integer("layouts"), 200);
  EXPECT_EQ(spec.parameters.integer("crossings"), 2);  // the preset's
  EXPECT_EQ(spec.parameters.text("reward"), "lavaworld");
  ASSERT_TRUE(spec.trueReward.has_value());
  EXPECT_EQ((*spec.trueReward)(1), -8.0);
  const nlohmann::ordered_json echo = cellConfigJson(config);
  EXPECT_EQ(echo["family"], "lavacrossing-s9n2");
  EXPECT_EQ(echo["environment"]["parameters"]["layouts"], 200);
  EXPECT_EQ(echo["environment"]["true_reward"][1], -8.0);
  EXPECT_EQ(cellName(config), "lavacrossing-s9n2-demonstration");
}

TEST(EnvironmentConfig, TheHashCoversEveryParameter) {
  const std::string base = "[environment]\nfamily = \"gridworld\"\n";
  const std::string h0 = cellConfigHash(parseCellConfig(base, "c.toml"));
  EXPECT_EQ(h0, cellConfigHash(parseCellConfig(base + "size = 6\n", "c.toml")));  // the default, spelled out
  EXPECT_NE(h0, cellConfigHash(parseCellConfig(base + "size = 7\n", "c.toml")));
  EXPECT_NE(h0, cellConfigHash(parseCellConfig(base + "slip = 0.1\n", "c.toml")));
  EXPECT_NE(h0, cellConfigHash(parseCellConfig(base + "true_reward = [1, 0, 0, 0]\n", "c.toml")));
  EXPECT_NE(h0, cellConfigHash(parseCellConfig(base + "name = \"grid\"\n", "c.toml")));
}

TEST(EnvironmentConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(environmentConfigError("[environment]\nsize = 0\n").find("cell.toml: environment.size: 0 is out of range [2, 100]"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\ncolors = 2.5\n").find("cell.toml: environment.colors: expected an integer, got a number"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\nfamily = \"lavaworld\"\ncolors = 3\n").find("unknown key 'environment.colors'"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\nfamily = \"lavagap-s5\"\nkind = \"maze\"\n").find("environment.kind: unknown value"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\nshare_min = 0.9\nshare_max = 0.5\n").find("cell.toml: environment: GridWorld: colour shares"),
            std::string::npos)
      << environmentConfigError("[environment]\nshare_min = 0.9\nshare_max = 0.5\n");
  EXPECT_NE(environmentConfigError("[environment]\ntrue_reward = [1, 2]\n").find("environment.true_reward: 2 entries, expected d = 4"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\ntrue_reward = [0, 0, 0, 0]\n").find("all zeros"), std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\ntrue_reward = [1, \"a\", 0, 0]\n").find("entry 1 is not a number"),
            std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\nname = \"a/b\"\n").find("not a valid family name"), std::string::npos);
  EXPECT_NE(environmentConfigError("[environment]\nfamily = \"files\"\n").find("environment.paths: is empty"), std::string::npos);
}

TEST(EnvironmentConfig, FilesAreResolvedAgainstTheConfigsFolderAndDigested) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hscot-envconfig-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const EnvironmentFamily two = makeEnvironmentFamily("two-mdp", 0);
  for (std::size_t i = 0; i < two.size(); ++i)
    writeMdpDocument({two.mdps[i], two.trueReward, std::nullopt, std::nullopt, std::nullopt, two.layouts[i]},
                     dir / "envs" / ("m" + std::to_string(i) + ".json"));
  writeFileAtomically(dir / "cell.toml", "[environment]\nfamily = \"files\"\nname = \"two\"\npaths = [\"envs\"]\n");
  const CellConfig config = readCellConfig(dir / "cell.toml");
  ASSERT_EQ(config.base.environment.files.size(), 2u);
  EXPECT_EQ(config.base.environment.files[1].source, "envs/m1.json");
  const std::string before = cellConfigHash(config);
  const EnvironmentFamily family = makeConfiguredFamily(config.base);
  ASSERT_EQ(family.size(), 2u);
  EXPECT_EQ(family.mdps[1], two.mdps[1]);
  // Editing a member changes the hash of the config read again.
  writeMdpDocument({two.mdps[0], two.trueReward, std::nullopt, std::nullopt, std::nullopt, std::nullopt},
                   dir / "envs" / "m1.json");
  EXPECT_NE(cellConfigHash(readCellConfig(dir / "cell.toml")), before);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hscot
