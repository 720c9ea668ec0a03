#pragma once
// Learning from people's answers (`hscot answers import DIR ANSWERS --out LEARNED.json`, docs/queries.md).
//
// Every answer is validated against the query it answers (queries/QueryJson.hpp) and turned into rows with
// provenance (query id, "answered"; queries/AnswerRows.hpp). The learner (learning/LearnerRegistry.hpp, default
// max-margin) learns ŵ from them; the report gives its status, G(D) (analysis/ConeVolume.hpp) and the blind-spot
// dimension (constraints/BlindSpots.hpp) of the answered rows.
//
// Contradictions: when the rows admit no non-zero w (the cone is {0}), the answers contradict each other. A small
// conflicting set is named by the deletion filter: go through the answers in order and drop each one whose removal
// leaves the rest still contradictory; what remains is a minimal set of answers that cannot all hold (removing any
// one of them makes the rest consistent). ŵ then comes from the soft-margin learner.
//
// With a known w* (design.json): each answer's agreement with the designed one (the same action, choice, stop step or
// path) and whether its rows hold for w*, and ŵ's regret on the query environments and the held-out ones.
//
// Demonstrations: the rows use the successor features ψ of the policy the demonstrator follows. For an exported
// teaching set that is the optimal policy of the design's w* (the paper's setting: the learner knows the
// demonstrator's ψ; the rows are then exactly the atoms' rows, queries/AnswerRows.hpp). Without a known w* (and always
// in a question pool of `hscot queries next`) it is the demonstrated policy π_D itself (Ng and Russell's condition for
// IRL: if π_D is optimal for w, then w·(ψ^{π_D}(s,a) − ψ^{π_D}(s,b)) ≥ 0 at every demonstrated (s, a)): the
// demonstrated action at every answered state, and elsewhere uniform actions at first, then the optimal action of
// the estimate ŵ learnt from all rows; repeated until that policy stops changing (at most kDemonstrationRounds).
// When every state is answered, π_D is known and one round is exact.
//
// Noise: the respondent's β (boltzmann:β) and mistake rate p (mistake:p) from their comparisons, by
// feedback/NoiseCalibration.hpp (respondentNoise below).

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/feedback/NoiseCalibration.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/queries/Query.hpp"

#include <filesystem>
#include <optional>

namespace hscot {

inline constexpr int kDemonstrationRounds = 4;

struct AnswerLearningOptions {
  std::string learner = "max-margin";  ///< a learner's name
  LearnerOptions learnerOptions;
  std::uint64_t seed = 1;  ///< the G(D) estimate's and a stochastic learner's stream
  unsigned threads = 1;
  /// Demonstration ψ from the design's w* (exports of a teaching set) instead of the current estimate.
  bool demonstratorKnowsTruth = true;
  bool volume = true;  ///< estimate G(D)
};

struct LearnedAnswer {
  QueryAnswer answer;
  Modality modality = Modality::Comparison;
  std::vector<Vector> rows;
  std::optional<bool> agreesWithDesign;     ///< when the design has an answer for the query
  std::optional<bool> consistentWithTruth;  ///< when w* is known: every row holds for it
};

struct AnswerLearning {
  std::string exportId;
  std::size_t queries = 0;  ///< the queries the answers could have answered
  std::vector<LearnedAnswer> answers;
  std::string learner;  ///< the learner that gave ŵ (the soft-margin learner after a contradiction)
  LearnerResult learned;
  bool contradictory = false;
  std::vector<std::string> conflict;  ///< a minimal set of contradicting answers' ids (deletion filter)
  BlindSpots blindSpots;
  std::optional<VolumeEstimate> volume;
  std::optional<Vector> trueReward;
  std::optional<RegretSummary> queryRegret;    ///< on the query environments, when w* is known
  std::optional<RegretSummary> heldOutRegret;  ///< on the design's held-out environments
  int demonstrationRounds = 0;  ///< estimate/ψ rounds run for demonstration rows (0: none needed)
  /// The respondent's β and mistake rate from the comparisons answered A or B, against w* when known, else ŵ/‖ŵ‖
  /// (respondentNoise).
  NoiseCalibration noise;
};

/// The gain g = w·v of each comparison answered A or B (its one row v = Φ(chosen) − Φ(other)), in answer order, and
/// their calibration: w = w* when known ("true_reward"), else ŵ/‖ŵ‖ ("learned"; no gains while ŵ = 0). Against ŵ
/// the estimates are biased towards a less noisy respondent: ŵ was fit to these answers (docs/queries.md).
[[nodiscard]] NoiseCalibration respondentNoise(const AnswerLearning& learning);

/// Learns from `answers` (already validated against `set`). `design` may be null.
[[nodiscard]] AnswerLearning learnFromAnswers(const QuerySet& set, const std::vector<QueryAnswer>& answers,
                                              const QueryDesign* design, const AnswerLearningOptions& options);

[[nodiscard]] nlohmann::ordered_json toJson(const AnswerLearning& learning);

/// The folder-level import: reads DIR's queries.json (and design.json when present), validates ANSWERS against it,
/// and learns. In a question pool (DIR has candidates.json) the answers are also added to DIR/answered.json (an answer
/// to a query already answered is an error), and learning uses every answer collected so far. Writes `out`
/// atomically; on any error nothing is written.
[[nodiscard]] AnswerLearning importAnswers(const std::filesystem::path& folder, const std::filesystem::path& answers,
                                           const std::filesystem::path& out, const AnswerLearningOptions& options);

/// The folder's question pool (candidates.json) and answers so far (answered.json, empty when none), for `queries
/// next` and imports into a pool.
struct QuestionPool {
  QuerySet candidates;
  std::vector<QueryAnswer> answered;
  std::optional<QueryDesign> design;
};
[[nodiscard]] QuestionPool readQuestionPool(const std::filesystem::path& folder);

}  // namespace hscot
