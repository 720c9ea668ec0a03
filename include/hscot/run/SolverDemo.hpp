#pragma once
// The solver demo: generate named families, solve every member, and cross-check the solvers against each other
//   (1) Q*(s,a) = w*·ψ(s,a) on every non-terminal state (value iteration vs successor features), and
//   (2) V^{π_greedy} = V* (exact policy evaluation of the greedy policy vs value iteration).
// It is the main job of `hscot demo` until the teaching pipeline exists.

#include "hscot/core/Status.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct FamilySolveSummary {
  std::string name;
  int members = 0;
  int minStates = 0;
  int maxStates = 0;
  int featureDim = 0;
  double gamma = 0.0;
  double meanIterations = 0.0;        ///< value-iteration sweeps, mean over members
  int maxIterations = 0;
  double minValue = 0.0;              ///< smallest V*(s) over members and non-terminal states
  double maxValue = 0.0;
  double meanTiedStates = 0.0;        ///< non-terminal states with more than one optimal action, per member
  double maxSuccessorFeatureError = 0.0;  ///< max |Q*(s,a) − w*·ψ(s,a)|
  double maxPolicyEvaluationError = 0.0;  ///< max |V^{greedy}(s) − V*(s)|
  bool allConverged = true;
  double seconds = 0.0;               ///< wall time of generation + solving
};

struct SolverDemoOptions {
  std::vector<std::string> families;  ///< registry names; empty = every registered family
  std::uint64_t seed = 1337;
  unsigned threads = 0;               ///< 0 = every core
};

struct SolverDemoResult {
  std::uint64_t seed = 0;
  std::vector<FamilySolveSummary> families;
};

[[nodiscard]] SolverDemoResult runSolverDemo(const SolverDemoOptions& options);

/// The result as JSON (the root seed recorded). Timings are left out, so the same seed gives the same bytes.
[[nodiscard]] nlohmann::ordered_json toJson(const SolverDemoResult& result);

}  // namespace hscot
