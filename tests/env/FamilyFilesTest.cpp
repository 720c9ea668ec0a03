// Families from files: an exported family read back is the same family; order, globs, folders and family files;
// every rule about d, γ, w* and bad paths is an error naming the file.
#include "hscot/core/AtomicFile.hpp"
#include "hscot/env/FamilyFiles.hpp"
#include "hscot/env/FamilyPack.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

namespace hscot {
namespace {

namespace fs = std::filesystem;

class FamilyFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("hscot-files-") + info->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes members [0, count) of `family` as dir/<sub>/m-NN.json.
  void exportMembers(const EnvironmentFamily& family, std::size_t count, const std::string& sub) {
    for (std::size_t i = 0; i < count; ++i) {
      MdpDocument document{family.mdps[i], family.trueReward, family.seed, family.name, static_cast<int>(i),
                           family.layouts[i]};
      writeMdpDocument(document, dir_ / sub / fmt::format("m-{:02}.json", i));
    }
  }

  FamilySpec filesSpec(std::vector<std::string> paths) const {
    FamilySpec spec = namedFamilySpec("files");
    spec.parameters.set("paths", std::move(paths));
    return spec;
  }

  std::string errorOf(FamilySpec spec) const {
    try {
      resolveFamilySpec(spec, dir_);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "(no error)";
  }

  fs::path dir_;
};

TEST_F(FamilyFilesTest, AnExportedFamilyReadsBackIdentical) {
  const EnvironmentFamily original = makeEnvironmentFamily("lavaworld", 1341);
  exportMembers(original, 12, "envs");
  FamilySpec spec = filesSpec({"envs"});
  resolveFamilySpec(spec, dir_);
  ASSERT_EQ(spec.files.size(), 12u);
  EXPECT_EQ(spec.files[3].source, "envs/m-03.json");
  EXPECT_EQ(spec.dimension, 4);
  const EnvironmentFamily back = makeFamily(spec, 1);
  ASSERT_EQ(back.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(back.mdps[k], original.mdps[k]) << k;
    EXPECT_EQ(back.layouts[k], original.layouts[k]) << k;
  }
  EXPECT_EQ(back.trueReward, original.trueReward);
  EXPECT_EQ(back.name, "files");

  // A glob and a family file give the same members in the same order.
  FamilySpec globbed = filesSpec({"envs/m-1*.json", "envs/m-0[0-1].json"});
  resolveFamilySpec(globbed, dir_);
  ASSERT_EQ(globbed.files.size(), 4u);
  EXPECT_EQ(globbed.files[0].source, "envs/m-10.json");
  EXPECT_EQ(globbed.files[3].source, "envs/m-01.json");
  writeFamilyPack(packFamily(back), dir_ / "pack.json");
  FamilySpec packed = filesSpec({"pack.json"});
  resolveFamilySpec(packed, dir_);
  const EnvironmentFamily fromPack = makeFamily(packed, 1);
  ASSERT_EQ(fromPack.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(fromPack.mdps[k], original.mdps[k]) << k;
}

TEST_F(FamilyFilesTest, LayoutTextsAreMembers) {
  writeFileAtomically(dir_ / "rooms" / "a.txt", "WGWGWGWGWG\nWG>>VR  WG\nWG      WG\nWG  VRGGWG\nWGWGWGWGWG");
  writeFileAtomically(dir_ / "rooms" / "b.txt", "#####\n#>..#\n#.L.#\n#..G#\n#####\n");
  FamilySpec spec = filesSpec({"rooms"});
  spec.parameters.set("layout_rules", std::string("minigrid-lava"));
  resolveFamilySpec(spec, dir_);
  const EnvironmentFamily family = makeFamily(spec, 0);
  ASSERT_EQ(family.size(), 2u);
  EXPECT_EQ(family.mdps[0].numStates(), 36);
  EXPECT_EQ(family.mdps[1].numStates(), 36);
  EXPECT_EQ(family.layouts[1].at(2, 2), Cell::Lava);
  EXPECT_EQ(family.mdps[1].name(), "b");
}

TEST_F(FamilyFilesTest, EditingAFileChangesTheDigestAndIsNoticed) {
  const EnvironmentFamily original = makeEnvironmentFamily("two-mdp", 0);
  exportMembers(original, 2, "two");
  FamilySpec spec = filesSpec({"two"});
  resolveFamilySpec(spec, dir_);
  const std::string before = spec.files[1].digest;
  std::string text = readTextFile(dir_ / "two" / "m-01.json");
  text.replace(text.find("\"gamma\": 0.99"), 13, "\"gamma\": 0.98");
  writeFileAtomically(dir_ / "two" / "m-01.json", text);
  try {
    (void)makeFamily(spec, 0);
    ADD_FAILURE() << "an edited file was read silently";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("two/m-01.json: the file changed"), std::string::npos) << error.what();
  }
  EXPECT_NE(errorOf(spec).find("two/m-01.json: gamma = 0.98, expected 0.99 like two/m-00.json"), std::string::npos)
      << errorOf(spec);
  EXPECT_NE(resolveFamilyPaths({"two"}, dir_)[1].digest, before);
}

TEST_F(FamilyFilesTest, BadPathsAndMismatchesNameTheFile) {
  const EnvironmentFamily grid = makeEnvironmentFamily("gridworld", 1);
  exportMembers(grid, 2, "grid");
  fs::create_directories(dir_ / "empty");
  writeFileAtomically(dir_ / "empty" / "notes.md", "not a member\n");
  EXPECT_NE(errorOf(filesSpec({"empty"})).find("paths[0] \"empty\": the folder holds no .json, .txt or .layout file"),
            std::string::npos);
  EXPECT_NE(errorOf(filesSpec({"grid/*.txt"})).find("paths[0] \"grid/*.txt\": matches no file"), std::string::npos);
  EXPECT_NE(errorOf(filesSpec({"nowhere.json"})).find("no such file or folder"), std::string::npos);
  EXPECT_NE(errorOf(filesSpec({"grid", "grid/m-01.json"})).find("is already a member"), std::string::npos);

  // Mismatched d: a 3-colour GridWorld member among 4-colour ones.
  FamilySpec threeColours = namedFamilySpec("gridworld");
  threeColours.parameters.set("colors", std::int64_t{3});
  resolveFamilySpec(threeColours);
  const EnvironmentFamily three = makeFamily(threeColours, 1);
  MdpDocument threeDoc{three.mdps[0], three.trueReward, std::nullopt, std::nullopt, std::nullopt, three.layouts[0]};
  writeMdpDocument(threeDoc, dir_ / "grid" / "m-05.json");
  EXPECT_NE(errorOf(filesSpec({"grid"})).find("paths: grid/m-05.json: d = 3 features, expected 4 like grid/m-00.json"),
            std::string::npos)
      << errorOf(filesSpec({"grid"}));
  fs::remove(dir_ / "grid" / "m-05.json");
  // Mismatched γ: a LavaWorld member with another discount.
  FamilySpec otherGamma = namedFamilySpec("gridworld");
  otherGamma.parameters.set("gamma", 0.9);
  resolveFamilySpec(otherGamma);
  const EnvironmentFamily discounted = makeFamily(otherGamma, 1);
  writeMdpDocument({discounted.mdps[0], grid.trueReward, std::nullopt, std::nullopt, std::nullopt, std::nullopt},
                   dir_ / "grid" / "m-05.json");
  EXPECT_NE(errorOf(filesSpec({"grid"})).find("grid/m-05.json: gamma = 0.9, expected 0.99"), std::string::npos);
  fs::remove(dir_ / "grid" / "m-05.json");

  // w*: missing, disagreeing, or overridden.
  MdpDocument noReward{grid.mdps[2], std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  writeMdpDocument(noReward, dir_ / "grid" / "m-02.json");
  EXPECT_NE(errorOf(filesSpec({"grid"})).find("grid/m-02.json: carries no true_reward"), std::string::npos);
  MdpDocument otherReward{grid.mdps[2], -grid.trueReward, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  writeMdpDocument(otherReward, dir_ / "grid" / "m-02.json");
  EXPECT_NE(errorOf(filesSpec({"grid"})).find("grid/m-02.json: true_reward"), std::string::npos);
  FamilySpec chosen = filesSpec({"grid"});
  chosen.trueReward = grid.trueReward;
  resolveFamilySpec(chosen, dir_);
  EXPECT_EQ(makeFamily(chosen, 0).trueReward, grid.trueReward);

  // A layout without a goal, and a file that is not JSON.
  writeFileAtomically(dir_ / "nogoal" / "room.txt", "#####\n#>..#\n#...#\n#####\n");
  EXPECT_NE(errorOf(filesSpec({"nogoal"})).find("nogoal/room.txt: the layout has no goal cell"), std::string::npos);
  writeFileAtomically(dir_ / "nan" / "x.json", "{\"format\": \"hscot-mdp\", \"gamma\": NaN}");
  EXPECT_NE(errorOf(filesSpec({"nan"})).find("nan/x.json: invalid JSON"), std::string::npos);
}

}  // namespace
}  // namespace hscot
