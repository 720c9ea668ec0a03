#pragma once
// The configuration of one experiment cell (`hscot run CONFIG`): the feedback stage's config (family, seed, split,
// feedback settings; FeedbackConfig.hpp), plus the teachers to compare, the learner and the evaluation. Read from TOML
// (docs/configs.md); every key defaults to the paper's setting; unknown keys, wrong types and bad values are errors
// naming the file and the key.
//
//   [cell]        name = "" (derived: "<family>-<modality>+<modality>...")
//   [environment] family, seed, count, heldout_fraction, name, true_reward, the family's parameters (FeedbackConfig)
//   [feedback]    ...                                            (FeedbackConfig)
//   [teaching]    methods = ["hscot", "uniform"] (teachers' names), and every teacher's options (teacherOptions():
//                 uniform_trials, cover_multiplicity, support_degrees, expected_mistake_rate)
//   [learner]     objective = "max-margin" (a learner's name), and every learner's options (learnerOptions():
//                 epsilon, uniform_epsilon, zero_on_failure, unique, penalty, beta, mistake_rate, samples, ...)
//   [evaluation]  start = "non-terminal" | "all-states" | "mdp-start", worst_case_ties = true, single_flips = false
//   [constraints] merge_opposite_rows = false (true: the authors' canonical key, v and −v one row; reproduction only)
//   [run]         threads = 0

#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/core/OptionTable.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/teaching/TeacherOptions.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// [study]: what the answering page of an export of this cell tells and asks a person (docs/queries.md "Running a
/// study"). Texts are shown as text (never as HTML); a blank line starts a new paragraph.
struct StudySettings {
  std::string title;         ///< the page's heading (empty: the export's title)
  std::string instructions;  ///< shown before the first question, and on request
  std::string consent;       ///< shown before the first question; the respondent agrees before answering
  bool shuffle = true;       ///< each respondent sees the questions in their own seeded order
  int attentionChecks = 0;   ///< comparisons with an answer every consistent reward agrees on, mixed in
  bool operator==(const StudySettings&) const = default;
};
inline constexpr std::size_t kMaxStudyTextLength = 20'000;  ///< characters of one study text
inline constexpr int kMaxAttentionChecks = 20;

struct CellConfig {
  std::string name;  ///< empty: cellName() derives it
  FeedbackConfig base;
  std::vector<std::string> methods{"hscot", "uniform"};  ///< teachers by name (teaching/TeacherRegistry.hpp)
  TeacherOptions teaching;  ///< the rest of [teaching]: the teachers' options
  std::string learnerName = "max-margin";  ///< learner.objective, by name (learning/LearnerRegistry.hpp)
  LearnerOptions learner;  ///< the rest of [learner] (its `objective` is set from learnerName when it runs)
  RegretOptions evaluation;
  /// evaluation.single_flips: for every run, relearn with each atom's answer flipped in turn and report how many of
  /// D's atoms a single wrong answer makes the learned reward depend on (run/SingleFlips.hpp).
  bool singleFlips = false;
  /// The authors' canonical key, which identifies v with −v, in the universe and the learner's deduplication
  /// (constraints/CanonicalKey.hpp KeySign::MergeOpposite): a defect kept only so that the reference profile
  /// reproduces the published demonstration bars (docs/reproduction.md).
  bool mergeOppositeRows = false;
  /// [study], when the config has one (echoed only then, so other configs hash as before).
  std::optional<StudySettings> study{};
};

/// The options the [teaching] and [learner] tables hold besides "methods" and "objective": every teacher's and every
/// learner's (registryOptionLists()). A test passes lists with an option added, to see that a config which does not
/// set it reads, echoes and hashes as before (the echo rule, core/OptionTable.hpp).
struct CellOptionLists {
  const OptionList<TeacherOptions>* teaching = nullptr;
  const OptionList<LearnerOptions>* learner = nullptr;
};

/// teacherOptions() and learnerOptions().
[[nodiscard]] CellOptionLists registryOptionLists();

/// The [teaching], [learner], [evaluation] and [constraints] tables as JSON, with the reader's key names:
/// {"teaching": {...}, "learner": {...}, "evaluation": {...}, "constraints": {...}}. The options of the first two
/// follow the echo rule of core/OptionTable.hpp (an unset optional one, e.g. uniform_epsilon, is null).
[[nodiscard]] nlohmann::ordered_json cellTablesJson(const CellConfig& config,
                                                    const CellOptionLists& options = registryOptionLists());

/// The configured name, or "<family>-<modalities joined by '+'>" (e.g. "gridworld-demonstration").
[[nodiscard]] std::string cellName(const CellConfig& config);

/// Parses TOML text; `source` names it in error messages, `folder` resolves relative environment.paths (empty: the
/// working directory). Throws std::invalid_argument.
[[nodiscard]] CellConfig parseCellConfig(std::string_view text, std::string_view source,
                                         const std::filesystem::path& folder = {},
                                         const CellOptionLists& options = registryOptionLists());
/// Reads and parses a file. Throws std::invalid_argument naming the file.
[[nodiscard]] CellConfig readCellConfig(const std::filesystem::path& path);

}  // namespace hscot
