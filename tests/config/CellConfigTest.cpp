// Cell configs: the built-in default is the shipped default.toml, every key is read, errors name the key.
#include "hscot/config/CellConfig.hpp"

#include "hscot/results/CellResultJson.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace hscot {
namespace {

std::string cellConfigError(const std::string& text) {
  try {
    (void)parseCellConfig(text, "cell.toml");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text;
  return {};
}

const std::filesystem::path kConfigs = std::filesystem::path(HSCOT_SOURCE_DIR) / "configs" / "run";

TEST(CellConfig, DefaultIsThePapersGridWorldDemonstrationCell) {
  const CellConfig config = parseCellConfig("", "empty.toml");
  EXPECT_EQ(cellName(config), "gridworld-demonstration");
  EXPECT_EQ(config.base.environment.name, "gridworld");
  EXPECT_EQ(config.base.seed, 1337U);
  EXPECT_EQ(config.base.environments, 0);
  EXPECT_EQ(config.base.feedback.modalities, std::vector<Modality>{Modality::Demonstration});
  EXPECT_EQ(config.methods, (std::vector<std::string>{"hscot", "uniform"}));
  EXPECT_EQ(config.teaching.uniformTrials, 10);
  EXPECT_EQ(config.learnerName, "max-margin");
  EXPECT_EQ(config.evaluation.start, RegretStart::UniformNonTerminal);

  // configs/run/default.toml spells out the same cell.
  const CellConfig shipped = readCellConfig(kConfigs / "default.toml");
  EXPECT_EQ(cellName(shipped), cellName(config));
  EXPECT_EQ(shipped.base.seed, config.base.seed);
  EXPECT_EQ(shipped.base.feedback.modalities, config.base.feedback.modalities);
  EXPECT_EQ(shipped.base.feedback.trajsPerState, config.base.feedback.trajsPerState);
  EXPECT_EQ(shipped.base.feedback.maxHorizon, config.base.feedback.maxHorizon);
  EXPECT_EQ(shipped.base.feedback.totalBudget, config.base.feedback.totalBudget);
  EXPECT_EQ(shipped.methods, config.methods);
  EXPECT_EQ(shipped.teaching.uniformTrials, config.teaching.uniformTrials);
  EXPECT_EQ(shipped.learnerName, config.learnerName);
  EXPECT_EQ(shipped.evaluation.start, config.evaluation.start);
}

TEST(CellConfig, EveryKeyIsRead) {
  const CellConfig config = parseCellConfig(R"(
[cell]
name = "my-cell"
[environment]
family = "lavaworld"
count = 12
heldout_fraction = 0.25
[feedback]
modalities = ["estop", "demonstration"]
[teaching]
methods = ["scot-random", "hscot", "uniform", "hscot-implication", "scot-largest"]
uniform_trials = 3
[learner]
objective = "reference-maximin"
epsilon = 1e-4
zero_on_failure = true
[evaluation]
start = "all-states"
worst_case_ties = false
[run]
threads = 2
)",
                                            "t.toml");
  EXPECT_EQ(cellName(config), "my-cell");
  EXPECT_EQ(config.base.environments, 12);
  EXPECT_EQ(config.base.heldoutFraction, 0.25);
  EXPECT_EQ(config.methods.size(), 5U);
  EXPECT_EQ(config.methods.front(), "scot-random");
  EXPECT_EQ(config.teaching.uniformTrials, 3);
  EXPECT_EQ(config.learnerName, "reference-maximin");
  EXPECT_EQ(config.learner.referenceEpsilon, 1e-4);
  EXPECT_TRUE(config.learner.referenceZeroOnFailure);
  EXPECT_EQ(config.evaluation.start, RegretStart::AllStates);
  EXPECT_FALSE(config.evaluation.worstCaseTies);
  EXPECT_EQ(config.base.threads, 2U);
  // Without a name: family and modalities in the configured order.
  EXPECT_EQ(cellName(parseCellConfig("[feedback]\nmodalities = [\"estop\", \"demonstration\"]\n", "t.toml")),
            "gridworld-estop+demonstration");
}

/// JSON as TOML: objects become tables, null values are left out (the key's default), the rest as TOML writes it.
void writeToml(const nlohmann::ordered_json& table, const std::string& path, std::ostringstream& out) {
  if (!path.empty()) out << "[" << path << "]\n";
  for (const auto& [key, value] : table.items())
    if (!value.is_object() && !value.is_null()) out << key << " = " << value.dump() << "\n";
  for (const auto& [key, value] : table.items())
    if (value.is_object()) writeToml(value, path.empty() ? key : path + "." + key, out);
}

TEST(CellConfig, TheResultFileSpellsEverySettingAsTheConfigDoes) {
  // The echo's tables, written back as a config, are read to the same config: one name per key both ways.
  const CellConfig config = parseCellConfig(R"(
[environment]
family = "lavaworld"
count = 12
heldout_fraction = 0.25
[feedback]
modalities = ["estop", "demonstration"]
always_add_demonstrations = true
trajs_per_state = 7
max_horizon = 33
total_budget = 99
correction_trials = 2
[feedback.demonstration]
candidates = "sampled-states"
count = 5
length = 3
tie_rows = true
[feedback.estop]
halt = "truncate"
rule = "reference"
reference_beta = 2.5
[feedback.beta]
comparison = 3.0
[teaching]
methods = ["scot-random", "hscot", "uniform"]
uniform_trials = 4
[learner]
objective = "reference-mean-margin"
epsilon = 1e-4
uniform_epsilon = 1e-3
zero_on_failure = true
[evaluation]
start = "mdp-start"
worst_case_ties = false
)",
                                            "t.toml");
  const nlohmann::ordered_json echo = cellConfigJson(config);
  nlohmann::ordered_json tables;
  tables["environment"] = echo.at("settings").at("environment");
  tables["environment"]["family"] = "lavaworld";
  tables["feedback"] = echo.at("settings").at("feedback");
  for (const char* table : {"teaching", "learner", "evaluation"}) tables[table] = echo.at(table);
  std::ostringstream toml;
  writeToml(tables, "", toml);
  const CellConfig reread = parseCellConfig(toml.str(), "echo.toml");
  EXPECT_EQ(cellConfigJson(reread).dump(), echo.dump()) << toml.str();
  EXPECT_EQ(echo.at("evaluation").at("start"), "mdp-start");
  EXPECT_EQ(echo.at("settings").at("feedback").at("beta").at("estop"), nullptr);  // rational: null, i.e. unset
}

TEST(CellConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(cellConfigError("[teaching]\nmethod = [\"hscot\"]\n").find("cell.toml: unknown key 'teaching.method'"),
            std::string::npos);
  EXPECT_NE(cellConfigError("[teaching]\nmethods = [\"hscott\"]\n").find("teaching.methods: unknown method \"hscott\""),
            std::string::npos);
  EXPECT_NE(cellConfigError("[teaching]\nmethods = [\"uniform\"]\n").find("list \"hscot\" too"), std::string::npos);
  EXPECT_NE(cellConfigError("[teaching]\nmethods = []\n").find("is empty"), std::string::npos);
  EXPECT_NE(cellConfigError("[teaching]\nuniform_trials = 0\n").find("teaching.uniform_trials: 0 is out of range"),
            std::string::npos);
  EXPECT_NE(cellConfigError("[learner]\nobjective = \"bayes\"\n").find("learner.objective: unknown learner \"bayes\" (known: max-margin, soft-margin, bayesian, reference-mean-margin, reference-maximin, robust-em)"),
            std::string::npos);
  EXPECT_NE(cellConfigError("[learner]\nepsilon = 0\n").find("learner.epsilon"), std::string::npos);
  EXPECT_NE(cellConfigError("[evaluation]\nstart = \"first\"\n").find("evaluation.start"), std::string::npos);
  EXPECT_NE(cellConfigError("[cell]\nname = \"a/b\"\n").find("cell.name"), std::string::npos);
  EXPECT_NE(cellConfigError("[environment]\ncount = -1\n").find("environment.count"), std::string::npos);
  EXPECT_NE(cellConfigError("[feedback]\nmax_horizon = 0\n").find("feedback.max_horizon"), std::string::npos);
  EXPECT_NE(cellConfigError("[cel]\n").find("unknown key 'cel'"), std::string::npos);
}

TEST(CellConfig, ShippedConfigsParse) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW((void)readCellConfig(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(CellConfig, ReferenceProfileOptionsAreRead) {
  const CellConfig config = parseCellConfig(R"(
[feedback]
always_add_demonstrations = true
modalities = ["comparison"]
[feedback.estop]
reference_beta = 2
[learner]
uniform_epsilon = 1e-3
)",
                                            "r.toml");
  EXPECT_TRUE(config.base.feedback.alwaysAddDemonstrations);
  EXPECT_TRUE(config.base.feedback.requested(Modality::Demonstration));
  EXPECT_EQ(cellName(config), "gridworld-comparison");  // the setting stays the requested modalities
  EXPECT_EQ(config.base.feedback.estopReferenceBeta, 2.0);
  ASSERT_TRUE(config.learner.uniformEpsilon.has_value());
  EXPECT_EQ(*config.learner.uniformEpsilon, 1e-3);
  EXPECT_FALSE(parseCellConfig("", "e.toml").learner.uniformEpsilon.has_value());
  EXPECT_NE(cellConfigError("[learner]\nuniform_epsilon = 2\n").find("learner.uniform_epsilon"), std::string::npos);
  EXPECT_NE(cellConfigError("[feedback.estop]\nreference_beta = inf\n").find("feedback.estop.reference_beta"),
            std::string::npos);
}

}  // namespace
}  // namespace hscot
