#pragma once
// The robust-EM learner (`learner.objective = "robust-em"`, `answers import --learner robust-em`): max-margin on the
// answers it trusts, where an answer is distrusted when it conflicts with the rest. For respondents who sometimes
// answer wrongly regardless of the gap (mistake:p, docs/robustness.md).
//
// Model. D's rows are grouped by answer (atom) a = 1..m (LearnerInput::sources; with none, every row is its own
// answer); v̂_r = v_r/‖v_r‖₂ (zero rows dropped). Each answer carries a hidden indicator z_a ∈ {0, 1} (1: a mistake)
// with prior P(z_a = 1) = p (LearnerOptions::robustMistakeRate). Given a direction w (‖w‖₁ = 1) with margins
// m_r = v̂_r·w and their scale s = the median of |m_r| over all rows (1 when that is 0, so the likelihood does not
// depend on ‖w‖):
//     P(answer a | z_a = 0, w) = Π_{r ∈ a} σ(β m_r / s)      (a right answer lies on the cone's side of its rows)
//     P(answer a | z_a = 1, w) = Π_{r ∈ a} 1/2                (a mistake is a coin flip, whatever w)
// with β = LearnerOptions::robustBeta. The E-step's posterior is
//     ρ_a = p·2^{−|a|} / ( p·2^{−|a|} + (1 − p)·Π_r σ(β m_r / s) ).
// The M-step is classification EM (Celeux & Govaert 1992, the hard-assignment form of EM): with the trusted set
// T = {a : ρ_a ≤ 1/2}, ŵ = the max-margin learner's fit of the rows of T (learning/MaxMarginLearner.hpp: its chain,
// the centre of its optimal face, and its soft margin when T's rows still contradict each other). Start: T = every
// answer. Iterate until T stops changing (a fixed point) or robustIterations rounds; an empty T keeps the last one.
// Deterministic: every step is (the max-margin learner is).
//
// Invariants. On rows that a w ≠ 0 separates, the first fit has every margin ≥ t* > 0, so σ(β m_r/s) > 1/2 and
// ρ_a < p: with p < 1/2 no answer is distrusted and ŵ IS the max-margin ŵ (one round). A lone answer against the
// others (its rows violated by their fit, margins −s or worse) has ρ_a ≥ p/(p + (1 − p)σ(−β)) ≈ 0.87 at p = 0.2,
// β = 4, so it is dropped and the rest are obeyed. A single wrong answer that contradicts nothing is invisible to
// any learner: asking a corroborating question (`queries next --strategy verify`) is what makes it conflict.
//
// Reported (LearnerResult::robust): ρ_a per answer, the distrusted answers (ρ_a > 1/2), rounds run and whether T
// converged. margin and violatedRows are ŵ's on every row of D (distrusted ones included): status SoftMargin when
// a distrusted row is violated, else the trusted fit's status. Keys: em_mistake_rate (p, default 0.2), em_beta (β,
// default 4), em_iterations (default 20).

#include "hscot/learning/MaxMarginLearner.hpp"

namespace hscot {

struct LearnerInput;
struct LearnerEntry;

/// The robust-EM fit of the input (the header comment). Throws std::invalid_argument for rows without columns, a
/// non-finite entry, sources of the wrong length, or options out of range.
[[nodiscard]] LearnerResult learnRobustEm(const LearnerInput& input, LpSolver& solver,
                                          const LearnerOptions& options = {});

/// "robust-em" in the learner registry (learning/LearnerRegistry.hpp).
[[nodiscard]] LearnerEntry robustEmLearner();

}  // namespace hscot
