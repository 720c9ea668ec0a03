#pragma once
// The answers a study collected (DIR/answers.sqlite, study/StudyDatabase.hpp), read back as answer sheets for an
// import: one AnswerSheet per respondent (by respondent id) with its current answers only (the last stored per
// query), in queries.json's order, each validated against DIR/queries.json as an answers.json would be.

#include "hscot/queries/Query.hpp"

#include <filesystem>
#include <vector>

namespace hscot {

/// Throws std::invalid_argument naming the file: no queries.json or no answers.sqlite, a damaged database, another
/// export's database, a stored answer that no longer validates.
[[nodiscard]] std::vector<AnswerSheet> readStudyAnswers(const std::filesystem::path& folder);

}  // namespace hscot
