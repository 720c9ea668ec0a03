#pragma once
// The registry of named environment configurations, used by the CLI, configs and the Python module alike. Each is a
// preset: a family kind (env/FamilyKind.hpp) with some of its parameters set; a config's [environment] table can
// name a preset (or a kind) and override any parameter of its kind.

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilyParameters.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hscot {

/// The seed used when none is given: the paper's first seed.
inline constexpr std::uint64_t kDefaultSeed = 1337;

struct RegistryEntry {
  std::string name{};         ///< e.g. "lavacrossing-s9n1"
  std::string description{};  ///< one line
  std::string kind{};         ///< the family kind
  std::vector<std::pair<std::string, ParameterValue>> preset{};  ///< the parameters it sets; the rest keep defaults

  /// The preset's resolved spec.
  [[nodiscard]] FamilySpec spec() const;
  /// The family generated from `seed`.
  [[nodiscard]] EnvironmentFamily make(std::uint64_t seed) const;
};

/// Every named configuration, in the order `hscot env list` prints them.
[[nodiscard]] const std::vector<RegistryEntry>& environmentRegistry();

/// The entry called `name`, or nullptr.
[[nodiscard]] const RegistryEntry* findRegistryEntry(std::string_view name);

/// The unresolved spec a family name stands for: a named configuration's preset, or a family kind at its defaults.
/// Throws std::invalid_argument listing the known names.
[[nodiscard]] FamilySpec namedFamilySpec(std::string_view name);

/// The family called `name`, generated from `seed`. Throws std::invalid_argument listing the known names.
[[nodiscard]] EnvironmentFamily makeEnvironmentFamily(const std::string& name, std::uint64_t seed = kDefaultSeed);

}  // namespace hscot
