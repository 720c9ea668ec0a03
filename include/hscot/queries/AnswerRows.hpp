#pragma once
// The constraint rows an answer means (w·v ≥ 0), by its query's question (queries/QuestionDescriptor.hpp), built as
// the teacher's atom of its modality builds them, so that the designed answers of an exported teaching set give back
// exactly the rows it taught. Rounding noise (core/Cancellation.hpp) is never a row. ψ(s,·) of demonstrated pairs
// are the action successor features of the policy a demonstrator is assumed to follow: the optimal policy of the
// reward the caller solved the environment for (`solved`; required for questions whose answers demonstrate).

#include "hscot/env/SolvedFamily.hpp"
#include "hscot/queries/Query.hpp"

#include <utility>
#include <vector>

namespace hscot {

/// The distinct (s, a) an answer demonstrates, in visiting order (none for questions whose answers do not).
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
