// Feedback configs: the paper's defaults, every key read, unknown keys and bad values reported with their name.
#include "hscot/config/FeedbackConfig.hpp"



#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace hscot {
namespace {

std::string feedbackConfigError(const std::string& text) {
  try {
    (void)parseFeedbackConfig(text, "test.toml");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text;
  return {};
}

TEST(FeedbackConfig, EmptyConfigGivesThePapersDefaults) {
  const FeedbackConfig config = parseFeedbackConfig("", "empty.toml");
  EXPECT_EQ(config.environment.name, "gridworld");
  EXPECT_EQ(config.seed, 1337U);
  EXPECT_EQ(config.heldoutFraction, 0.2);
  EXPECT_EQ(config.feedback.trajsPerState, 500);
  EXPECT_EQ(config.feedback.maxHorizon, 150);
  EXPECT_EQ(config.feedback.totalBudget, 10'000);
  EXPECT_EQ(config.feedback.correctionTrials, 5);
  EXPECT_EQ(config.feedback.demoCandidates, DemonstrationCandidates::EveryState);
  EXPECT_FALSE(config.feedback.demoTieRows);
  EXPECT_EQ(config.feedback.estopHalt, EStopHalt::Stay);
  EXPECT_EQ(config.feedback.estopRule, EStopRule::BestHaltedReturn);
  for (const Modality m : kAllModalities) EXPECT_TRUE(std::isinf(config.feedback.betaOf(m)));
  EXPECT_EQ(config.threads, 0U);
}

TEST(FeedbackConfig, EveryKeyIsRead) {
  const FeedbackConfig config = parseFeedbackConfig(R"(
[environment]
family = "lavaworld"
seed = 1340
heldout_fraction = 0.3
[feedback]
modalities = ["comparison", "estop"]
trajs_per_state = 20
max_horizon = 400
total_budget = 800
correction_trials = 7
[feedback.demonstration]
candidates = "trajectories"
count = 12
length = 4
tie_rows = true
[feedback.estop]
halt = "truncate"
rule = "reference"
[feedback.beta]
estop = 2
comparison = 1.5
[run]
threads = 2
)",
                                                    "full.toml");
  EXPECT_EQ(config.environment.name, "lavaworld");
  EXPECT_EQ(config.seed, 1340U);
  EXPECT_EQ(config.heldoutFraction, 0.3);
  EXPECT_EQ(config.feedback.modalities, (std::vector<Modality>{Modality::Comparison, Modality::EStop}));
  EXPECT_EQ(config.feedback.trajsPerState, 20);
  EXPECT_EQ(config.feedback.maxHorizon, 400);
  EXPECT_EQ(config.feedback.totalBudget, 800);
  EXPECT_EQ(config.feedback.correctionTrials, 7);
  EXPECT_EQ(config.feedback.demoCandidates, DemonstrationCandidates::Trajectories);
  EXPECT_EQ(config.feedback.demoCount, 12);
  EXPECT_EQ(config.feedback.demoLength, 4);
  EXPECT_TRUE(config.feedback.demoTieRows);
  EXPECT_EQ(config.feedback.estopHalt, EStopHalt::Truncate);
  EXPECT_EQ(config.feedback.estopRule, EStopRule::Reference);
  EXPECT_EQ(config.feedback.betaOf(Modality::EStop), 2.0);
  EXPECT_EQ(config.feedback.betaOf(Modality::Comparison), 1.5);
  EXPECT_TRUE(std::isinf(config.feedback.betaOf(Modality::Demonstration)));
  EXPECT_EQ(config.threads, 2U);
}

TEST(FeedbackConfig, InfinityIsTheRationalTeacher) {
  const FeedbackConfig config = parseFeedbackConfig("[feedback.beta]\ndemonstration = inf\n", "t.toml");
  EXPECT_TRUE(std::isinf(config.feedback.betaOf(Modality::Demonstration)));
}

TEST(FeedbackConfig, TeacherModelsPerModality) {
  const FeedbackConfig config = parseFeedbackConfig(
      "[feedback]\nequal_answers = \"none\"\n[feedback.teacher]\ncomparison = \"mistake:0.1\"\nestop = \"equal:0.5\"\n"
      "[feedback.beta]\ndemonstration = 2\n",
      "t.toml");
  EXPECT_EQ(config.feedback.teacher[Modality::Comparison], TeacherModel::mistake(0.1));
  EXPECT_EQ(config.feedback.teacher[Modality::EStop], TeacherModel::equal(0.5));
  EXPECT_EQ(config.feedback.teacher[Modality::Demonstration], TeacherModel::boltzmann(2.0));
  EXPECT_EQ(config.feedback.teacher[Modality::Correction], TeacherModel::rational());
  EXPECT_EQ(config.feedback.equalAnswers, EqualAnswers::None);
  // The table as result files record it reads back to the same settings (β and teacher both written).
  const nlohmann::ordered_json table = feedbackTableJson(config.feedback);
  EXPECT_EQ(table["teacher"]["comparison"], "mistake:0.1");
  EXPECT_EQ(table["beta"]["demonstration"], 2.0);
  const FeedbackConfig again = parseFeedbackConfig(
      "[feedback]\nequal_answers = \"none\"\n[feedback.teacher]\ndemonstration = \"boltzmann:2\"\n"
      "comparison = \"mistake:0.1\"\nestop = \"equal:0.5\"\ncorrection = \"rational\"\n[feedback.beta]\n"
      "demonstration = 2\n",
      "t.toml");
  EXPECT_EQ(again.feedback.teacher, config.feedback.teacher);
}

TEST(FeedbackConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(feedbackConfigError("[feedback.teacher]\ncomparison = \"mistake:2\"\n")
                .find("test.toml: feedback.teacher.comparison: mistake: p must be in [0, 1); got 2"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.teacher]\ncomparison = \"sloppy\"\n").find("unknown teacher model"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.teacher]\ncomparison = 3\n").find("feedback.teacher.comparison: expected"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.teacher]\ncomparison = \"mistake:0.1\"\n[feedback.beta]\ncomparison = 2\n")
                .find("contradicts feedback.beta.comparison = boltzmann:2"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.estop]\nrule = \"reference\"\n[feedback.teacher]\nestop = \"skip:1\"\n")
                .find("cannot answer under feedback.estop.rule"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nequal_answers = \"both\"\n").find("feedback.equal_answers"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\ntrajs_per_stat = 3\n").find("test.toml: unknown key 'feedback.trajs_per_stat'"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedbak]\n").find("unknown key 'feedbak'"), std::string::npos);
  EXPECT_NE(feedbackConfigError("[environment]\nfamily = \"gridwrld\"\n").find("environment.family: unknown environment"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nmax_horizon = \"long\"\n").find("feedback.max_horizon: expected an integer"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nmax_horizon = 0\n").find("feedback.max_horizon: 0 is out of range"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nmodalities = [\"demo\"]\n").find("unknown modality \"demo\""), std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nmodalities = []\n").find("is empty"), std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback]\nmodalities = [\"estop\", \"estop\"]\n").find("listed twice"), std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.estop]\nhalt = \"jump\"\n").find("unknown value \"jump\""), std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.beta]\nestop = -1\n").find("feedback.beta.estop: β must be in (0, 1e+09]"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[feedback.beta]\nestop = nan\n").find("feedback.beta.estop"), std::string::npos);
  EXPECT_NE(feedbackConfigError("[environment]\nheldout_fraction = 1.0\n").find("environment.heldout_fraction"),
            std::string::npos);
  EXPECT_NE(feedbackConfigError("[environment\n").find("test.toml:1:"), std::string::npos);
}

TEST(FeedbackConfig, ShippedConfigsParse) {
  const std::filesystem::path folder = std::filesystem::path(HSCOT_SOURCE_DIR) / "configs" / "feedback";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW((void)readFeedbackConfig(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace
}  // namespace hscot
