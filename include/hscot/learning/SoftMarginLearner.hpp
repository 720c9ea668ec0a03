#pragma once
// The soft-margin learner (`learner.objective = "soft-margin"`): a max-margin LP that may give up rows, for
// teachers that make mistakes. On the unit rows v̂_i of D (n of them, deduplicated as for the max-margin learner):
//
//     maximise  t − (C/n) Σ_i ξ_i   s.t.  v̂_i·w ≥ t − ξ_i,  ξ_i ≥ 0,  t ≥ τ,  ‖w‖₁ ≤ 1          (C = penalty ≥ 1)
//
// For a fixed w with margins m_i the best ξ_i = (t − m_i)⁺ and the objective's slope in t is 1 − (C/n)·#{m_i < t}:
// t rises until more than n/C rows lie below it. So at the optimum at most a fraction 1/C of the rows is inside the
// margin (the ν-property of the ν-SVM, ν = 1/C), those rows pay their hinge t − m_i, and a row that disagrees with
// most of the others is given up rather than obeyed. With C ≥ n no row is given up while the rows are separable:
// the max-margin point (the floor τ = tolerance::kSoftMarginTarget only matters when they are not). When they are
// not, t = τ and the LP minimises the total hinge Σ (τ − v̂_i·w)⁺, as the max-margin chain's last step does.
//
// ŵ is rescaled to ‖ŵ‖₁ = 1. Status Separated when every row holds with a positive margin, SoftMargin when some row
// is violated or inside the margin, Failed when the LP fails or gives w = 0. Key: penalty (LearnerOptions::
// softMarginPenalty, default 4: at most a quarter of the rows given up).

#include "hscot/learning/MaxMarginLearner.hpp"

namespace hscot {

/// The soft-margin fit of `rows` (the header comment). Throws std::invalid_argument for rows without columns, a
/// non-finite entry, or a penalty that is not a finite number ≥ 1.
[[nodiscard]] LearnerResult learnSoftMargin(const Matrix& rows, LpSolver& solver, const LearnerOptions& options = {});

struct LearnerEntry;
/// "soft-margin" in the learner registry (learning/LearnerRegistry.hpp).
[[nodiscard]] LearnerEntry softMarginLearner();

}  // namespace hscot
