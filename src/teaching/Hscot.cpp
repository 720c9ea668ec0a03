#include "hscot/teaching/Hscot.hpp"

#include "hscot/core/Error.hpp"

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

HscotResult teachHscot(const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
  checkUniverseMatches(candidates, universe);
  const int n = static_cast<int>(universe.size());
  std::vector<int> everything(static_cast<std::size_t>(n));
  std::iota(everything.begin(), everything.end(), 0);

  HscotResult result;
  // Stage 1: environments.
  result.environmentCover = greedySetCover(universe.environmentElements, everything, n);
  result.teaching.selectedEnvironments = result.environmentCover.chosen;

  // Stage 2: atoms of the selected environments, in selection order.
  const std::vector<ChosenAtom> pool = atomsOfEnvironments(candidates, result.teaching.selectedEnvironments);
  std::vector<std::vector<int>> sets;
  sets.reserve(pool.size());
  for (const ChosenAtom& a : pool)
    sets.push_back(universe.atomElements[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)]);
  result.atomCover = greedySetCover(sets, everything, n);
  for (const int i : result.atomCover.chosen) result.teaching.atoms.push_back(pool[static_cast<std::size_t>(i)]);
  result.teaching.uncoveredElements = result.atomCover.uncovered;
  result.teaching.complete = result.atomCover.complete();
  return result;
}

}  // namespace hscot
