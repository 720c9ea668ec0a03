#pragma once
// The four feedback modalities of the paper (§2.2).

#include <array>
#include <optional>
#include <string_view>

namespace hscot {

enum class Modality { Demonstration, Comparison, EStop, Correction };

inline constexpr std::array<Modality, 4> kAllModalities = {Modality::Demonstration, Modality::Comparison,
                                                           Modality::EStop, Modality::Correction};

/// "demonstration", "comparison", "estop", "correction" (the names configs use).
[[nodiscard]] constexpr std::string_view toString(Modality modality) {
  switch (modality) {
    case Modality::Demonstration: return "demonstration";
    case Modality::Comparison: return "comparison";
    case Modality::EStop: return "estop";
    case Modality::Correction: return "correction";
  }
  return "unknown";
}

/// The modality called `name`, or nothing.
[[nodiscard]] constexpr std::optional<Modality> modalityFromString(std::string_view name) {
  for (const Modality m : kAllModalities)
    if (toString(m) == name) return m;
  return std::nullopt;
}

}  // namespace hscot
