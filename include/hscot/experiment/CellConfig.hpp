#pragma once
// The configuration of one experiment cell (`hscot run CONFIG`): the feedback stage's config (family, seed, split,
// feedback settings; FeedbackConfig.hpp), plus the teachers to compare, the learner and the evaluation. Read from TOML
// (docs/configs.md); every key defaults to the paper's setting; unknown keys, wrong types and bad values are errors
// naming the file and the key.
//
//   [cell]        name = "" (derived: "<family>-<modality>+<modality>...")
//   [environment] family, seed, count, heldout_fraction, name, true_reward, the family's parameters (FeedbackConfig)
//   [feedback]    ...                                            (FeedbackConfig)
//   [teaching]    methods = ["hscot", "uniform"], uniform_trials = 10
//   [learner]     objective = "max-margin", epsilon = 1e-6, uniform_epsilon (unset), zero_on_failure = false
//   [evaluation]  start = "non-terminal" | "all-states" | "mdp-start", worst_case_ties = true
//   [run]         threads = 0

#include "hscot/evaluation/Regret.hpp"
#include "hscot/experiment/FeedbackConfig.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

enum class TeachingMethod {
  Hscot,             ///< HSCOT, exact coverage (teaching/Hscot.hpp)
  HscotImplication,  ///< HSCOT with implication coverage and pruning (teaching/ImplicationHscot.hpp)
  Uniform,           ///< |D_HSCOT| atoms uniformly, R trials (teaching/UniformTeacher.hpp)
  ScotLargest,       ///< single-environment SCOT in the environment with the largest U_k (teaching/Scot.hpp)
  ScotRandom,        ///< single-environment SCOT in a uniformly drawn training environment
};

[[nodiscard]] std::string_view toString(TeachingMethod method);
[[nodiscard]] std::optional<TeachingMethod> teachingMethodFromString(std::string_view name);

struct CellConfig {
  std::string name;  ///< empty: cellName() derives it
  FeedbackConfig base;
  std::vector<TeachingMethod> methods{TeachingMethod::Hscot, TeachingMethod::Uniform};
  int uniformTrials = 10;  ///< R
  LearnerOptions learner;
  /// ε of the reference objectives for the uniform baseline only: the authors' GridWorld baseline hard-codes 1e-3
  /// (python-reference.md §8.2, §12.3; reference profile). Unset: the same learner as every other method.
  std::optional<double> uniformEpsilon;
  RegretOptions evaluation;
};

/// The configured name, or "<family>-<modalities joined by '+'>" (e.g. "gridworld-demonstration").
[[nodiscard]] std::string cellName(const CellConfig& config);

/// Parses TOML text; `source` names it in error messages, `folder` resolves relative environment.paths (empty: the
/// working directory). Throws std::invalid_argument.
[[nodiscard]] CellConfig parseCellConfig(std::string_view text, std::string_view source,
                                         const std::filesystem::path& folder = {});
/// Reads and parses a file. Throws std::invalid_argument naming the file.
[[nodiscard]] CellConfig readCellConfig(const std::filesystem::path& path);

}  // namespace hscot
