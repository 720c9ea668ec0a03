#pragma once
// Options declared once. A learner or a teacher declares each option it reads as one OptionSpec, in a table beside
// its registry entry (learning/LearnerRegistry.hpp, teaching/TeacherRegistry.hpp):
//   name      the key in its config section ([learner], [teaching]) and the Python keyword
//   field     where the value lives: a member of the options struct (LearnerOptions, TeacherOptions). Its type is the
//             option's: bool, int, double, or std::optional<double> (a number or unset; unset echoes as null)
//   default   the member's default initialiser: the one place it is written
//   min, max  the interval a value must lie in, each end open or closed (integers: closed)
//   note      said after a value out of range, e.g. "a majority of answers right"
//   doc       one line, for the docs' table and the Python docstring
//   echo      Always or WhenSet (the echo rule below)
//   keyword   also a keyword of the Python call (false: a cell's setting only, e.g. learner.uniform_epsilon)
// A section's options are the union of its owners' tables (collectOptions): an option that two owners declare must
// be the same spec. From that list the config reader reads and checks the keys (src/config/OptionSection.hpp),
// cellTablesJson echoes them, the Python bindings apply keywords, and optionsMarkdown renders the docs' table.
//
// The echo rule. The config echo is what result files record and config_hash hashes, so an option added later must
// not change the echo of a config that does not set it. An option declared WhenSet (every option added since the
// tables exist) is echoed only when its value differs from its default; the options that existed before are Always
// echoed, in the union's order (the order result files have always had).

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace hscot {

/// The alternatives of OptionSpec::Field, in this order.
enum class OptionType { Bool, Int, Double, OptionalDouble };

/// A value of an option, or one given for it by a config or a Python keyword. monostate: unset.
using OptionValue = std::variant<std::monostate, bool, std::int64_t, double>;

/// One end of an option's interval.
struct OptionBound {
  double value = 0.0;
  bool open = false;  ///< the end itself is outside the interval
  bool operator==(const OptionBound&) const = default;
};

/// The ends of an interval: .min = exclusive(0.0), .max = inclusive(1.0) is (0, 1].
[[nodiscard]] constexpr OptionBound exclusive(double value) { return {value, true}; }
[[nodiscard]] constexpr OptionBound inclusive(double value) { return {value, false}; }

enum class OptionEcho {
  Always,   ///< always in the echo (the options older than the tables)
  WhenSet,  ///< in the echo only when the value differs from the default (every option added since)
};

/// A spec without its field: what the checks, the echo and the docs read.
struct OptionInfo {
  std::string_view name{};
  OptionType type = OptionType::Double;
  std::string_view doc{};
  std::optional<OptionBound> min{};
  std::optional<OptionBound> max{};
  std::string_view note{};
  OptionEcho echo = OptionEcho::WhenSet;
  bool keyword = true;
};

template <typename Options>
struct OptionSpec {
  using Field = std::variant<bool Options::*, int Options::*, double Options::*, std::optional<double> Options::*>;

  std::string_view name{};
  Field field{};
  std::string_view doc{};
  std::optional<OptionBound> min{};
  std::optional<OptionBound> max{};
  std::string_view note{};
  OptionEcho echo = OptionEcho::WhenSet;
  bool keyword = true;

  bool operator==(const OptionSpec&) const = default;

  [[nodiscard]] OptionInfo info() const {
    return {name, static_cast<OptionType>(field.index()), doc, min, max, note, echo, keyword};
  }

  /// The value in `options` (an int as std::int64_t; an unset optional as monostate).
  [[nodiscard]] OptionValue get(const Options& options) const {
    return std::visit(
        [&](auto member) -> OptionValue {
          const auto& value = options.*member;
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, int>) return std::int64_t{value};
          else if constexpr (std::is_same_v<T, std::optional<double>>)
            return value ? OptionValue(*value) : OptionValue(std::monostate{});
          else return value;
        },
        field);
  }

  /// The default: the options struct's own.
  [[nodiscard]] OptionValue defaultValue() const { return get(Options{}); }

  /// Stores a value that checkOption accepted for this spec (of the field's type, or monostate for an optional).
  void set(Options& options, const OptionValue& value) const {
    std::visit(
        [&](auto member) {
          auto& target = options.*member;
          using T = std::decay_t<decltype(target)>;
          if constexpr (std::is_same_v<T, int>) target = static_cast<int>(std::get<std::int64_t>(value));
          else if constexpr (std::is_same_v<T, std::optional<double>>)
            target = std::holds_alternative<double>(value) ? std::optional<double>(std::get<double>(value))
                                                           : std::nullopt;
          else target = std::get<T>(value);
        },
        field);
  }
};

/// A spec checked against a value: the value to store (an integer given for a number becomes a double), or the
/// problem ("0.5 is not in [1, 1e+12] (...)", "expected an integer, got a floating-point number"), without the key.
struct CheckedOption {
  OptionValue value;
  std::string problem;  ///< empty: valid
};

/// Checks the type (an integer is a number; unset only for an optional; a NaN is no number) and the interval.
[[nodiscard]] CheckedOption checkOption(const OptionInfo& info, const OptionValue& given);

/// What a value of the type must be, as errors say it: "true or false", "an integer", "a number".
[[nodiscard]] std::string_view optionExpectation(OptionType type);

/// The interval as written in errors and docs: "[1, 1000000]", "(0, 1)", "[0, 0.5)"; empty when there is none.
[[nodiscard]] std::string optionRange(const OptionInfo& info);

/// A value as a config spells it: true, 3, 1e-06; "unset" for monostate.
[[nodiscard]] std::string formatOptionValue(const OptionValue& value);

/// An option of a section's list: its spec and the owners (learners or teachers) whose tables declare it.
template <typename Options>
struct DeclaredOption {
  OptionSpec<Options> spec;
  std::vector<std::string_view> owners;
};

template <typename Options>
using OptionList = std::vector<DeclaredOption<Options>>;

/// A learner's or a teacher's table, by the owner's name.
template <typename Options>
struct OptionOwner {
  std::string_view name;
  std::span<const OptionSpec<Options>> table;
};

/// The union of the owners' tables, in the order of first declaration (owners as given). Throws std::logic_error
/// when a table declares a name twice or two owners declare one name differently: a name is one spec everywhere.
template <typename Options>
[[nodiscard]] OptionList<Options> collectOptions(std::span<const OptionOwner<Options>> owners) {
  OptionList<Options> list;
  for (const OptionOwner<Options>& owner : owners) {
    for (const OptionSpec<Options>& spec : owner.table) {
      auto found = list.begin();
      while (found != list.end() && found->spec.name != spec.name) ++found;
      if (found == list.end()) {
        list.push_back({spec, {owner.name}});
        continue;
      }
      if (!(found->spec == spec))
        throw std::logic_error("option \"" + std::string(spec.name) + "\" of " + std::string(owner.name) +
                               " differs from that of " + std::string(found->owners.front()));
      if (found->owners.back() == owner.name)
        throw std::logic_error(std::string(owner.name) + " declares option \"" + std::string(spec.name) + "\" twice");
      found->owners.push_back(owner.name);
    }
  }
  return list;
}

/// The option called `name`, or nullptr.
template <typename Options>
[[nodiscard]] const DeclaredOption<Options>* findOption(const OptionList<Options>& list, std::string_view name) {
  for (const DeclaredOption<Options>& option : list)
    if (option.spec.name == name) return &option;
  return nullptr;
}

/// Checks `given` for the option and stores it in `target`. Returns the problem ("" when stored).
template <typename Options>
[[nodiscard]] std::string assignOption(const OptionSpec<Options>& spec, const OptionValue& given, Options& target) {
  CheckedOption checked = checkOption(spec.info(), given);
  if (checked.problem.empty()) spec.set(target, checked.value);
  return std::move(checked.problem);
}

/// An option of a list with its value in one options struct: what the echo and the docs render.
struct OptionState {
  OptionInfo info;
  OptionValue value;
  OptionValue defaultValue;
  std::span<const std::string_view> owners;
};

/// The list's options with their values in `options` (they refer to `list`, which must outlive them).
template <typename Options>
[[nodiscard]] std::vector<OptionState> optionStates(const OptionList<Options>& list, const Options& options) {
  std::vector<OptionState> states;
  states.reserve(list.size());
  for (const DeclaredOption<Options>& option : list)
    states.push_back({option.spec.info(), option.spec.get(options), option.spec.defaultValue(), option.owners});
  return states;
}

/// Adds the options to a section's echo `table`, by the echo rule (above): null for an unset optional.
void echoOptions(std::span<const OptionState> options, nlohmann::ordered_json& table);

/// The docs' Markdown table of a section's options (their values ignored: each row shows the default):
///   | key | default | range | read by | meaning |   with the key as `section.name`.
[[nodiscard]] std::string optionsMarkdown(std::string_view section, std::span<const OptionState> options);

/// "<where>: unknown keyword '<name>' (known: a, b, ...)", listing the options that are keywords.
[[nodiscard]] std::string unknownKeywordMessage(std::string_view where, std::string_view name,
                                                std::span<const OptionState> options);

}  // namespace hscot
