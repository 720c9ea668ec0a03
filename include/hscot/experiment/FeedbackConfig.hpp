#pragma once
// The configuration of `hscot feedback`: which family, which seed, the train/held-out split, and every feedback
// setting. Read from TOML (docs/configs.md); every key has the paper's default; an unknown key, a wrong type or a bad
// value is an error naming the file, the key and the problem.
//
//   [environment]  family = "gridworld", seed = 1337, count = 0 (all members), heldout_fraction = 0.2
//   [feedback]     modalities = [...], trajs_per_state, max_horizon, total_budget, correction_trials
//   [feedback.demonstration]  candidates = "every-state" | "sampled-states" | "trajectories", count, length, tie_rows
//   [feedback.estop]          halt = "stay" | "truncate", rule = "best-halted-return" | "reference"
//   [feedback.beta]           demonstration, comparison, estop, correction  (inf = the rational teacher)
//   [run]          threads = 0 (every core)

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hscot {

struct FeedbackConfig {
  std::string family = "gridworld";  ///< registry name
  std::uint64_t seed = 1337;
  int environments = 0;  ///< use the family's first `environments` members (0 = all of them)
  double heldoutFraction = 0.2;
  FeedbackSettings feedback;
  unsigned threads = 0;  ///< 0 = every core
};

/// Parses TOML text; `source` names it in error messages. Throws std::invalid_argument.
[[nodiscard]] FeedbackConfig parseFeedbackConfig(std::string_view text, std::string_view source);
/// Reads and parses a file. Throws std::invalid_argument naming the file.
[[nodiscard]] FeedbackConfig readFeedbackConfig(const std::filesystem::path& path);

/// The configured family: the registry family at the seed, cut to its first `environments` members when that is
/// set. Throws std::invalid_argument when the family has fewer members.
[[nodiscard]] EnvironmentFamily makeConfiguredFamily(const FeedbackConfig& config);

}  // namespace hscot
