#pragma once
// k-fold HSCOT (`hscot-kfold`): teaching that survives a few wrong answers. Both HSCOT stages become k-fold covers
// (teaching/SetCover.hpp greedySetMulticover): every element of U must be produced by k distinct atoms of D.
//
//   Stage 1: greedy k-fold cover of U by the environments, environment k offering each element as many times as its
//            atoms produce it (the multiset ⊎_a U_{k,a}); ties to the lowest training index.
//   Stage 2: greedy k-fold cover of U by the atoms of the selected environments (in selection order, then generation
//            order, ties to the first).
// An element produced by fewer than k candidate atoms is covered as often as it can be and reported: the teaching
// set is then not complete, uncovered_elements lists those elements, and the facts say by how much they fall short.
// k = 1 is HSCOT, atom for atom.
//
// Which atoms count for an element (θ = teaching.support_degrees). With θ = 0 an atom counts for the elements it
// produces (exact canonical keys, as HSCOT). But two answers rarely give the same direction exactly (on GridWorld
// comparisons an exact 3-fold cover is short on nearly every element: docs/teaching.md), so with θ > 0 an atom also *attests* every element e
// with a row within θ of ±e: it answers nearly the same question, either way. A k-fold cover then puts k answers to
// each of U's questions in D, and a learner that weighs them (soft-margin, bayesian) can outvote a wrong one; the
// rows of U that are themselves wrong answers get attested by the right answers to nearly the same question.
//
// Choosing k (coverMultiplicityFor): if each answer is wrong independently with probability p, an element covered
// by k atoms is outvoted when at least ⌈k/2⌉ of them are wrong, with probability P(Bin(k, p) ≥ ⌈k/2⌉) (for odd k).
// A learner that weighs answers (soft-margin, bayesian) recovers every element when no element is outvoted; by the
// union bound that fails with probability at most |U|·P(Bin(k, p) ≥ ⌈k/2⌉). The rule takes the smallest odd k that
// keeps this below `risk` (default 0.05). For |U| = 20: p = 0.01 → k = 3, p = 0.05 → k = 5, p = 0.1 → k = 9,
// p = 0.2 → k = 19 (docs/teaching.md has the table).

#include "hscot/constraints/Universe.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <cstddef>

namespace hscot {

struct KFoldHscotResult {
  TeachingSet teaching;
  int multiplicity = 1;
  std::size_t shortElements = 0;   ///< elements covered fewer than k times
  long long missingCovers = 0;     ///< Σ over them of the covers they lack
};

/// k-fold HSCOT (the header comment). Throws std::invalid_argument for k < 1 or a universe not built from these
/// candidates.
[[nodiscard]] KFoldHscotResult teachKFoldHscot(const CandidateAtoms& candidates, const ConstraintUniverse& universe,
                                               int multiplicity, double supportDegrees = 0.0);

/// For every candidate atom (by environment, then atom), the elements it counts for at support angle θ (above),
/// ascending. Throws std::invalid_argument for θ outside [0, 90) or a universe not built from these candidates.
[[nodiscard]] std::vector<std::vector<std::vector<int>>> attestedElements(const CandidateAtoms& candidates,
                                                                         const ConstraintUniverse& universe,
                                                                         double supportDegrees);

/// The smallest odd k ≤ kMaxCoverMultiplicity with elements · P(Bin(k, p) ≥ (k+1)/2) ≤ risk (the rule above); 1 for
/// p = 0. Throws std::invalid_argument for p outside [0, 0.5), risk outside (0, 1), or no k ≤ the cap that suffices.
[[nodiscard]] int coverMultiplicityFor(double mistakeRate, std::size_t elements, double risk = 0.05);

/// P(Bin(k, p) ≥ ⌈k/2⌉): the chance that wrong answers are at least half of k independent ones.
[[nodiscard]] double outvotedProbability(int k, double mistakeRate);

inline constexpr int kMaxCoverMultiplicity = 99;

struct TeacherEntry;
/// "hscot-kfold" in the teacher registry (k from teaching.cover_multiplicity or teaching.expected_mistake_rate).
[[nodiscard]] TeacherEntry kFoldHscotTeacher();

}  // namespace hscot
