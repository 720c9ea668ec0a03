#pragma once
// The configuration of `hscot feedback`: which family, which seed, the train/held-out split, and every feedback
// setting. Read from TOML (docs/configs.md); every key has the paper's default; an unknown key, a wrong type or a bad
// value is an error naming the file, the key and the problem.
//
//   [environment]  family = "gridworld" (a named configuration or a family kind), seed = 1337, count = 0 (all
//                  members), heldout_fraction = 0.2, name (the family's; default: family), true_reward = [...], and
//                  any parameter of the family's kind (env/FamilyKind.hpp; `hscot env list`)
//   [feedback]     modalities = [...], trajs_per_state, max_horizon, segment_length (off unless given: 1..max_horizon),
//                  total_budget, correction_trials, equal_answers = "pair" | "none"
//   [feedback.demonstration]  candidates = "every-state" | "sampled-states" | "trajectories", count, length, tie_rows
//   [feedback.estop]          halt = "stay" | "truncate", rule = "best-halted-return" | "reference"
//   [feedback.teacher]        demonstration, comparison, estop, correction = "rational" | "boltzmann:β" |
//                             "mistake:p" | "skip:δ" | "equal:δ" | "myopic:γ'"  (feedback/TeacherModel.hpp)
//   [feedback.beta]           the same four: a Boltzmann teacher's β (inf = the rational teacher)
//   [run]          threads = 0 (every core)

#include "hscot/config/CostLimits.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FamilySpec.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace hscot {

/// The paper's GridWorld, resolved: the family a config names when it names none.
[[nodiscard]] FamilySpec defaultEnvironmentSpec();

struct FeedbackConfig {
  FamilySpec environment = defaultEnvironmentSpec();  ///< how to make the family
  /// A family built by the caller (Python's EnvironmentFamily objects), used as it is instead of making one from
  /// `environment`; its own spec describes it.
  std::shared_ptr<const EnvironmentFamily> given;
  std::uint64_t seed = 1337;
  int environments = 0;  ///< use the family's first `environments` members (0 = all of them)
  double heldoutFraction = 0.2;
  FeedbackSettings feedback;
  unsigned threads = 0;  ///< 0 = every core
  /// Not read from the file: the name its errors give it (the file's path, "<dict>"), and what a run of it may use
  /// (config/CostEstimate.hpp checks it before the run allocates anything).
  std::string source;
  CostLimits limits;
};

/// The family's name: the given family's, or the spec's.
[[nodiscard]] const std::string& familyName(const FeedbackConfig& config);
/// The family's record for result files (env/FamilyKind.hpp familyRecordJson).
[[nodiscard]] nlohmann::ordered_json familyRecordJson(const FeedbackConfig& config);

/// Parses TOML text; `source` names it in error messages and `folder` resolves relative environment.paths (empty:
/// the working directory). Throws std::invalid_argument.
[[nodiscard]] FeedbackConfig parseFeedbackConfig(std::string_view text, std::string_view source,
                                                 const std::filesystem::path& folder = {});
/// Reads and parses a file. Throws std::invalid_argument naming the file.
[[nodiscard]] FeedbackConfig readFeedbackConfig(const std::filesystem::path& path);

/// The [feedback] table as JSON, with the reader's key names and sub-tables (demonstration, estop, beta, teacher; β
/// null for every teacher but a Boltzmann one, an absent key in TOML): parseFeedbackConfig reads the same keys back
/// to the same settings.
[[nodiscard]] nlohmann::ordered_json feedbackTableJson(const FeedbackSettings& settings);

/// The settings a result file records (its "settings" object): {"environment": {"count", "heldout_fraction"},
/// "feedback": feedbackTableJson} — the [environment] keys that are not the family's, and the [feedback] table.
[[nodiscard]] nlohmann::ordered_json feedbackSettingsJson(const FeedbackConfig& config);

/// The configured family: the given one, or the spec's family made at the seed; cut to its first `environments`
/// members when that is set (a generated family makes only those, env/FamilyKind.hpp). Throws std::invalid_argument
/// when the family has fewer members.
[[nodiscard]] EnvironmentFamily makeConfiguredFamily(const FeedbackConfig& config);

}  // namespace hscot
