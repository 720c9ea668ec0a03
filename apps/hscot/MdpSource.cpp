#include "MdpSource.hpp"
#include "OptionChecks.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/InputFile.hpp"
#include "hscot/env/FamilyFiles.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilyPack.hpp"
#include "hscot/env/LayoutMdp.hpp"

#include <charconv>
#include <filesystem>
#include <limits>
#include <map>

namespace hscot::cli {
namespace {

/// "6" → integer, "0.3" → number, "true"/"false" → boolean, "a,b" for list parameters, else text.
ParameterValue parseSetValue(const FamilyParameters& parameters, const std::string& key, const std::string& text) {
  const ParameterValue& type = parameters.spec(key).defaultValue;
  if (std::holds_alternative<std::vector<std::string>>(type)) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      items.push_back(text.substr(start, comma - start));
      start = comma + 1;
    }
    return items;
  }
  if (std::holds_alternative<std::string>(type)) return text;
  if (text == "true") return true;
  if (text == "false") return false;
  std::int64_t integer = 0;
  if (const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), integer);
      error == std::errc() && end == text.data() + text.size())
    return integer;
  double number = 0.0;
  if (const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
      error == std::errc() && end == text.data() + text.size())
    return number;
  return text;
}

Vector parseWeights(const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    double value = 0.0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size() || !std::isfinite(value))
      throwInvalid("--true-reward: '{}' is not a number (expected e.g. -1,0.5,2)", part);
    values.push_back(value);
    start = comma + 1;
  }
  Vector w(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) w(static_cast<Eigen::Index>(i)) = values[i];
  if (const std::string problem = trueRewardProblem(w); !problem.empty()) throwInvalid("--true-reward: {}", problem);
  return w;
}

}  // namespace

bool looksLikeFile(const std::string& argument) {
  // A named configuration or kind wins over a file or folder of the same name in the working directory.
  if (findRegistryEntry(argument) != nullptr) return false;
  for (const FamilyKind& kind : familyKinds())
    if (kind.name == argument) return false;
  return isPresent(argument) || argument.find('/') != std::string::npos ||
         argument.ends_with(".json") || argument.ends_with(".txt") || argument.ends_with(".layout") ||
         argument.find_first_of("*?[") != std::string::npos;
}

void addMdpArgument(CLI::App& command, MdpArgument& argument, const char* what) {
  command.add_option("NAME", argument.name, what)->required();
  command.add_option("--seed", argument.seed, "root seed of the family")
      ->check(seedValue())
      ->capture_default_str();
  command.add_option("--index", argument.index, "which member of the family")
      ->check(integerIn(0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command.add_option("--set", argument.set, "KEY=VALUE: a parameter of the named family's kind (hscot env list)");
  command.add_option("--format", argument.format, "how to read the file: auto, json, ascii or minigrid (pprint_grid)")
      ->check(CLI::IsMember({"auto", "json", "ascii", "minigrid"}))
      ->capture_default_str();
  command.add_option("--rules", argument.rules, "layout texts: the cell rules, auto, gridworld, lavaworld or minigrid-lava")
      ->check(CLI::IsMember({"auto", "gridworld", "lavaworld", "minigrid-lava"}))
      ->capture_default_str();
  command.add_option("--colors", argument.colors, "layout texts under gridworld rules: the number of colours d")
      ->check(integerIn(1, 64))
      ->capture_default_str();
  // γ and slip for layout texts: the rule of the files kind's parameters (the same as a config's).
  const FamilyParameters files(familyKind("files").parameters);
  command.add_option("--gamma", argument.gamma, "layout texts: the discount γ")
      ->check(parameterNumber(files.spec("gamma")))
      ->capture_default_str();
  command.add_option("--slip", argument.slip, "layout texts: probability of each perpendicular move")
      ->check(parameterNumber(files.spec("slip")))
      ->capture_default_str();
  command.add_option("--feature-names", argument.featureNames,
                     "name1,name2,...: layout texts: a name per feature (what each colour means)")
      ->delimiter(',');
  command.add_option("--true-reward", argument.trueReward, "w1,w2,...: the true reward w*, replacing the family's");
  command.add_option("--features", argument.features,
                     "family (the family's own) or state (one indicator per state), as environment.features")
      ->check(CLI::IsMember({"family", "state"}))
      ->capture_default_str();
}

EnvironmentFamily loadFamily(const MdpArgument& argument) {
  FamilySpec spec;
  if (looksLikeFile(argument.name)) {
    if (argument.name.find_first_of("*?[") == std::string::npos && !isPresent(argument.name))
      throwInvalid("{}: no such file or folder", argument.name);
    if (!argument.set.empty()) throwInvalid("--set: parameters belong to named families, not to files");
    spec = namedFamilySpec("files");
    spec.name = std::filesystem::path(argument.name).stem().string();
    if (spec.name.empty()) spec.name = "files";
    spec.parameters.set("paths", std::vector<std::string>{argument.name});
    if (argument.format != "json") spec.parameters.set("layout_format", argument.format);
    spec.parameters.set("layout_rules", argument.rules);
    spec.parameters.set("colors", std::int64_t{argument.colors});
    spec.parameters.set("gamma", argument.gamma);
    spec.parameters.set("slip", argument.slip);
    spec.parameters.set("feature_names", argument.featureNames);
    if (argument.format != "auto" && argument.format != "json" && argument.name.ends_with(".json"))
      throwInvalid("--format {}: {} is a JSON file", argument.format, argument.name);
  } else {
    spec = namedFamilySpec(argument.name);
    std::map<std::string, std::string> given;  // a key set twice is an error, not "the last one wins"
    for (const std::string& assignment : argument.set) {
      const std::size_t equals = assignment.find('=');
      if (equals == std::string::npos || equals == 0)
        throwInvalid("--set '{}': expected KEY=VALUE, e.g. --set size=10", assignment);
      const std::string key = assignment.substr(0, equals);
      if (const auto [earlier, added] = given.emplace(key, assignment); !added)
        throwInvalid("--set: '{}' is set twice ('{}', then '{}')", key, earlier->second, assignment);
      try {
        spec.parameters.set(key, parseSetValue(spec.parameters, key, assignment.substr(equals + 1)));
      } catch (const std::invalid_argument& error) {
        throwInvalid("--set {}", error.what());
      }
    }
  }
  if (!argument.trueReward.empty()) spec.trueReward = parseWeights(argument.trueReward);
  spec.features = featureKindFromName(argument.features);
  if (spec.kind != "files" || spec.features == FeatureKind::State) {  // tabular features need w*: a checked family
    resolveFamilySpec(spec, {});
    return makeFamily(spec, argument.seed);
  }
  // Files are looked at even without a w* (a layout text under gridworld rules, an MDP JSON file without one).
  spec.files = resolveFamilyPaths(spec.parameters.texts("paths"), {});
  EnvironmentFamily family = readFamilyFiles(spec, argument.seed, false);
  family.spec = spec;
  return family;
}

MdpDocument loadMdp(const MdpArgument& argument) {
  const EnvironmentFamily family = loadFamily(argument);
  const int index = argument.index;
  if (index < 0 || static_cast<std::size_t>(index) >= family.size())
    throwInvalid("--index {} is out of range: {} has {} members (0..{})", index, argument.name, family.size(),
                 family.size() - 1);
  const auto i = static_cast<std::size_t>(index);
  MdpDocument document{family.mdps[i], family.trueReward, argument.seed, family.name, index, std::nullopt};
  if (family.trueReward.size() == 0) document.trueReward.reset();
  if (family.spec.kind == "files") document.seed.reset();
  if (i < family.layouts.size() && family.layouts[i].width > 0) document.layout = family.layouts[i];
  return document;
}

}  // namespace hscot::cli
