#pragma once
// Reading a section's declared options (core/OptionTable.hpp) from its TOML table (private to the library): the
// [teaching] and [learner] tables of a cell config.

#include "TomlSection.hpp"
#include "hscot/core/OptionTable.hpp"

#include <set>
#include <string>

namespace hscot::config {

/// The keys a section knows: `others` (e.g. "objective") and the options' names.
template <typename Options>
[[nodiscard]] std::set<std::string> optionKeys(const OptionList<Options>& options, std::set<std::string> others) {
  for (const DeclaredOption<Options>& option : options) others.insert(std::string(option.spec.name));
  return others;
}

/// The TOML value as an OptionValue: a boolean, an integer or a floating-point number; nullopt for any other type.
[[nodiscard]] inline std::optional<OptionValue> optionValueOf(const toml::node& node) {
  if (const auto value = node.value_exact<bool>()) return OptionValue(*value);
  if (const auto value = node.value_exact<std::int64_t>()) return OptionValue(*value);
  if (const auto value = node.value_exact<double>()) return OptionValue(*value);
  return std::nullopt;
}

/// Reads every option of `options` that `section` sets into `target` (the others keep their values), checked against
/// its spec. An error names the source and the key: "cell.toml: learner.penalty: 0.5 is not in [1, 1e+12] (...)".
template <typename Options>
void readOptions(const Section& section, const OptionList<Options>& options, Options& target) {
  for (const DeclaredOption<Options>& option : options) {
    const std::string key(option.spec.name);
    const toml::node* node = section.find(key);
    if (node == nullptr) continue;
    const std::optional<OptionValue> value = optionValueOf(*node);
    if (!value)
      section.fail(key, fmt::format("expected {}, got {}", optionExpectation(option.spec.info().type),
                                    Section::typeName(*node)));
    if (const std::string problem = assignOption(option.spec, *value, target); !problem.empty())
      section.fail(key, problem);
  }
}

}  // namespace hscot::config
