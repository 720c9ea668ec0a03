#pragma once
// --max-memory GIB and --max-work STEPS, the limits a run's cost estimate is checked against before anything is
// allocated (config/CostEstimate.hpp), for every command that runs a config. Unset, the defaults of
// config/CostLimits.hpp (2 GiB, 10¹¹ steps).

#include "OptionChecks.hpp"

#include "hscot/config/CostLimits.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <optional>
#include <string>

namespace hscot::cli {

struct CostOptions {
  std::optional<double> maxMemoryGib;
  std::optional<double> maxWork;

  void add(CLI::App& command) {
    command
        .add_option("--max-memory", maxMemoryGib,
                    "GiB a run may use (default 2); a config whose estimate needs more is refused before it runs")
        ->check(numberIn(0.001, 1e6));
    command
        .add_option("--max-work", maxWork,
                    "steps of work a run may do (default 1e11, a few minutes); one more is refused before it runs")
        ->check(numberIn(1.0, 1e30));
  }

  [[nodiscard]] CostLimits limits() const {
    CostLimits limits;
    if (maxMemoryGib) limits.memoryBytes = *maxMemoryGib * 1024.0 * 1024.0 * 1024.0;
    if (maxWork) limits.workSteps = *maxWork;
    return limits;
  }
};

}  // namespace hscot::cli
