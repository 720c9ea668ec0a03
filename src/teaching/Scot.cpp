#include "hscot/teaching/Scot.hpp"

#include "hscot/constraints/CanonicalKey.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <nlohmann/json.hpp>

#include <numeric>
#include <optional>
#include <unordered_map>

namespace hscot {

ScotResult teachScotInEnvironment(const CandidateAtoms& candidates, int environment, LpSolver& solver) {
  if (environment < 0 || static_cast<std::size_t>(environment) >= candidates.environments.size())
    throwInvalid("SCOT: environment {} is outside the {} training environments", environment,
                 candidates.environments.size());
  const auto& atoms = candidates.environments[static_cast<std::size_t>(environment)].atoms;
  ScotResult result;
  result.environment = environment;
  result.teaching.selectedEnvironments = {environment};

  // k's rows, unit length, with the atom each came from.
  std::vector<Vector> rows;
  std::vector<std::size_t> atomOfRow;
  for (std::size_t a = 0; a < atoms.size(); ++a) {
    for (const Vector& v : atoms[a].rows) {
      rows.push_back(v.normalized());
      atomOfRow.push_back(a);
    }
  }
  if (rows.empty()) return result;  // nothing to teach here
  const Eigen::Index d = rows.front().size();
  Matrix all(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t r = 0; r < rows.size(); ++r) all.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();

  // U^(k): distinct directions, then the non-redundant ones.
  const std::vector<std::size_t> distinct = deduplicateRows(all);
  Matrix distinctRows(static_cast<Eigen::Index>(distinct.size()), d);
  for (std::size_t i = 0; i < distinct.size(); ++i)
    distinctRows.row(static_cast<Eigen::Index>(i)) = all.row(static_cast<Eigen::Index>(distinct[i]));
  const RedundancyResult redundancy = removeRedundantRows(distinctRows, solver);
  result.ownUniverseComplete = redundancy.complete();
  result.ownUniverseSize = redundancy.kept.size();

  // Each atom covers the elements of U^(k) whose key one of its rows has.
  std::unordered_map<CanonicalKey, int, CanonicalKeyHash> elementOfKey;
  for (std::size_t e = 0; e < redundancy.kept.size(); ++e)
    elementOfKey.emplace(canonicalKey(distinctRows.row(static_cast<Eigen::Index>(redundancy.kept[e])).transpose()),
                         static_cast<int>(e));
  std::vector<std::vector<int>> sets(atoms.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (const auto it = elementOfKey.find(canonicalKey(rows[r])); it != elementOfKey.end())
      sets[atomOfRow[r]].push_back(it->second);

  std::vector<int> target(redundancy.kept.size());
  std::iota(target.begin(), target.end(), 0);
  result.cover = greedySetCover(sets, target, static_cast<int>(target.size()));
  for (const int a : result.cover.chosen) result.teaching.atoms.push_back({environment, a});
  result.teaching.uncoveredElements = result.cover.uncovered;
  result.teaching.complete = result.cover.complete();
  return result;
}

int largestUniverseEnvironment(const ConstraintUniverse& universe) {
  int best = 0;
  for (std::size_t k = 1; k < universe.environmentElements.size(); ++k)
    if (universe.environmentElements[k].size() > universe.environmentElements[static_cast<std::size_t>(best)].size())
      best = static_cast<int>(k);
  if (universe.environmentElements.empty()) throwInvalid("SCOT: the universe has no training environment");
  return best;
}

int randomTrainingEnvironment(const CandidateAtoms& candidates, Rng& rng) {
  std::vector<int> withAtoms;
  for (std::size_t k = 0; k < candidates.environments.size(); ++k)
    if (!candidates.environments[k].atoms.empty()) withAtoms.push_back(static_cast<int>(k));
  if (withAtoms.empty()) throwInvalid("SCOT: no training environment has a candidate atom");
  return withAtoms[static_cast<std::size_t>(rng.below(withAtoms.size()))];
}

namespace {

TeacherOutput scotIn(const TeacherInput& in, int environment) {
  const ScotResult result = teachScotInEnvironment(in.candidates, environment, in.solver);
  TeacherOutput out;
  out.teaching = result.teaching;
  out.facts["scot_environment"] = in.candidates.environments[static_cast<std::size_t>(environment)].familyIndex;
  out.facts["scot_universe_size"] = result.ownUniverseSize;
  return out;
}

/// The oracle: SCOT in every training environment with an atom, the lowest held-out regret kept.
TeacherOutput scotBest(const TeacherInput& in) {
  if (in.heldOutRegret == nullptr) throwInvalid("scot-best: needs the held-out regret oracle of the cell runner");
  std::optional<ScotResult> best;
  double bestRegret = 0.0;
  nlohmann::ordered_json regrets = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < in.candidates.environments.size(); ++k) {
    if (in.candidates.environments[k].atoms.empty()) continue;
    ScotResult result = teachScotInEnvironment(in.candidates, static_cast<int>(k), in.solver);
    const double regret = (*in.heldOutRegret)(result.teaching, in.solver);
    regrets[std::to_string(in.candidates.environments[k].familyIndex)] = regret;
    if (!best || regret < bestRegret || (regret == bestRegret && result.teaching.size() < best->teaching.size())) {
      bestRegret = regret;
      best = std::move(result);
    }
  }
  if (!best) throwInvalid("scot-best: no training environment has a candidate atom");
  TeacherOutput out;
  out.teaching = best->teaching;
  out.facts["scot_environment"] = in.candidates.environments[static_cast<std::size_t>(best->environment)].familyIndex;
  out.facts["scot_universe_size"] = best->ownUniverseSize;
  out.facts["oracle_heldout_regret"] = std::move(regrets);
  return out;
}

}  // namespace

TeacherEntry scotBestTeacher() {
  return {.name = "scot-best",
          .label = "Best single env. (oracle)",
          .description = "oracle: SCOT in every training environment, the one with the lowest held-out regret kept",
          .oracle = true,
          .universeLps = true,
          .teach = &scotBest};
}

TeacherEntry scotLargestTeacher() {
  return {.name = "scot-largest",
          .label = "SCOT (largest env.)",
          .description = "single-environment SCOT in the training environment with the largest U_k",
          .universeLps = true,
          .teach = [](const TeacherInput& in) { return scotIn(in, largestUniverseEnvironment(in.universe)); }};
}

TeacherEntry scotRandomTeacher() {
  return {.name = "scot-random",
          .label = "SCOT (random env.)",
          .description = "single-environment SCOT in a uniformly drawn training environment",
          .universeLps = true,
          .teach = [](const TeacherInput& in) {
            Rng rng = Rng(in.seed).child("scot-environment");
            return scotIn(in, randomTrainingEnvironment(in.candidates, rng));
          }};
}

}  // namespace hscot
