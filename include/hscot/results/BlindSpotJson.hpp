#pragma once
// The files of `hscot analyze blind-spots` (docs/analysis.md "Blind spots"): blind-spots.json holds, per cell and
// seed, every analysed set with its lineality basis, its extreme consistent rewards and their held-out regrets;
// blind-spots.csv one line per set.

#include "hscot/run/CellBlindSpots.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hscot {

/// One set's blind spots: rows, complete, cone_dimension, lineality_dimension, lineality_basis, only_zero,
/// constant_shift_invisible, true_reward_consistent, pinned, extremes [{weights, direction, angle_degrees, capped}],
/// largest (index or null).
[[nodiscard]] nlohmann::ordered_json blindSpotsJson(const BlindSpots& spots);
[[nodiscard]] nlohmann::ordered_json toJson(const BlindSpotAnalysis& analysis);
/// One line per row: set,modality,environment,method,rows,cone_dimension,blind_directions,pinned,
/// constant_shift_invisible,largest_ambiguity_degrees,largest_regret,worst_regret.
[[nodiscard]] std::string toCsv(const std::vector<BlindSpotAnalysis>& analyses);

}  // namespace hscot
