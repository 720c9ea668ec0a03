#include "hscot/run/SolverDemo.hpp"

#include "hscot/core/Stopwatch.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace hscot {
namespace {

FamilySolveSummary summarize(const std::string& name, std::uint64_t seed, unsigned threads) {
  const auto start = StopwatchClock::now();
  const EnvironmentFamily family = makeEnvironmentFamily(name, seed);
  const std::vector<SolvedEnvironment> solved = solveFamily(family, threads);

  FamilySolveSummary summary;
  summary.name = name;
  summary.members = static_cast<int>(family.size());
  summary.minStates = std::numeric_limits<int>::max();
  summary.minValue = std::numeric_limits<double>::infinity();
  summary.maxValue = -std::numeric_limits<double>::infinity();
  const Vector& w = family.trueReward;
  summary.featureDim = static_cast<int>(w.size());
  for (std::size_t i = 0; i < family.size(); ++i) {
    const Mdp& mdp = family.mdps[i];
    const ValueIterationResult& vi = solved[i].optimal;
    const SuccessorFeatures& psi = solved[i].successorFeatures;
    summary.gamma = mdp.gamma();
    summary.minStates = std::min(summary.minStates, mdp.numStates());
    summary.maxStates = std::max(summary.maxStates, mdp.numStates());
    summary.meanIterations += vi.iterations;
    summary.maxIterations = std::max(summary.maxIterations, vi.iterations);
    summary.allConverged = summary.allConverged && vi.status == SolveStatus::Converged;
    const PolicyEvaluationResult greedy = evaluatePolicy(mdp, Policy::greedy(mdp, vi), w);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      if (mdp.isTerminal(s)) continue;
      summary.minValue = std::min(summary.minValue, vi.values(s));
      summary.maxValue = std::max(summary.maxValue, vi.values(s));
      if (vi.optimalActions[static_cast<std::size_t>(s)].size() > 1) summary.meanTiedStates += 1.0;
      summary.maxPolicyEvaluationError =
          std::max(summary.maxPolicyEvaluationError, std::abs(greedy.values(s) - vi.values(s)));
      for (ActionId a = 0; a < mdp.numActions(); ++a)
        summary.maxSuccessorFeatureError =
            std::max(summary.maxSuccessorFeatureError, std::abs(vi.q(s, a) - psi.at(s, a).dot(w)));
    }
  }
  summary.meanIterations /= static_cast<double>(family.size());
  summary.meanTiedStates /= static_cast<double>(family.size());
  summary.seconds = secondsSince(start);
  return summary;
}

}  // namespace

SolverDemoResult runSolverDemo(const SolverDemoOptions& options) {
  std::vector<std::string> names = options.families;
  if (names.empty())
    for (const RegistryEntry& entry : environmentRegistry()) names.push_back(entry.name);
  SolverDemoResult result;
  result.seed = options.seed;
  for (const std::string& name : names) result.families.push_back(summarize(name, options.seed, options.threads));
  return result;
}

nlohmann::ordered_json toJson(const SolverDemoResult& result) {
  nlohmann::ordered_json out;
  out["job"] = "solver-demo";
  out["seed"] = result.seed;
  out["families"] = nlohmann::ordered_json::array();
  for (const FamilySolveSummary& f : result.families) {
    nlohmann::ordered_json row;
    row["name"] = f.name;
    row["members"] = f.members;
    row["states"] = {f.minStates, f.maxStates};
    row["feature_dim"] = f.featureDim;
    row["gamma"] = f.gamma;
    row["value_iteration_sweeps_mean"] = f.meanIterations;
    row["value_iteration_sweeps_max"] = f.maxIterations;
    row["all_converged"] = f.allConverged;
    row["optimal_value_range"] = {f.minValue, f.maxValue};
    row["tied_states_mean"] = f.meanTiedStates;
    row["max_abs_q_minus_w_dot_psi"] = f.maxSuccessorFeatureError;
    row["max_abs_greedy_value_minus_optimal"] = f.maxPolicyEvaluationError;
    out["families"].push_back(std::move(row));
  }
  return out;
}

}  // namespace hscot
