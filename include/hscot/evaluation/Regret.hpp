#pragma once
// Regret of a learned reward ŵ (the paper's loss, Eq. (loss_multi), §6.1):
//   regret_k(ŵ) = Σ_s μ(s) ( V*(s; w*) − V^{π(ŵ)}(s; w*) ),
// where π(ŵ) is greedy in ŵ (value iteration under ŵ, mdp/ValueIteration.hpp) and V^{π(ŵ)}(·; w*) is its exact value
// under the true reward (mdp/PolicyEvaluation.hpp, LU). V* = SolvedEnvironment::optimal.values (value iteration under
// w*, within tolerance::kValueIteration·ρ(w*) of the optimum, ρ the value scale of mdp/ValueIteration.hpp). The paper's Loss over a set of environments is the mean of
// regret_k over them (evaluateRegrets).
//
// Start distribution μ (RegretStart):
//   UniformNonTerminal (default, the paper's and the authors' LavaWorld choice, docs/reference-behaviour.md §10.2),
//   AllStates          uniform over all S states including terminals (the authors' GridWorld choice, §10.1). Both
//                      conventions give terminals V = 0, so this is UniformNonTerminal × (S − #terminals)/S,
//   MdpStart           the MDP's own start distribution (Mdp::startDistribution()).
//
// Ties. ŵ often ties actions (a sparse ŵ, and ŵ = 0 ties everything), and which tied action a learner "would" take is
// not determined by ŵ. Two numbers are reported:
//   regret          first-index tie-breaking: the lowest action among ŵ's tied optimal actions (within
//                   ValueIterationOptions::tieTolerance), i.e. the authors' argmax (§10.1–10.2) and Policy::greedy;
//   worstTieRegret  the worst deterministic policy that is greedy in ŵ: π(s) ∈ T̂(s) (ŵ's tied set), minimising
//                   V^π(·; w*). One such policy is worst at every state at once (see src/evaluation/Regret.cpp), so
//                   worstTieRegret ≥ regret, with equality when ŵ has no ties.
// Both are ≥ 0: per-state values within tolerance::kRegretNegative·ρ(w*) below 0 are rounding and are clamped to 0; a
// larger negative means `solved` is not the solution of this MDP under w*, and throws std::invalid_argument.
// ŵ = c·w* (c > 0) gives π(ŵ) optimal under w*, so regret = 0 (to ties within tieTolerance·ρ(ŵ): a first-index action
// within δ = tieTolerance·ρ(ŵ) of the best under ŵ is taken as tied).

#include "hscot/core/EnumNames.hpp"
#include "hscot/core/Status.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/mdp/DiscountedSums.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <array>
#include <limits>
#include <string_view>
#include <vector>

namespace hscot {

enum class RegretStart {
  UniformNonTerminal,  ///< uniform over the non-terminal states (default)
  AllStates,           ///< uniform over all states, terminals (V = 0) included: the authors' GridWorld mean
  MdpStart,            ///< the MDP's start distribution
};

/// The names configs, Python and result files use.
inline constexpr std::array kRegretStartNames{
    EnumName<RegretStart>{RegretStart::UniformNonTerminal, "non-terminal"},
    EnumName<RegretStart>{RegretStart::AllStates, "all-states"},
    EnumName<RegretStart>{RegretStart::MdpStart, "mdp-start"},
};

/// "non-terminal", "all-states", "mdp-start": as configs, Python and result files spell it.
[[nodiscard]] constexpr std::string_view toString(RegretStart start) { return nameOf(kRegretStartNames, start); }

struct RegretOptions {
  RegretStart start = RegretStart::UniformNonTerminal;
  ValueIterationOptions learnedSolve;  ///< value iteration under ŵ; its tieTolerance defines ŵ's tied actions
  LinearSolveOptions evaluation;       ///< exact policy evaluation under w*
  bool worstCaseTies = true;           ///< compute worstTieRegret (one exact evaluation per policy-iteration step)
  int maxPolicyIterations = 10'000;    ///< cap of the worst-case policy iteration
  /// Start value iteration under ŵ from max_a ŵ·ψ*(s,a) (the w*-optimal policy's values under ŵ) instead of 0: the
  /// same answer to the stopping tolerance in fewer sweeps (src/evaluation/Regret.cpp). Off: the cold start.
  bool warmStart = true;
};

struct RegretResult {
  double regret = 0.0;          ///< Σ μ(s)(V*(s) − V^{π(ŵ)}(s)), first-index tie-breaking
  double worstTieRegret = 0.0;  ///< the same for the worst ŵ-greedy policy (= regret when !worstCaseTies)
  bool learnedHasTies = false;  ///< some non-terminal state has ≥ 2 actions tied under ŵ
  int tiedStates = 0;           ///< number of such states
  Vector stateRegret;           ///< V*(s) − V^{π(ŵ)}(s), S entries (0 at terminals), clamped at 0
  Vector worstStateRegret;      ///< the same for the worst ŵ-greedy policy
  std::vector<ActionId> policy;       ///< π(ŵ): the first tied action per state (0 at terminals)
  std::vector<ActionId> worstPolicy;  ///< the worst ŵ-greedy policy (= policy when !worstCaseTies)
  SolveStatus learnedSolveStatus = SolveStatus::Converged;  ///< value iteration under ŵ
  SolveStatus worstCaseStatus = SolveStatus::Converged;     ///< IterationLimit if policy iteration hit its cap
  int policyIterations = 0;  ///< improvement steps of the worst-case policy iteration
  int learnedSolveSweeps = 0;  ///< sweeps of the value iteration under ŵ
};

/// Regret of ŵ in one environment. `solved` must be the solution of `mdp` under `trueReward` (solveFamily). Throws
/// std::invalid_argument for weights of the wrong size or non-finite, a `solved` of another size, or a regret below
/// −kRegretNegative (see the header comment).
[[nodiscard]] RegretResult evaluateRegret(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                          const Vector& learnedReward, const RegretOptions& options = {});

struct RegretSummary {
  std::vector<int> environments;      ///< the family indices evaluated, in the order given
  std::vector<RegretResult> results;  ///< one per entry of `environments`
  std::vector<double> regrets;        ///< results[i].regret
  std::vector<double> worstTieRegrets;  ///< results[i].worstTieRegret
  double meanRegret = std::numeric_limits<double>::quiet_NaN();  ///< the paper's Loss; NaN for an empty list
  double meanWorstTieRegret = std::numeric_limits<double>::quiet_NaN();
  int environmentsWithTies = 0;  ///< results with learnedHasTies
};

/// evaluateRegret for each listed family index (e.g. the training and the held-out environments), in parallel
/// (core/Parallel.hpp, one slot per index, so the result does not depend on `threads`; 0 = every core), with the
/// family's true reward. `solved` = solveFamily(family). Throws std::invalid_argument for an index out of range or
/// `solved` of another size.
[[nodiscard]] RegretSummary evaluateRegrets(const EnvironmentFamily& family,
                                            const std::vector<SolvedEnvironment>& solved,
                                            const std::vector<int>& environments, const Vector& learnedReward,
                                            const RegretOptions& options = {}, unsigned threads = 0);

}  // namespace hscot
