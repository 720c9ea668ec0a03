#include "hscot/experiment/CellConfig.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "CellConfigTable.hpp"
#include "FeedbackSections.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <utility>

namespace hscot {
namespace {

using config::Section;

constexpr std::array<std::pair<TeachingMethod, std::string_view>, 5> kMethodNames{{
    {TeachingMethod::Hscot, "hscot"},
    {TeachingMethod::HscotImplication, "hscot-implication"},
    {TeachingMethod::Uniform, "uniform"},
    {TeachingMethod::ScotLargest, "scot-largest"},
    {TeachingMethod::ScotRandom, "scot-random"},
}};

}  // namespace

std::string_view toString(TeachingMethod method) {
  for (const auto& [m, name] : kMethodNames)
    if (m == method) return name;
  return "unknown";
}

std::optional<TeachingMethod> teachingMethodFromString(std::string_view name) {
  for (const auto& [m, text] : kMethodNames)
    if (text == name) return m;
  return std::nullopt;
}

std::string cellName(const CellConfig& config) {
  if (!config.name.empty()) return config.name;
  std::string name = familyName(config.base) + "-";
  for (std::size_t i = 0; i < config.base.feedback.modalities.size(); ++i)
    name += (i ? "+" : "") + std::string(toString(config.base.feedback.modalities[i]));
  return name;
}

CellConfig parseCellConfigTable(const toml::table& root, const std::string& src, bool allowSweep,
                                const std::filesystem::path& folder) {
  CellConfig config;
  std::set<std::string> topKeys{"cell", "environment", "feedback", "teaching", "learner", "evaluation", "run"};
  if (allowSweep) topKeys.insert("sweep");
  const Section top(&root, "", src, topKeys);

  const Section cell(top.table("cell"), "cell", src, {"name"});
  cell.read("name", config.name);
  if (config.name.find_first_of("/\\") != std::string::npos || config.name == "." || config.name == "..")
    cell.fail("name", fmt::format("\"{}\" is not a valid folder name", config.name));

  readFeedbackSections(top, config.base, folder);

  const Section teaching(top.table("teaching"), "teaching", src, {"methods", "uniform_trials"});
  if (const toml::node* node = teaching.find("methods")) {
    const toml::array* list = node->as_array();
    if (list == nullptr) teaching.fail("methods", "expected an array of method names");
    config.methods.clear();
    for (const toml::node& item : *list) {
      const auto name = item.value_exact<std::string>();
      const auto method = name ? teachingMethodFromString(*name) : std::nullopt;
      if (!method) {
        std::string known;
        for (const auto& [m, methodName] : kMethodNames) known += (known.empty() ? "" : ", ") + std::string(methodName);
        teaching.fail("methods", fmt::format("unknown method {} (known: {})",
                                             name ? "\"" + *name + "\"" : std::string("(not a string)"), known));
      }
      for (const TeachingMethod m : config.methods)
        if (m == *method) teaching.fail("methods", fmt::format("\"{}\" is listed twice", *name));
      config.methods.push_back(*method);
    }
    if (config.methods.empty()) teaching.fail("methods", "is empty: list at least one teaching method");
  }
  teaching.read("uniform_trials", config.uniformTrials, 1, 1'000'000);
  const auto listed = [&](TeachingMethod m) {
    return std::find(config.methods.begin(), config.methods.end(), m) != config.methods.end();
  };
  if (listed(TeachingMethod::Uniform) && !listed(TeachingMethod::Hscot))
    teaching.fail("methods", "\"uniform\" draws as many atoms as HSCOT chose: list \"hscot\" too");

  const Section learner(top.table("learner"), "learner", src,
                        {"objective", "epsilon", "uniform_epsilon", "zero_on_failure"});
  learner.readChoice("objective", config.learner.objective,
                     std::map<std::string, LearnerObjective>{
                         {"max-margin", LearnerObjective::MaxMargin},
                         {"reference-mean-margin", LearnerObjective::ReferenceMeanMargin},
                         {"reference-maximin", LearnerObjective::ReferenceMaximin}});
  learner.read("epsilon", config.learner.referenceEpsilon);
  if (!(config.learner.referenceEpsilon > 0.0 && config.learner.referenceEpsilon < 1.0))
    learner.fail("epsilon", fmt::format("{} is not in (0, 1)", config.learner.referenceEpsilon));
  learner.read("zero_on_failure", config.learner.referenceZeroOnFailure);
  if (learner.find("uniform_epsilon") != nullptr) {
    double epsilon = 0.0;
    learner.read("uniform_epsilon", epsilon);
    if (!(epsilon > 0.0 && epsilon < 1.0)) learner.fail("uniform_epsilon", fmt::format("{} is not in (0, 1)", epsilon));
    config.uniformEpsilon = epsilon;
  }

  const Section evaluation(top.table("evaluation"), "evaluation", src, {"start", "worst_case_ties"});
  evaluation.readChoice("start", config.evaluation.start,
                        std::map<std::string, RegretStart>{{"non-terminal", RegretStart::UniformNonTerminal},
                                                           {"all-states", RegretStart::AllStates},
                                                           {"mdp-start", RegretStart::MdpStart}});
  evaluation.read("worst_case_ties", config.evaluation.worstCaseTies);
  return config;
}

CellConfig parseCellConfig(std::string_view text, std::string_view source, const std::filesystem::path& folder) {
  return parseCellConfigTable(config::parseToml(text, source), std::string(source), false, folder);
}

CellConfig readCellConfig(const std::filesystem::path& path) {
  return parseCellConfig(readTextFile(path), path.string(), path.parent_path());
}

}  // namespace hscot
