#pragma once
// Test support shared by the sweep tests: a 6-cell GridWorld sweep small enough for a debug build, and fresh
// folders for their results.

#include <filesystem>
#include <string>

namespace hscot::testing {

/// 3 feedback settings × seeds 5, 6 on 8 small GridWorld layouts, HSCOT and 2 uniform trials.
inline constexpr const char* kSmallSweep = R"(
[environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
[feedback]
trajs_per_state = 6
max_horizon = 30
total_budget = 60
[teaching]
methods = ["hscot", "uniform"]
uniform_trials = 2
[sweep]
modalities = [["demonstration"], ["comparison"], ["demonstration", "estop"]]
seeds = [5, 6]
)";

/// An empty temporary folder "hscot-<name>" (removed first if it exists); names must differ between tests, which
/// may run at the same time.
inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("hscot-" + name);
  std::filesystem::remove_all(folder);
  return folder;
}

}  // namespace hscot::testing
