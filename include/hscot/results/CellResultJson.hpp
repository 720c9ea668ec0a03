#pragma once
// The result file of one experiment cell (`hscot run`; docs/run.md "The result file"): config echo and version,
// universe sizes, per method the chosen atoms with rows and provenance, environments used, |D|, coverage, ŵ, learner
// status and margin, regrets per environment and their means (both tie rules), per trial of a repeated teacher. No
// timings, so the same config and seed give the same bytes whatever the thread count; timingsJson has them.

#include "hscot/config/CellConfig.hpp"
#include "hscot/run/CellRun.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace hscot {

/// How the trajectories the atoms refer to are recorded (docs/run.md "Trajectories"). Either way each one is stored
/// once per cell, in the top-level "trajectories" list, with its environment, pool index and rollout seed σ; atoms
/// name theirs by position in it ("trajectory_ids").
enum class TrajectoryRecord {
  Once,   ///< with its states and actions: the full record (the default)
  Seeds,  ///< without them: the smallest file; TrajectoryPool::trajectory redraws each from (MDP, start, σ)
};

[[nodiscard]] constexpr std::string_view toString(TrajectoryRecord record) {
  return record == TrajectoryRecord::Once ? "once" : "seeds";
}

/// "once" or "seeds" (the spelling of `hscot run --trajectories`); std::invalid_argument naming `where` otherwise.
[[nodiscard]] TrajectoryRecord parseTrajectoryRecord(std::string_view name, std::string_view where);

struct CellResultJsonOptions {
  TrajectoryRecord trajectories = TrajectoryRecord::Once;
};

[[nodiscard]] nlohmann::ordered_json toJson(const CellResult& result, const CellResultJsonOptions& options = {});

/// The config as recorded in the result file: family, seed-independent settings, methods, learner, evaluation.
/// (The seed is recorded beside it.) `options`: as for cellTablesJson (config/CellConfig.hpp).
[[nodiscard]] nlohmann::ordered_json cellConfigJson(const CellConfig& config,
                                                    const CellOptionLists& options = registryOptionLists());

/// A hash of the hscot version, the cell name, the seed and cellConfigJson: a result file whose "config_hash"
/// equals it was computed from this config (a sweep skips such cells when resumed).
[[nodiscard]] std::string cellConfigHash(const CellConfig& config,
                                         const CellOptionLists& options = registryOptionLists());

/// The pieces of a method run's record, shared with other result files (queries/AnswerImport.hpp): regrets per
/// environment and their means; the blind-spot summary; the learner's status, ŵ, margin and posterior.
[[nodiscard]] nlohmann::ordered_json regretJson(const RegretSummary& summary);
[[nodiscard]] nlohmann::ordered_json blindSpotSummaryJson(const BlindSpots& spots);
[[nodiscard]] nlohmann::ordered_json learnerResultJson(const LearnerResult& learned, std::size_t rows);

/// Seconds per stage and per method run (the `.timings.json` file beside the result).
[[nodiscard]] nlohmann::ordered_json timingsJson(const CellResult& result);

}  // namespace hscot
