#include "hscot/env/MdpJson.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/env/LayoutConsistency.hpp"
#include "hscot/env/LayoutText.hpp"

#include <cmath>
#include <limits>

namespace hscot {
namespace {

using MdpJsonValue = nlohmann::json;

constexpr const char* kMdpJsonFormat = "hscot-mdp";
constexpr int kMdpJsonVersion = 1;

// Typed access that names the JSON path of a problem.
const MdpJsonValue& member(const MdpJsonValue& object, const char* key, const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end()) throwInvalid("{}: missing field \"{}\"", path.empty() ? "document" : path, key);
  return *it;
}

std::string child(const std::string& path, std::size_t index) { return fmt::format("{}[{}]", path, index); }

const MdpJsonValue& requireArray(const MdpJsonValue& value, const std::string& path) {
  if (!value.is_array()) throwInvalid("{}: expected an array, got {}", path, value.type_name());
  return value;
}

double asDouble(const MdpJsonValue& value, const std::string& path) {
  if (!value.is_number()) throwInvalid("{}: expected a number, got {}", path, value.type_name());
  return value.get<double>();
}

std::int64_t asInteger(const MdpJsonValue& value, const std::string& path) {
  return jsonInteger(value, path, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
}

int asIndex(const MdpJsonValue& value, const std::string& path, std::int64_t bound, const char* what) {
  if (!value.is_number_integer()) throwInvalid("{}: expected an integer, got {}", path, value.type_name());
  // Compared in the type the JSON holds, so that an unsigned value above INT64_MAX cannot wrap into range.
  const bool inRange = value.is_number_unsigned() ? value.get<std::uint64_t>() < static_cast<std::uint64_t>(bound)
                                                  : value.get<std::int64_t>() >= 0 && value.get<std::int64_t>() < bound;
  if (!inRange) throwInvalid("{}: {} {} is out of range [0, {})", path, what, value.dump(), bound);
  return static_cast<int>(value.get<std::int64_t>());
}

std::string asString(const MdpJsonValue& value, const std::string& path) {
  if (!value.is_string()) throwInvalid("{}: expected a string, got {}", path, value.type_name());
  return value.get<std::string>();
}

Vector asVector(const MdpJsonValue& value, const std::string& path) {
  requireArray(value, path);
  Vector v(static_cast<Eigen::Index>(value.size()));
  for (std::size_t i = 0; i < value.size(); ++i) v(static_cast<Eigen::Index>(i)) = asDouble(value[i], child(path, i));
  return v;
}

std::vector<std::string> asStrings(const MdpJsonValue& value, const std::string& path) {
  requireArray(value, path);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) out.push_back(asString(value[i], child(path, i)));
  return out;
}

MdpJsonValue vectorJson(const Vector& v) {
  MdpJsonValue out = MdpJsonValue::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

}  // namespace

nlohmann::ordered_json toJson(const MdpDocument& document) {
  const MdpSpec& spec = document.mdp.spec();
  nlohmann::ordered_json out;
  out["format"] = kMdpJsonFormat;
  out["version"] = kMdpJsonVersion;
  out["name"] = spec.name;
  if (document.family) out["family"] = *document.family;
  if (document.index) out["index"] = *document.index;
  if (document.seed) out["seed"] = *document.seed;
  // JSON has no NaN or infinity (they would be written as null, which no reader takes back): refuse them here.
  if (document.trueReward) {
    for (Eigen::Index k = 0; k < document.trueReward->size(); ++k)
      if (!std::isfinite((*document.trueReward)(k)))
        throwInvalid("{}: true_reward[{}] is {}, not a finite number (JSON cannot hold it)", spec.name, k,
                     (*document.trueReward)(k));
    out["true_reward"] = vectorJson(*document.trueReward);
  }
  out["num_states"] = spec.numStates;
  out["num_actions"] = spec.numActions;
  out["action_names"] = spec.actionNames;
  out["gamma"] = spec.gamma;
  out["feature_names"] = spec.featureNames;
  MdpJsonValue features = MdpJsonValue::array();
  for (Eigen::Index s = 0; s < spec.features.rows(); ++s) features.push_back(vectorJson(spec.features.row(s).transpose()));
  out["features"] = std::move(features);
  MdpJsonValue transitions = MdpJsonValue::array();
  for (StateId s = 0; s < spec.numStates; ++s) {
    MdpJsonValue perAction = MdpJsonValue::array();
    for (ActionId a = 0; a < spec.numActions; ++a) {
      MdpJsonValue successors = MdpJsonValue::array();
      for (const Transition& tr : document.mdp.transitions(s, a)) successors.push_back(MdpJsonValue::array({tr.next, tr.probability}));
      perAction.push_back(std::move(successors));
    }
    transitions.push_back(std::move(perAction));
  }
  out["transitions"] = std::move(transitions);
  out["terminals"] = spec.terminals;
  out["start_distribution"] = vectorJson(spec.startDistribution);
  if (!spec.labels.empty()) {
    MdpJsonValue labels = MdpJsonValue::array();
    for (const StateLabel& label : spec.labels) labels.push_back(MdpJsonValue::array({label.x, label.y, label.direction}));
    out["labels"] = std::move(labels);
  }
  if (!spec.kinds.empty()) {
    MdpJsonValue kinds = MdpJsonValue::array();
    for (const StateKind kind : spec.kinds) kinds.push_back(std::string(toString(kind)));
    out["state_kinds"] = std::move(kinds);
  }
  if (document.layout && hasAsciiForm(*document.layout)) {  // colours above 9 have no ASCII character
    MdpJsonValue rows = MdpJsonValue::array();
    const std::string ascii = toAsciiLayout(*document.layout);
    std::size_t start = 0;
    for (std::size_t end = ascii.find('\n'); end != std::string::npos; end = ascii.find('\n', start)) {
      rows.push_back(ascii.substr(start, end - start));
      start = end + 1;
    }
    out["layout"] = std::move(rows);
  }
  return out;
}

MdpDocument mdpDocumentFromJson(const nlohmann::json& json) {
  if (!json.is_object()) throwInvalid("document: expected a JSON object, got {}", json.type_name());
  requireKnownKeys(json,
                   {"format", "version", "name", "family", "index", "seed", "true_reward", "num_states", "num_actions",
                    "action_names", "gamma", "feature_names", "features", "transitions", "terminals",
                    "start_distribution", "labels", "state_kinds", "layout"},
                   "document");
  const std::string format = asString(member(json, "format", ""), "format");
  if (format != kMdpJsonFormat) throwInvalid("format: got \"{}\", expected \"{}\"", format, kMdpJsonFormat);
  const std::int64_t version = asInteger(member(json, "version", ""), "version");
  if (version != kMdpJsonVersion) throwInvalid("version: got {}, expected {}", version, kMdpJsonVersion);

  MdpSpec spec;
  if (json.contains("name")) spec.name = asString(json["name"], "name");
  const std::int64_t S = asInteger(member(json, "num_states", ""), "num_states");
  const std::int64_t A = asInteger(member(json, "num_actions", ""), "num_actions");
  if (S < 1 || S > 100'000'000) throwInvalid("num_states: got {}, expected a positive count", S);
  if (A < 1 || A > 1'000'000) throwInvalid("num_actions: got {}, expected a positive count", A);
  spec.numStates = static_cast<int>(S);
  spec.numActions = static_cast<int>(A);
  if (json.contains("action_names")) spec.actionNames = asStrings(json["action_names"], "action_names");
  spec.gamma = asDouble(member(json, "gamma", ""), "gamma");
  if (json.contains("feature_names")) spec.featureNames = asStrings(json["feature_names"], "feature_names");

  // Every size is checked against the content before anything is allocated in proportion to it: the features are
  // an S × d matrix only once every row is an array of the first row's length.
  const MdpJsonValue& features = requireArray(member(json, "features", ""), "features");
  if (features.size() != static_cast<std::size_t>(S))
    throwInvalid("features: {} rows, expected num_states = {}", features.size(), S);
  const std::size_t d = requireArray(features[0], "features[0]").size();
  if (d == 0) throwInvalid("features[0]: empty, expected at least one feature");
  for (std::size_t s = 1; s < features.size(); ++s)
    if (requireArray(features[s], child("features", s)).size() != d)
      throwInvalid("features[{}]: {} entries, expected {} like features[0]", s, features[s].size(), d);
  spec.features.resize(S, static_cast<Eigen::Index>(d));
  for (std::size_t s = 0; s < features.size(); ++s)
    spec.features.row(static_cast<Eigen::Index>(s)) = asVector(features[s], child("features", s)).transpose();

  const MdpJsonValue& transitions = requireArray(member(json, "transitions", ""), "transitions");
  if (transitions.size() != static_cast<std::size_t>(S))
    throwInvalid("transitions: {} states, expected num_states = {}", transitions.size(), S);
  for (std::size_t s = 0; s < transitions.size(); ++s) {  // S × A lists only once the file holds S × A of them
    const std::string statePath = child("transitions", s);
    if (requireArray(transitions[s], statePath).size() != static_cast<std::size_t>(A))
      throwInvalid("{}: {} actions, expected num_actions = {}", statePath, transitions[s].size(), A);
  }
  spec.transitions.resize(static_cast<std::size_t>(S * A));
  for (std::size_t s = 0; s < transitions.size(); ++s) {
    const std::string statePath = child("transitions", s);
    const MdpJsonValue& perAction = transitions[s];
    for (std::size_t a = 0; a < perAction.size(); ++a) {
      const std::string actionPath = child(statePath, a);
      auto& list = spec.transitions[s * static_cast<std::size_t>(A) + a];
      for (std::size_t k = 0; k < requireArray(perAction[a], actionPath).size(); ++k) {
        const std::string entryPath = child(actionPath, k);
        const MdpJsonValue& entry = requireArray(perAction[a][k], entryPath);
        if (entry.size() != 2) throwInvalid("{}: expected [next_state, probability], got {} values", entryPath, entry.size());
        list.push_back({asIndex(entry[0], child(entryPath, std::size_t{0}), S, "state"), asDouble(entry[1], child(entryPath, std::size_t{1}))});
      }
    }
  }

  if (json.contains("terminals")) {
    const MdpJsonValue& terminals = requireArray(json["terminals"], "terminals");
    for (std::size_t i = 0; i < terminals.size(); ++i)
      spec.terminals.push_back(asIndex(terminals[i], child("terminals", i), S, "state"));
  }
  if (json.contains("start_distribution")) spec.startDistribution = asVector(json["start_distribution"], "start_distribution");
  if (json.contains("labels")) {
    const MdpJsonValue& labels = requireArray(json["labels"], "labels");
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string path = child("labels", i);
      const MdpJsonValue& label = requireArray(labels[i], path);
      if (label.size() != 3) throwInvalid("{}: expected [x, y, direction], got {} values", path, label.size());
      // Checked here, before narrowing to int, so that the error names the JSON path (Mdp checks them again).
      const auto entry = [&](std::size_t k, std::int64_t lowest, std::int64_t highest) {
        const std::int64_t v = asInteger(label[k], child(path, k));
        if (v < lowest || v > highest)
          throwInvalid("{}: {} is out of range [{}, {}]", child(path, k), v, lowest, highest);
        return static_cast<int>(v);
      };
      spec.labels.push_back({entry(0, 0, kMaxLabelCoordinate), entry(1, 0, kMaxLabelCoordinate), entry(2, -1, 3)});
    }
  }
  if (json.contains("state_kinds")) {
    const MdpJsonValue& kinds = requireArray(json["state_kinds"], "state_kinds");
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      const std::string path = child("state_kinds", i);
      if (!kinds[i].is_string()) throwInvalid("{}: expected a string ({} or unspecified)", path, stateKindNames());
      const std::optional<StateKind> kind = stateKindFromString(kinds[i].get<std::string>());
      if (!kind)
        throwInvalid("{}: unknown state kind '{}' (expected {} or unspecified)", path, kinds[i].get<std::string>(),
                     stateKindNames());
      spec.kinds.push_back(*kind);
    }
  }

  std::optional<Vector> trueReward;
  if (json.contains("true_reward")) {
    trueReward = asVector(json["true_reward"], "true_reward");
    if (trueReward->size() != spec.features.cols())
      throwInvalid("true_reward: {} entries, expected d = {} (the width of features)", trueReward->size(),
                   spec.features.cols());
  }
  std::optional<std::uint64_t> seed;
  if (json.contains("seed")) {
    if (!json["seed"].is_number_unsigned()) throwInvalid("seed: expected a non-negative integer, got {}", json["seed"].dump());
    seed = json["seed"].get<std::uint64_t>();
  }
  std::optional<std::string> family;
  if (json.contains("family")) family = asString(json["family"], "family");
  std::optional<int> index;
  if (json.contains("index"))
    index = static_cast<int>(jsonInteger(json["index"], "index", 0, std::numeric_limits<int>::max()));
  std::optional<GridLayout> layout;
  if (json.contains("layout")) {
    std::string ascii;
    for (const std::string& row : asStrings(json["layout"], "layout")) ascii += row + "\n";
    try {
      layout = parseAsciiLayout(ascii);
    } catch (const std::invalid_argument& error) {
      throwInvalid("layout: {}", error.what());
    }
  }

  std::optional<Mdp> mdp;
  try {
    mdp.emplace(std::move(spec));
  } catch (const std::invalid_argument& error) {
    throwInvalid("invalid MDP: {}", error.what());
  }
  if (layout) {
    try {
      checkLayoutMatchesMdp(*layout, *mdp);
    } catch (const std::invalid_argument& error) {
      throwInvalid("layout: does not match the transitions: {}", error.what());
    }
  }
  return MdpDocument{std::move(*mdp), std::move(trueReward), seed, std::move(family), index, std::move(layout)};
}

void writeMdpDocument(const MdpDocument& document, const std::filesystem::path& path) {
  const nlohmann::ordered_json json = toJson(document);
  // What is written must read back: the reader's rules are checked on the document before the file is written
  // (a true reward of the wrong length, a NaN written as null, an MDP beyond the reader's limits).
  try {
    static_cast<void>(mdpDocumentFromJson(nlohmann::json(json)));
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: not written, the MDP file would not read back: {}", path.string(), error.what());
  }
  writeFileAtomically(path, json.dump(1) + "\n");
}

MdpDocument mdpDocumentFromText(std::string_view text, std::string_view source) {
  const nlohmann::json json = parseJsonDocument(text, source);
  try {
    return mdpDocumentFromJson(json);
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: {}", source, error.what());
  }
}

MdpDocument readMdpDocument(const std::filesystem::path& path) {
  return mdpDocumentFromText(readTextFile(path), path.string());
}

MdpDocument memberDocument(const EnvironmentFamily& family, std::size_t i) {
  if (i >= family.size()) throwInvalid("family '{}': member {} is out of range [0, {})", family.name, i, family.size());
  MdpDocument document{family.mdps[i], std::nullopt, std::nullopt, family.name, static_cast<int>(i), std::nullopt};
  if (family.trueReward.size() > 0) document.trueReward = family.trueReward;
  if (family.spec.kind != "files") document.seed = family.seed;
  if (i < family.layouts.size() && family.layouts[i].width > 0) document.layout = family.layouts[i];
  return document;
}

}  // namespace hscot
