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
// one of them makes the rest consistent). ŵ then comes from the soft-margin learner (unless the learner tolerates
// contradictions itself: soft-margin, bayesian, robust-em).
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
//
// Many respondents (importAnswerSheets; docs/queries.md "Many respondents"): every sheet is one respondent, learnt
// from alone (its agreement with the design, noise and held-out regret) and pooled (AnswerPooling), with Krippendorff's
// α between them (queries/RespondentAgreement.hpp).

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/feedback/NoiseCalibration.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/queries/Query.hpp"
#include "hscot/queries/RespondentAgreement.hpp"

#include <filesystem>
#include <optional>
#include <string_view>

namespace hscot {

inline constexpr int kDemonstrationRounds = 4;

/// How the answers of several respondents become one ŵ (`--pool`):
///   All            every respondent's answers together (contradictions as for one respondent: a minimal conflicting
///                  set and the soft-margin learner)
///   Majority       per query the most common answer (RespondentAgreement.hpp majorityAnswers; ties to the first
///                  respondent among the tied), learnt as one respondent's
///   NoiseWeighted  every answer, under the Bayesian learner with each respondent's own β: the rows of respondent r
///                  are scaled by s_r = min(β_r, β)/β (β the learner's bayes_beta). Every factor of that likelihood
///                  is a function of β·w·v (Bradley–Terry σ(β w·v), a demonstration's softmax over β w·v_b,
///                  Plackett–Luce over sums of rows), so the scaled rows give respondent r's factors at min(β_r, β)
///                  exactly. β_r is the respondent's Boltzmann estimate (β̂ of their comparisons) for a unit reward:
///                  β̂·‖w*‖ against w*, β̂ against ŵ/‖ŵ‖. The learner's β caps it: it is the most rationality the
///                  learner credits anybody with (a respondent with no disagreeing answer has β̂ at the search
///                  range's top), so only respondents whose answers show noise are down-weighted; one who answered no
///                  comparison A or B keeps β (s_r = 1).
enum class AnswerPooling { All, Majority, NoiseWeighted };
[[nodiscard]] AnswerPooling parseAnswerPooling(std::string_view name);
[[nodiscard]] std::string_view toString(AnswerPooling pooling);

struct AnswerLearningOptions {
  std::string learner = "max-margin";  ///< a learner's name
  LearnerOptions learnerOptions;
  std::uint64_t seed = 1;  ///< the G(D) estimate's and a stochastic learner's stream
  unsigned threads = 1;
  /// Demonstration ψ from the design's w* (exports of a teaching set) instead of the current estimate.
  bool demonstratorKnowsTruth = true;
  bool volume = true;  ///< estimate G(D)
  AnswerPooling pool = AnswerPooling::All;  ///< several respondents (importAnswerSheets)
  /// Per answer of learnFromAnswers: its rows are multiplied by this before the learner sees them (empty: 1 each;
  /// the noise-weighted pooling's β_r/β). Only the Bayesian learner's likelihood depends on a row's length.
  std::vector<double> answerScales;
};

struct LearnedAnswer {
  QueryAnswer answer;
  Modality modality = Modality::Comparison;
  std::vector<Vector> rows;
  std::optional<bool> agreesWithDesign;     ///< when the design has an answer for the query
  std::optional<bool> consistentWithTruth;  ///< when w* is known: every row holds for it
  std::string respondent;  ///< whose answer, when several respondents are pooled (else empty)
  /// An attention check of the design (queries/AttentionChecks.hpp): scored against its designed answer, never
  /// learnt from (its rows are implied by the teaching set's anyway; a careless answer would only cut the cone).
  bool attentionCheck = false;
};

struct AnswerLearning {
  std::string exportId;
  std::size_t queries = 0;  ///< the queries the answers could have answered
  std::vector<LearnedAnswer> answers;
  std::size_t skipped = 0;           ///< answers that are skips ("can't tell": no rows)
  std::size_t attentionChecks = 0;   ///< answers to attention checks
  std::size_t attentionPassed = 0;   ///< of them, equal to the designed answer
  std::string learner;  ///< the learner that gave ŵ (the soft-margin learner after a contradiction)
  LearnerResult learned;
  bool contradictory = false;
  std::vector<std::string> conflict;  ///< a minimal set of contradicting answers' ids (deletion filter)
  std::vector<std::size_t> conflictAnswers;  ///< their positions in `answers`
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

/// The answers of a learning that have a designed answer to compare with (skips have none), and of those the ones
/// equal to it.
struct DesignAgreement {
  std::size_t answers = 0;
  std::size_t agreeing = 0;
};
[[nodiscard]] DesignAgreement designAgreement(const AnswerLearning& learning);

/// One respondent of a many-respondent import: their answers learnt from alone.
struct RespondentLearning {
  std::string name;          ///< the sheet's respondent, or "respondent K" (K its 1-based position)
  std::size_t answers = 0;   ///< answers given (abstentions included); their agreement: designAgreement(learning)
  double betaScale = 1.0;    ///< the noise-weighted pooling's s_r = min(β_r, β)/β (1 in the other poolings)
  AnswerLearning learning;   ///< ŵ, noise and regrets from this respondent's answers alone (no G(D))
};

struct RespondentsLearning {
  AnswerPooling pool = AnswerPooling::All;
  std::vector<RespondentLearning> respondents;
  NominalAlpha agreement;  ///< Krippendorff's α over the queries answered by at least two respondents
  MajorityAnswers majority;  ///< the majority pooling's answers and ties (empty in the other poolings)
  AnswerLearning pooled;   ///< the pooled ŵ (answers labelled with their respondent when there are several)
};

/// Learns from each sheet alone and from them pooled (options.pool). Sheets already validated against `set`; the
/// same non-empty respondent name twice is an error.
[[nodiscard]] RespondentsLearning learnFromRespondents(const QuerySet& set, const std::vector<AnswerSheet>& sheets,
                                                       const QueryDesign* design, const AnswerLearningOptions& options);

/// LEARNED.json: toJson(pooled) with "pool", "respondents", "agreement" and, pooled by majority, "majority".
[[nodiscard]] nlohmann::ordered_json toJson(const RespondentsLearning& learning);

/// The folder-level import of several respondents' answer sheets (each one respondent; from files, or from a
/// study's database): each sheet is validated against the queries it answers (DIR/queries.json, or in a question
/// pool the batch of `queries next` its export id names), then learnt from (learnFromRespondents). In a question pool
/// the sheets are added to DIR/answered.json, per respondent (a respondent of the same name, or the unnamed one, gets
/// their answers added; an answer to a query they answered before is an error), and learning uses every respondent's
/// answers so far. Writes `out` atomically; on any error nothing is written.
[[nodiscard]] RespondentsLearning importAnswerSheets(const std::filesystem::path& folder,
                                                     const std::vector<AnswerSheet>& sheets,
                                                     const std::filesystem::path& out,
                                                     const AnswerLearningOptions& options);

/// importAnswerSheets of answers files (each one respondent); the same file twice is an error.
[[nodiscard]] RespondentsLearning importAnswerFiles(const std::filesystem::path& folder,
                                                    const std::vector<std::filesystem::path>& answers,
                                                    const std::filesystem::path& out,
                                                    const AnswerLearningOptions& options);

/// The folder-level import of one answers file: importAnswerFiles of it, its pooled learning.
[[nodiscard]] AnswerLearning importAnswers(const std::filesystem::path& folder, const std::filesystem::path& answers,
                                           const std::filesystem::path& out, const AnswerLearningOptions& options);

/// The folder's question pool (candidates.json) and answers so far (answered.json, empty when none), for `queries
/// next` and imports into a pool.
/// answered.json is an answers file (format hscot-answers) while one respondent has answered; with several it is
/// {"format": "hscot-pool-answers", "version": 1, "export_id", "respondents": [one hscot-answers object each]}.
struct QuestionPool {
  QuerySet candidates;
  std::vector<QueryAnswer> answered;  ///< every respondent's answers, respondent after respondent
  std::optional<QueryDesign> design;
  std::vector<AnswerSheet> sheets;    ///< per respondent
};
[[nodiscard]] QuestionPool readQuestionPool(const std::filesystem::path& folder);

}  // namespace hscot
