#pragma once
// What a respondent's browser sends the study server and what it gets back (docs/queries.md "The study server").
//
// POST /api/answers, body (at most kStudyBodyLimit bytes):
//   {"export_id": "<queries.json's>", "respondent": "<id>", "submission": "<id>", "answer": <one answers.json entry>}
// Ids (respondent, submission): 1..64 of letters, digits, '-' and '_'. The entry is validated against queries.json by
// the answers reader (queries/QueryJson.hpp answerSheetFromJson: its query exists, the answer is of its kind and legal
// in its environment) and stored in its canonical form (answerJson), so a retried body is the same text.

#include "hscot/queries/Query.hpp"
#include "hscot/study/StudyDatabase.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

inline constexpr std::size_t kStudyBodyLimit = 64 * 1024;
inline constexpr std::size_t kStudyIdLength = 64;

/// A request the server refuses: the HTTP status (4xx) and the reason, logged and sent back as {"error": reason}.
class StudyRefusal : public std::invalid_argument {
 public:
  StudyRefusal(int status, const std::string& reason) : std::invalid_argument(reason), status_(status) {}
  [[nodiscard]] int status() const { return status_; }

 private:
  int status_;
};

/// 1..kStudyIdLength letters, digits, '-' and '_'.
[[nodiscard]] bool isStudyId(std::string_view id);
/// A fresh respondent id: 16 hex digits from std::random_device (not reproducible, and need not be).
[[nodiscard]] std::string newRespondentId();

/// The body of POST /api/answers, checked against the folder's queries; throws StudyRefusal: 400 malformed JSON, a
/// missing or unknown key, a bad id; 409 another export's id; 422 an unknown query id or an invalid answer.
[[nodiscard]] StudySubmission parseStudySubmission(std::string_view body, const QuerySet& set);

/// The study descriptor the page is served with (its element #hscot-study):
/// {"respondent": id, "export_id": ..., "answer_url": "/api/answers", "saved": [the query ids it has answered]}.
[[nodiscard]] nlohmann::ordered_json studyDescriptor(const std::string& respondent, const std::string& exportId,
                                                     const std::vector<std::string>& saved);

/// GET /api/progress: {"export_id", "queries": N, "respondents": [{"respondent", "answered", "submissions",
/// "last_answer_at"}], "finished": respondents with every query answered}.
[[nodiscard]] nlohmann::ordered_json studyProgressJson(const std::vector<RespondentProgress>& progress,
                                                       const QuerySet& set);
/// GET /progress: the same as a small HTML page (every text escaped).
[[nodiscard]] std::string studyProgressHtml(const std::vector<RespondentProgress>& progress, const QuerySet& set);

}  // namespace hscot
