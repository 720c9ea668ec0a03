#pragma once
// Simulated respondents (`hscot answers simulate DIR --teacher T --seed S`): answers to a folder's queries from a
// known reward w* and a teacher model (feedback/TeacherModel.hpp), written in the answers file format, so the whole
// loop of export, answer, import and ask-again runs in tests and benchmarks.
//
// Per query, with returns and Q* under w*, the answer its question's respondent gives (QuestionDescriptor::simulate;
// src/queries/<Name>Question.cpp says each); query i's draws come from Rng(seed).child("respondent", {i}) of the
// query's place in the pool, so an answer does not depend on which other queries are asked.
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
