#pragma once
// The cost of a run, estimated from its config before anything is allocated: the memory held at its peak and the
// work it does, each a sum of terms (the formulas are in src/config/CostEstimate.cpp, beside the code; the feedback
// modalities' own are their descriptors' `cost`, feedback/ModalityTable.hpp). A run whose estimate exceeds its limits
// (config/CostLimits.hpp) is refused before it makes the family, with one line naming the config, the key its
// largest term grows with, and the option that raises the limit (docs/configs.md "Cost limits").
//
// The terms bound from above what the config fixes: members, states, pools, budgets, horizons, trials, chains. Two
// things only a run finds are assumed instead: U has at most d² + 16d elements (so a teaching set at most that many
// times k atoms; measured: at most 0.73·d²), and a regret evaluation, warm-started, takes at most 200 sweeps of value
// iteration (measured: 20 to 80).
//
// Work is counted in steps: a step is about one move of a random rollout (a categorical draw and d sums) or one
// successor's update in value iteration, some 2 ns on the 2-core AMD EPYC machine of docs/performance.md.

#include "hscot/config/CellConfig.hpp"
#include "hscot/config/CostLimits.hpp"
#include "hscot/config/FeedbackConfig.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// One term of an estimate: what it counts, its amount (bytes or steps), and the key it grows with most (the one
/// furthest above its default) with that key's value.
struct CostTerm {
  std::string what;
  double amount = 0.0;
  std::string key;
  double value = 0.0;
};

struct CostEstimate {
  std::vector<CostTerm> memory;  ///< bytes held at the peak
  std::vector<CostTerm> work;    ///< steps
  [[nodiscard]] double memoryBytes() const;
  [[nodiscard]] double workSteps() const;
  [[nodiscard]] const CostTerm& largestMemory() const;
  [[nodiscard]] const CostTerm& largestWork() const;
};

/// `hscot feedback`: the family, its solutions, the pools, the candidates and U; `atomsFile`: also the JSON of every
/// atom (--out).
[[nodiscard]] CostEstimate estimateFeedbackCost(const FeedbackConfig& config, bool atomsFile = false);
/// One cell: the feedback stage, every teacher's runs with their learning and evaluation, and the result file.
[[nodiscard]] CostEstimate estimateCellCost(const CellConfig& config);

/// Throws std::invalid_argument when the estimate exceeds a limit, memory first, naming the largest term's key:
///   "<source>: <key>: <value>: about 45.3 GiB of memory, 22.9 GiB of it for <what>, more than the 2 GiB a run may
///    use (raise it with --max-memory GIB)"
///   "<source>: <key>: <value>: about 2.25e+14 steps of work, 2.25e+14 of them for <what>, more than the 1e+11 a run
///    may do (raise it with --max-work STEPS)"
void requireWithinLimits(const CostEstimate& estimate, const CostLimits& limits, std::string_view source);
/// estimateCellCost checked against config.base.limits, naming config.base.source.
void requireAffordable(const CellConfig& config);
/// estimateFeedbackCost checked against config.limits, naming config.source.
void requireAffordable(const FeedbackConfig& config, bool atomsFile = false);

/// "512 KiB", "38.2 MiB", "2 GiB": three significant digits.
[[nodiscard]] std::string formatBytes(double bytes);

}  // namespace hscot
