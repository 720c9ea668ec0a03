// The cells a command names (include/hscot/results/CellInputs.hpp).

#include "hscot/results/CellInputs.hpp"

#include "hscot/config/SweepConfig.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/results/ResultConfig.hpp"

#include <algorithm>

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

std::vector<CellConfig> selectConfigCells(const std::filesystem::path& config, const std::string& cell,
                                          const std::vector<std::uint64_t>& seeds, std::string_view what) {
  const SweepConfig sweep = readSweepConfig(config);
  std::vector<CellConfig> cells;
  for (const CellConfig& c : sweep.cells) {
    if (!cell.empty() && cellName(c) != cell) continue;
    if (!seeds.empty() && std::find(seeds.begin(), seeds.end(), c.base.seed) == seeds.end()) continue;
    cells.push_back(c);
  }
  if (cells.empty()) {
    std::string names;
    for (const CellConfig& c : sweep.cells)
      if (names.find(cellName(c)) == std::string::npos) names += (names.empty() ? "" : ", ") + cellName(c);
    throwInvalid("{}: {} has no cell {}{}(its cells: {})", what, config.string(),
                 cell.empty() ? "" : "\"" + cell + "\" ", seeds.empty() ? "" : "with the given seeds ", names);
  }
  return cells;
}

CellResult rerunResultCell(const nlohmann::json& result, const std::string& source, unsigned threads,
                           const CostLimits& limits) {
  CellConfig config = cellConfigFromResult(result, source);
  config.base.threads = threads;
  config.base.limits = limits;
  CellResult cell = runCell(config);
  requireSameTeaching(cell, result, source);
  return cell;
}

}  // namespace hscot
