#pragma once
// What a run may use: the limits its cost estimate (config/CostEstimate.hpp) is checked against before anything is
// allocated, and how a refusal says to raise them. Not config keys: the same config may run under other limits on
// another machine. The CLI's --max-memory GIB and --max-work STEPS set them, as Python's max_memory and max_work
// keywords do (docs/configs.md "Cost limits").

#include <string>

namespace hscot {

/// The memory a run may use by default: 2 GiB (the paper's sweeps peak at about 135 MiB a run, the 1,000-layout
/// family of configs/scale/ at about 540 MiB).
inline constexpr double kDefaultMaxMemoryBytes = 2.0 * 1024.0 * 1024.0 * 1024.0;
/// The work a run may do by default: 10¹¹ steps (a step is about one move of a rollout, some 2 ns: a few minutes).
inline constexpr double kDefaultMaxWorkSteps = 1e11;

struct CostLimits {
  double memoryBytes = kDefaultMaxMemoryBytes;
  double workSteps = kDefaultMaxWorkSteps;
  std::string memoryOption = "--max-memory GIB";  ///< what raises memoryBytes, as a refusal names it
  std::string workOption = "--max-work STEPS";    ///< what raises workSteps
};

}  // namespace hscot
