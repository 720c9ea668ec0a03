// The [teaching] and [learner] options of cell configs, read and echoed from the teachers' and learners' option tables
// (core/OptionTable.hpp): errors name the section, the key and the bound; an option added to a learner's table leaves
// the echo and the config_hash of every golden result unchanged until a config sets it.
#include "hscot/config/CellConfig.hpp"

#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/results/ResultConfig.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hscot {
namespace {

std::string errorOf(const std::string& text, const CellOptionLists& options = registryOptionLists()) {
  try {
    (void)parseCellConfig(text, "cell.toml", {}, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text;
  return {};
}

TEST(CellOptions, ErrorsNameTheSectionTheKeyAndTheBound) {
  EXPECT_EQ(errorOf("[learner]\npenalty = 0.5\n"),
            "cell.toml: learner.penalty: 0.5 is not in [1, 1e+12] (at most a fraction 1/penalty of the rows lies "
            "inside the margin)");
  EXPECT_EQ(errorOf("[learner]\nepsilon = 0\n"), "cell.toml: learner.epsilon: 0 is not in (0, 1)");
  EXPECT_EQ(errorOf("[learner]\nuniform_epsilon = 1\n"), "cell.toml: learner.uniform_epsilon: 1 is not in (0, 1)");
  EXPECT_EQ(errorOf("[learner]\nbeta = 0\n"), "cell.toml: learner.beta: 0 is not in (0, 1e+06]");
  EXPECT_EQ(errorOf("[learner]\nmistake_rate = 1\n"), "cell.toml: learner.mistake_rate: 1 is not in [0, 1)");
  EXPECT_EQ(errorOf("[learner]\nchains = 65\n"), "cell.toml: learner.chains: 65 is out of range [1, 64]");
  EXPECT_EQ(errorOf("[learner]\nburn_in = -1\n"), "cell.toml: learner.burn_in: -1 is out of range [0, 1000000]");
  EXPECT_EQ(errorOf("[learner]\nsamples = 1.5\n"),
            "cell.toml: learner.samples: expected an integer, got a floating-point number");
  EXPECT_EQ(errorOf("[learner]\nunique = 1\n"), "cell.toml: learner.unique: expected true or false, got an integer");
  EXPECT_EQ(errorOf("[learner]\nbeta = \"high\"\n"), "cell.toml: learner.beta: expected a number, got a string");
  EXPECT_EQ(errorOf("[learner]\nbeta = nan\n"), "cell.toml: learner.beta: expected a number, got nan");
  EXPECT_EQ(errorOf("[teaching]\nuniform_trials = 0\n"),
            "cell.toml: teaching.uniform_trials: 0 is out of range [1, 1000000]");
  EXPECT_EQ(errorOf("[teaching]\ncover_multiplicity = 100\n"),
            "cell.toml: teaching.cover_multiplicity: 100 is out of range [1, 99]");
  EXPECT_EQ(errorOf("[teaching]\nsupport_degrees = 90\n"),
            "cell.toml: teaching.support_degrees: 90 is not in [0, 90) (an angle in degrees)");
  EXPECT_EQ(errorOf("[teaching]\nexpected_mistake_rate = 0.5\n"),
            "cell.toml: teaching.expected_mistake_rate: 0.5 is not in [0, 0.5) (a majority of answers right)");
  // An integer is a number; the ends of the intervals.
  const CellConfig ends = parseCellConfig("[learner]\npenalty = 1\nbeta = 1e6\nburn_in = 0\n[teaching]\n"
                                          "support_degrees = 0\nexpected_mistake_rate = 0\n",
                                          "ends.toml");
  EXPECT_EQ(ends.learner.softMarginPenalty, 1.0);
  EXPECT_EQ(ends.learner.bayesBeta, 1e6);
  EXPECT_EQ(ends.teaching.expectedMistakeRate, 0.0);
}

TEST(CellOptions, TheRulesBetweenOptionsStay) {
  EXPECT_EQ(errorOf("[teaching]\ncover_multiplicity = 3\nexpected_mistake_rate = 0.1\n"),
            "cell.toml: teaching.expected_mistake_rate: and cover_multiplicity both choose k: set one of them");
  EXPECT_EQ(errorOf("[learner]\nsamples = 600000\nchains = 4\n"),
            "cell.toml: learner.samples: samples × chains = 600000 × 4 exceeds 1000000 kept draws");
  EXPECT_NE(errorOf("[teaching]\nmethods = [\"uniform-kfold\", \"hscot\"]\n").find("list \"hscot-kfold\" too"),
            std::string::npos);
  // uniform_epsilon is unset unless given, and echoes as null then.
  EXPECT_EQ(cellTablesJson(parseCellConfig("", "e.toml")).at("learner").at("uniform_epsilon"), nullptr);
}

TEST(CellOptions, EveryLearnersAndTeachersOptionIsInItsSectionsList) {
  for (const LearnerEntry& learner : learnerRegistry())
    for (const LearnerOption& spec : learner.options) {
      const DeclaredOption<LearnerOptions>* option = findOption(learnerOptions(), spec.name);
      ASSERT_NE(option, nullptr) << spec.name;
      EXPECT_EQ(option->spec, spec);
      EXPECT_NE(std::find(option->owners.begin(), option->owners.end(), learner.name), option->owners.end());
    }
  for (const TeacherEntry& teacher : teacherRegistry())
    for (const TeacherOption& spec : teacher.options) {
      const DeclaredOption<TeacherOptions>* option = findOption(teacherOptions(), spec.name);
      ASSERT_NE(option, nullptr) << spec.name;
      EXPECT_EQ(option->spec, spec);
      EXPECT_NE(std::find(option->owners.begin(), option->owners.end(), teacher.name), option->owners.end());
    }
  // The echo's order, which result files have always had.
  std::vector<std::string_view> learner;
  for (const DeclaredOption<LearnerOptions>& option : learnerOptions()) learner.push_back(option.spec.name);
  EXPECT_EQ(learner, (std::vector<std::string_view>{"epsilon", "uniform_epsilon", "zero_on_failure", "unique",
                                                    "penalty", "beta", "mistake_rate", "samples", "burn_in",
                                                    "chains", "em_mistake_rate", "em_beta", "em_iterations"}));
  std::vector<std::string_view> teaching;
  for (const DeclaredOption<TeacherOptions>& option : teacherOptions()) teaching.push_back(option.spec.name);
  EXPECT_EQ(teaching, (std::vector<std::string_view>{"uniform_trials", "cover_multiplicity", "support_degrees",
                                                     "expected_mistake_rate"}));
}

/// A new option of the max-margin learner, as one would add it: echoed only when set (LearnerOptions::marginTolerance,
/// not a config key today).
constexpr LearnerOption kAddedOption{.name = "margin_tolerance",
                                     .field = &LearnerOptions::marginTolerance,
                                     .doc = "t* above this: strictly separable",
                                     .min = inclusive(0.0),
                                     .max = exclusive(1.0)};

/// learnerOptions() with kAddedOption appended to max-margin's table (placed as collectOptions places it: after the
/// options of that table).
OptionList<LearnerOptions> withAddedOption() {
  OptionList<LearnerOptions> list = learnerOptions();
  const auto last = std::find_if(list.rbegin(), list.rend(), [](const DeclaredOption<LearnerOptions>& option) {
    return std::find(option.owners.begin(), option.owners.end(), "max-margin") != option.owners.end();
  });
  list.insert(last.base(), DeclaredOption<LearnerOptions>{kAddedOption, {"max-margin"}});
  return list;
}

std::vector<std::filesystem::path> goldenResults() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path expected = std::filesystem::path(HSCOT_TEST_DATA_DIR) / "golden" / "expected";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(expected)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("seed_") && name.ends_with(".json") && !name.ends_with(".timings.json"))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CellOptions, AnOptionAddedToALearnerLeavesEveryGoldenEchoAndHashUnchanged) {
  const OptionList<LearnerOptions> added = withAddedOption();
  const CellOptionLists lists{&teacherOptions(), &added};
  const std::vector<std::filesystem::path> files = goldenResults();
  ASSERT_GE(files.size(), 10U);
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::ordered_json result = nlohmann::ordered_json::parse(text.str());
    // The config the file records (its hash checked against today's tables), echoed again with the option added.
    const CellConfig config = cellConfigFromResult(nlohmann::json::parse(text.str()), file.string());
    EXPECT_EQ(cellConfigJson(config, lists).dump(), result.at("config").dump());
    EXPECT_EQ(cellConfigHash(config, lists), result.at("config_hash").get<std::string>());
  }
}

TEST(CellOptions, AnAddedOptionIsReadAndEchoedWhenSetAndOnlyThen) {
  const OptionList<LearnerOptions> added = withAddedOption();
  const CellOptionLists lists{&teacherOptions(), &added};
  const CellConfig plain = parseCellConfig("", "plain.toml");
  // Set to its default: the same echo and hash as without it.
  const double defaultTolerance = LearnerOptions{}.marginTolerance;
  const CellConfig atDefault =
      parseCellConfig(fmt::format("[learner]\nmargin_tolerance = {}\n", defaultTolerance), "default.toml", {}, lists);
  EXPECT_EQ(cellConfigJson(atDefault, lists).dump(), cellConfigJson(plain).dump());
  EXPECT_EQ(cellConfigHash(atDefault, lists), cellConfigHash(plain));
  // Set to another value: read, echoed after the max-margin learner's other option, and hashed.
  const CellConfig set = parseCellConfig("[learner]\nmargin_tolerance = 1e-7\n", "set.toml", {}, lists);
  EXPECT_EQ(set.learner.marginTolerance, 1e-7);
  const nlohmann::ordered_json learner = cellTablesJson(set, lists).at("learner");
  std::vector<std::string> keys;
  for (const auto& [key, value] : learner.items()) keys.push_back(key);
  const auto unique = std::find(keys.begin(), keys.end(), "unique");
  ASSERT_NE(unique, keys.end());
  EXPECT_EQ(*(unique + 1), "margin_tolerance");
  EXPECT_EQ(learner.at("margin_tolerance"), 1e-7);
  EXPECT_NE(cellConfigHash(set, lists), cellConfigHash(plain));
  // Its bounds are checked as every option's; without it in the tables the key is unknown.
  EXPECT_EQ(errorOf("[learner]\nmargin_tolerance = 1\n", lists),
            "cell.toml: learner.margin_tolerance: 1 is not in [0, 1)");
  EXPECT_NE(errorOf("[learner]\nmargin_tolerance = 1e-7\n").find("unknown key 'learner.margin_tolerance'"),
            std::string::npos);
}

}  // namespace
}  // namespace hscot
