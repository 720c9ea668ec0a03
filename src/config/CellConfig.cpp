#include "hscot/config/CellConfig.hpp"

#include "CellConfigTable.hpp"
#include "FeedbackSections.hpp"
#include "OptionSection.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/FolderName.hpp"
#include "hscot/learning/BayesianLearner.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace {

using config::optionKeys;
using config::readOptions;
using config::Section;

}  // namespace

std::string cellName(const CellConfig& config) {
  if (!config.name.empty()) return config.name;
  std::string name = familyName(config.base) + "-";
  for (std::size_t i = 0; i < config.base.feedback.modalities.size(); ++i)
    name.append(i ? "+" : "").append(toString(config.base.feedback.modalities[i]));
  return name;
}

CellOptionLists registryOptionLists() { return {&teacherOptions(), &learnerOptions()}; }

nlohmann::ordered_json cellTablesJson(const CellConfig& config, const CellOptionLists& options) {
  nlohmann::ordered_json tables;
  tables["teaching"]["methods"] = config.methods;
  echoOptions(optionStates(*options.teaching, config.teaching), tables["teaching"]);
  // A config sets one of the two ways to choose k (checked when it is read), so the echo, read again, must too.
  if (config.teaching.expectedMistakeRate) tables["teaching"].erase("cover_multiplicity");
  tables["learner"]["objective"] = config.learnerName;
  echoOptions(optionStates(*options.learner, config.learner), tables["learner"]);
  tables["evaluation"]["start"] = nameOf(kRegretStartNames, config.evaluation.start);
  tables["evaluation"]["worst_case_ties"] = config.evaluation.worstCaseTies;
  tables["evaluation"]["single_flips"] = config.singleFlips;
  tables["constraints"]["merge_opposite_rows"] = config.mergeOppositeRows;
  if (config.study) {
    nlohmann::ordered_json& study = tables["study"];
    study["title"] = config.study->title;
    study["instructions"] = config.study->instructions;
    study["consent"] = config.study->consent;
    study["shuffle"] = config.study->shuffle;
    study["attention_checks"] = config.study->attentionChecks;
  }
  return tables;
}

CellConfig parseCellConfigTable(const toml::table& root, const std::string& src, bool allowSweep,
                                const std::filesystem::path& folder, const CellOptionLists& options) {
  CellConfig config;
  std::set<std::string> topKeys{"cell",    "environment", "feedback", "teaching", "learner",
                                "evaluation", "constraints", "run", "study"};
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

  const Section teaching(top.table("teaching"), "teaching", src, optionKeys(*options.teaching, {"methods"}));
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
  // expected_mistake_rate chooses k instead of cover_multiplicity: a config sets one of them.
  if (teaching.find("expected_mistake_rate") != nullptr && teaching.find("cover_multiplicity") != nullptr)
    teaching.fail("expected_mistake_rate", "and cover_multiplicity both choose k: set one of them");
  readOptions(teaching, *options.teaching, config.teaching);
  // A teacher sized by another draws as many atoms as that one chose: it needs it listed.
  for (const std::string& method : config.methods) {
    const TeacherEntry& teacher = teacherNamed(method);
    if (!teacher.sizedBy.empty() &&
        std::find(config.methods.begin(), config.methods.end(), teacher.sizedBy) == config.methods.end())
      teaching.fail("methods", fmt::format("\"{}\" draws as many atoms as \"{}\" chose: list \"{}\" too", method,
                                           teacher.sizedBy, teacher.sizedBy));
  }

  const Section learner(top.table("learner"), "learner", src, optionKeys(*options.learner, {"objective"}));
  learner.read("objective", config.learnerName);
  if (findLearner(config.learnerName) == nullptr)
    learner.fail("objective", fmt::format("unknown learner \"{}\" (known: {})", config.learnerName, learnerNames()));
  readOptions(learner, *options.learner, config.learner);
  // The Bayesian chains keep samples × chains draws in all: at most kMaxBayesDraws (learning/BayesianLearner.hpp).
  const LearnerOptions& chain = config.learner;
  if (static_cast<long long>(chain.bayesSamples) * chain.bayesChains > kMaxBayesDraws)
    learner.fail("samples", fmt::format("samples × chains = {} × {} exceeds {} kept draws", chain.bayesSamples,
                                        chain.bayesChains, kMaxBayesDraws));

  const Section evaluation(top.table("evaluation"), "evaluation", src, {"start", "worst_case_ties", "single_flips"});
  evaluation.readChoice("start", config.evaluation.start, kRegretStartNames);
  evaluation.read("worst_case_ties", config.evaluation.worstCaseTies);
  evaluation.read("single_flips", config.singleFlips);

  const Section constraints(top.table("constraints"), "constraints", src, {"merge_opposite_rows"});
  constraints.read("merge_opposite_rows", config.mergeOppositeRows);

  if (top.find("study") != nullptr) {
    const Section study(top.table("study"), "study", src,
                        {"title", "instructions", "consent", "shuffle", "attention_checks"});
    StudySettings settings;
    study.read("title", settings.title);
    study.read("instructions", settings.instructions);
    study.read("consent", settings.consent);
    for (const auto& [key, text] : {std::pair<const char*, const std::string*>{"title", &settings.title},
                                    {"instructions", &settings.instructions},
                                    {"consent", &settings.consent}})
      if (text->size() > kMaxStudyTextLength)
        study.fail(key, fmt::format("is {} characters long, at most {}", text->size(), kMaxStudyTextLength));
    study.read("shuffle", settings.shuffle);
    study.read("attention_checks", settings.attentionChecks, 0, kMaxAttentionChecks);
    config.study = settings;
  }
  return config;
}

CellConfig parseCellConfig(std::string_view text, std::string_view source, const std::filesystem::path& folder,
                           const CellOptionLists& options) {
  return parseCellConfigTable(config::parseToml(text, source), std::string(source), false, folder, options);
}

CellConfig readCellConfig(const std::filesystem::path& path) {
  return parseCellConfig(readTextFile(path), path.string(), path.parent_path());
}

}  // namespace hscot
