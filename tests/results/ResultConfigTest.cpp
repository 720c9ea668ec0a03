// cellConfigFromResult: a result file's config echo reads back to the config that wrote it (same hash, the same cell
// when run again), for every family kind that can be made again; edits and foreign files are errors.
#include "hscot/results/ResultConfig.hpp"

#include "hscot/results/CellResultJson.hpp"
#include "hscot/run/CellRun.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace hscot {
namespace {

CellConfig echoCellConfig(const std::string& environment, const std::string& extra) {
  const std::string text = "[environment]\n" + environment +
                           "\ncount = 6\nheldout_fraction = 0.34\nseed = 11\n"
                           "[feedback]\nmodalities = [\"demonstration\", \"estop\"]\ntrajs_per_state = 5\n"
                           "max_horizon = 25\ntotal_budget = 40\n[feedback.beta]\nestop = 2.5\n"
                           "[teaching]\nmethods = [\"hscot\", \"uniform\"]\nuniform_trials = 2\n" + extra;
  CellConfig config = parseCellConfig(text, "echo.toml");
  config.base.threads = 1;
  return config;
}

nlohmann::json resultFileOf(const CellConfig& config) {
  return nlohmann::json::parse(toJson(runCell(config)).dump());
}

TEST(ResultConfig, TheEchoReadsBackToTheSameConfig) {
  const std::pair<std::string, std::string> cases[] = {
      {"family = \"gridworld\"", ""},
      {"family = \"lavaworld-open\"", "[learner]\nobjective = \"reference-maximin\"\nzero_on_failure = true\n"},
      {"family = \"gridworld-sparse\"\ncolors = 6\ntrue_reward = [1.0, -0.5, 0.25, 0.0, 2.0, -1.0]",
       "[evaluation]\nstart = \"all-states\"\n[constraints]\nmerge_opposite_rows = true\n"},
      {"family = \"gridworld-blocked\"", "[cell]\nname = \"blocked cell\"\n"},
  };
  for (const auto& [environment, extra] : cases) {
    SCOPED_TRACE(environment);
    const CellConfig config = echoCellConfig(environment, extra);
    const nlohmann::json result = resultFileOf(config);
    const CellConfig back = cellConfigFromResult(result, "seed_11.json");
    EXPECT_EQ(cellConfigHash(back), cellConfigHash(config));
    EXPECT_EQ(cellName(back), cellName(config));
    CellConfig rerun = back;
    rerun.base.threads = 2;
    EXPECT_EQ(nlohmann::json::parse(toJson(runCell(rerun)).dump()), result) << "the rebuilt config runs another cell";
  }
}

TEST(ResultConfig, EditsAndForeignFilesAreErrors) {
  const nlohmann::json result = resultFileOf(echoCellConfig("family = \"gridworld\"", ""));
  nlohmann::json edited = result;
  edited["config"]["settings"]["feedback"]["max_horizon"] = 26;
  EXPECT_THROW((void)cellConfigFromResult(edited, "edited.json"), std::invalid_argument);
  nlohmann::json truncated = result;
  truncated["config"].erase("settings");
  try {
    (void)cellConfigFromResult(truncated, "truncated.json");
    ADD_FAILURE() << "a result without settings was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.json: not a complete result file"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)cellConfigFromResult(nlohmann::json{{"job", "feedback"}}, "feedback.json"), std::invalid_argument);
  nlohmann::json inMemory = result;
  inMemory["config"]["environment"]["kind"] = "mdps";
  EXPECT_THROW((void)cellConfigFromResult(inMemory, "mdps.json"), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
