#include "hscot/run/TrainTestSplit.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Rng.hpp"

#include <algorithm>
#include <cmath>

namespace hscot {

TrainTestSplit splitEnvironments(int numEnvironments, double heldoutFraction, std::uint64_t seed) {
  if (numEnvironments < 1) throwInvalid("the family has no environment to split");
  if (!(heldoutFraction >= 0.0 && heldoutFraction < 1.0))
    throwInvalid("heldout_fraction: {} is not in [0, 1)", heldoutFraction);
  // K·(1 − f) is rounded down, after absorbing floating-point noise such as 10·(1 − 0.3) = 6.999…: a fraction
  // is never meant to within a billionth of an environment.
  constexpr double kCountRounding = 1e-9;
  const auto trainCount =
      static_cast<std::size_t>(std::floor(numEnvironments * (1.0 - heldoutFraction) + kCountRounding));
  if (trainCount == 0)
    throwInvalid("heldout_fraction: {} of {} environment{} holds out all of them (⌊{} × (1 − {})⌋ = 0 for training)",
                 heldoutFraction, numEnvironments, numEnvironments == 1 ? "" : "s", numEnvironments, heldoutFraction);
  Rng rng = Rng(seed).child("split");
  std::vector<std::size_t> chosen = rng.sampleWithoutReplacement(static_cast<std::size_t>(numEnvironments), trainCount);
  std::sort(chosen.begin(), chosen.end());
  TrainTestSplit split;
  std::vector<bool> isTraining(static_cast<std::size_t>(numEnvironments), false);
  for (const std::size_t i : chosen) {
    split.training.push_back(static_cast<int>(i));
    isTraining[i] = true;
  }
  for (int i = 0; i < numEnvironments; ++i)
    if (!isTraining[static_cast<std::size_t>(i)]) split.heldOut.push_back(i);
  return split;
}

TrainTestSplit configuredSplit(int numEnvironments, const FeedbackConfig& config) {
  try {
    return splitEnvironments(numEnvironments, config.heldoutFraction, config.seed);
  } catch (const std::invalid_argument& error) {
    throwInvalid("environment.{}", error.what());
  }
}

}  // namespace hscot
