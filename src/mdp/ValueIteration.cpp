#include "hscot/mdp/ValueIteration.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hscot {
namespace {

// The Bellman backup in a flat form over the non-terminal states only: entry i = k·A + a of the k-th non-terminal
// state holds Q(s,a) = c_i + γ Σ_j p_j V(s'_j), with c_i = Σ_j p_j w·φ(s'_j) fixed. Terminal successors are kept;
// their V stays 0. When every (s,a) has one successor (deterministic worlds), `next` has one entry per i and the
// sweep needs no inner loop; multiplying by p = 1 is exact, so both paths compute the same numbers.
struct FlatBackup {
  std::vector<StateId> states;       // the non-terminal states, ascending
  std::vector<double> immediate;     // c_i
  std::vector<std::size_t> offsets;  // successors of entry i are [offsets[i], offsets[i+1])
  std::vector<StateId> next;
  std::vector<double> probability;
  bool deterministic = true;
};

FlatBackup flatten(const Mdp& mdp, const Vector& reward) {
  FlatBackup flat;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    flat.states.push_back(s);
    for (ActionId a = 0; a < mdp.numActions(); ++a) {
      flat.offsets.push_back(flat.next.size());
      double c = 0.0;
      const auto successors = mdp.transitions(s, a);
      flat.deterministic = flat.deterministic && successors.size() == 1;
      for (const Transition& tr : successors) {
        c += tr.probability * reward(tr.next);
        flat.next.push_back(tr.next);
        flat.probability.push_back(tr.probability);
      }
      flat.immediate.push_back(c);
    }
  }
  flat.offsets.push_back(flat.next.size());
  return flat;
}

// Q(s,a) of entry i for values v.
template <bool Deterministic>
inline double backup(const FlatBackup& flat, std::size_t i, const double* v, double gamma) {
  if constexpr (Deterministic) {
    return flat.immediate[i] + gamma * v[flat.next[i]];
  } else {
    double expected = 0.0;
    for (std::size_t j = flat.offsets[i]; j < flat.offsets[i + 1]; ++j) expected += flat.probability[j] * v[flat.next[j]];
    return flat.immediate[i] + gamma * expected;
  }
}

// One synchronous sweep vNext = max_a Q(·, a; v) over the non-terminal states; returns ‖vNext − v‖∞.
template <bool Deterministic>
double sweep(const FlatBackup& flat, std::size_t numActions, const double* v, double* vNext, double gamma) {
  double change = 0.0;
  std::size_t i = 0;
  for (const StateId s : flat.states) {
    double best = backup<Deterministic>(flat, i++, v, gamma);
    for (std::size_t a = 1; a < numActions; ++a) best = std::max(best, backup<Deterministic>(flat, i++, v, gamma));
    vNext[s] = best;
    change = std::max(change, std::abs(best - v[s]));
  }
  return change;
}

/// ρ = max_s |r(s)| / (1 − γ) for the state rewards r = Φw.
double scaleOfRewards(const Vector& rewards, double gamma) { return rewards.cwiseAbs().maxCoeff() / (1.0 - gamma); }

}  // namespace

std::vector<std::vector<ActionId>> optimalActionsFromQ(const Mdp& mdp, const Matrix& q, double tieTolerance) {
  std::vector<std::vector<ActionId>> actions(static_cast<std::size_t>(mdp.numStates()));
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const double best = q.row(s).maxCoeff();
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      if (q(s, a) >= best - tieTolerance) actions[static_cast<std::size_t>(s)].push_back(a);
  }
  return actions;
}

double valueScale(const Mdp& mdp, const Vector& w) {
  requireRewardWeights(mdp, w, "valueScale");
  return scaleOfRewards(mdp.stateRewards(w), mdp.gamma());
}

ValueIterationResult solveValueIteration(const Mdp& mdp, const Vector& w, const ValueIterationOptions& options) {
  return solveValueIteration(mdp, w, options, Vector::Zero(mdp.numStates()));
}

ValueIterationResult solveValueIteration(const Mdp& mdp, const Vector& w, const ValueIterationOptions& options,
                                         const Vector& initialValues) {
  requireRewardWeights(mdp, w, "solveValueIteration");
  requireEqual(initialValues.size(), static_cast<Eigen::Index>(mdp.numStates()),
               "solveValueIteration: size of the initial values vs S");
  if (!initialValues.allFinite()) throwInvalid("solveValueIteration: the initial values have a non-finite entry");
  if (!(options.epsilon > 0.0)) throwInvalid("solveValueIteration: epsilon must be positive, got {}", options.epsilon);
  if (!(options.tieTolerance >= 0.0))
    throwInvalid("solveValueIteration: tieTolerance must be non-negative, got {}", options.tieTolerance);
  if (options.maxIterations < 1)
    throwInvalid("solveValueIteration: maxIterations must be at least 1, got {}", options.maxIterations);

  const auto S = static_cast<std::size_t>(mdp.numStates());
  const auto A = static_cast<std::size_t>(mdp.numActions());
  const double gamma = mdp.gamma();
  const Vector rewards = mdp.stateRewards(w);
  const FlatBackup flat = flatten(mdp, rewards);
  const double scale = scaleOfRewards(rewards, gamma);
  if (!std::isfinite(scale))
    throwInvalid("{}the values overflow a double: max|Φw|/(1 − γ) is infinite (|Φw| up to {:.3g}, γ = {}); scale "
                 "the features or the weights down",
                 mdpPrefix(mdp), rewards.cwiseAbs().maxCoeff(), gamma);
  const double threshold =
      gamma > 0.0 ? options.epsilon * scale * (1.0 - gamma) / gamma : std::numeric_limits<double>::infinity();

  std::vector<double> v(S, 0.0);
  std::vector<double> vNext(S, 0.0);
  for (const StateId s : flat.states) v[static_cast<std::size_t>(s)] = initialValues(s);  // V(terminal) stays 0
  ValueIterationResult result;
  result.valueScale = scale;
  result.status = SolveStatus::IterationLimit;
  for (int k = 1; k <= options.maxIterations; ++k) {
    const double change = flat.deterministic ? sweep<true>(flat, A, v.data(), vNext.data(), gamma)
                                             : sweep<false>(flat, A, v.data(), vNext.data(), gamma);
    v.swap(vNext);
    result.iterations = k;
    result.residual = change;
    if (!std::isfinite(change)) break;  // overflow: reported below
    if (change <= threshold) {
      result.status = SolveStatus::Converged;
      break;
    }
  }

  result.values = Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(S));
  // Finite rewards can still give values beyond a double (|r| near 1e308, γ near 1); an infinity is never a result.
  if (!std::isfinite(result.residual) || !result.values.allFinite())
    throwInvalid("{}the values overflow a double after {} sweeps (|Φw| up to {:.3g}, γ = {}); scale the features "
                 "or the weights down",
                 mdpPrefix(mdp), result.iterations, mdp.stateRewards(w).cwiseAbs().maxCoeff(), gamma);
  result.q = Matrix::Zero(static_cast<Eigen::Index>(S), static_cast<Eigen::Index>(A));
  std::size_t i = 0;
  for (const StateId s : flat.states)
    for (std::size_t a = 0; a < A; ++a)
      result.q(s, static_cast<Eigen::Index>(a)) = flat.deterministic ? backup<true>(flat, i++, v.data(), gamma)
                                                                     : backup<false>(flat, i++, v.data(), gamma);
  result.optimalActions = optimalActionsFromQ(mdp, result.q, options.tieTolerance * scale);
  return result;
}

void requireConverged(const ValueIterationResult& result, const Mdp& mdp, const ValueIterationOptions& options) {
  if (result.status == SolveStatus::Converged) return;
  const double gamma = mdp.gamma();
  const double needed = std::log(options.epsilon * (1.0 - gamma) / gamma) / std::log(gamma);
  throwInvalid("{}value iteration did not converge in {} sweeps (γ = {}: the stopping rule needs about {:.2g}); use "
               "a discount further from 1",
               mdpPrefix(mdp), result.iterations, gamma, needed);
}

}  // namespace hscot
