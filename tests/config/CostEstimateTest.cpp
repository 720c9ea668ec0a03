// The cost estimate of a run: it grows with every factor it counts, names the key that drives it, refuses a config
// above the limits (and only above them) with one line naming the file, the key and the option, and counts only the
// members a run makes.
#include "hscot/config/CostEstimate.hpp"

#include "hscot/config/CellConfig.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hscot {
namespace {

/// A small cell of every modality and four teachers, with `changes` ("table.key" → TOML value; an empty value drops
/// the key) applied to it.
CellConfig cellWith(const std::map<std::string, std::string>& changes = {}) {
  std::map<std::string, std::map<std::string, std::string>> tables{
      {"environment", {{"family", "\"gridworld\""}, {"count", "8"}}},
      {"feedback",
       {{"modalities", "[\"demonstration\", \"comparison\", \"estop\", \"correction\", \"ranking\"]"},
        {"trajs_per_state", "10"},
        {"max_horizon", "30"},
        {"total_budget", "200"}}},
      {"teaching", {{"methods", "[\"hscot\", \"uniform\", \"hscot-implication\", \"scot-best\"]"},
                    {"uniform_trials", "3"}}},
      {"learner", {}},
      {"run", {{"threads", "2"}}},
  };
  for (const auto& [path, value] : changes) {
    const std::size_t dot = path.find('.');
    std::string table = path.substr(0, dot);
    std::string key = path.substr(dot + 1);
    if (key.find('.') != std::string::npos) {  // feedback.demonstration.count: a sub-table
      table += "." + key.substr(0, key.find('.'));
      key = key.substr(key.find('.') + 1);
    }
    if (value.empty()) {
      tables[table].erase(key);
    } else {
      tables[table][key] = value;
    }
  }
  std::string text;
  for (const auto& [table, keys] : tables) {
    text += "[" + table + "]\n";
    for (const auto& [key, value] : keys) text += key + " = " + value + "\n";
  }
  return parseCellConfig(text, "cost.toml");
}

std::string refusal(const CellConfig& config) {
  try {
    requireAffordable(config);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(accepted)";
}

struct Growth {
  std::string name;
  CellConfig larger;
  bool memory;  ///< the factor adds memory (else only work)
};

TEST(CostEstimate, GrowsWithEveryFactorItCounts) {
  const CellConfig base = cellWith();
  const CostEstimate small = estimateCellCost(base);
  EXPECT_GT(small.memoryBytes(), 0.0);
  EXPECT_GT(small.workSteps(), 0.0);
  CellConfig threads = base;
  threads.base.threads = 8;
  std::vector<Growth> growths{
      {"count", cellWith({{"environment.count", "16"}}), true},
      {"layouts", cellWith({{"environment.count", ""}, {"environment.layouts", "20"}}), true},
      {"size", cellWith({{"environment.size", "9"}}), true},
      {"colors", cellWith({{"environment.colors", "9"}}), true},
      {"trajs_per_state", cellWith({{"feedback.trajs_per_state", "40"}}), true},
      {"max_horizon", cellWith({{"feedback.max_horizon", "90"}}), true},
      {"total_budget", cellWith({{"feedback.total_budget", "5000"}}), true},
      {"correction_trials", cellWith({{"feedback.correction_trials", "50"}}), false},
      {"ranking.size", cellWith({{"feedback.ranking.size", "6"}}), true},
      {"demonstration.count",
       cellWith({{"feedback.demonstration.candidates", "\"trajectories\""}, {"feedback.demonstration.count", "9000"}}),
       true},
      {"uniform_trials", cellWith({{"teaching.uniform_trials", "30"}}), true},
      {"burn_in", cellWith({{"learner.objective", "\"bayesian\""}, {"learner.burn_in", "100000"}}), false},
      {"threads", threads, true},
  };
  CellConfig flips = base;
  flips.singleFlips = true;
  growths.push_back({"single_flips", flips, false});
  for (const Growth& g : growths) {
    const CostEstimate larger = estimateCellCost(g.larger);
    EXPECT_GE(larger.memoryBytes(), small.memoryBytes()) << g.name;
    EXPECT_GE(larger.workSteps(), small.workSteps()) << g.name;
    if (g.memory) {
      EXPECT_GT(larger.memoryBytes(), small.memoryBytes()) << g.name;
    } else {
      EXPECT_GT(larger.workSteps(), small.workSteps()) << g.name;
    }
  }
  // Demonstrations along trajectories grow with their length; the pools with d through their Φ rows.
  const std::map<std::string, std::string> trajectories{{"feedback.demonstration.candidates", "\"trajectories\""},
                                                         {"feedback.demonstration.count", "50"}};
  std::map<std::string, std::string> longWalks = trajectories;
  longWalks["feedback.demonstration.length"] = "40";
  const CellConfig walks = cellWith(trajectories);
  const CellConfig longer = cellWith(longWalks);
  EXPECT_GT(estimateCellCost(longer).memoryBytes(), estimateCellCost(walks).memoryBytes());
  EXPECT_GT(estimateCellCost(longer).workSteps(), estimateCellCost(walks).workSteps());
}

TEST(CostEstimate, NamesTheKeyItsLargestTermGrowsWith) {
  const std::vector<std::pair<CellConfig, std::string>> cases{
      {cellWith({{"feedback.total_budget", "100000000"}}), "feedback.total_budget"},
      {cellWith({{"feedback.trajs_per_state", "1000000"}, {"feedback.max_horizon", "100"}}), "feedback.trajs_per_state"},
      {cellWith({{"feedback.correction_trials", "100000000"}}), "feedback.correction_trials"},
      {cellWith({{"teaching.uniform_trials", "1000000"}}), "teaching.uniform_trials"},
      {cellWith({{"environment.count", ""}, {"environment.layouts", "100000"}}), "environment.layouts"},
  };
  for (const auto& [config, key] : cases) {
    const CostEstimate estimate = estimateCellCost(config);
    const bool overMemory = estimate.memoryBytes() > kDefaultMaxMemoryBytes;
    const CostTerm& lead = overMemory ? estimate.largestMemory() : estimate.largestWork();
    EXPECT_EQ(lead.key, key);
    const std::string message = refusal(config);
    EXPECT_EQ(message.rfind("cost.toml: " + key + ": ", 0), 0U) << message;
    EXPECT_NE(message.find(overMemory ? "a run may use (raise it with --max-memory GIB)"
                                      : "a run may do (raise it with --max-work STEPS)"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CostEstimate, RefusesAboveTheLimitsOnly) {
  CellConfig config = cellWith();
  EXPECT_EQ(refusal(config), "(accepted)");
  const CostEstimate estimate = estimateCellCost(config);
  // Just below the estimate: refused, naming the limit; at the estimate: accepted.
  config.base.limits.memoryBytes = estimate.memoryBytes() * 0.99;
  EXPECT_NE(refusal(config).find("of memory"), std::string::npos) << refusal(config);
  config.base.limits.memoryBytes = estimate.memoryBytes();
  EXPECT_EQ(refusal(config), "(accepted)");
  config.base.limits.workSteps = estimate.workSteps() * 0.99;
  config.base.limits.workOption = "max_work=STEPS";
  const std::string work = refusal(config);
  EXPECT_NE(work.find("steps of work"), std::string::npos) << work;
  EXPECT_NE(work.find("(raise it with max_work=STEPS)"), std::string::npos) << work;
  config.base.limits.workSteps = estimate.workSteps();
  EXPECT_EQ(refusal(config), "(accepted)");

  // A budget beyond the default limit runs once the limit is raised above its estimate.
  CellConfig large = cellWith({{"feedback.total_budget", "100000000"}});
  EXPECT_NE(refusal(large), "(accepted)");
  large.base.limits.memoryBytes = 1e15;
  large.base.limits.workSteps = 1e20;
  EXPECT_EQ(refusal(large), "(accepted)");
}

TEST(CostEstimate, CountsOnlyTheMembersARunMakes) {
  // environment.count = 5 of 100,000 layouts costs what a family of 5 costs.
  const CostEstimate cut = estimateCellCost(cellWith({{"environment.count", "5"}, {"environment.layouts", "100000"}}));
  const CostEstimate five = estimateCellCost(cellWith({{"environment.count", ""}, {"environment.layouts", "5"}}));
  EXPECT_DOUBLE_EQ(cut.memoryBytes(), five.memoryBytes());
  EXPECT_DOUBLE_EQ(cut.workSteps(), five.workSteps());
  EXPECT_EQ(refusal(cellWith({{"environment.count", "5"}, {"environment.layouts", "100000"}})), "(accepted)");
}

TEST(CostEstimate, FeedbackRunsCountTheAtomsFileWhenWritten) {
  const FeedbackConfig config = parseFeedbackConfig(
      "[feedback]\nmodalities = [\"comparison\"]\ntotal_budget = 1000000\n", "feedback.toml");
  const CostEstimate without = estimateFeedbackCost(config);
  const CostEstimate with = estimateFeedbackCost(config, /*atomsFile=*/true);
  EXPECT_GT(with.memoryBytes(), without.memoryBytes());
  EXPECT_DOUBLE_EQ(with.workSteps(), without.workSteps());
}

TEST(CostEstimate, FormatsBytesWithThreeDigits) {
  EXPECT_EQ(formatBytes(512.0 * 1024.0), "512 KiB");
  EXPECT_EQ(formatBytes(38.25 * 1024.0 * 1024.0), "38.2 MiB");
  EXPECT_EQ(formatBytes(kDefaultMaxMemoryBytes), "2 GiB");
}

}  // namespace
}  // namespace hscot
