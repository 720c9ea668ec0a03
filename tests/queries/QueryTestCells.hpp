#pragma once
// Small cells for the queries tests: the GridWorld cell of tests/data/queries/gridworld.toml with rankings added
// (every modality), run once per test binary, and its question pool.

#include "hscot/config/CellConfig.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/run/CellRun.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace hscot::testing {

/// An ordered JSON document as the reader sees a file: parsed again, keys unordered.
inline nlohmann::json parsed(const nlohmann::ordered_json& json) { return nlohmann::json::parse(json.dump()); }

/// The message of the std::invalid_argument `f` throws (fails the test when it throws none).
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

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
