#pragma once
// The constraint rows an answer means (w·v ≥ 0), built as the teacher's atom of its modality builds them
// (feedback/Demonstration.hpp, Comparison.hpp, EStop.hpp, Correction.hpp), so that the designed answers of an
// exported teaching set give back exactly the rows it taught:
//   demonstration  action a at s:  ψ(s,a) − ψ(s,b) for every b not tied with a;  a path: the same for every
//                  distinct (s_t, a_t) of it, t < L
//   comparison     A preferred: Φ(A) − Φ(B);  B: Φ(B) − Φ(A);  "equal": both (EqualAnswers::Pair) or none
//   estop          stop at t: Φ(ξ_halted,t) − Φ(ξ_R) (the cell's halt semantics);  never: none (as the teacher
//                  who lets a rollout run gives no atom)
//   correction     a path ξ_c: Φ(ξ_c) − Φ(ξ_R);  keep: none
// Rows with ‖v‖₂ < tolerance::kZeroRow are dropped. ψ(s,·) are the action successor features of the policy a
// demonstrator is assumed to follow: the optimal policy of the reward the caller solved the environment for
// (`solved`; required for demonstrations only).

#include "hscot/env/SolvedFamily.hpp"
#include "hscot/queries/Query.hpp"

#include <utility>
#include <vector>

namespace hscot {

/// The distinct (s, a) a demonstration answer shows, in visiting order: (state, action), or every (s_t, a_t) of a path.
[[nodiscard]] std::vector<std::pair<StateId, ActionId>> demonstratedPairs(const QueryAnswer& answer,
                                                                          const Query& query);

[[nodiscard]] std::vector<Vector> answerRows(const QueryAnswer& answer, const Query& query, const QuerySet& set,
                                             const SolvedEnvironment* solved);

/// One-step demonstration rows, for a first estimate when nothing is known of the demonstrator's policy: the
/// expected next features of a minus those of b, E[φ(s')|s,a] − E[φ(s')|s,b], for every b where they differ.
[[nodiscard]] std::vector<Vector> oneStepDemonstrationRows(const Mdp& mdp, StateId s, ActionId a);

/// Φ of a query's trajectory under its environment's features and γ.
[[nodiscard]] Vector queryFeatureCount(const QuerySet& set, const Query& query, const Trajectory& trajectory);

}  // namespace hscot
