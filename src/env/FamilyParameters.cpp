#include "hscot/env/FamilyParameters.hpp"

#include "hscot/core/Error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace {

std::string quoted(const std::string& text) { return nlohmann::json(text).dump(); }

}  // namespace

std::string_view parameterTypeName(const ParameterValue& value) {
  switch (value.index()) {
    case 0: return "an integer";
    case 1: return "a number";
    case 2: return "true or false";
    case 3: return "a string";
    default: return "an array of strings";
  }
}

std::string formatParameterValue(const ParameterValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) return quoted(v);
        else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          std::string out = "[";
          for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
          return out + "]";
        } else {
          return nlohmann::json(v).dump();  // shortest round-trip form of a number
        }
      },
      value);
}

FamilyParameters::FamilyParameters(const std::vector<ParameterSpec>& specs) : specs_(specs) {
  values_.reserve(specs_.size());
  for (const ParameterSpec& spec : specs_) values_.push_back(spec.defaultValue);
}

std::size_t FamilyParameters::indexOf(std::string_view key) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].key == key) return i;
  std::string known;
  for (const ParameterSpec& spec : specs_) known += (known.empty() ? "" : ", ") + spec.key;
  throwInvalid("{}: unknown parameter (known: {})", key, known.empty() ? "none" : known);
}

std::string parameterRange(const ParameterSpec& spec) {
  return fmt::format("[{}, {}{}", spec.min, spec.max, spec.maxExcluded ? ")" : "]");
}

std::string numberProblem(const ParameterSpec& spec, double value) {
  if (!std::isfinite(value)) return fmt::format("expected a finite number, got {}", value);
  if (value < spec.min || value > spec.max || (spec.maxExcluded && value == spec.max))
    return fmt::format("{} is out of range {}", value, parameterRange(spec));
  return {};
}

bool FamilyParameters::has(std::string_view key) const {
  return std::any_of(specs_.begin(), specs_.end(), [&](const ParameterSpec& spec) { return spec.key == key; });
}

const ParameterSpec& FamilyParameters::spec(std::string_view key) const { return specs_[indexOf(key)]; }

void FamilyParameters::set(std::string_view key, ParameterValue value) {
  const std::size_t i = indexOf(key);
  const ParameterSpec& spec = specs_[i];
  if (spec.defaultValue.index() == 1 && value.index() == 0)  // an integer where a number is expected
    value = static_cast<double>(std::get<std::int64_t>(value));
  if (value.index() != spec.defaultValue.index())
    throwInvalid("{}: expected {}, got {}", key, parameterTypeName(spec.defaultValue), parameterTypeName(value));
  if (value.index() <= 1) {
    const double v = value.index() == 0 ? static_cast<double>(std::get<std::int64_t>(value)) : std::get<double>(value);
    if (const std::string problem = numberProblem(spec, v); !problem.empty()) throwInvalid("{}: {}", key, problem);
  }
  if (value.index() == 3 && !spec.choices.empty()) {
    const std::string& text = std::get<std::string>(value);
    if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
      std::string list;
      for (const std::string& choice : spec.choices) list += (list.empty() ? "" : ", ") + quoted(choice);
      throwInvalid("{}: unknown value {} (expected one of {})", key, quoted(text), list);
    }
  }
  values_[i] = std::move(value);
}

int FamilyParameters::integer(std::string_view key) const {
  return static_cast<int>(std::get<std::int64_t>(values_[indexOf(key)]));
}
double FamilyParameters::number(std::string_view key) const { return std::get<double>(values_[indexOf(key)]); }
bool FamilyParameters::boolean(std::string_view key) const { return std::get<bool>(values_[indexOf(key)]); }
const std::string& FamilyParameters::text(std::string_view key) const {
  return std::get<std::string>(values_[indexOf(key)]);
}
const std::vector<std::string>& FamilyParameters::texts(std::string_view key) const {
  return std::get<std::vector<std::string>>(values_[indexOf(key)]);
}

nlohmann::ordered_json FamilyParameters::toJson() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < specs_.size(); ++i)
    std::visit([&](const auto& v) { out[specs_[i].key] = v; }, values_[i]);
  return out;
}

std::string FamilyParameters::summary() const {
  std::string out;
  for (std::size_t i = 0; i < specs_.size(); ++i)
    out += (i ? " " : "") + specs_[i].key + "=" + formatParameterValue(values_[i]);
  return out;
}

bool FamilyParameters::operator==(const FamilyParameters& other) const {
  if (values_ != other.values_ || specs_.size() != other.specs_.size()) return false;
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].key != other.specs_[i].key) return false;
  return true;
}

}  // namespace hscot
