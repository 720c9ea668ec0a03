// A result file's config echo, back to the config it records (include/hscot/results/ResultConfig.hpp).

#include "hscot/results/ResultConfig.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/MemoryFamily.hpp"
#include "hscot/results/CellResultJson.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <memory>
#include <sstream>
#include <vector>

namespace hscot {
namespace {

using EchoJson = nlohmann::json;

/// A JSON scalar or array as a TOML value. Strings: JSON's escapes are TOML's; numbers keep their shortest form.
std::string tomlValue(const EchoJson& value, const std::string& key) {
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + tomlValue(value[i], key);
    return out + "]";
  }
  if (value.is_string() || value.is_boolean() || value.is_number_integer() || value.is_number_unsigned())
    return value.dump();
  if (value.is_number_float()) {
    const std::string text = fmt::format("{}", value.get<double>());
    return text.find_first_of(".e") == std::string::npos ? text + ".0" : text;  // a TOML float (JSON has no inf)
  }
  throwInvalid("{}: cannot be written as TOML", key);
}

/// `table`'s scalars as "key = value" lines under [name], then its sub-tables as [name.sub]; null values are absent
/// keys (the reader's defaults, e.g. a rational teacher's β).
void writeTable(std::ostringstream& toml, const std::string& name, const EchoJson& table) {
  toml << "[" << name << "]\n";
  for (const auto& [key, value] : table.items())
    if (!value.is_object() && !value.is_null()) toml << key << " = " << tomlValue(value, name + "." + key) << "\n";
  for (const auto& [key, value] : table.items())
    if (value.is_object()) writeTable(toml, name + "." + key, value);
}

/// A family made again from the members a record holds (env/FamilyKind.hpp familyMembersJson writes each as MDP
/// JSON, with its layout when it has one), under the true reward `w`.
EnvironmentFamily familyOfMembers(const EchoJson& record, const std::vector<double>& w) {
  std::vector<Mdp> mdps;
  std::vector<GridLayout> layouts;
  const EchoJson& members = record.at("members");
  for (std::size_t i = 0; i < members.size(); ++i) {
    MdpDocument member = mdpDocumentFromJson(members[i]);
    layouts.push_back(member.layout.value_or(GridLayout{}));
    mdps.push_back(std::move(member.mdp));
  }
  EnvironmentFamily family = familyFromMdps(mdps, Eigen::Map<const Vector>(w.data(), static_cast<Eigen::Index>(w.size())),
                                            record.at("name").get<std::string>());
  if (std::any_of(layouts.begin(), layouts.end(), [](const GridLayout& l) { return l.width > 0; }))
    family.layouts = std::move(layouts);
  // The members are recorded with the features they were run with; the record says which kind those are.
  if (record.contains("features")) family.spec.features = featureKindFromName(record.at("features").get<std::string>());
  return family;
}

/// A family read from files, made again from the members its result records (results/CellResultJson.cpp), not from
/// the files: the result is read from any working directory, after its config's folder moved or its files are gone.
/// The spec is the record's (parameters, w* override, the files' sources and digests), so the config hash is the
/// one the files gave; the members' digest tells a member edited in the result.
EnvironmentFamily filesFamilyOf(const EchoJson& record, const EchoJson& result) {
  if (contentDigest(record.at("members").dump()) != record.at("members_digest").get<std::string>())
    throwInvalid("config.environment.members: its digest is not members_digest (the members were edited)");
  EnvironmentFamily family = familyOfMembers(record, result.at("true_reward").get<std::vector<double>>());
  FamilySpec spec = defaultFamilySpec(familyKind("files"), record.at("name").get<std::string>());
  for (const auto& [key, value] : record.at("parameters").items()) {
    if (value.is_array()) spec.parameters.set(key, value.get<std::vector<std::string>>());
    else if (value.is_string()) spec.parameters.set(key, value.get<std::string>());
    else if (value.is_boolean()) spec.parameters.set(key, value.get<bool>());
    else if (value.is_number_integer()) spec.parameters.set(key, value.get<std::int64_t>());
    else spec.parameters.set(key, value.get<double>());
  }
  if (const EchoJson& w = record.at("true_reward"); !w.is_null()) {
    const std::vector<double> entries = w.get<std::vector<double>>();
    spec.trueReward = Eigen::Map<const Vector>(entries.data(), static_cast<Eigen::Index>(entries.size()));
  }
  for (const EchoJson& file : record.at("files"))
    spec.files.push_back({file.at("source").get<std::string>(), {}, file.at("digest").get<std::string>()});
  spec.features = family.spec.features;
  spec.dimension = static_cast<int>(family.mdps.front().featureDim());
  family.spec = std::move(spec);
  return family;
}

}  // namespace

CellConfig cellConfigFromResult(const nlohmann::json& result, std::string_view source,
                                const std::filesystem::path& folder) {
  std::ostringstream toml;
  std::shared_ptr<const EnvironmentFamily> given;
  try {
    if (!result.is_object() || result.value("job", "") != "run") throwInvalid("not a result file of hscot run");
    const EchoJson& echo = result.at("config");
    const EchoJson& family = echo.at("environment");
    toml << "[cell]\nname = " << tomlValue(result.at("cell"), "cell") << "\n";
    if (family.at("kind") == "mdps" || family.contains("members")) {  // the members are in the record: given
      given = std::make_shared<const EnvironmentFamily>(
          family.at("kind") == "mdps" ? familyOfMembers(family, family.at("true_reward").get<std::vector<double>>())
                                      : filesFamilyOf(family, result));
      toml << "[environment]\nseed = " << tomlValue(result.at("seed"), "seed") << "\n";
    } else {
      toml << "[environment]\nfamily = " << tomlValue(family.at("kind"), "environment.kind")
           << "\nname = " << tomlValue(family.at("name"), "environment.name")
           << "\nseed = " << tomlValue(result.at("seed"), "seed") << "\n";
      for (const auto& [key, value] : family.at("parameters").items())
        toml << key << " = " << tomlValue(value, "environment.parameters." + key) << "\n";
      if (family.contains("features"))
        toml << "features = " << tomlValue(family.at("features"), "environment.features") << "\n";
      if (!family.at("true_reward").is_null())
        toml << "true_reward = " << tomlValue(family.at("true_reward"), "environment.true_reward") << "\n";
    }
    for (const auto& [key, value] : echo.at("settings").at("environment").items())
      toml << key << " = " << tomlValue(value, "settings.environment." + key) << "\n";
    writeTable(toml, "feedback", echo.at("settings").at("feedback"));
    for (const char* table : {"teaching", "learner", "evaluation", "constraints", "study"})
      if (echo.contains(table)) writeTable(toml, table, echo.at(table));
  } catch (const nlohmann::json::exception& e) {
    throwInvalid("{}: not a complete result file ({})", source, e.what());
  } catch (const std::invalid_argument& e) {
    throwInvalid("{}: {}", source, e.what());
  }
  CellConfig config;
  try {
    config = parseCellConfig(toml.str(), fmt::format("{} (its config)", source), folder);
    config.base.given = std::move(given);
  } catch (const std::invalid_argument& e) {
    throwInvalid("{}", e.what());
  }
  const std::string recorded = result.value("config_hash", "");
  if (cellConfigHash(config) != recorded)
    throwInvalid("{}: its config_hash {} is not the hash of its config ({}): written by another version of hscot "
                 "({}) or edited", source, recorded, cellConfigHash(config), result.value("version", "?"));
  return config;
}

}  // namespace hscot
