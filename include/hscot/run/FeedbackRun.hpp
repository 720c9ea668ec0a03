#pragma once
// One run of the feedback stage (`hscot feedback CONFIG`): generate the family, solve every member under w*, split
// it into training and held-out environments, generate the candidate atoms of the training environments, and build
// the constraint universe U with U_k. results/FeedbackResultJson.hpp writes the
// result as JSON (docs/feedback-json.md).

#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/constraints/Universe.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/run/TrainTestSplit.hpp"

namespace hscot {

struct FeedbackStageSeconds {
  double family = 0.0;      ///< generating the layouts
  double solve = 0.0;       ///< value iteration + successor features of every member
  double candidates = 0.0;  ///< trajectory pools and atoms (wall time)
  double universe = 0.0;    ///< rows, deduplication, redundancy removal, U_k
};

struct FeedbackRunResult {
  FeedbackConfig config;
  EnvironmentFamily family;
  TrainTestSplit split;
  CandidateAtoms candidates;
  ConstraintUniverse universe{1};
  FeedbackStageSeconds seconds;
};

/// Throws std::invalid_argument for an invalid config, and, before anything is allocated, for one whose cost estimate
/// exceeds config.limits (config/CostEstimate.hpp).
[[nodiscard]] FeedbackRunResult runFeedback(const FeedbackConfig& config);

}  // namespace hscot
