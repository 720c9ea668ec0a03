#pragma once
// Resolving a command-line environment argument: a named configuration or family kind (with --seed, --index and
// --set KEY=VALUE for its parameters), an MDP JSON file, a family file, a layout text (--format, --rules, --colors,
// --gamma, --slip say how to read it), or a folder or glob pattern of such files (a family read from files).

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/Registry.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot::cli {

/// The positional NAME and the options every environment-taking subcommand spells the same way.
struct MdpArgument {
  std::string name;
  std::uint64_t seed = kDefaultSeed;
  int index = 0;
  std::vector<std::string> set;        ///< KEY=VALUE parameters of a named family's kind
  std::string format = "auto";         ///< auto | json | ascii | minigrid
  std::string rules = "auto";          ///< layout texts: auto | gridworld | lavaworld | minigrid-lava
  int colors = 4;                      ///< layout texts under gridworld rules: d
  double gamma = 0.99;                 ///< layout texts: γ
  double slip = 0.0;                   ///< layout texts: perpendicular-move probability
  std::string trueReward;              ///< "w1,w2,...": replaces w*
  std::string features = "family";     ///< family | state (environment.features)
  std::vector<std::string> featureNames;  ///< layout texts: d feature names (empty: the rules')
};

/// Registers NAME and the options on `command`, writing into `argument`.
void addMdpArgument(CLI::App& command, MdpArgument& argument, const char* what);

/// True when `argument` names files (an existing path, a name with a '/', a .json/.txt/.layout name or a glob)
/// rather than a named configuration or family kind (which win when both exist).
[[nodiscard]] bool looksLikeFile(const std::string& argument);

/// The family the argument names (a single MDP JSON file or layout text is a family of one). Throws
/// std::invalid_argument for an unknown name, a bad parameter, or a missing or invalid file.
[[nodiscard]] EnvironmentFamily loadFamily(const MdpArgument& argument);

/// Member --index of loadFamily(argument), with w*, provenance and layout. Throws std::invalid_argument for an index
/// out of range.
[[nodiscard]] MdpDocument loadMdp(const MdpArgument& argument);

/// solve(), with its std::invalid_argument prefixed by the argument's name ("room.json: its values overflow ...").
template <typename Solve>
[[nodiscard]] auto solvedOrNamed(const std::string& name, Solve&& solve) {
  try {
    return solve();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(name + ": " + error.what());
  }
}

}  // namespace hscot::cli
