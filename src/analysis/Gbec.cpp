#include "hscot/analysis/Gbec.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <algorithm>

namespace hscot {

Gbec optimalDemonstrationGbec(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                              LpSolver& solver) {
  requireRewardWeights(mdp, trueReward, "optimalDemonstrationGbec");
  const auto& optimal = solved.optimal.optimalActions;
  if (static_cast<int>(optimal.size()) != mdp.numStates())
    throwInvalid("optimalDemonstrationGbec: the solution has {} states, the MDP {}", optimal.size(), mdp.numStates());
  const SuccessorFeatures& psi = solved.successorFeatures;
  std::vector<Vector> rows;
  Gbec gbec;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const auto& best = optimal[static_cast<std::size_t>(s)];
    for (const ActionId a : best)
      for (ActionId b = 0; b < mdp.numActions(); ++b) {
        if (std::find(best.begin(), best.end(), b) != best.end()) continue;
        if (isCancellationOf(psi.at(s, a), psi.at(s, b))) continue;  // tied ψ, up to rounding
        const Vector v = (psi.at(s, a) - psi.at(s, b)).transpose();
        rows.push_back(v / v.norm());
        gbec.sources.push_back({s, a, b});
      }
  }
  const auto d = static_cast<Eigen::Index>(mdp.featureDim());
  gbec.rows.resize(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    gbec.rows.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
    if (trueReward.dot(rows[i]) < -tolerance::kConeImplication) gbec.trueRewardFeasible = false;
  }
  if (!rows.empty()) gbec.redundancy = removeRedundantRows(gbec.rows, solver);
  gbec.kept = gbec.redundancy.kept;
  gbec.keptRows.resize(static_cast<Eigen::Index>(gbec.kept.size()), d);
  for (std::size_t k = 0; k < gbec.kept.size(); ++k) {
    gbec.keptRows.row(static_cast<Eigen::Index>(k)) = gbec.rows.row(static_cast<Eigen::Index>(gbec.kept[k]));
    gbec.margins.push_back(gbec.keptRows.row(static_cast<Eigen::Index>(k)).dot(trueReward));
  }
  return gbec;
}

}  // namespace hscot
