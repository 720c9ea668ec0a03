#include "hscot/run/FeedbackRun.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/Stopwatch.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <chrono>

namespace hscot {

FeedbackRunResult runFeedback(const FeedbackConfig& config) {
  config.feedback.validate();
  requireAffordable(config);  // before anything is allocated
  FeedbackRunResult result;
  result.config = config;

  auto start = StopwatchClock::now();
  result.family = makeConfiguredFamily(config);
  result.seconds.family = secondsSince(start);

  start = StopwatchClock::now();
  const std::vector<SolvedEnvironment> solved = solveFamily(result.family, config.threads);
  result.seconds.solve = secondsSince(start);

  result.split = configuredSplit(static_cast<int>(result.family.size()), config);
  start = StopwatchClock::now();
  result.candidates = generateCandidateAtoms(result.family, solved, result.split.training, config.feedback,
                                             config.seed, config.threads);
  result.seconds.candidates = secondsSince(start);

  start = StopwatchClock::now();
  const auto solver = makeDefaultLpSolver();
  result.universe = buildConstraintUniverse(result.candidates, static_cast<int>(result.family.trueReward.size()), *solver);
  result.seconds.universe = secondsSince(start);
  return result;
}

}  // namespace hscot
