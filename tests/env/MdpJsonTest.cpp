// The JSON MDP format: exact round trips, validation errors naming the JSON path, atomic writes.
#include "hscot/core/AtomicFile.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace hscot {
namespace {

namespace fs = std::filesystem;

MdpDocument documentOf(const std::string& name, std::size_t index, std::uint64_t seed = 1337) {
  EnvironmentFamily family = makeEnvironmentFamily(name, seed);
  return {family.mdps[index], family.trueReward, seed, family.name, static_cast<int>(index), family.layouts[index]};
}

std::string expectError(const nlohmann::json& json) {
  try {
    (void)mdpDocumentFromJson(json);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hscot-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(MdpJson, RoundTripIsExactForEveryRegisteredFamily) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    SCOPED_TRACE(entry.name);
    const MdpDocument original = documentOf(entry.name, 1);
    const std::string text = toJson(original).dump(1);
    const MdpDocument back = mdpDocumentFromJson(nlohmann::json::parse(text));
    EXPECT_EQ(back.mdp, original.mdp);
    EXPECT_EQ(*back.trueReward, *original.trueReward);
    EXPECT_EQ(back.seed, original.seed);
    EXPECT_EQ(back.family, original.family);
    EXPECT_EQ(back.index, original.index);
    EXPECT_EQ(back.layout, original.layout);
    EXPECT_EQ(toJson(back).dump(1), text);  // byte-identical re-export
  }
}

TEST(MdpJson, RoundTripKeepsAwkwardDoublesExactly) {
  MdpSpec spec;
  spec.numStates = 2;
  spec.numActions = 1;
  spec.transitions = {{{0, 1.0 / 3.0}, {1, 2.0 / 3.0}}, {{1, 1.0}}};
  spec.features.resize(2, 2);
  spec.features << 0.1, -1e-300, 1.0 / 7.0, 12345.678901234567;
  spec.terminals = {1};
  spec.gamma = 0.95;
  const MdpDocument original{Mdp(spec), std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  const MdpDocument back = mdpDocumentFromJson(nlohmann::json::parse(toJson(original).dump()));
  EXPECT_EQ(back.mdp, original.mdp);
  EXPECT_FALSE(back.trueReward.has_value());
}

TEST(MdpJson, ErrorsNameThePlace) {
  const nlohmann::json good = nlohmann::json::parse(toJson(documentOf("two-mdp", 0)).dump());
  nlohmann::json json = good;
  json["transitions"][3][1][0][1] = 0.5;
  EXPECT_NE(expectError(json).find("state 3 action 1"), std::string::npos);
  // Labels are checked before they are narrowed to int: 2^32 does not wrap to 0.
  for (const auto& [label, place] : std::vector<std::pair<nlohmann::json, std::string>>{
           {nlohmann::json::array({4294967296LL, 0, -1}), "labels[1][0]: 4294967296 is out of range [0, 65535]"},
           {nlohmann::json::array({0, -3, -1}), "labels[1][1]: -3 is out of range"},
           {nlohmann::json::array({0, 0, 7}), "labels[1][2]: 7 is out of range [-1, 3]"}}) {
    json = good;
    ASSERT_TRUE(json.contains("labels"));
    json["labels"][1] = label;
    EXPECT_NE(expectError(json).find(place), std::string::npos) << expectError(json);
  }
  json = good;
  json["transitions"][2][0][0][0] = 17;
  EXPECT_NE(expectError(json).find("transitions[2][0][0][0]"), std::string::npos);
  json = good;
  json.erase("gamma");
  EXPECT_NE(expectError(json).find("missing field \"gamma\""), std::string::npos);
  json = good;
  json["features"][4] = {1.0};
  EXPECT_NE(expectError(json).find("features[4]"), std::string::npos);
  json = good;
  json["features"][4][0] = "red";
  EXPECT_NE(expectError(json).find("features[4][0]: expected a number"), std::string::npos);
  json = good;
  json["format"] = "gym";
  EXPECT_NE(expectError(json).find("format"), std::string::npos);
  json = good;
  json["gamma"] = 1.0;
  EXPECT_NE(expectError(json).find("gamma"), std::string::npos);
  json = good;
  json["true_reward"] = {1.0, 2.0, 3.0};
  EXPECT_NE(expectError(json).find("true_reward"), std::string::npos);
  json = good;
  json["layout"] = {"1?B", "111"};
  EXPECT_NE(expectError(json).find("layout"), std::string::npos);
  EXPECT_NE(expectError(nlohmann::json::array()).find("expected a JSON object"), std::string::npos);
}

TEST_F(TempDir, FilesRoundTripAndReadErrorsNameTheFile) {
  const MdpDocument document = documentOf("lavaworld", 3);
  const fs::path path = dir_ / "sub" / "lava.json";
  writeMdpDocument(document, path);
  EXPECT_EQ(readMdpDocument(path).mdp, document.mdp);
  for (const auto& entry : fs::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().filename(), "lava.json") << "temporary file left behind";

  const fs::path broken = dir_ / "broken.json";
  writeFileAtomically(broken, "{\"format\": \"hscot-mdp\", ");
  try {
    (void)readMdpDocument(broken);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("broken.json: invalid JSON"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)readMdpDocument(dir_ / "missing.json"), std::invalid_argument);
}

TEST_F(TempDir, FailedWriteLeavesNoFile) {
  // The parent "folder" is a regular file, so the write must fail and leave nothing.
  writeFileAtomically(dir_ / "plain", "x");
  EXPECT_THROW(writeMdpDocument(documentOf("two-mdp", 0), dir_ / "plain" / "out.json"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "out.json"));
}

TEST(MdpJson, StateKindsReadBackAndBadOnesNameTheEntry) {
  // Minigrid's lava rooms: lava is a failure terminal, the goal a goal, the rest floor.
  const MdpDocument lava = documentOf("lavagap-s6", 0);
  std::set<StateKind> kinds(lava.mdp.spec().kinds.begin(), lava.mdp.spec().kinds.end());
  EXPECT_EQ(kinds, (std::set<StateKind>{StateKind::Floor, StateKind::Goal, StateKind::Failure}));
  nlohmann::json json = nlohmann::json::parse(toJson(lava).dump());
  EXPECT_EQ(mdpDocumentFromJson(json).mdp, lava.mdp);
  json["state_kinds"][0] = "lava";
  EXPECT_NE(expectError(json).find("state_kinds[0]: unknown state kind 'lava'"), std::string::npos);
  json["state_kinds"][0] = 3;
  EXPECT_NE(expectError(json).find("state_kinds[0]: expected a string"), std::string::npos);
  json["state_kinds"] = {"floor"};
  EXPECT_NE(expectError(json).find("state kinds, expected none or S"), std::string::npos);
}

TEST(MdpJson, UnknownAndDuplicateKeysAreErrors) {
  const std::string good = toJson(documentOf("two-mdp", 0)).dump();
  nlohmann::json json = nlohmann::json::parse(good);
  json["terminal"] = json["terminals"];  // a typo is not ignored
  json.erase("terminals");
  EXPECT_NE(expectError(json).find("document: unknown key \"terminal\""), std::string::npos) << expectError(json);
  const std::string twice = good.substr(0, good.size() - 1) + ",\"gamma\":0.5}";
  try {
    (void)mdpDocumentFromText(twice, "m.json");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "m.json: document: duplicate key \"gamma\"");
  }
  EXPECT_EQ(mdpDocumentFromText(good, "m.json").mdp, documentOf("two-mdp", 0).mdp);
}

TEST(MdpJson, IntegersAboveTheirRangeAreNotTruncated) {
  nlohmann::json json = nlohmann::json::parse(toJson(documentOf("two-mdp", 0)).dump());
  json["index"] = 4294967296LL;
  EXPECT_NE(expectError(json).find("index: 4294967296 is out of range"), std::string::npos) << expectError(json);
  json = nlohmann::json::parse(toJson(documentOf("two-mdp", 0)).dump());
  json["transitions"][0][0][0][0] = 4294967297LL;  // 2^32 + 1 would narrow to state 1
  EXPECT_NE(expectError(json).find("transitions[0][0][0][0]: state 4294967297 is out of range"), std::string::npos);
  json["transitions"][0][0][0][0] = 18446744073709551615ULL;
  EXPECT_NE(expectError(json).find("state 18446744073709551615 is out of range"), std::string::npos);
}

TEST(MdpJson, DeclaredSizesAreCheckedAgainstTheContentFirst) {
  // A million actions declared over two states holding one each: an error, found before S × A lists exist.
  nlohmann::json json = nlohmann::json::parse(toJson(documentOf("two-mdp", 0)).dump());
  json["num_actions"] = 1'000'000;
  EXPECT_NE(expectError(json).find("transitions[0]: 4 actions, expected num_actions = 1000000"), std::string::npos)
      << expectError(json);
  // A long first feature row: the S × d matrix is not sized from it before every row is seen.
  json = nlohmann::json::parse(toJson(documentOf("two-mdp", 0)).dump());
  json["features"][0] = std::vector<double>(100'000, 0.0);
  EXPECT_NE(expectError(json).find("features[1]: 2 entries, expected 100000 like features[0]"), std::string::npos)
      << expectError(json);
}

TEST_F(TempDir, WhatIsWrittenReadsBack) {
  MdpDocument document = documentOf("two-mdp", 0);
  document.trueReward = Vector::Constant(3, 1.0);  // d = 2
  const fs::path path = dir_ / "wrong.json";
  try {
    writeMdpDocument(document, path);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("would not read back: true_reward: 3 entries"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace hscot

