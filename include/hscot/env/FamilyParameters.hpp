#pragma once
// The named parameters of an environment family kind (docs/environments/your-own.md, docs/configs.md): what a
// config's [environment] table sets, `hscot env list` prints and a result file's "environment" record holds.
//
// A kind declares its parameters as ParameterSpecs (key, type and default, range or choices, one line of meaning).
// FamilyParameters holds one value per declared parameter, defaults filled in, in the declared order; set() checks
// the type and the range, so every stored value is valid on its own (relations between parameters are the kind's
// check).

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace hscot {

/// A parameter value; the alternative is the parameter's type: integer, number, boolean, text or list of texts.
using ParameterValue = std::variant<std::int64_t, double, bool, std::string, std::vector<std::string>>;

struct ParameterSpec {
  std::string key;              ///< e.g. "size"
  ParameterValue defaultValue;  ///< also fixes the type
  std::string meaning;          ///< one line, for `hscot env list --parameters` and the docs
  double min = -std::numeric_limits<double>::infinity();  ///< integers and numbers: inclusive range
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  ///< texts: the allowed values (empty: any)
  bool maxExcluded = false;          ///< the range is [min, max) (γ, slip), not [min, max]
};

/// "[0, 1)" or "[1, 100]": the range of a number or integer parameter as its errors and listings write it.
[[nodiscard]] std::string parameterRange(const ParameterSpec& spec);
/// "" when `value` is a number in the parameter's range, else the problem ("1 is out of range [0, 1)"). The one rule
/// for the value however it arrives: a config, a result's record, the CLI's options for layout texts, Python.
[[nodiscard]] std::string numberProblem(const ParameterSpec& spec, double value);

/// "an integer", "a number", "true or false", "a string", "an array of strings".
[[nodiscard]] std::string_view parameterTypeName(const ParameterValue& value);
/// The value as a config would spell it: 6, 0.3, true, "lavagap", ["a", "b"].
[[nodiscard]] std::string formatParameterValue(const ParameterValue& value);

class FamilyParameters {
 public:
  FamilyParameters() = default;
  /// Every parameter at its default.
  explicit FamilyParameters(const std::vector<ParameterSpec>& specs);

  /// Sets a parameter. Throws std::invalid_argument "<key>: <problem>" for an unknown key, a value of the wrong type
  /// (an integer is accepted as a number) or one out of range or not among the choices.
  void set(std::string_view key, ParameterValue value);
  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] const ParameterSpec& spec(std::string_view key) const;

  [[nodiscard]] int integer(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] const std::string& text(std::string_view key) const;
  [[nodiscard]] const std::vector<std::string>& texts(std::string_view key) const;

  [[nodiscard]] const std::vector<ParameterSpec>& specs() const { return specs_; }
  [[nodiscard]] const std::vector<ParameterValue>& values() const { return values_; }
  /// {"key": value, ...} in the declared order.
  [[nodiscard]] nlohmann::ordered_json toJson() const;
  /// "key=value key=value ..." in the declared order.
  [[nodiscard]] std::string summary() const;

  bool operator==(const FamilyParameters&) const;

 private:
  [[nodiscard]] std::size_t indexOf(std::string_view key) const;
  std::vector<ParameterSpec> specs_;
  std::vector<ParameterValue> values_;
};

}  // namespace hscot
