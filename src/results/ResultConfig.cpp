// A result file's config echo, back to the config it records (include/hscot/results/ResultConfig.hpp).

#include "hscot/results/ResultConfig.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/results/CellResultJson.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sstream>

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

}  // namespace

CellConfig cellConfigFromResult(const nlohmann::json& result, std::string_view source,
                                const std::filesystem::path& folder) {
  std::ostringstream toml;
  try {
    if (!result.is_object() || result.value("job", "") != "run") throwInvalid("not a result file of hscot run");
    const EchoJson& echo = result.at("config");
    const EchoJson& family = echo.at("environment");
    if (family.at("kind") == "mdps")
      throwInvalid("the family was built in memory (Python) and the result file does not hold its members, so the "
                   "cell cannot be made again from this file; save the family (EnvironmentFamily.save) and run it from "
                   "that file to analyse it later");
    toml << "[cell]\nname = " << tomlValue(result.at("cell"), "cell") << "\n";
    toml << "[environment]\nfamily = " << tomlValue(family.at("kind"), "environment.kind")
         << "\nname = " << tomlValue(family.at("name"), "environment.name")
         << "\nseed = " << tomlValue(result.at("seed"), "seed") << "\n";
    for (const auto& [key, value] : family.at("parameters").items())
      toml << key << " = " << tomlValue(value, "environment.parameters." + key) << "\n";
    if (!family.at("true_reward").is_null())
      toml << "true_reward = " << tomlValue(family.at("true_reward"), "environment.true_reward") << "\n";
    for (const auto& [key, value] : echo.at("settings").at("environment").items())
      toml << key << " = " << tomlValue(value, "settings.environment." + key) << "\n";
    writeTable(toml, "feedback", echo.at("settings").at("feedback"));
    for (const char* table : {"teaching", "learner", "evaluation", "constraints"})
      if (echo.contains(table)) writeTable(toml, table, echo.at(table));
  } catch (const nlohmann::json::exception& e) {
    throwInvalid("{}: not a complete result file ({})", source, e.what());
  } catch (const std::invalid_argument& e) {
    throwInvalid("{}: {}", source, e.what());
  }
  CellConfig config;
  try {
    config = parseCellConfig(toml.str(), fmt::format("{} (its config)", source), folder);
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
