#include "hscot/config/FeedbackConfig.hpp"


#include "FeedbackSections.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/FolderName.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/feedback/ModalityTable.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <set>

namespace hscot {

using config::Section;

namespace {

const std::set<std::string> kCommonEnvironmentKeys{"family",           "name",        "seed",    "count",
                                                   "heldout_fraction", "true_reward", "features"};

/// A TOML value as a family parameter value, or nullopt for a type no parameter has.
std::optional<ParameterValue> parameterValue(const toml::node& node) {
  if (const auto v = node.value_exact<std::int64_t>()) return ParameterValue(*v);
  if (const auto v = node.value_exact<double>()) return ParameterValue(*v);
  if (const auto v = node.value_exact<bool>()) return ParameterValue(*v);
  if (const auto v = node.value_exact<std::string>()) return ParameterValue(*v);
  if (const toml::array* list = node.as_array()) {
    std::vector<std::string> texts;
    for (const toml::node& item : *list) {
      const auto text = item.value_exact<std::string>();
      if (!text) return std::nullopt;
      texts.push_back(*text);
    }
    return ParameterValue(std::move(texts));
  }
  return std::nullopt;
}

/// The message of a FamilyParameters error without its leading "<key>: ".
std::string withoutKey(const std::string& message, const std::string& key) {
  return message.rfind(key + ": ", 0) == 0 ? message.substr(key.size() + 2) : message;
}

void readEnvironment(const Section& top, FeedbackConfig& config, const std::filesystem::path& folder) {
  const std::string& src = top.source();
  const toml::table* table = top.table("environment");
  // The family first: its kind says which other keys exist.
  const Section familyOnly(nullptr, "environment", src, {});
  FamilySpec spec = config.environment;
  if (table != nullptr && table->get("family") != nullptr) {
    const auto name = table->get("family")->value_exact<std::string>();
    if (!name) familyOnly.fail("family", "expected a string");
    try {
      spec = namedFamilySpec(*name);
    } catch (const std::invalid_argument& error) {
      familyOnly.fail("family", error.what());
    }
  }
  std::set<std::string> known = kCommonEnvironmentKeys;
  for (const ParameterSpec& parameter : spec.parameters.specs()) known.insert(parameter.key);
  const Section environment(table, "environment", src, known);

  if (table != nullptr) {
    for (const auto& [key, node] : *table) {
      const std::string k(key.str());
      if (kCommonEnvironmentKeys.count(k)) continue;
      const std::optional<ParameterValue> value = parameterValue(node);
      if (!value)
        environment.fail(k, fmt::format("expected {}", parameterTypeName(spec.parameters.spec(k).defaultValue)));
      try {
        spec.parameters.set(k, *value);
      } catch (const std::invalid_argument& error) {
        environment.fail(k, withoutKey(error.what(), k));
      }
    }
  }
  environment.read("name", spec.name);
  if (!isFolderName(spec.name))
    environment.fail("name", fmt::format("\"{}\" is not a valid family name (it names results folders: one path "
                                         "component of at most {} printable characters)",
                                         spec.name, kMaxFolderNameLength));
  if (const toml::node* node = environment.find("true_reward")) {
    const toml::array* list = node->as_array();
    if (list == nullptr || list->empty()) environment.fail("true_reward", "expected a non-empty array of numbers");
    Vector w(static_cast<Eigen::Index>(list->size()));
    for (std::size_t i = 0; i < list->size(); ++i) {
      const auto v = (*list)[i].value<double>();
      if (!v || (*list)[i].is_boolean()) environment.fail("true_reward", fmt::format("entry {} is not a number", i));
      w(static_cast<Eigen::Index>(i)) = *v;
    }
    if (const std::string problem = trueRewardProblem(w); !problem.empty()) environment.fail("true_reward", problem);
    spec.trueReward = w;
  }
  if (environment.find("features") != nullptr) {
    std::string features;
    environment.read("features", features);
    try {
      spec.features = featureKindFromName(features);
    } catch (const std::invalid_argument& error) {
      environment.fail("features", withoutKey(error.what(), "features"));
    }
  }
  try {
    resolveFamilySpec(spec, folder);
  } catch (const std::invalid_argument& error) {
    // "environment.<key>: ..." when the message starts with a key of the table, else "environment: ...".
    const std::string message = error.what();
    const std::size_t end = message.find_first_of(":[ ");
    const std::string head = message.substr(0, end);
    const bool keyed = end != std::string::npos && (head == "true_reward" || head == "features" || spec.parameters.has(head));
    throwInvalid("{}: environment{}{}", src, keyed ? "." : ": ", message);
  }
  config.environment = std::move(spec);

  std::int64_t seed = static_cast<std::int64_t>(config.seed);
  environment.read("seed", seed, 0, std::numeric_limits<std::int64_t>::max());
  config.seed = static_cast<std::uint64_t>(seed);
  environment.read("count", config.environments, 0, 1'000'000);
  environment.read("heldout_fraction", config.heldoutFraction);
  if (!(config.heldoutFraction >= 0.0 && config.heldoutFraction < 1.0))
    environment.fail("heldout_fraction", fmt::format("{} is not in [0, 1)", config.heldoutFraction));
}

}  // namespace

FamilySpec defaultEnvironmentSpec() {
  FamilySpec spec = namedFamilySpec("gridworld");
  resolveFamilySpec(spec);
  return spec;
}

const std::string& familyName(const FeedbackConfig& config) {
  return config.given ? config.given->spec.name : config.environment.name;
}

nlohmann::ordered_json familyRecordJson(const FeedbackConfig& config) {
  if (config.given) return familyRecordJson(config.given->spec, config.given->seed, config.given.get());
  return familyRecordJson(config.environment, config.seed);
}

void readFeedbackSections(const Section& top, FeedbackConfig& config, const std::filesystem::path& folder) {
  const std::string& src = top.source();
  config.source = src;
  readEnvironment(top, config, folder);

  FeedbackSettings& fb = config.feedback;
  std::set<std::string> feedbackKeys{"modalities",   "always_add_demonstrations", "trajs_per_state", "max_horizon",
                                     "total_budget", "correction_trials", "equal_answers", "demonstration", "estop",
                                     "beta",         "teacher", "segment_length"};
  for (const Modality m : kAllModalities)  // [feedback.<modality>]: the options a modality declares
    if (!modalityDescriptor(m).options.empty()) feedbackKeys.insert(std::string(toString(m)));
  const Section feedback(top.table("feedback"), "feedback", src, feedbackKeys);
  if (const toml::node* node = feedback.find("modalities")) {
    const toml::array* list = node->as_array();
    if (list == nullptr) feedback.fail("modalities", "expected an array of modality names");
    fb.modalities.clear();
    for (const toml::node& item : *list) {
      const auto name = item.value_exact<std::string>();
      const auto modality = name ? modalityFromString(*name) : std::nullopt;
      if (!modality)
        feedback.fail("modalities", fmt::format("unknown modality {} (expected demonstration, comparison, estop or "
                                                "correction)", name ? "\"" + *name + "\"" : std::string("(not a string)")));
      for (const Modality m : fb.modalities)
        if (m == *modality) feedback.fail("modalities", fmt::format("\"{}\" is listed twice", *name));
      fb.modalities.push_back(*modality);
    }
    if (fb.modalities.empty()) feedback.fail("modalities", "is empty: request at least one modality");
  }
  feedback.read("always_add_demonstrations", fb.alwaysAddDemonstrations);
  constexpr int kMaxCount = 100'000'000;
  feedback.read("trajs_per_state", fb.trajsPerState, 1, kMaxCount);
  feedback.read("max_horizon", fb.maxHorizon, 1, kMaxCount);
  // The pool holds up to trajs_per_state × max_horizon steps per state: bounded, so that two numbers in a small
  // file cannot ask for terabytes (the paper's sweep uses 500 × 400 = 2·10⁵).
  constexpr std::int64_t kMaxPoolStepsPerState = 100'000'000;
  if (static_cast<std::int64_t>(fb.trajsPerState) * fb.maxHorizon > kMaxPoolStepsPerState)
    feedback.fail("max_horizon", fmt::format("trajs_per_state × max_horizon = {} × {} exceeds {} rollout steps per "
                                             "state",
                                             fb.trajsPerState, fb.maxHorizon, kMaxPoolStepsPerState));
  if (feedback.find("segment_length") != nullptr) {
    // Given: a length of at least one step (0 is not "off": leave the key out), and within one rollout.
    feedback.read("segment_length", fb.segmentLength, 1, FeedbackSettings::kMaxSegmentLength);
    if (fb.segmentLength > fb.maxHorizon)
      feedback.fail("segment_length", fmt::format("{} is longer than feedback.max_horizon = {} (a segment is part of "
                                                  "a rollout)",
                                                  fb.segmentLength, fb.maxHorizon));
  }
  feedback.read("total_budget", fb.totalBudget, 0, kMaxCount);
  feedback.read("correction_trials", fb.correctionTrials, 0, kMaxCount);
  feedback.readChoice("equal_answers", fb.equalAnswers, kEqualAnswersNames);

  const Section demo(feedback.table("demonstration"), "feedback.demonstration", src,
                     {"candidates", "count", "length", "tie_rows"});
  demo.readChoice("candidates", fb.demoCandidates, kDemonstrationCandidatesNames);
  demo.read("count", fb.demoCount, 1, kMaxCount);
  demo.read("length", fb.demoLength, 1, kMaxCount);
  demo.read("tie_rows", fb.demoTieRows);

  const Section estop(feedback.table("estop"), "feedback.estop", src, {"halt", "rule", "reference_beta"});
  estop.readChoice("halt", fb.estopHalt, kEStopHaltNames);
  estop.readChoice("rule", fb.estopRule, kEStopRuleNames);
  estop.read("reference_beta", fb.estopReferenceBeta);
  if (!(fb.estopReferenceBeta > 0.0) || !(fb.estopReferenceBeta <= FeedbackSettings::kMaxFiniteBeta))
    estop.fail("reference_beta", fmt::format("β of the reference rule must be in (0, {:g}], got {:.6g}",
                                             FeedbackSettings::kMaxFiniteBeta, fb.estopReferenceBeta));

  std::set<std::string> modalityNames;
  for (const Modality m : kAllModalities) modalityNames.insert(std::string(toString(m)));
  // [feedback.beta] sets Boltzmann teachers (the shorthand kept from before teacher models); [feedback.teacher]
  // names any model. Both may name a modality's teacher only when they agree (a result file's echo writes both).
  const Section beta(feedback.table("beta"), "feedback.beta", src, modalityNames);
  const Section teacher(feedback.table("teacher"), "feedback.teacher", src, modalityNames);
  for (const Modality m : kAllModalities) {
    const std::string key(toString(m));
    std::optional<TeacherModel> fromBeta;
    if (beta.find(key) != nullptr) {
      double value = 0.0;
      beta.read(key, value);
      if (!(value > 0.0) || (std::isfinite(value) && value > FeedbackSettings::kMaxFiniteBeta))
        beta.fail(key, fmt::format("β must be in (0, {:g}], or inf for the rational teacher; got {:.6g}",
                                   FeedbackSettings::kMaxFiniteBeta, value));
      fromBeta = TeacherModel::boltzmann(value);
      fb.teacher[m] = *fromBeta;
    }
    if (teacher.find(key) != nullptr) {
      std::string text;
      teacher.read(key, text);
      try {
        fb.teacher[m] = parseTeacherModel(text);
      } catch (const std::invalid_argument& error) {
        teacher.fail(key, error.what());
      }
      if (fromBeta && !(*fromBeta == fb.teacher[m]))
        teacher.fail(key, fmt::format("\"{}\" contradicts feedback.beta.{} = {}: name the teacher once", text, key,
                                      toString(*fromBeta)));
    }
  }

  for (const Modality m : kAllModalities) {
    const std::span<const ModalityOption> options = modalityDescriptor(m).options;
    if (options.empty()) continue;
    const std::string name(toString(m));
    std::set<std::string> keys;
    for (const ModalityOption& option : options) keys.insert(std::string(option.name));
    const Section own(feedback.table(name), "feedback." + name, src, keys);
    for (const ModalityOption& option : options) {
      const std::string key(option.name);
      if (own.find(key) == nullptr) continue;
      int value = option.defaultValue;
      own.read(key, value, option.minimum, option.maximum);
      fb.modalityOptions[name + "." + key] = value;
    }
  }

  const Section run(top.table("run"), "run", src, {"threads"});
  int threads = 0;
  run.read("threads", threads, 0, static_cast<int>(kMaxThreads));
  config.threads = static_cast<unsigned>(threads);

  try {
    fb.validate();
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: {}", src, error.what());
  }
}

nlohmann::ordered_json feedbackTableJson(const FeedbackSettings& fb) {
  using OrderedJson = nlohmann::ordered_json;
  OrderedJson table;
  OrderedJson modalities = OrderedJson::array();
  for (const Modality m : fb.modalities) modalities.push_back(std::string(toString(m)));
  table["modalities"] = modalities;
  table["always_add_demonstrations"] = fb.alwaysAddDemonstrations;
  table["trajs_per_state"] = fb.trajsPerState;
  table["max_horizon"] = fb.maxHorizon;
  // Echoed only when on: a config without segments keeps its echo and its config hash.
  if (fb.segmentLength > 0) table["segment_length"] = fb.segmentLength;
  table["total_budget"] = fb.totalBudget;
  table["correction_trials"] = fb.correctionTrials;
  table["equal_answers"] = nameOf(kEqualAnswersNames, fb.equalAnswers);
  OrderedJson demonstration;
  demonstration["candidates"] = nameOf(kDemonstrationCandidatesNames, fb.demoCandidates);
  demonstration["count"] = fb.demoCount;
  demonstration["length"] = fb.demoLength;
  demonstration["tie_rows"] = fb.demoTieRows;
  table["demonstration"] = demonstration;
  OrderedJson estop;
  estop["halt"] = nameOf(kEStopHaltNames, fb.estopHalt);
  estop["rule"] = nameOf(kEStopRuleNames, fb.estopRule);
  estop["reference_beta"] = fb.estopReferenceBeta;
  table["estop"] = estop;
  // The paper's four modalities always; one added later only where requested (feedback/Modality.hpp listedAlways).
  OrderedJson beta;
  for (const Modality m : kAllModalities)
    if (modalityListed(m, fb.modalities)) beta[std::string(toString(m))] = std::isinf(fb.betaOf(m)) ? OrderedJson(nullptr) : OrderedJson(fb.betaOf(m));
  table["beta"] = beta;
  OrderedJson teacher;
  for (const Modality m : kAllModalities)
    if (modalityListed(m, fb.modalities)) teacher[std::string(toString(m))] = toString(fb.teacher[m]);
  table["teacher"] = teacher;
  for (const Modality m : kAllModalities) {  // a modality's own options, where it is listed
    if (modalityDescriptor(m).options.empty() || !modalityListed(m, fb.modalities)) continue;
    OrderedJson own;
    for (const ModalityOption& option : modalityDescriptor(m).options)
      own[std::string(option.name)] = fb.modalityOption(m, option.name);
    table[std::string(toString(m))] = std::move(own);
  }
  return table;
}

nlohmann::ordered_json feedbackSettingsJson(const FeedbackConfig& config) {
  nlohmann::ordered_json settings;
  settings["environment"]["count"] = config.environments;
  settings["environment"]["heldout_fraction"] = config.heldoutFraction;
  settings["feedback"] = feedbackTableJson(config.feedback);
  return settings;
}

FeedbackConfig parseFeedbackConfig(std::string_view text, std::string_view source, const std::filesystem::path& folder) {
  const toml::table root = config::parseToml(text, source);
  FeedbackConfig config;
  readFeedbackSections(Section(&root, "", std::string(source), {"environment", "feedback", "run"}), config, folder);
  return config;
}

FeedbackConfig readFeedbackConfig(const std::filesystem::path& path) {
  return parseFeedbackConfig(readTextFile(path), path.string(), path.parent_path());
}

EnvironmentFamily makeConfiguredFamily(const FeedbackConfig& config) {
  // Only the members used are made (env/FamilyKind.hpp: member i does not depend on the members after it).
  EnvironmentFamily family =
      config.given ? *config.given : makeFamily(config.environment, config.seed, config.environments);
  if (config.environments > 0) {
    const auto count = static_cast<std::size_t>(config.environments);
    if (count > family.size())
      throwInvalid("environment.count = {}: family '{}' has only {} members", count, familyName(config), family.size());
    family.mdps.erase(family.mdps.begin() + static_cast<std::ptrdiff_t>(count), family.mdps.end());
    if (family.layouts.size() > count)
      family.layouts.erase(family.layouts.begin() + static_cast<std::ptrdiff_t>(count), family.layouts.end());
  }
  return family;
}

}  // namespace hscot
