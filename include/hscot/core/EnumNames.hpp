#pragma once
// One name table per enum, read by both the config readers and the result writers, so that a value is spelled the
// same way in both directions:
//   inline constexpr std::array kEStopHaltNames{EnumName{EStopHalt::Stay, "stay"}, ...};
//   nameOf(kEStopHaltNames, EStopHalt::Stay) == "stay";  valueNamed(kEStopHaltNames, "stay") == EStopHalt::Stay.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hscot {

template <typename Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

template <typename Enum, std::size_t N>
[[nodiscard]] constexpr std::string_view nameOf(const std::array<EnumName<Enum>, N>& table, Enum value) {
  for (const EnumName<Enum>& entry : table)
    if (entry.value == value) return entry.name;
  return "unknown";
}

template <typename Enum, std::size_t N>
[[nodiscard]] constexpr std::optional<Enum> valueNamed(const std::array<EnumName<Enum>, N>& table,
                                                       std::string_view name) {
  for (const EnumName<Enum>& entry : table)
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

/// "a, b, c": the names, for error messages.
template <typename Enum, std::size_t N>
[[nodiscard]] std::string namesOf(const std::array<EnumName<Enum>, N>& table) {
  std::string out;
  for (const EnumName<Enum>& entry : table) out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

}  // namespace hscot
