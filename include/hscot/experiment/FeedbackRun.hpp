#pragma once
// One run of the feedback stage (`hscot feedback CONFIG`): generate the family, solve every member under w*, split
// it into training and held-out environments, generate the candidate atoms of the training environments, and build
// the constraint universe U with U_k. The result can be written as JSON (docs/feedback-json.md).

#include "hscot/constraints/Universe.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/experiment/FeedbackConfig.hpp"
#include "hscot/experiment/TrainTestSplit.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"

#include <nlohmann/json.hpp>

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

[[nodiscard]] FeedbackRunResult runFeedback(const FeedbackConfig& config);

/// The result as JSON: config, split, per-environment atoms (payloads, rows, the U elements they produce, the pool
/// trajectories they refer to), every row with provenance, U, U_k and the counts. No timings, so the same config
/// gives the same bytes whatever the thread count.
[[nodiscard]] nlohmann::ordered_json toJson(const FeedbackRunResult& result);

/// The settings part of a config as JSON (environment count, held-out fraction and every feedback setting; β = null
/// for the rational teacher): the "settings" object of the feedback JSON, echoed by every result file.
[[nodiscard]] nlohmann::ordered_json feedbackSettingsJson(const FeedbackConfig& config);

}  // namespace hscot
