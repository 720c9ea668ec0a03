#include "hscot/teaching/Hscot.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <numeric>

namespace hscot {

void checkUniverseMatches(const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
  if (universe.environmentElements.size() != candidates.environments.size() ||
      universe.atomElements.size() != candidates.environments.size())
    throwInvalid("teaching: the universe has {} environments, the candidates {}", universe.environmentElements.size(),
                 candidates.environments.size());
  for (std::size_t k = 0; k < candidates.environments.size(); ++k)
    if (universe.atomElements[k].size() != candidates.environments[k].atoms.size())
      throwInvalid("teaching: environment {} has {} atoms in the universe and {} candidates", k,
                   universe.atomElements[k].size(), candidates.environments[k].atoms.size());
}

std::vector<ChosenAtom> atomsOfEnvironments(const CandidateAtoms& candidates, const std::vector<int>& environments) {
  std::vector<ChosenAtom> out;
  for (const int k : environments) {
    if (k < 0 || static_cast<std::size_t>(k) >= candidates.environments.size())
      throwInvalid("teaching: environment {} is outside the {} training environments", k,
                   candidates.environments.size());
    const std::size_t n = candidates.environments[static_cast<std::size_t>(k)].atoms.size();
    for (std::size_t a = 0; a < n; ++a) out.push_back({k, static_cast<int>(a)});
  }
  return out;
}

namespace {

std::vector<int> allElements(const ConstraintUniverse& universe) {
  std::vector<int> everything(universe.size());
  std::iota(everything.begin(), everything.end(), 0);
  return everything;
}

}  // namespace

AtomCover coverByAtomsOf(const CandidateAtoms& candidates, const ConstraintUniverse& universe,
                         const std::vector<int>& environments) {
  checkUniverseMatches(candidates, universe);
  const std::vector<ChosenAtom> pool = atomsOfEnvironments(candidates, environments);
  std::vector<std::vector<int>> sets;
  sets.reserve(pool.size());
  for (const ChosenAtom& a : pool)
    sets.push_back(universe.atomElements[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)]);
  AtomCover out;
  out.cover = greedySetCover(sets, allElements(universe), static_cast<int>(universe.size()));
  out.teaching.selectedEnvironments = environments;
  for (const int i : out.cover.chosen) out.teaching.atoms.push_back(pool[static_cast<std::size_t>(i)]);
  out.teaching.uncoveredElements = out.cover.uncovered;
  out.teaching.complete = out.cover.complete();
  return out;
}

HscotResult teachHscot(const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
  checkUniverseMatches(candidates, universe);
  HscotResult result;
  // Stage 1: environments.
  result.environmentCover =
      greedySetCover(universe.environmentElements, allElements(universe), static_cast<int>(universe.size()));
  // Stage 2: atoms of the selected environments, in selection order.
  AtomCover stage2 = coverByAtomsOf(candidates, universe, result.environmentCover.chosen);
  result.teaching = std::move(stage2.teaching);
  result.atomCover = std::move(stage2.cover);
  return result;
}

TeacherEntry hscotTeacher() {
  return {.name = "hscot",
          .label = "HSCOT",
          .description = "HSCOT, exact coverage: greedy environment cover, then atom cover (the paper's)",
          .teach = [](const TeacherInput& in) {
            TeacherOutput out;
            out.teaching = teachHscot(in.candidates, in.universe).teaching;
            return out;
          }};
}

}  // namespace hscot
