#pragma once
// The split of a family into training environments (used for teaching) and held-out ones (never seen while
// teaching, used to measure generalisation). As in the paper: ⌊K·(1 − heldoutFraction)⌋ training environments
// drawn uniformly without replacement (stream "split" of the root seed), both lists sorted ascending.

#include "hscot/config/FeedbackConfig.hpp"

#include <cstdint>
#include <vector>

namespace hscot {

struct TrainTestSplit {
  std::vector<int> training;  ///< family indices, ascending
  std::vector<int> heldOut;   ///< family indices, ascending
};

/// Throws std::invalid_argument unless 0 ≤ heldoutFraction < 1 and at least one environment is left to train on.
[[nodiscard]] TrainTestSplit splitEnvironments(int numEnvironments, double heldoutFraction, std::uint64_t seed);
/// The split a config asks for; its errors name the key ("environment.heldout_fraction: ...").
[[nodiscard]] TrainTestSplit configuredSplit(int numEnvironments, const FeedbackConfig& config);

}  // namespace hscot
