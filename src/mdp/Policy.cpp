#include "hscot/mdp/Policy.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <cmath>

namespace hscot {

Policy::Policy(const Mdp& mdp, Matrix probabilities) : probabilities_(std::move(probabilities)) {
  if (probabilities_.rows() != mdp.numStates() || probabilities_.cols() != mdp.numActions())
    throwInvalid("Policy: matrix is {}×{}, expected S×A = {}×{}", probabilities_.rows(), probabilities_.cols(),
                 mdp.numStates(), mdp.numActions());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) {
      probabilities_.row(s).setZero();
      continue;
    }
    double sum = 0.0;
    for (ActionId a = 0; a < mdp.numActions(); ++a) {
      const double p = probabilities_(s, a);
      if (!(p >= 0.0 && p <= 1.0))
        throwInvalid("Policy: π({}|{}) = {}, expected a probability in [0, 1]", a, s, p);
      sum += p;
    }
    if (std::abs(sum - 1.0) > tolerance::kProbabilitySum)
      throwInvalid("Policy: probabilities of state {} sum to {:.12g}, expected 1", s, sum);
  }
}

Policy Policy::deterministic(const Mdp& mdp, const std::vector<ActionId>& actions) {
  if (actions.size() != static_cast<std::size_t>(mdp.numStates()))
    throwInvalid("Policy::deterministic: {} actions given, expected S = {}", actions.size(), mdp.numStates());
  Matrix p = Matrix::Zero(mdp.numStates(), mdp.numActions());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const ActionId a = actions[static_cast<std::size_t>(s)];
    if (a < 0 || a >= mdp.numActions())
      throwInvalid("Policy::deterministic: action {} of state {} is out of range [0, {})", a, s, mdp.numActions());
    p(s, a) = 1.0;
  }
  return {mdp, std::move(p)};
}

namespace {

// Throws unless `solution` has a non-empty list of in-range optimal actions for every non-terminal state of `mdp`.
void requireOptimalActions(const Mdp& mdp, const ValueIterationResult& solution, const char* what) {
  if (solution.optimalActions.size() != static_cast<std::size_t>(mdp.numStates()))
    throwInvalid("{}: solution has {} states, expected S = {}", what, solution.optimalActions.size(), mdp.numStates());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const auto& best = solution.optimalActions[static_cast<std::size_t>(s)];
    if (best.empty()) throwInvalid("{}: non-terminal state {} has no optimal action in the solution", what, s);
    for (const ActionId a : best)
      if (a < 0 || a >= mdp.numActions())
        throwInvalid("{}: optimal action {} of state {} is out of range [0, {})", what, a, s, mdp.numActions());
  }
}

}  // namespace

Policy Policy::greedy(const Mdp& mdp, const ValueIterationResult& solution) {
  requireOptimalActions(mdp, solution, "Policy::greedy");
  std::vector<ActionId> actions(static_cast<std::size_t>(mdp.numStates()), 0);
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) actions[static_cast<std::size_t>(s)] = solution.optimalActions[static_cast<std::size_t>(s)].front();
  return deterministic(mdp, actions);
}

Policy Policy::tieAveraged(const Mdp& mdp, const ValueIterationResult& solution) {
  requireOptimalActions(mdp, solution, "Policy::tieAveraged");
  Matrix p = Matrix::Zero(mdp.numStates(), mdp.numActions());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const auto& best = solution.optimalActions[static_cast<std::size_t>(s)];
    for (const ActionId a : best) p(s, a) = 1.0 / static_cast<double>(best.size());
  }
  return {mdp, std::move(p)};
}

Policy Policy::uniformRandom(const Mdp& mdp) {
  return {mdp, Matrix::Constant(mdp.numStates(), mdp.numActions(), 1.0 / mdp.numActions())};
}

}  // namespace hscot
