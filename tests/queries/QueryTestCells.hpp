#pragma once
// Small cells for the queries tests: the GridWorld cell of tests/data/queries/gridworld.toml with rankings added
// (every modality), run once per test binary, and its question pool.

#include "hscot/config/CellConfig.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/run/CellRun.hpp"

#include <string>

namespace hscot::testing {

/// The cell with `extraFeedback` lines appended to its [feedback] table (e.g. a teacher model).
inline CellConfig queriesTestConfig(const std::string& extraFeedback = "") {
  return parseCellConfig(R"([environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
seed = 3
[feedback]
modalities = ["demonstration", "comparison", "estop", "correction", "ranking"]
trajs_per_state = 6
max_horizon = 30
total_budget = 40
)" + extraFeedback + R"(
[teaching]
methods = ["hscot", "uniform"]
uniform_trials = 2
[run]
threads = 2
)",
                         "queries-test.toml");
}

inline const CellResult& queriesTestCell() {
  static const CellResult cell = runCell(queriesTestConfig());
  return cell;
}

inline const QueryExport& queriesTestPool() {
  static const QueryExport pool = exportQueries(queriesTestCell(), "candidates", 0, {{"kind", "test"}});
  return pool;
}

}  // namespace hscot::testing
