#pragma once
// The family file format (docs/mdp-json.md, "Family files"): a whole family in one JSON file, written by
// `hscot env pack` and read wherever a family's paths are (env/FamilyFiles.hpp):
// {
//   "format": "hscot-family", "version": 1, "name": "...",
//   "true_reward": [...],                       (optional: w*, shared by every member)
//   "members": [ {an MDP JSON document}, ... ]   (docs/mdp-json.md; each may carry its own matching true_reward)
// }

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/MdpJson.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hscot {

struct FamilyPack {
  std::string name;
  std::optional<Vector> trueReward;
  std::vector<MdpDocument> members;
};

/// True when the JSON is a family file (its "format" is "hscot-family").
[[nodiscard]] bool isFamilyPackJson(const nlohmann::json& json);
[[nodiscard]] nlohmann::ordered_json toJson(const FamilyPack& pack);
/// Parses and validates; errors name the JSON path ("members[3]: transitions[2][0]: ...").
[[nodiscard]] FamilyPack familyPackFromJson(const nlohmann::json& json);
/// The pack of a family: its name, w*, and every member with its layout and provenance.
[[nodiscard]] FamilyPack packFamily(const EnvironmentFamily& family);
/// Writes atomically.
void writeFamilyPack(const FamilyPack& pack, const std::filesystem::path& path);

}  // namespace hscot
