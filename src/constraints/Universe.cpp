#include "hscot/constraints/Universe.hpp"

#include "hscot/constraints/CanonicalKey.hpp"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace hscot {
namespace {

// The rows of `set` with the given indices, as a matrix.
Matrix rowsAt(const ConstraintSet& set, const std::vector<std::size_t>& indices) {
  Matrix out(static_cast<Eigen::Index>(indices.size()), set.dimension());
  for (std::size_t i = 0; i < indices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = set.row(indices[i]).transpose();
  return out;
}

void sortUnique(std::vector<int>& values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

}  // namespace

Matrix ConstraintUniverse::elementRows() const { return rowsAt(rows, elements); }

ConstraintUniverse buildConstraintUniverse(const CandidateAtoms& candidates, int dimension, LpSolver& solver,
                                           KeySign sign) {
  ConstraintUniverse universe(dimension);

  // 1. Every row, with provenance.
  for (std::size_t k = 0; k < candidates.environments.size(); ++k) {
    const EnvironmentCandidates& environment = candidates.environments[k];
    for (std::size_t i = 0; i < environment.atoms.size(); ++i) {
      const Atom& atom = environment.atoms[i];
      UniverseCounts& counts = universe.perModality[atom.modality()];
      for (std::size_t j = 0; j < atom.rows.size(); ++j) {
        ++counts.rawRows;
        if (!universe.rows.add(atom.rows[j], {static_cast<int>(k), atom.modality(), static_cast<int>(i),
                                              static_cast<int>(j)}))
          ++counts.zeroRows;
      }
    }
  }

  // 2–3. Distinct directions, then the non-redundant ones: the elements of U.
  const std::vector<std::size_t> distinct = deduplicate(universe.rows, sign);
  universe.redundancy = removeRedundantRows(rowsAt(universe.rows, distinct), solver);
  for (const std::size_t kept : universe.redundancy.kept) universe.elements.push_back(distinct[kept]);
  for (const std::size_t failed : universe.redundancy.keptBecauseLpFailed) {
    const auto position = std::find(universe.redundancy.kept.begin(), universe.redundancy.kept.end(), failed);
    universe.keptBecauseLpFailed.push_back(static_cast<std::size_t>(position - universe.redundancy.kept.begin()));
  }

  // 4. Which element each row produces: exact canonical-key match.
  std::unordered_map<CanonicalKey, int, CanonicalKeyHash> elementOfKey;
  for (std::size_t e = 0; e < universe.elements.size(); ++e)
    elementOfKey.emplace(canonicalKey(universe.rows.row(universe.elements[e]), sign), static_cast<int>(e));
  universe.elementOfRow.assign(universe.rows.size(), -1);
  for (std::size_t r = 0; r < universe.rows.size(); ++r)
    if (const auto it = elementOfKey.find(canonicalKey(universe.rows.row(r), sign)); it != elementOfKey.end())
      universe.elementOfRow[r] = it->second;

  universe.environmentElements.assign(candidates.environments.size(), {});
  universe.atomElements.resize(candidates.environments.size());
  for (std::size_t k = 0; k < candidates.environments.size(); ++k)
    universe.atomElements[k].assign(candidates.environments[k].atoms.size(), {});
  PerModality<std::vector<std::size_t>> rowsOfModality;
  PerModality<std::unordered_set<int>> elementsOfModality;
  for (std::size_t r = 0; r < universe.rows.size(); ++r) {
    const RowProvenance& p = universe.rows.provenance()[r];
    rowsOfModality[p.modality].push_back(r);
    const int element = universe.elementOfRow[r];
    if (element < 0) continue;
    const auto k = static_cast<std::size_t>(p.environment);
    universe.atomElements[k][static_cast<std::size_t>(p.atom)].push_back(element);
    universe.environmentElements[k].push_back(element);
    elementsOfModality[p.modality].insert(element);
  }
  for (auto& environment : universe.atomElements)
    for (auto& atom : environment) sortUnique(atom);
  for (auto& environment : universe.environmentElements) sortUnique(environment);

  // Per-modality counts: distinct and non-redundant among that modality's own rows.
  for (const Modality m : kAllModalities) {
    UniverseCounts& counts = universe.perModality[m];
    const std::vector<std::size_t>& own = rowsOfModality[m];
    if (!own.empty()) {
      const ConstraintSet ownSet = universe.rows.subset(own);
      const std::vector<std::size_t> ownDistinct = deduplicate(ownSet, sign);
      counts.distinctRows = ownDistinct.size();
      counts.nonRedundantRows = removeRedundantRows(rowsAt(ownSet, ownDistinct), solver).kept.size();
    }
    counts.universeElements = elementsOfModality[m].size();
    universe.total.rawRows += counts.rawRows;
    universe.total.zeroRows += counts.zeroRows;
  }
  universe.total.distinctRows = distinct.size();
  universe.total.nonRedundantRows = universe.elements.size();
  universe.total.universeElements = universe.elements.size();
  return universe;
}

}  // namespace hscot
