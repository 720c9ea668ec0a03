#include "hscot/teaching/TeachingSet.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>

namespace hscot {

std::vector<int> environmentsUsed(const TeachingSet& set) {
  std::vector<int> out;
  out.reserve(set.atoms.size());
  for (const ChosenAtom& a : set.atoms) out.push_back(a.environment);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

const Atom& atomOf(const CandidateAtoms& candidates, const ChosenAtom& chosen) {
  if (chosen.environment < 0 || static_cast<std::size_t>(chosen.environment) >= candidates.environments.size())
    throwInvalid("teaching set: environment {} is outside the {} training environments", chosen.environment,
                 candidates.environments.size());
  const auto& atoms = candidates.environments[static_cast<std::size_t>(chosen.environment)].atoms;
  if (chosen.atom < 0 || static_cast<std::size_t>(chosen.atom) >= atoms.size())
    throwInvalid("teaching set: atom {} of environment {} is outside its {} atoms", chosen.atom, chosen.environment,
                 atoms.size());
  return atoms[static_cast<std::size_t>(chosen.atom)];
}

Matrix teachingRows(const TeachingSet& set, const CandidateAtoms& candidates, int dimension) {
  std::size_t count = 0;
  for (const ChosenAtom& chosen : set.atoms) count += atomOf(candidates, chosen).rows.size();
  Matrix rows(static_cast<Eigen::Index>(count), dimension);
  Eigen::Index r = 0;
  for (const ChosenAtom& chosen : set.atoms) {
    for (const Vector& v : atomOf(candidates, chosen).rows) {
      if (v.size() != dimension)
        throwInvalid("teaching set: a row of atom {} of environment {} has {} entries, expected {}", chosen.atom,
                     chosen.environment, v.size(), dimension);
      rows.row(r++) = v.normalized().transpose();  // atoms never emit zero rows (feedback/Atom.hpp)
    }
  }
  return rows;
}

}  // namespace hscot
