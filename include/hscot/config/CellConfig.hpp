#pragma once
// The configuration of one experiment cell (`hscot run CONFIG`): the feedback stage's config (family, seed, split,
// feedback settings; FeedbackConfig.hpp), plus the teachers to compare, the learner and the evaluation. Read from TOML
// (docs/configs.md); every key defaults to the paper's setting; unknown keys, wrong types and bad values are errors
// naming the file and the key.
//
//   [cell]        name = "" (derived: "<family>-<modality>+<modality>...")
//   [environment] family, seed, count, heldout_fraction, name, true_reward, the family's parameters (FeedbackConfig)
//   [feedback]    ...                                            (FeedbackConfig)
//   [teaching]    methods = ["hscot", "uniform"] (teachers' names), uniform_trials = 10, cover_multiplicity = 3,
//                 expected_mistake_rate (unset), support_degrees = 0
//   [learner]     objective = "max-margin" (a learner's name), epsilon = 1e-6, uniform_epsilon (unset),
//                 zero_on_failure = false, unique = true (max-margin), penalty = 4 (soft-margin), beta = 10,
//                 mistake_rate = 0, samples = 1000, burn_in = 1000, chains = 4 (bayesian)
//   [evaluation]  start = "non-terminal" | "all-states" | "mdp-start", worst_case_ties = true, single_flips = false
//   [constraints] merge_opposite_rows = false (true: the authors' canonical key, v and −v one row; reproduction only)
//   [run]         threads = 0

#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

struct CellConfig {
  std::string name;  ///< empty: cellName() derives it
  FeedbackConfig base;
  std::vector<std::string> methods{"hscot", "uniform"};  ///< teachers by name (teaching/TeacherRegistry.hpp)
  int uniformTrials = 10;  ///< R, the trials of a repeated teacher
  int coverMultiplicity = 3;  ///< k of hscot-kfold (teaching.cover_multiplicity)
  double supportDegrees = 0.0;  ///< θ of hscot-kfold (teaching.support_degrees): attested elements
  /// teaching.expected_mistake_rate: when set, hscot-kfold takes k = coverMultiplicityFor(p, |U|) instead
  /// (teaching/KFoldHscot.hpp).
  std::optional<double> expectedMistakeRate;
  std::string learnerName = "max-margin";  ///< learner.objective, by name (learning/LearnerRegistry.hpp)
  LearnerOptions learner;  ///< the learner's options (its `objective` is set from learnerName when it runs)
  /// ε of the reference objectives for the uniform baseline only: the authors' GridWorld baseline hard-codes 1e-3
  /// (docs/reference-behaviour.md §8.2, §12.3; reference profile). Unset: the same learner as every other method.
  std::optional<double> uniformEpsilon;
  RegretOptions evaluation;
  /// evaluation.single_flips: for every run, relearn with each atom's answer flipped in turn and report how many of
  /// D's atoms a single wrong answer makes the learned reward depend on (run/SingleFlips.hpp).
  bool singleFlips = false;
  /// The authors' canonical key, which identifies v with −v, in the universe and the learner's deduplication
  /// (constraints/CanonicalKey.hpp KeySign::MergeOpposite): a defect kept only so that the reference profile
  /// reproduces the published demonstration bars (docs/reproduction.md).
  bool mergeOppositeRows = false;
};

/// The [teaching], [learner], [evaluation] and [constraints] tables as JSON, with the reader's key names
/// (uniform_epsilon: null when unset): {"teaching": {...}, "learner": {...}, "evaluation": {...}, "constraints": {...}}.
[[nodiscard]] nlohmann::ordered_json cellTablesJson(const CellConfig& config);

/// The configured name, or "<family>-<modalities joined by '+'>" (e.g. "gridworld-demonstration").
[[nodiscard]] std::string cellName(const CellConfig& config);

/// Parses TOML text; `source` names it in error messages, `folder` resolves relative environment.paths (empty: the
/// working directory). Throws std::invalid_argument.
[[nodiscard]] CellConfig parseCellConfig(std::string_view text, std::string_view source,
                                         const std::filesystem::path& folder = {});
/// Reads and parses a file. Throws std::invalid_argument naming the file.
[[nodiscard]] CellConfig readCellConfig(const std::filesystem::path& path);

}  // namespace hscot
