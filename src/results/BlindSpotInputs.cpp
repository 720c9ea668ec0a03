// The blind spots of the cells a result file or a config names (include/hscot/results/BlindSpotInputs.hpp).

#include "hscot/results/BlindSpotInputs.hpp"

#include "hscot/config/SweepConfig.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/results/ResultConfig.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>

namespace hscot {
namespace {

/// The atoms of a method's runs as the result file lists them: per run, (family index, atom index) pairs.
std::vector<std::vector<std::pair<int, int>>> recordedAtoms(const nlohmann::json& method) {
  std::vector<std::vector<std::pair<int, int>>> runs;
  const auto add = [&](const nlohmann::json& run) {
    std::vector<std::pair<int, int>> atoms;
    for (const nlohmann::json& atom : run.at("atoms")) atoms.emplace_back(atom.at("environment"), atom.at("atom"));
    runs.push_back(std::move(atoms));
  };
  if (method.contains("trials"))
    for (const nlohmann::json& run : method.at("trials")) add(run);
  else
    add(method.at("result"));
  return runs;
}

/// The recomputed cell must teach what the file records: otherwise its blind spots are not the file's.
void requireSameTeaching(const CellResult& cell, const nlohmann::json& result, const std::string& source) {
  for (const MethodResult& method : cell.methods) {
    std::vector<std::vector<std::pair<int, int>>> recomputed;
    for (const MethodRun& run : method.runs) {
      std::vector<std::pair<int, int>> atoms;
      for (const ChosenAtom& a : run.teaching.atoms)
        atoms.emplace_back(cell.candidates.environments[static_cast<std::size_t>(a.environment)].familyIndex, a.atom);
      recomputed.push_back(std::move(atoms));
    }
    if (recomputed != recordedAtoms(result.at("methods").at(method.method)))
      throwInvalid("{}: recomputed, method {} teaches other atoms than the file records (another build of hscot?)",
                   source, method.method);
  }
}

}  // namespace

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
    cells.push_back(cellConfigFromResult(*result, input.string()));
  } else {
    const SweepConfig sweep = readSweepConfig(input);
    for (const CellConfig& cell : sweep.cells) {
      if (!request.cell.empty() && cellName(cell) != request.cell) continue;
      if (!request.seeds.empty() &&
          std::find(request.seeds.begin(), request.seeds.end(), cell.base.seed) == request.seeds.end())
        continue;
      cells.push_back(cell);
    }
    if (cells.empty()) {
      std::string names;
      for (const CellConfig& cell : sweep.cells)
        if (names.find(cellName(cell)) == std::string::npos) names += (names.empty() ? "" : ", ") + cellName(cell);
      throwInvalid("blind spots: {} has no cell {}{}(its cells: {})", input.string(),
                   request.cell.empty() ? "" : "\"" + request.cell + "\" ",
                   request.seeds.empty() ? "" : "with the given seeds ", names);
    }
  }

  std::vector<BlindSpotAnalysis> analyses;
  for (CellConfig& config : cells) {
    config.base.threads = request.threads;
    const CellResult cell = runCell(config);
    if (result) requireSameTeaching(cell, *result, input.string());
    analyses.push_back(analyzeCellBlindSpots(cell, {request.candidates, request.threads}));
  }
  return analyses;
}

}  // namespace hscot
