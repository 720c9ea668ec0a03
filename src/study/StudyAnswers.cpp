// A study's answers read back as answer sheets (include/hscot/study/StudyAnswers.hpp).

#include "hscot/study/StudyAnswers.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/study/StudyDatabase.hpp"

#include <algorithm>
#include <map>

namespace hscot {

std::vector<AnswerSheet> readStudyAnswers(const std::filesystem::path& folder) {
  const QuerySet set = readQuerySet(folder / "queries.json");
  const std::filesystem::path file = folder / kStudyDatabaseFile;
  const StudyDatabase database(file, set.exportId, StudyDatabase::Mode::OpenExisting);
  std::map<std::string, std::size_t> position;  // query id -> its place in queries.json
  for (std::size_t i = 0; i < set.queries.size(); ++i) position[set.queries[i].id] = i;
  std::map<std::string, std::vector<std::pair<std::size_t, nlohmann::json>>> entries;  // by respondent
  for (const StudyAnswerRow& row : database.currentAnswers()) {
    const auto at = position.find(row.queryId);
    if (at == position.end())
      throwInvalid("{}: answer {} is for query {}, which queries.json does not have", file.string(), row.seq,
                   row.queryId);
    nlohmann::json entry;
    try {
      entry = nlohmann::json::parse(row.answer);
    } catch (const nlohmann::json::exception&) {
      throwInvalid("{}: answer {} is not JSON", file.string(), row.seq);
    }
    entries[row.respondent].emplace_back(at->second, std::move(entry));
  }
  std::vector<AnswerSheet> sheets;
  for (auto& [respondent, answers] : entries) {
    std::sort(answers.begin(), answers.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    nlohmann::json list = nlohmann::json::array();
    for (auto& answer : answers) list.push_back(std::move(answer.second));
    const nlohmann::json sheet = {{"format", kAnswersFormat}, {"version", kQueriesVersion},
                                  {"export_id", set.exportId}, {"respondent", respondent}, {"answers", list}};
    sheets.push_back(answerSheetFromJson(sheet, file.string() + ": respondent " + respondent, set));
  }
  return sheets;
}

}  // namespace hscot
