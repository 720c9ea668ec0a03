#pragma once
// Asking the next questions when the reward is unknown (`hscot queries next STATE_DIR --strategy S --batch B`,
// docs/queries.md "Asking the next questions").
//
// The state: a question pool (candidates.json, every candidate query of the training environments) and the answers
// so far (answered.json). The current estimate ŵ is what the answers teach (queries/AnswerImport.hpp, max-margin,
// without any known reward). Each unanswered pool query q has a finite set of answer options o, each with
//   value_o  the features a respondent with reward w compares: the rational answer under w is argmax_o w·value_o
//   rows_o   the rows the answer would add (queries/AnswerRows.hpp)
// as its question defines them (QuestionDescriptor::options; src/queries/<Name>Question.cpp says each).
//
// Strategies (a registry: a strategy is its own file plus one entry in kStrategies, src/queries/ActiveQueries.cpp):
//   random          B unanswered queries uniformly (the "uniform queries" baseline)
//   volume-removal  the B queries whose answer is expected to remove the most of the feasible cone: with N points
//                   w_j of C ∩ B (analysis/ConeVolume.hpp coneSamples; N = kVolumeSamples), p_o the share of
//                   points whose rational answer is o and r_o the share satisfying rows_o,
//                     removal(q) = Σ_o p_o (1 − r_o)        (1 − Σ p_o² for a comparison)
//   max-min         the B queries closest to halving the cone through its centre ĉ = ŵ/‖ŵ‖: with o* = the rational
//                   answer at ĉ, the smallest margin min_{v ∈ rows_o*} v̂·ĉ (for a comparison |v̂·ĉ|: the distance of ĉ
//                   from the query's hyperplane); queries whose o* adds no row come last
//   hscot-estimate  HSCOT planned as if ŵ were true: the rational answers under ŵ of every pool query become atoms,
//                   their universe is built and HSCOT run on it; its first B atoms not yet answered are asked (then
//                   random ones, when HSCOT's set is exhausted)
//   verify          volume removal that checks the answers ŵ hangs on (src/queries/VerifyQueries.cpp has the rule):
//                   an answer i is suspect when relearning without it turns ŵ by more than kVerifyAngleDegrees;
//                   every second question asked (by the count of answers so far) goes to the most suspect answer,
//                   as the unanswered pool question whose answer is implied by it on the current cone and best
//                   predicts, over points of the cone of the other answers, on which side of answer i's rows w lies
//                   (a corroborating question); the other questions are volume removal's
// With no estimate yet (ŵ = 0) every strategy but random has nothing to go on and draws at random.
// The estimate (and the leave-one-out estimates of a strategy that asks for them) comes from the learner named to
// nextQueries (`queries next --learner`, default max-margin), as `answers import` would learn it.

#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace hscot {

inline constexpr int kVolumeSamples = 400;


/// What a strategy sees.
struct ActiveState {
  const QuerySet& pool;
  const std::vector<std::vector<AnswerOption>>& options;  ///< per pool query
  const std::vector<char>& answered;                      ///< per pool query
  const Matrix& rows;                                     ///< the answered rows (the current cone)
  const Vector& estimate;                                 ///< ŵ; zero when nothing is known yet
  std::size_t batch = 1;
  Rng& rng;
  LpSolver& solver;
  /// Per row of `rows`: the position of its answer in the pool's answers so far.
  std::span<const std::size_t> rowAnswer{};
  /// Per answer so far: the pool index of the query it answers.
  std::span<const std::size_t> answerQuery{};
  /// Per answer so far, for a strategy with `dependence`: ŵ learnt from every answer but that one (zero when
  /// nothing is learnt without it).
  std::span<const Vector> withoutAnswer{};
};

/// A verifying strategy's "materially": relearning without one answer turns ŵ by more than this angle.
inline constexpr double kVerifyAngleDegrees = 5.0;

struct QueryStrategyEntry {
  std::string_view name;
  std::string_view description;
  /// Up to `batch` distinct unanswered pool indices, in asking order.
  std::vector<std::size_t> (*pick)(const ActiveState& state) = nullptr;
  /// It reads the estimate, the answered rows and the answer options (all but random): nextQueries computes them,
  /// and draws at random instead while there is no estimate.
  bool informed = true;
  /// It reads ActiveState::withoutAnswer (one relearning per answer so far; informed strategies only).
  bool dependence = false;
};

[[nodiscard]] std::span<const QueryStrategyEntry> queryStrategyRegistry();
[[nodiscard]] const QueryStrategyEntry& queryStrategyNamed(std::string_view name);
[[nodiscard]] std::string queryStrategyNames();

/// The rational option under w (first among equal values).
[[nodiscard]] std::size_t rationalOption(const std::vector<AnswerOption>& options, const Vector& w);
/// `count` unanswered pool indices drawn uniformly, none of `taken`.
[[nodiscard]] std::vector<std::size_t> randomUnanswered(const ActiveState& state, std::size_t count,
                                                        const std::vector<std::size_t>& taken = {});

struct NextQueries {
  QuerySet batch;  ///< the pool's chosen queries, as a queries file (its own export id)
  std::vector<std::size_t> picked;  ///< their pool indices
  std::size_t answered = 0;
  std::size_t poolSize = 0;
};

/// The next `batch` questions by `strategy`, streams from Rng(seed).child("next", {answered}).
/// `learner` (learning/LearnerRegistry.hpp) learns the estimate from the answers so far.
[[nodiscard]] NextQueries nextQueries(const QuestionPool& pool, std::string_view strategy, std::size_t batch,
                                      std::uint64_t seed, std::string_view learner = "max-margin");

/// `hscot queries next DIR`: the next batch of DIR's question pool, written as DIR's queries.json, index.html and
/// pictures (queries/QueryExport.hpp writeQueryPage), and kept as DIR/batches/<export id>.json (answers to it stay
/// importable after the next batch); `lines` gets what was written.
[[nodiscard]] NextQueries askNextQueries(const std::filesystem::path& folder, std::string_view strategy,
                                         std::size_t batch, std::uint64_t seed, bool pictures,
                                         std::vector<std::string>* lines = nullptr,
                                         std::string_view learner = "max-margin");

namespace detail {
/// The entries of kStrategies (one file each).
QueryStrategyEntry randomQueries();
QueryStrategyEntry volumeRemovalQueries();
QueryStrategyEntry maxMinQueries();
QueryStrategyEntry hscotEstimateQueries();
QueryStrategyEntry verifyQueries();
/// Volume removal's pick (src/queries/VolumeRemovalQueries.cpp), for strategies built on it.
std::vector<std::size_t> pickByVolumeRemoval(const ActiveState& state);
}  // namespace detail

}  // namespace hscot
