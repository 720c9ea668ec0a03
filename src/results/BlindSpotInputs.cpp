// The blind spots of the cells a result file or a config names (include/hscot/results/BlindSpotInputs.hpp).

#include "hscot/results/BlindSpotInputs.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/results/CellInputs.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace hscot {

std::vector<BlindSpotAnalysis> analyzeBlindSpots(const BlindSpotRequest& request) {
  if (request.input.empty())
    throwInvalid("blind spots: name a result file (<cell>/seed_<S>.json) or a config (.toml)");
  const std::filesystem::path input(request.input);
  std::vector<CellConfig> cells;
  std::optional<nlohmann::json> result;
  if (input.extension() == ".json") {
    if (!request.cell.empty() || !request.seeds.empty())
      throwInvalid("blind spots: --cell and --seeds select cells of a config, not of a result file");
    result = parseJsonDocument(readTextFile(input), input.string());
  } else {
    cells = selectConfigCells(input, request.cell, request.seeds, "blind spots");
  }

  std::vector<BlindSpotAnalysis> analyses;
  if (result) {
    analyses.push_back(analyzeCellBlindSpots(rerunResultCell(*result, input.string(), request.threads, request.limits),
                                             {request.candidates, request.threads}));
  }
  for (CellConfig& config : cells) {  // every cell within the limits before the first runs
    config.base.threads = request.threads;
    config.base.limits = request.limits;
    requireAffordable(config);
  }
  for (const CellConfig& config : cells) {
    analyses.push_back(analyzeCellBlindSpots(runCell(config), {request.candidates, request.threads}));
  }
  return analyses;
}

}  // namespace hscot
