#include "hscot/core/OptionTable.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace hscot {
namespace {

/// How errors name the type of a given value (TOML's names: a config's value is one of these).
std::string_view givenTypeName(const OptionValue& value) {
  switch (value.index()) {
    case 0: return "no value";
    case 1: return "a boolean";
    case 2: return "an integer";
    default: return "a floating-point number";
  }
}

std::string boundText(double value) { return fmt::format("{:g}", value); }

bool below(double value, const std::optional<OptionBound>& min) {
  return min && (min->open ? !(value > min->value) : !(value >= min->value));
}

bool above(double value, const std::optional<OptionBound>& max) {
  return max && (max->open ? !(value < max->value) : !(value <= max->value));
}

/// An integer option's interval: its bounds, or the whole of int (where the value lives).
std::pair<std::int64_t, std::int64_t> integerRange(const OptionInfo& info) {
  return {info.min ? static_cast<std::int64_t>(info.min->value) : std::numeric_limits<int>::min(),
          info.max ? static_cast<std::int64_t>(info.max->value) : std::numeric_limits<int>::max()};
}

/// Text for a Markdown table cell: '|' escaped.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string rangeProblem(const std::string& value, const OptionInfo& info) {
  std::string problem = fmt::format("{} is not in {}", value, optionRange(info));
  if (!info.note.empty()) problem += fmt::format(" ({})", info.note);
  return problem;
}

}  // namespace

std::string_view optionExpectation(OptionType type) {
  switch (type) {
    case OptionType::Bool: return "true or false";
    case OptionType::Int: return "an integer";
    case OptionType::Double:
    case OptionType::OptionalDouble: break;
  }
  return "a number";
}

std::string optionRange(const OptionInfo& info) {
  if (info.type == OptionType::Bool) return {};
  if (info.type == OptionType::Int) {
    const auto [min, max] = integerRange(info);
    return fmt::format("[{}, {}]", min, max);
  }
  if (!info.min && !info.max) return {};
  const bool closedBelow = info.min && !info.min->open;
  const bool closedAbove = info.max && !info.max->open;
  return fmt::format("{}{}, {}{}", closedBelow ? "[" : "(", info.min ? boundText(info.min->value) : "-inf",
                     info.max ? boundText(info.max->value) : "inf", closedAbove ? "]" : ")");
}

std::string formatOptionValue(const OptionValue& value) {
  switch (value.index()) {
    case 0: return "unset";
    case 1: return std::get<bool>(value) ? "true" : "false";
    case 2: return fmt::format("{}", std::get<std::int64_t>(value));
    default: return fmt::format("{}", std::get<double>(value));
  }
}

CheckedOption checkOption(const OptionInfo& info, const OptionValue& given) {
  const auto mismatch = [&] {
    return CheckedOption{given, fmt::format("expected {}, got {}", optionExpectation(info.type), givenTypeName(given))};
  };
  switch (info.type) {
    case OptionType::Bool:
      if (!std::holds_alternative<bool>(given)) return mismatch();
      return {given, {}};
    case OptionType::Int: {
      if (!std::holds_alternative<std::int64_t>(given)) return mismatch();
      const std::int64_t value = std::get<std::int64_t>(given);
      const auto [min, max] = integerRange(info);
      if (value < min || value > max) return {given, fmt::format("{} is out of range [{}, {}]", value, min, max)};
      return {given, {}};
    }
    case OptionType::Double:
    case OptionType::OptionalDouble: break;
  }
  if (std::holds_alternative<std::monostate>(given) && info.type == OptionType::OptionalDouble) return {given, {}};
  double value = 0.0;
  if (const auto* integer = std::get_if<std::int64_t>(&given)) value = static_cast<double>(*integer);
  else if (const auto* number = std::get_if<double>(&given)) value = *number;
  else return mismatch();
  if (std::isnan(value)) return {given, "expected a number, got nan"};
  if (below(value, info.min) || above(value, info.max)) return {given, rangeProblem(formatOptionValue(value), info)};
  return {value, {}};
}

void echoOptions(std::span<const OptionState> options, nlohmann::ordered_json& table) {
  for (const OptionState& option : options) {
    if (option.info.echo == OptionEcho::WhenSet && option.value == option.defaultValue) continue;
    nlohmann::ordered_json& entry = table[std::string(option.info.name)];
    std::visit(
        [&](const auto& value) {
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::monostate>) entry = nullptr;
          else entry = value;
        },
        option.value);
  }
}

std::string optionsMarkdown(std::string_view section, std::span<const OptionState> options) {
  std::string out = "| key | default | range | read by | meaning |\n|---|---|---|---|---|\n";
  for (const OptionState& option : options) {
    std::string owners;
    for (const std::string_view owner : option.owners)
      owners += fmt::format("{}`{}`", owners.empty() ? "" : ", ", owner);
    const std::string range = optionRange(option.info);
    out += fmt::format("| `{}.{}` | {} | {} | {} | {} |\n", section, option.info.name,
                       std::holds_alternative<std::monostate>(option.defaultValue)
                           ? std::string("unset")
                           : fmt::format("`{}`", formatOptionValue(option.defaultValue)),
                       range.empty() ? "–" : range, owners, cell(option.info.doc));
  }
  return out;
}

std::string unknownKeywordMessage(std::string_view where, std::string_view name, std::span<const OptionState> options) {
  std::string known;
  for (const OptionState& option : options)
    if (option.info.keyword) known += fmt::format("{}{}", known.empty() ? "" : ", ", option.info.name);
  return fmt::format("{}: unknown keyword '{}' (known: {})", where, name, known);
}

}  // namespace hscot
