#include "hscot/config/CellConfig.hpp"

#include "CellConfigTable.hpp"
#include "FeedbackSections.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/FolderName.hpp"
#include "hscot/learning/BayesianLearner.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace {

using config::Section;

}  // namespace

std::string cellName(const CellConfig& config) {
  if (!config.name.empty()) return config.name;
  std::string name = familyName(config.base) + "-";
  for (std::size_t i = 0; i < config.base.feedback.modalities.size(); ++i)
    name.append(i ? "+" : "").append(toString(config.base.feedback.modalities[i]));
  return name;
}

nlohmann::ordered_json cellTablesJson(const CellConfig& config) {
  using OrderedJson = nlohmann::ordered_json;
  OrderedJson tables;
  tables["teaching"]["methods"] = config.methods;
  tables["teaching"]["uniform_trials"] = config.uniformTrials;
  tables["teaching"]["cover_multiplicity"] = config.coverMultiplicity;
  tables["teaching"]["support_degrees"] = config.supportDegrees;
  tables["teaching"]["expected_mistake_rate"] =
      config.expectedMistakeRate ? OrderedJson(*config.expectedMistakeRate) : OrderedJson(nullptr);
  OrderedJson& learner = tables["learner"];
  learner["objective"] = config.learnerName;
  learner["epsilon"] = config.learner.referenceEpsilon;
  learner["uniform_epsilon"] = config.uniformEpsilon ? OrderedJson(*config.uniformEpsilon) : OrderedJson(nullptr);
  learner["zero_on_failure"] = config.learner.referenceZeroOnFailure;
  learner["unique"] = config.learner.uniqueOptimum;
  learner["penalty"] = config.learner.softMarginPenalty;
  learner["beta"] = config.learner.bayesBeta;
  learner["mistake_rate"] = config.learner.bayesMistakeRate;
  learner["samples"] = config.learner.bayesSamples;
  learner["burn_in"] = config.learner.bayesBurnIn;
  learner["chains"] = config.learner.bayesChains;
  tables["evaluation"]["start"] = nameOf(kRegretStartNames, config.evaluation.start);
  tables["evaluation"]["worst_case_ties"] = config.evaluation.worstCaseTies;
  tables["evaluation"]["single_flips"] = config.singleFlips;
  tables["constraints"]["merge_opposite_rows"] = config.mergeOppositeRows;
  return tables;
}

CellConfig parseCellConfigTable(const toml::table& root, const std::string& src, bool allowSweep,
                                const std::filesystem::path& folder) {
  CellConfig config;
  std::set<std::string> topKeys{"cell",    "environment", "feedback", "teaching", "learner",
                                "evaluation", "constraints", "run"};
  if (allowSweep) topKeys.insert("sweep");
  const Section top(&root, "", src, topKeys);

  const Section cell(top.table("cell"), "cell", src, {"name"});
  cell.read("name", config.name);
  // The name is a folder of the results: one path component of printable characters, short enough for any file system.
  if (!config.name.empty() && !isFolderName(config.name))
    cell.fail("name", fmt::format("\"{}\" is not a valid folder name (one path component of at most {} printable "
                                  "characters)",
                                  config.name, kMaxFolderNameLength));

  readFeedbackSections(top, config.base, folder);

  const Section teaching(top.table("teaching"), "teaching", src,
                         {"methods", "uniform_trials", "cover_multiplicity", "expected_mistake_rate",
                          "support_degrees"});
  if (const toml::node* node = teaching.find("methods")) {
    const toml::array* list = node->as_array();
    if (list == nullptr) teaching.fail("methods", "expected an array of method names");
    config.methods.clear();
    for (const toml::node& item : *list) {
      const auto name = item.value_exact<std::string>();
      if (!name || findTeacher(*name) == nullptr)
        teaching.fail("methods", fmt::format("unknown method {} (known: {})",
                                             name ? "\"" + *name + "\"" : std::string("(not a string)"), teacherNames()));
      if (std::find(config.methods.begin(), config.methods.end(), *name) != config.methods.end())
        teaching.fail("methods", fmt::format("\"{}\" is listed twice", *name));
      config.methods.push_back(*name);
    }
    if (config.methods.empty()) teaching.fail("methods", "is empty: list at least one teaching method");
  }
  teaching.read("uniform_trials", config.uniformTrials, 1, 1'000'000);
  teaching.read("cover_multiplicity", config.coverMultiplicity, 1, kMaxCoverMultiplicity);
  teaching.read("support_degrees", config.supportDegrees);
  if (!(config.supportDegrees >= 0.0 && config.supportDegrees < 90.0))
    teaching.fail("support_degrees", fmt::format("{} is not an angle in [0, 90)", config.supportDegrees));
  if (teaching.find("expected_mistake_rate") != nullptr) {
    if (teaching.find("cover_multiplicity") != nullptr)
      teaching.fail("expected_mistake_rate", "and cover_multiplicity both choose k: set one of them");
    double p = 0.0;
    teaching.read("expected_mistake_rate", p);
    if (!(p >= 0.0 && p < 0.5))
      teaching.fail("expected_mistake_rate", fmt::format("{} is not in [0, 0.5) (a majority of answers right)", p));
    config.expectedMistakeRate = p;
  }
  for (const std::string& method : config.methods) {
    const TeacherEntry& teacher = teacherNamed(method);
    if (!teacher.sizedBy.empty() &&
        std::find(config.methods.begin(), config.methods.end(), teacher.sizedBy) == config.methods.end())
      teaching.fail("methods", fmt::format("\"{}\" draws as many atoms as \"{}\" chose: list \"{}\" too", method,
                                           teacher.sizedBy, teacher.sizedBy));
  }

  const Section learner(top.table("learner"), "learner", src,
                        {"objective", "epsilon", "uniform_epsilon", "zero_on_failure", "unique", "penalty", "beta",
                         "mistake_rate", "samples", "burn_in", "chains"});
  learner.read("objective", config.learnerName);
  if (findLearner(config.learnerName) == nullptr)
    learner.fail("objective", fmt::format("unknown learner \"{}\" (known: {})", config.learnerName, learnerNames()));
  learner.read("epsilon", config.learner.referenceEpsilon);
  if (!(config.learner.referenceEpsilon > 0.0 && config.learner.referenceEpsilon < 1.0))
    learner.fail("epsilon", fmt::format("{} is not in (0, 1)", config.learner.referenceEpsilon));
  learner.read("zero_on_failure", config.learner.referenceZeroOnFailure);
  LearnerOptions& options = config.learner;
  learner.read("unique", options.uniqueOptimum);
  learner.read("penalty", options.softMarginPenalty);
  if (!(std::isfinite(options.softMarginPenalty) && options.softMarginPenalty >= 1.0 &&
        options.softMarginPenalty <= 1e12))
    learner.fail("penalty", fmt::format("{} is not a number in [1, 1e12] (at most a fraction 1/penalty of the rows "
                                        "lies inside the margin)",
                                        options.softMarginPenalty));
  learner.read("beta", options.bayesBeta);
  if (!(options.bayesBeta > 0.0 && options.bayesBeta <= kMaxBayesBeta))
    learner.fail("beta", fmt::format("{} is not in (0, {:g}]", options.bayesBeta, kMaxBayesBeta));
  learner.read("mistake_rate", options.bayesMistakeRate);
  if (!(options.bayesMistakeRate >= 0.0 && options.bayesMistakeRate < 1.0))
    learner.fail("mistake_rate", fmt::format("{} is not in [0, 1)", options.bayesMistakeRate));
  learner.read("chains", options.bayesChains, 1, kMaxBayesChains);
  learner.read("samples", options.bayesSamples, 1, static_cast<int>(kMaxBayesDraws));
  learner.read("burn_in", options.bayesBurnIn, 0, static_cast<int>(kMaxBayesDraws));
  if (static_cast<long long>(options.bayesSamples) * options.bayesChains > kMaxBayesDraws)
    learner.fail("samples", fmt::format("samples × chains = {} × {} exceeds {} kept draws", options.bayesSamples,
                                        options.bayesChains, kMaxBayesDraws));
  if (learner.find("uniform_epsilon") != nullptr) {
    double epsilon = 0.0;
    learner.read("uniform_epsilon", epsilon);
    if (!(epsilon > 0.0 && epsilon < 1.0)) learner.fail("uniform_epsilon", fmt::format("{} is not in (0, 1)", epsilon));
    config.uniformEpsilon = epsilon;
  }

  const Section evaluation(top.table("evaluation"), "evaluation", src, {"start", "worst_case_ties", "single_flips"});
  evaluation.readChoice("start", config.evaluation.start, kRegretStartNames);
  evaluation.read("worst_case_ties", config.evaluation.worstCaseTies);
  evaluation.read("single_flips", config.singleFlips);

  const Section constraints(top.table("constraints"), "constraints", src, {"merge_opposite_rows"});
  constraints.read("merge_opposite_rows", config.mergeOppositeRows);
  return config;
}

CellConfig parseCellConfig(std::string_view text, std::string_view source, const std::filesystem::path& folder) {
  return parseCellConfigTable(config::parseToml(text, source), std::string(source), false, folder);
}

CellConfig readCellConfig(const std::filesystem::path& path) {
  return parseCellConfig(readTextFile(path), path.string(), path.parent_path());
}

}  // namespace hscot
