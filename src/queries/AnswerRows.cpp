// The constraint rows of an answer (include/hscot/queries/AnswerRows.hpp).

#include "hscot/queries/AnswerRows.hpp"

#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <utility>

namespace hscot {

std::vector<Vector> oneStepDemonstrationRows(const Mdp& mdp, StateId s, ActionId a) {
  const auto next = [&](ActionId b) {
    Vector phi = Vector::Zero(mdp.featureDim());
    for (const Transition& t : mdp.transitions(s, b)) phi += t.probability * mdp.features().row(t.next).transpose();
    return phi;
  };
  std::vector<Vector> rows;
  const Vector mine = next(a);
  for (ActionId b = 0; b < mdp.numActions(); ++b)
    if (b != a && !isCancellationOf(mine, next(b))) rows.push_back(mine - next(b));
  return rows;
}

Vector queryFeatureCount(const QuerySet& set, const Query& query, const Trajectory& trajectory) {
  return discountedFeatureCount(set.environmentOf(query).mdp, trajectory);
}

std::vector<std::pair<StateId, ActionId>> demonstratedPairs(const QueryAnswer& answer, const Query& query) {
  const QuestionDescriptor& question = questionDescriptor(query.modality);
  if (!question.demonstrated || answer.kind == QueryAnswer::Kind::Skip) return {};
  return question.demonstrated(answer, query);
}

std::vector<Vector> answerRows(const QueryAnswer& answer, const Query& query, const QuerySet& set,
                               const SolvedEnvironment* solved) {
  if (answer.kind == QueryAnswer::Kind::Skip) return {};  // an abstention says nothing about w
  return questionDescriptor(query.modality).rows(answer, query, {set.environmentOf(query).mdp, set.settings, solved});
}

}  // namespace hscot
