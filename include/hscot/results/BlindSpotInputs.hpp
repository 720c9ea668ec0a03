#pragma once
// The cells whose blind spots `hscot analyze blind-spots RESULT_OR_CONFIG` and Python's `hscot.blind_spot_analysis`
// report: a result file's cell (its config rebuilt by results/ResultConfig.hpp, run again, and required to teach
// exactly the atoms the file records), or every selected cell of a config. Each is analysed by run/CellBlindSpots.hpp.

#include "hscot/config/CostLimits.hpp"
#include "hscot/run/CellBlindSpots.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct BlindSpotRequest {
  std::string input;                 ///< a result file (.json) or a config (.toml; a sweep: every cell)
  std::string cell;                  ///< configs: only this cell (empty: every cell)
  std::vector<std::uint64_t> seeds;  ///< configs: only these seeds (empty: the config's)
  bool candidates = true;            ///< also every modality's candidates in every training environment
  unsigned threads = 0;              ///< 0: every core; the result does not depend on it
  CostLimits limits;                 ///< what each cell's run may use (config/CostEstimate.hpp)
};

/// One analysis per selected cell, in the config's order. Throws std::invalid_argument naming the input.
[[nodiscard]] std::vector<BlindSpotAnalysis> analyzeBlindSpots(const BlindSpotRequest& request);

}  // namespace hscot
