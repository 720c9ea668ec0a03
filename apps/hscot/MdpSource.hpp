#pragma once
// Resolving a command-line MDP argument: a registry name (with --seed and --index) or a JSON MDP file.

#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace hscot::cli {

/// The positional NAME with --seed and --index, as every MDP-taking subcommand spells them.
struct MdpArgument {
  std::string name;
  std::uint64_t seed = kDefaultSeed;
  int index = 0;
};

/// Registers NAME, --seed and --index on `command`, writing into `argument`.
void addMdpArgument(CLI::App& command, MdpArgument& argument, const char* what);

/// True when `argument` names a JSON file rather than a registry entry (it ends in ".json" or contains a '/').
[[nodiscard]] bool looksLikeFile(const std::string& argument);

/// The MDP named by `argument`: member `index` of the registry family generated from `seed`, or the JSON file.
/// Throws std::invalid_argument for an unknown name, a missing or invalid file, or an index out of range.
[[nodiscard]] MdpDocument loadMdp(const MdpArgument& argument);

}  // namespace hscot::cli
