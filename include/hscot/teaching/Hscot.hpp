#pragma once
// HSCOT: hierarchical set-cover optimal teaching (paper §5.3, Algorithms S1–S3), with exact coverage.
//
//   Stage 1 (S1, environment cover): greedy cover of U by the sets U_k (the elements environment k's atoms produce):
//            repeatedly take the environment with the largest number of newly covered elements, ties to the lowest
//            training index; stop at full cover or zero gain.
//   Stage 2 (S2, atom cover): greedy cover of U by the atoms of the selected environments only, each atom covering
//            the elements its rows produce (exact canonical-key match). Candidates are ordered by stage-1 selection
//            order, then generation order, and ties go to the first (as in the authors' code, docs/reference-behaviour.md §7.2).
//   Result (S3): the atoms in pick order; TeachingCost = (number of environments used, |D|).
// Both stages are the lazy greedy of SetCover.hpp. When some element cannot be covered (it cannot happen for the
// universe's own elements, every one of which some training atom produces, but the code does not assume it), the
// stages stop and report which elements are left.

#include "hscot/constraints/Universe.hpp"
#include "hscot/teaching/SetCover.hpp"
#include "hscot/teaching/TeachingSet.hpp"

namespace hscot {

struct HscotResult {
  TeachingSet teaching;         ///< selectedEnvironments = stage 1's picks, in order
  SetCoverResult environmentCover;  ///< stage 1 (indices are training environments)
  SetCoverResult atomCover;         ///< stage 2 (indices into the stage-2 candidate list)
};

/// Throws std::invalid_argument when the universe was not built from these candidates (sizes differ).
[[nodiscard]] HscotResult teachHscot(const CandidateAtoms& candidates, const ConstraintUniverse& universe);

/// Stage 2 alone: the greedy atom cover of U by the atoms of `environments` (candidates in that order, atoms in
/// generation order, ties to the first). The teaching set's selectedEnvironments is `environments`.
struct AtomCover {
  TeachingSet teaching;
  SetCoverResult cover;  ///< indices into atomsOfEnvironments(candidates, environments)
};
[[nodiscard]] AtomCover coverByAtomsOf(const CandidateAtoms& candidates, const ConstraintUniverse& universe,
                                       const std::vector<int>& environments);

/// The stage-2 candidates: (environment, atom) for every atom of `environments`, in that order, atoms in order.
[[nodiscard]] std::vector<ChosenAtom> atomsOfEnvironments(const CandidateAtoms& candidates,
                                                          const std::vector<int>& environments);

/// Throws std::invalid_argument when the universe's per-environment, per-atom lists do not match the candidates.
void checkUniverseMatches(const CandidateAtoms& candidates, const ConstraintUniverse& universe);

struct TeacherEntry;
/// "hscot" in the teacher registry (teaching/TeacherRegistry.hpp).
[[nodiscard]] TeacherEntry hscotTeacher();

}  // namespace hscot
