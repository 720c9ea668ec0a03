#pragma once
// Resolving a command-line MDP argument: a registry name (with --seed and --index) or a JSON MDP file.

#include "hscot/env/MdpJson.hpp"

#include <cstdint>
#include <string>

namespace hscot::cli {

/// True when `argument` names a JSON file rather than a registry entry (it ends in ".json" or contains a '/').
[[nodiscard]] bool looksLikeFile(const std::string& argument);

/// The MDP called `argument`: member `index` of the registry family generated from `seed`, or the JSON file.
/// Throws std::invalid_argument for an unknown name, a missing or invalid file, or an index out of range.
[[nodiscard]] MdpDocument loadMdp(const std::string& argument, std::uint64_t seed, int index);

}  // namespace hscot::cli
