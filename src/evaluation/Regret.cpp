// Regret of a learned reward (include/hscot/evaluation/Regret.hpp).
//
// ── The worst ŵ-greedy policy, and why one policy is worst at every state ─────────────────────────────────────────
// Let T̂(s) be ŵ's tied optimal actions at s and Π_T the deterministic policies with π(s) ∈ T̂(s). The learner's
// behaviour is any π ∈ Π_T (or a mixture of them; a mixture's value is a convex combination's fixed point and is
// never below the worst deterministic one). Restrict the MDP to the actions T̂(s) and let the agent *minimise* the
// true return: that is an ordinary MDP with reward −w*·φ(s'), so (Bellman) its optimal value
//     V_min(s) = min_{a ∈ T̂(s)} Σ_s' T(s'|s,a) (w*·φ(s') + γ V_min(s'))
// is the pointwise minimum over all its policies, attained at every state simultaneously by one deterministic
// stationary policy (any policy greedy for the minimum in V_min). So worstTieRegret(s) = V*(s) − V_min(s) is the
// per-state maximum of the regret over Π_T, and its μ-average is the maximum over Π_T of the average regret.
//
// V_min is computed by policy iteration for the minimiser, with exact (LU) evaluation: start from π₀ = first-index
// (the policy of `regret`); evaluate Q^π under w*; switch s to argmin_{a ∈ T̂(s)} Q^π(s,a) (lowest index among
// equals) when it is below Q^π(s,π(s)) − kPolicyImprovement·ρ(w*); repeat until nothing switches. By the policy
// improvement theorem (for minimisation) every step lowers V^π weakly at every state, so worstTieRegret ≥ regret
// state by state; every step lowers it strictly somewhere, so it ends (finitely many policies). At the end no
// action of T̂(s) is more than δ = kPolicyImprovement·ρ(w*) below Q^π(s, π(s)), hence V^π ≤ V_min + δ/(1 − γ).
// (Value iteration with min over T̂(s) would give the same V_min to its stopping tolerance; policy iteration gives
// the value of an actual policy, evaluated exactly, and the ordering worst ≥ first-index by construction.)

#include "hscot/evaluation/Regret.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"

#include <algorithm>
#include <cstddef>

namespace hscot {
namespace {

/// μ of the options, S entries.
Vector startWeights(const Mdp& mdp, RegretStart start) {
  const int S = mdp.numStates();
  Vector mu = Vector::Zero(S);
  switch (start) {
    case RegretStart::UniformNonTerminal: {
      const int n = mdp.numNonTerminal();
      if (n == 0) return mu;  // nothing is ever decided: regret 0
      for (StateId s = 0; s < S; ++s)
        if (!mdp.isTerminal(s)) mu(s) = 1.0 / static_cast<double>(n);
      return mu;
    }
    case RegretStart::AllStates: mu.setConstant(1.0 / static_cast<double>(S)); return mu;
    case RegretStart::MdpStart: return mdp.startDistribution();
  }
  return mu;
}

/// V*(s) − V(s) per state, 0 at terminals, clamped at 0 within kRegretNegative; throws below that.
Vector stateRegret(const Mdp& mdp, const Vector& optimal, double scale, const Vector& values, const char* what) {
  Vector regret = Vector::Zero(mdp.numStates());
  const double rounding = tolerance::kRegretNegative * scale;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    const double r = optimal(s) - values(s);
    if (r < -rounding)
      throwInvalid(
          "evaluateRegret: the {} policy's value {} exceeds V* = {} at state {} of '{}' by more than {}: the "
          "solution passed in is not that of this MDP under the true reward",
          what, values(s), optimal(s), s, mdp.name(), rounding);
    regret(s) = std::max(r, 0.0);
  }
  return regret;
}

/// V_0 for value iteration under ŵ: V_0(s) = max_a ŵ·ψ*(s,a), where ψ* are the successor features of the
/// tie-averaged w*-optimal policy π* (solved.successorFeatures). ŵ·ψ*(s,a) = Q^{π*}_ŵ(s,a) ≤ Q*_ŵ(s,a), so V_0 ≤ V*_ŵ,
/// with equality when π* is also ŵ-optimal — the usual case for a well-taught ŵ, where value iteration stops after one
/// or two sweeps (1.44 per layout in bench/EvaluationBench.cpp) instead of the ≈ log(R/ε)/(1−γ) of a cold start. The
/// stopping rule bounds the error whatever V_0 is (mdp/ValueIteration.hpp), so the start changes only how many sweeps
/// are made. Zeros when ψ* is absent.
Vector warmStartValues(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& learnedReward) {
  const SuccessorFeatures& psi = solved.successorFeatures;
  const int S = mdp.numStates();
  const int A = mdp.numActions();
  Vector start = Vector::Zero(S);
  if (psi.numActions != A || psi.action.rows() != static_cast<Eigen::Index>(S) * A ||
      psi.action.cols() != learnedReward.size())
    return start;
  const Vector q = psi.action * learnedReward;
  for (StateId s = 0; s < S; ++s) {
    if (mdp.isTerminal(s)) continue;
    start(s) = q.segment(static_cast<Eigen::Index>(s) * A, A).maxCoeff();
  }
  return start.allFinite() ? start : Vector(Vector::Zero(S));
}

}  // namespace

RegretResult evaluateRegret(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                            const Vector& learnedReward, const RegretOptions& options) {
  requireRewardWeights(mdp, trueReward, "evaluateRegret: true reward");
  requireRewardWeights(mdp, learnedReward, "evaluateRegret: learned reward");
  requireEqual(solved.optimal.values.size(), static_cast<Eigen::Index>(mdp.numStates()),
               "evaluateRegret: size of solved.optimal.values vs S");
  if (options.maxPolicyIterations < 1)
    throwInvalid("evaluateRegret: maxPolicyIterations is {}, expected ≥ 1", options.maxPolicyIterations);

  const int S = mdp.numStates();
  const Vector mu = startWeights(mdp, options.start);
  const Vector& optimal = solved.optimal.values;

  // π(ŵ): value iteration under ŵ, first tied action.
  const ValueIterationResult learned =
      options.warmStart
          ? solveValueIteration(mdp, learnedReward, options.learnedSolve, warmStartValues(mdp, solved, learnedReward))
          : solveValueIteration(mdp, learnedReward, options.learnedSolve);
  RegretResult result;
  result.learnedSolveStatus = learned.status;
  result.learnedSolveSweeps = learned.iterations;
  result.policy.assign(static_cast<std::size_t>(S), 0);
  for (StateId s = 0; s < S; ++s) {
    if (mdp.isTerminal(s)) continue;
    const auto& tied = learned.optimalActions[static_cast<std::size_t>(s)];
    result.policy[static_cast<std::size_t>(s)] = tied.front();
    if (tied.size() > 1) ++result.tiedStates;
  }
  result.learnedHasTies = result.tiedStates > 0;

  PolicyEvaluationResult first =
      evaluatePolicy(mdp, Policy::deterministic(mdp, result.policy), trueReward, options.evaluation);
  // The unit of the rounding cuts: ρ(w*), from the solution passed in (or computed, for a hand-made one).
  const double scale =
      solved.optimal.valueScale > 0.0 ? solved.optimal.valueScale : valueScale(mdp, trueReward);
  result.stateRegret = stateRegret(mdp, optimal, scale, first.values, "first-index");
  result.regret = mu.dot(result.stateRegret);

  result.worstPolicy = result.policy;
  result.worstStateRegret = result.stateRegret;
  result.worstTieRegret = result.regret;
  if (!options.worstCaseTies || !result.learnedHasTies) return result;

  // Policy iteration for the minimiser over T̂(s) (see the comment at the top of the file).
  std::vector<ActionId> policy = result.policy;
  PolicyEvaluationResult current = std::move(first);
  result.worstCaseStatus = SolveStatus::IterationLimit;
  for (int iteration = 0; iteration < options.maxPolicyIterations; ++iteration) {
    bool changed = false;
    for (StateId s = 0; s < S; ++s) {
      if (mdp.isTerminal(s)) continue;
      const auto k = static_cast<std::size_t>(s);
      const double here = current.q(s, policy[k]);
      ActionId best = policy[k];
      double bestQ = here;
      for (const ActionId a : learned.optimalActions[k]) {
        if (current.q(s, a) < bestQ) {
          bestQ = current.q(s, a);
          best = a;
        }
      }
      if (best != policy[k] && bestQ < here - tolerance::kPolicyImprovement * scale) {
        policy[k] = best;
        changed = true;
      }
    }
    if (!changed) {
      result.worstCaseStatus = SolveStatus::Converged;
      break;
    }
    ++result.policyIterations;
    current = evaluatePolicy(mdp, Policy::deterministic(mdp, policy), trueReward, options.evaluation);
  }
  result.worstPolicy = policy;
  // Monotone in exact arithmetic; the max guards the ordering against rounding of the last solve.
  result.worstStateRegret =
      stateRegret(mdp, optimal, scale, current.values, "worst tied").cwiseMax(result.stateRegret);
  result.worstTieRegret = std::max(mu.dot(result.worstStateRegret), result.regret);
  return result;
}

RegretSummary evaluateRegrets(const EnvironmentFamily& family, const std::vector<SolvedEnvironment>& solved,
                              const std::vector<int>& environments, const Vector& learnedReward,
                              const RegretOptions& options, unsigned threads) {
  requireEqual(solved.size(), family.size(), "evaluateRegrets: number of solved environments vs family size");
  for (std::size_t i = 0; i < environments.size(); ++i) {
    const int k = environments[i];
    if (k < 0 || static_cast<std::size_t>(k) >= family.size())
      throwInvalid("evaluateRegrets: environment {} (entry {}) is out of range [0, {})", k, i, family.size());
  }
  RegretSummary summary;
  summary.environments = environments;
  summary.results.resize(environments.size());
  parallelFor(environments.size(), threads, [&](std::size_t i) {
    const auto k = static_cast<std::size_t>(environments[i]);
    summary.results[i] = evaluateRegret(family.mdps[k], solved[k], family.trueReward, learnedReward, options);
  });
  for (const RegretResult& r : summary.results) {
    summary.regrets.push_back(r.regret);
    summary.worstTieRegrets.push_back(r.worstTieRegret);
    if (r.learnedHasTies) ++summary.environmentsWithTies;
  }
  if (!environments.empty()) {
    double total = 0.0;
    double worst = 0.0;
    for (std::size_t i = 0; i < environments.size(); ++i) {
      total += summary.regrets[i];
      worst += summary.worstTieRegrets[i];
    }
    summary.meanRegret = total / static_cast<double>(environments.size());
    summary.meanWorstTieRegret = worst / static_cast<double>(environments.size());
  }
  return summary;
}

}  // namespace hscot
