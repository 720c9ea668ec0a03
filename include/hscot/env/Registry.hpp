#pragma once
// The registry of named environment configurations, used by the CLI and by experiment configs alike.

#include "hscot/env/EnvironmentFamily.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hscot {

/// The seed used when none is given: the paper's first seed.
inline constexpr std::uint64_t kDefaultSeed = 1337;

struct RegistryEntry {
  std::string name;         ///< e.g. "lavacrossing-s9n1"
  std::string description;  ///< one line
  std::function<EnvironmentFamily(std::uint64_t seed)> make;
};

/// Every named configuration, in the order `hscot env list` prints them.
[[nodiscard]] const std::vector<RegistryEntry>& environmentRegistry();

/// The family called `name`, generated from `seed`. Throws std::invalid_argument listing the known names.
[[nodiscard]] EnvironmentFamily makeEnvironmentFamily(const std::string& name, std::uint64_t seed = kDefaultSeed);

}  // namespace hscot
