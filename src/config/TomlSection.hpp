#pragma once
// Strict reading of TOML config tables, shared by the config readers of src/config/ (private to the library).
// A Section is one table: every key must be known, every read checks the type and range, and every error names the
// source file and the dotted key.

#include "hscot/core/EnumNames.hpp"
#include "hscot/core/Error.hpp"

#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace hscot::config {

/// Parses TOML text; a syntax error becomes std::invalid_argument "source:line:column: invalid TOML: ...".
[[nodiscard]] inline toml::table parseToml(std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    throwInvalid("{}:{}:{}: invalid TOML: {}", source, where.line, where.column, error.description());
  }
}

class Section {
 public:
  Section(const toml::table* table, std::string name, std::string source, std::set<std::string> known)
      : table_(table), name_(std::move(name)), source_(std::move(source)) {
    if (table_ == nullptr) return;
    for (const auto& [key, value] : *table_) {
      const std::string k(key.str());
      if (!known.count(k)) {
        std::string list;
        for (const auto& knownKey : known) list += (list.empty() ? "" : ", ") + knownKey;
        throwInvalid("{}: unknown key '{}' (known: {})", source_, qualified(k), list);
      }
    }
  }

  [[nodiscard]] const toml::node* find(const std::string& key) const {
    return table_ == nullptr ? nullptr : table_->get(key);
  }
  [[nodiscard]] const toml::table* table(const std::string& key) const {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) fail(key, "expected a table");
    return node->as_table();
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throwInvalid("{}: {}: {}", source_, qualified(key), problem);
  }
  [[nodiscard]] std::string qualified(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }
  [[nodiscard]] const std::string& source() const { return source_; }

  void read(const std::string& key, std::int64_t& out, std::int64_t min, std::int64_t max) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<std::int64_t>();
    if (!value) fail(key, fmt::format("expected an integer, got {}", typeName(*node)));
    if (*value < min || *value > max) fail(key, fmt::format("{} is out of range [{}, {}]", *value, min, max));
    out = *value;
  }
  void read(const std::string& key, int& out, int min, int max) const {
    std::int64_t wide = out;
    read(key, wide, min, max);
    out = static_cast<int>(wide);
  }
  void read(const std::string& key, double& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value<double>();  // integers are accepted as numbers
    if (!value || node->is_boolean()) fail(key, fmt::format("expected a number, got {}", typeName(*node)));
    if (std::isnan(*value)) fail(key, "expected a number, got nan");
    out = *value;
  }
  void read(const std::string& key, bool& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<bool>();
    if (!value) fail(key, fmt::format("expected true or false, got {}", typeName(*node)));
    out = *value;
  }
  void read(const std::string& key, std::string& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<std::string>();
    if (!value) fail(key, fmt::format("expected a string, got {}", typeName(*node)));
    out = *value;
  }

  /// How errors name a TOML value's type: "a string", "an integer", "a floating-point number", "a boolean", ...
  static std::string typeName(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a floating-point number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

  /// A string naming one entry of an enum's name table (core/EnumNames.hpp); absent: `out` is kept.
  template <typename Enum, std::size_t N>
  void readChoice(const std::string& key, Enum& out, const std::array<EnumName<Enum>, N>& names) const {
    if (find(key) == nullptr) return;
    std::string text;
    read(key, text);
    const std::optional<Enum> value = valueNamed(names, text);
    if (!value) {
      std::string list;
      for (const EnumName<Enum>& entry : names) list += (list.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
      fail(key, fmt::format("unknown value \"{}\" (expected one of {})", text, list));
    }
    out = *value;
  }

 private:
  const toml::table* table_;
  std::string name_;
  std::string source_;
};

}  // namespace hscot::config
