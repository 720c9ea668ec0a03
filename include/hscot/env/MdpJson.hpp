#pragma once
// The JSON MDP format (docs/mdp-json.md), so users can bring their own MDPs:
// {
//   "format": "hscot-mdp", "version": 1, "name": "...",
//   "num_states": S, "num_actions": A, "action_names": [...], "gamma": 0.99,
//   "feature_names": [...], "features": [[φ(0)], ..., [φ(S−1)]],
//   "transitions": [[[[s', p], ...] for each action] for each state],
//   "terminals": [t, ...], "start_distribution": [p_0, ..., p_{S−1}],
//   "labels": [[x, y, dir], ...]                                    (optional)
//   "true_reward": [...], "seed": 1337, "family": "gridworld", "index": 3, "layout": ["row", ...]   (optional)
// }
// Numbers are written in the shortest form that reads back to the same double, so export → import is exact.

#include "hscot/core/Types.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace hscot {

/// An MDP with the optional facts recorded beside it.
struct MdpDocument {
  Mdp mdp;
  std::optional<Vector> trueReward;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> family;
  std::optional<int> index;
  std::optional<GridLayout> layout;  ///< stored as ASCII rows
};

[[nodiscard]] nlohmann::ordered_json toJson(const MdpDocument& document);

/// Member i of a family as a document with everything the family knows of it: w*, the family's name and seed (not
/// for families read from files), the index and the layout (hscot env export; Python EnvironmentFamily.member_json).
[[nodiscard]] MdpDocument memberDocument(const EnvironmentFamily& family, std::size_t i);
/// Parses and validates; throws std::invalid_argument naming the JSON path of the problem (e.g. "transitions[3][1]").
[[nodiscard]] MdpDocument mdpDocumentFromJson(const nlohmann::json& json);

/// Writes the document atomically (a temporary file in the same folder, then a rename): a failure leaves no file.
/// A document the reader would reject (true reward of the wrong length, …) is an error and is not written.
void writeMdpDocument(const MdpDocument& document, const std::filesystem::path& path);
/// Parses (strictly: core/JsonInput.hpp) and validates an MDP file's text; errors are prefixed with `source`.
[[nodiscard]] MdpDocument mdpDocumentFromText(std::string_view text, std::string_view source);
/// Reads and validates a file; errors are prefixed with the file's path.
[[nodiscard]] MdpDocument readMdpDocument(const std::filesystem::path& path);

}  // namespace hscot
