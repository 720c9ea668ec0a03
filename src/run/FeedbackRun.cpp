#include "hscot/run/FeedbackRun.hpp"

#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <chrono>

namespace hscot {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

FeedbackRunResult runFeedback(const FeedbackConfig& config) {
  config.feedback.validate();
  FeedbackRunResult result;
  result.config = config;

  auto start = Clock::now();
  result.family = makeConfiguredFamily(config);
  result.seconds.family = secondsSince(start);

  start = Clock::now();
  const std::vector<SolvedEnvironment> solved = solveFamily(result.family, config.threads);
  result.seconds.solve = secondsSince(start);

  result.split = splitEnvironments(static_cast<int>(result.family.size()), config.heldoutFraction, config.seed);
  start = Clock::now();
  result.candidates = generateCandidateAtoms(result.family, solved, result.split.training, config.feedback,
                                             config.seed, config.threads);
  result.seconds.candidates = secondsSince(start);

  start = Clock::now();
  const auto solver = makeDefaultLpSolver();
  result.universe = buildConstraintUniverse(result.candidates, static_cast<int>(result.family.trueReward.size()), *solver);
  result.seconds.universe = secondsSince(start);
  return result;
}

}  // namespace hscot
