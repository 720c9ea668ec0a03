#pragma once
// Families from files (docs/environments/your-own.md): the family kind "files". Its parameter `paths` lists MDP
// JSON files (docs/mdp-json.md), family files (env/FamilyPack.hpp) and layout texts (docs/layout-format.md), folders
// of them and glob patterns; relative paths are resolved against the folder of the config that names them (the
// working directory in Python).
//
// Order: the entries of `paths` in the order given; a folder's files (those ending in .json, .txt or .layout, not
// hidden, not in subfolders) and a glob's matches sorted by name, byte by byte. A file matched twice is an error.
// A .json file is an MDP JSON document (one member) or a family file (its members, in order); any other file is a
// layout text, built under the layout rules of the parameters layout_format, layout_rules, colors, gamma and slip
// (env/LayoutMdp.hpp).
// Every member must have the first member's feature dimension d and discount γ. w*: the spec's true_reward when set;
// otherwise every member must carry one (an MDP JSON "true_reward", a family file's, a layout rule's own) and all
// must agree (to 1e-9).

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilySpec.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hscot {

/// The files `paths` name, in member order (see above). Throws std::invalid_argument "paths[i] \"...\": ..." for a
/// missing file, an empty folder, a glob that matches nothing, or a file matched twice.
[[nodiscard]] std::vector<FamilyFile> resolveFamilyPaths(const std::vector<std::string>& paths,
                                                         const std::filesystem::path& folder);

/// The family of a "files" spec whose files are resolved (seed is only recorded). Throws std::invalid_argument naming
/// the file (and within it the JSON path, line or cell) at fault, or a file whose bytes changed since it was
/// resolved. Without requireTrueReward, members that carry no w* are accepted and leave family.trueReward empty
/// (for looking at files, not for teaching).
[[nodiscard]] EnvironmentFamily readFamilyFiles(const FamilySpec& spec, std::uint64_t seed,
                                                bool requireTrueReward = true);

/// The family kind "files": parameters paths, layout_format, layout_rules, colors, gamma, slip.
[[nodiscard]] FamilyKind filesFamilyKind();

}  // namespace hscot
