// The constraint rows of an answer (include/hscot/queries/AnswerRows.hpp).

#include "hscot/queries/AnswerRows.hpp"

#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/Demonstration.hpp"
#include "hscot/feedback/EStop.hpp"

#include <set>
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
  std::vector<std::pair<StateId, ActionId>> pairs;
  if (answer.kind == QueryAnswer::Kind::Action) {
    pairs.emplace_back(query.state, answer.action);
    return pairs;
  }
  std::set<std::pair<StateId, ActionId>> seen;
  for (int t = 0; t < answer.path->length(); ++t) {
    const std::pair pair{answer.path->states()[static_cast<std::size_t>(t)],
                         answer.path->actions()[static_cast<std::size_t>(t)]};
    if (seen.insert(pair).second) pairs.push_back(pair);
  }
  return pairs;
}

std::vector<Vector> answerRows(const QueryAnswer& answer, const Query& query, const QuerySet& set,
                               const SolvedEnvironment* solved) {
  using Kind = QueryAnswer::Kind;
  const Mdp& mdp = set.environmentOf(query).mdp;
  std::vector<Vector> rows;
  const auto add = [&rows](Vector v, double operandNorm) {  // v = a − b with max(‖a‖, ‖b‖) = operandNorm
    if (!isCancellation(v.norm(), operandNorm)) rows.push_back(std::move(v));
  };
  switch (query.modality) {
    case Modality::Demonstration: {
      if (!solved) throwInvalid("answer {}: demonstration rows need the demonstrator's solved environment", query.id);
      for (const auto& [s, a] : demonstratedPairs(answer, query))
        for (Vector& v : demonstrationRows(mdp, *solved, s, a, set.settings.demoTieRows))
          rows.push_back(std::move(v));  // demonstrationRows drops rounding noise itself
      break;
    }
    case Modality::Comparison: {
      const Vector phiA = discountedFeatureCount(mdp, query.trajectories[0].trajectory);
      const Vector phiB = discountedFeatureCount(mdp, query.trajectories[1].trajectory);
      const double scale = std::max(phiA.norm(), phiB.norm());
      if (answer.choice == ComparisonChoice::A) {
        add(phiA - phiB, scale);
      } else if (answer.choice == ComparisonChoice::B) {
        add(phiB - phiA, scale);
      } else if (set.settings.equalAnswers == EqualAnswers::Pair) {
        add(phiA - phiB, scale);
        add(phiB - phiA, scale);
      }
      break;
    }
    case Modality::EStop:
      if (answer.kind == Kind::Stop) {
        const auto states = query.trajectories[0].trajectory.states();
        add(estopRow(mdp, states, answer.stop, set.settings.estopHalt),
            estopRowOperandNorm(mdp, states, answer.stop, set.settings.estopHalt));
      }
      break;
    case Modality::Correction:
      if (answer.kind == Kind::Path) {
        const Vector corrected = discountedFeatureCount(mdp, *answer.path);
        const Vector shown = discountedFeatureCount(mdp, query.trajectories[0].trajectory);
        add(corrected - shown, std::max(corrected.norm(), shown.norm()));
      }
      break;
  }
  return rows;
}

}  // namespace hscot
