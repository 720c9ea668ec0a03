#pragma once
// Attention checks: questions whose answer a respondent who pays attention cannot miss (docs/queries.md "Running a
// study").
//
// Checks are comparisons (the questions answered by a choice between two paths, QuestionDescriptor::answerKind
// "choice"). Every candidate comparison's row v (preferred minus other, as the rational teacher answered under w*) holds for
// every reward consistent with all the teacher's feedback: the consistent set is the cone C = {w : U w ≥ 0} of the
// universe U, the non-redundant part of all candidate rows, so each candidate row is implied by U and w·v ≥ 0 on all
// of C. Its designed answer is therefore the answer of every reward in the cone, not just of w*. Among the candidate
// comparisons that are not taught, answered by the rational teacher (one strict row, consistent with w*), the checks
// are the `count` with the widest normalised gap g = w*·v / (‖w*‖ ‖v‖), the most obvious ones, ties broken by
// candidate order (environment, then atom index).

#include "hscot/run/CellRun.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <vector>

namespace hscot {

/// The smallest normalised gap g of a check: a clear strict preference, not a near-tie.
inline constexpr double kMinAttentionGap = 1e-6;

/// The attention-check atoms of `cell` besides `taught`; throws std::invalid_argument naming the shortfall when the
/// cell has fewer than `count` such comparisons.
[[nodiscard]] std::vector<ChosenAtom> attentionCheckAtoms(const CellResult& cell, const std::vector<ChosenAtom>& taught,
                                                          int count);

}  // namespace hscot
