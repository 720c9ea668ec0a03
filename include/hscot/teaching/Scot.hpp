#pragma once
// Single-environment SCOT (Brown & Niekum 2019): set-cover optimal teaching inside one MDP, the setting the paper's
// Theorem 1 argues is not enough. For training environment k:
//   U^(k) = the non-redundant rows of the union of k's own candidate rows (deduplicated by canonical key, then
//           constraints/Redundancy.hpp) — the BEC of what can be taught in k;
//   D     = the greedy exact cover of U^(k) by k's atoms (SetCover.hpp; ties to the first atom).
// Taught this way, the learner sees only k's constraints; how much of the multi-environment universe U that leaves
// uncovered (and what it costs in held-out regret) is what the comparison shows.
//
// Which environment: the one with the largest |U_k| (the most elements of U, ties to the lowest index) — SCOT's
// best single-environment choice — or one drawn uniformly (Rng stream supplied by the caller), or (the oracle
// "scot-best") the one whose teaching set gives the lowest held-out regret, chosen by looking at the held-out
// environments, which no real teacher can do.

#include "hscot/constraints/Universe.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/teaching/SetCover.hpp"
#include "hscot/teaching/TeachingSet.hpp"

namespace hscot {

struct ScotResult {
  TeachingSet teaching;          ///< selectedEnvironments = {k}
  int environment = 0;           ///< k (training index)
  std::size_t ownUniverseSize = 0;  ///< |U^(k)|
  SetCoverResult cover;             ///< indices into k's atoms
  bool ownUniverseComplete = true;  ///< redundancy removal of k's rows decided every row (no LP failure)
};

/// SCOT in training environment k. Throws std::invalid_argument for k out of range.
[[nodiscard]] ScotResult teachScotInEnvironment(const CandidateAtoms& candidates, int environment, LpSolver& solver);

/// The training environment with the largest |U_k| (ties to the lowest index).
[[nodiscard]] int largestUniverseEnvironment(const ConstraintUniverse& universe);

/// A training environment drawn uniformly from those with at least one atom (rng.below).
[[nodiscard]] int randomTrainingEnvironment(const CandidateAtoms& candidates, Rng& rng);

struct TeacherEntry;
/// "scot-largest" and "scot-random" in the teacher registry (teaching/TeacherRegistry.hpp): SCOT in the environment
/// with the largest |U_k|, or in one drawn from Rng(seed).child("scot-environment"). Facts: scot_environment (its
/// family index) and scot_universe_size (|U^(k)|).
[[nodiscard]] TeacherEntry scotLargestTeacher();
[[nodiscard]] TeacherEntry scotRandomTeacher();
/// "scot-best", an oracle baseline: SCOT in every training environment that has an atom, each teaching set learned
/// and evaluated on the held-out environments (TeacherInput::heldOutRegret), the lowest mean held-out regret kept
/// (ties to fewer atoms, then the lower training index): the most any single-environment teacher could do. Facts:
/// scot_environment, scot_universe_size, and oracle_heldout_regret {family index: mean held-out regret}.
[[nodiscard]] TeacherEntry scotBestTeacher();

}  // namespace hscot
