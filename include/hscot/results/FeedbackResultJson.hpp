#pragma once
// The result file of the feedback stage (`hscot feedback`; docs/feedback-json.md).

#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/run/FeedbackRun.hpp"

#include <nlohmann/json.hpp>

namespace hscot {

/// The result as JSON: config, split, per-environment atoms (payloads, rows, the U elements they produce, the pool
/// trajectories they refer to), every row with provenance, U, U_k and the counts. No timings, so the same config
/// gives the same bytes whatever the thread count.
[[nodiscard]] nlohmann::ordered_json toJson(const FeedbackRunResult& result);

// Its "settings" object is config/FeedbackConfig.hpp's feedbackSettingsJson, written beside the reader it mirrors.

}  // namespace hscot
