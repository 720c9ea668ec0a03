#pragma once
// Simulated respondents (`hscot answers simulate DIR --teacher T --seed S`): answers to a folder's queries from a
// known reward w* and a teacher model (feedback/TeacherModel.hpp), written in the answers file format, so the whole
// loop of export, answer, import and ask-again runs in tests and benchmarks.
//
// Per query, with returns and Q* under w* (query i's draws come from Rng(seed).child("respondent", {i}) of the
// query's place in the pool, so an answer does not depend on which other queries are asked):
//   demonstration  rational: an optimal action at s, uniform among the tied; boltzmann:β: a ~ softmax(β Q*(s,·));
//                  mistake:p: the rational action, replaced with probability p by another one, uniformly
//   comparison     the binary decision of the model on g = R(A) − R(B) (a tie, g = 0, is "equal")
//   estop          t*, the best halt time (feedback/EStop.hpp bestHalt) with gain g: stop at t* when the model
//                  decides for halting on g, else never; mistake:p replaces the rational answer by one of the L others
//   correction     the respondent's path: from the rollout's start, an optimal action at each state (the first of the
//                  tied) and its most likely successor, until a terminal state or max_length steps; offered when the
//                  model decides for it on g = R(path) − R(rollout), else "keep"
// Only rational, boltzmann:β and mistake:p are respondent models.

#include "hscot/feedback/TeacherModel.hpp"
#include "hscot/queries/Query.hpp"

#include <cstdint>
#include <filesystem>

namespace hscot {

/// Answers to every query of `set`; `place(i)` is query i's index for its stream (its place in the pool; i when the
/// queries are the whole pool). Throws std::invalid_argument for another teacher model or a reward of the wrong size.
[[nodiscard]] AnswerSheet simulateAnswers(const QuerySet& set, const Vector& trueReward, const TeacherModel& teacher,
                                          std::uint64_t seed, const std::vector<std::size_t>& places = {});

/// `hscot answers simulate DIR`: answers to DIR's queries.json from the true reward of DIR/design.json (in a question
/// pool, the queries' places in candidates.json seed them), written atomically to `out`.
AnswerSheet simulateAnswerFile(const std::filesystem::path& folder, const TeacherModel& teacher, std::uint64_t seed,
                               const std::filesystem::path& out);

/// The optimal path of the respondent above from `start` (at most `maxLength` steps), under `reward`.
[[nodiscard]] Trajectory optimalPath(const Mdp& mdp, const std::vector<std::vector<ActionId>>& optimalActions,
                                     StateId start, int maxLength);

}  // namespace hscot
