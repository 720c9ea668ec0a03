#pragma once
// HSCOT with implication coverage (beyond the paper: hscot's own extension).
//
// An element u of U counts as covered by D when the cone of D's rows implies it: u ∈ cone(D), one LP
// (constraints/ConeImplication.hpp). The teacher
//   1. selects environments exactly as HSCOT's stage 1 (Hscot.hpp; implication by one environment's rows equals exact
//      coverage for the facets of a pointed cone, see Coverage.hpp);
//   2. greedily adds the atom of the selected environments that newly implies the most elements (ties to the first
//      in stage-1 order, then generation order), until every element is implied or no atom implies a new one (then
//      the elements left are reported). Joint implication is monotone but not submodular, so this is a heuristic
//      evaluated naively, not lazily;
//   3. prunes by reverse deletion: walking the chosen atoms from the last to the first, an atom is dropped when the
//      remaining atoms still imply every element the full set implied. Pruning never shrinks the implied set.
//
// Cost. A gain is |{u not yet implied : u ∈ cone(D ∪ a)}|. Almost every (atom, element) pair is settled without an
// LP, and every shortcut decides as the LP would (the tests compare with the plain LP teacher on random cones):
//   - a row of a with u's canonical key implies u (exact coverage);
//   - a certificate point w_u with D w_u ≥ 0, a w_u ≥ 0 and u·w_u < 0 proves a does not help with u. w_u is first
//     taken as the deepest point against u of the cone of every pool row except those of the atoms producing u
//     (constraint generation; used when its depth is at least kRayWitnessMargin): it lies in C(D ∪ a) for every D and
//     a that can still matter, so then only the atoms producing u exactly count for u. Otherwise w_u is taken just
//     across u's facet of C(U): max t s.t. e·w ≥ t for the other elements e, u·w = −δ, −1 ≤ w ≤ 1
//     (δ = kImplicationWitnessDepth), which violates only rows within a small angle of u. When D cuts w_u off it is
//     re-derived from C(D)'s extreme rays, else from the implication LP of D alone (its minimiser). Every use of w_u
//     is checked row by row;
//   - a generator of C(D ∪ a) with u·g < 0 (the double description of C(D), constraints/DoubleDescription.hpp,
//     extended by a's rows; dropped, and LPs decide, when C(D) has more than maxRays extreme rays) is such a point too;
//   - an atom whose gain bound (the elements it produces exactly plus those whose w_u it cuts off) cannot beat the
//     best gain of the round is not examined, nor is an atom further once its remaining candidates cannot.
// Only the remaining (atom, element) pairs take an LP; they share one LP object per round (the solver's warm start).
#include "hscot/constraints/Universe.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/teaching/SetCover.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <cstddef>

namespace hscot {

/// How far across u's facet the first certificate point lies (u·w_u = −δ with ‖w_u‖∞ ≤ 1).
inline constexpr double kImplicationWitnessDepth = 1e-3;

struct ImplicationHscotOptions {
  double tolerance = tolerance::kConeImplication;  ///< implication tolerance (ConeImplication.hpp)
  bool prune = true;                               ///< reverse-delete pruning (step 3)
  /// Rule (atom, element) pairs out with the double description of C(D) before any LP (only affects speed).
  bool useRays = true;
  /// The double description is dropped (LPs decide) when C(D) has more extreme rays than this.
  std::size_t maxRays = 20000;
  /// Start from one certificate per element against all pool rows not producing it (only affects speed).
  bool poolCertificates = true;
  /// Skip atoms whose gain bound cannot beat the best gain of the round (only affects speed).
  bool boundCandidates = true;
};

struct ImplicationHscotResult {
  TeachingSet teaching;                   ///< after pruning; selectedEnvironments = stage 1's picks
  SetCoverResult environmentCover;        ///< stage 1
  std::vector<ChosenAtom> beforePruning;  ///< step 2's picks, in order
  std::vector<int> implied;               ///< elements implied by the final set, ascending
  std::size_t lpsSolved = 0;
  std::size_t lpFailures = 0;  ///< implication LPs that failed (the pair counted as not implied; the atom is kept)
};

[[nodiscard]] ImplicationHscotResult teachHscotByImplication(const CandidateAtoms& candidates,
                                                             const ConstraintUniverse& universe, LpSolver& solver,
                                                             const ImplicationHscotOptions& options = {});

struct TeacherEntry;
/// "hscot-implication" in the teacher registry (teaching/TeacherRegistry.hpp).
[[nodiscard]] TeacherEntry implicationHscotTeacher();

}  // namespace hscot
