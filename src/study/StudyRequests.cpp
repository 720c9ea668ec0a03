// The study server's requests (include/hscot/study/StudyRequests.hpp).

#include "hscot/study/StudyRequests.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/queries/QueryJson.hpp"

#include <fmt/format.h>

#include <random>

namespace hscot {
namespace study_requests_detail {

const nlohmann::json& requiredMember(const nlohmann::json& body, const char* key) {
  const auto it = body.find(key);
  if (it == body.end()) throw StudyRefusal(400, fmt::format("the request has no \"{}\"", key));
  return *it;
}

std::string requiredId(const nlohmann::json& body, const char* key) {
  const nlohmann::json& value = requiredMember(body, key);
  if (!value.is_string() || !isStudyId(value.get_ref<const std::string&>()))
    throw StudyRefusal(400, fmt::format("\"{}\" must be 1 to {} letters, digits, '-' or '_'", key, kStudyIdLength));
  return value.get<std::string>();
}

std::string htmlEscaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace study_requests_detail

bool isStudyId(std::string_view id) {
  if (id.empty() || id.size() > kStudyIdLength) return false;
  for (const char c : id) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                         c == '_';
    if (!allowed) return false;
  }
  return true;
}

std::string newRespondentId() {
  std::random_device device;
  const std::uint64_t value = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  return fmt::format("{:016x}", value);
}

StudySubmission parseStudySubmission(std::string_view body, const QuerySet& set) {
  using namespace study_requests_detail;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception&) {
    throw StudyRefusal(400, "the body is not JSON");
  }
  if (!json.is_object()) throw StudyRefusal(400, "the body is not a JSON object");
  for (const auto& [key, value] : json.items())
    if (key != "export_id" && key != "respondent" && key != "submission" && key != "answer")
      throw StudyRefusal(400, fmt::format("unknown key \"{}\"", printableText(key.substr(0, 40))));
  const nlohmann::json& exportId = requiredMember(json, "export_id");
  if (!exportId.is_string()) throw StudyRefusal(400, "\"export_id\" is not a string");
  if (exportId.get_ref<const std::string&>() != set.exportId)
    throw StudyRefusal(409, fmt::format("the answer is for export {}, this study serves export {}",
                                        printableText(exportId.get<std::string>()).substr(0, 40), set.exportId));
  StudySubmission submission;
  submission.respondent = requiredId(json, "respondent");
  submission.submission = requiredId(json, "submission");
  const nlohmann::json& entry = requiredMember(json, "answer");
  if (!entry.is_object()) throw StudyRefusal(400, "\"answer\" is not an answers.json entry (an object)");
  const auto id = entry.find("id");
  if (id == entry.end() || !id->is_string()) throw StudyRefusal(400, "the answer has no \"id\" string");
  if (!set.find(id->get<std::string>()))
    throw StudyRefusal(422, fmt::format("no query {} in this study", printableText(id->get<std::string>())));
  // The answers reader validates the entry, as it would in an answers.json.
  const nlohmann::json sheet = {{"format", kAnswersFormat}, {"version", kQueriesVersion},
                                {"export_id", set.exportId}, {"answers", nlohmann::json::array({entry})}};
  AnswerSheet read;
  try {
    read = answerSheetFromJson(sheet, "answer", set);
  } catch (const std::invalid_argument& e) {
    throw StudyRefusal(422, e.what());
  }
  if (read.answers.size() != 1) throw StudyRefusal(422, "the answer was not read");
  submission.queryId = read.answers.front().id;
  submission.seconds = read.answers.front().seconds;
  submission.answer = answerJson(read.answers.front()).dump();
  return submission;
}

nlohmann::ordered_json studyDescriptor(const std::string& respondent, const std::string& exportId,
                                       const std::vector<std::string>& saved) {
  return {{"respondent", respondent}, {"export_id", exportId}, {"answer_url", "/api/answers"}, {"saved", saved}};
}

nlohmann::ordered_json studyProgressJson(const std::vector<RespondentProgress>& progress, const QuerySet& set) {
  nlohmann::ordered_json respondents = nlohmann::ordered_json::array();
  std::size_t finished = 0;
  for (const RespondentProgress& p : progress) {
    respondents.push_back({{"respondent", p.respondent}, {"answered", p.answered}, {"of", set.queries.size()},
                           {"submissions", p.submissions}, {"last_answer_at", p.lastAnswerAt}});
    if (p.answered >= set.queries.size()) ++finished;
  }
  return {{"export_id", set.exportId}, {"queries", set.queries.size()}, {"respondents", std::move(respondents)},
          {"finished", finished}};
}

std::string studyProgressHtml(const std::vector<RespondentProgress>& progress, const QuerySet& set) {
  using study_requests_detail::htmlEscaped;
  std::size_t finished = 0;
  for (const RespondentProgress& p : progress)
    if (p.answered >= set.queries.size()) ++finished;
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Study progress</title>\n"
      "<style>body{{font-family:sans-serif;margin:2rem}}td,th{{padding:.2rem .8rem;text-align:left}}</style></head>\n"
      "<body><h1>{}</h1>\n<p>Export {}: {} questions; {} respondents, {} finished.</p>\n"
      "<table><tr><th>respondent</th><th>answered</th><th>submissions</th><th>last answer (UTC)</th></tr>\n",
      htmlEscaped(set.title.empty() ? "Study progress" : set.title), htmlEscaped(set.exportId), set.queries.size(),
      progress.size(), finished);
  for (const RespondentProgress& p : progress)
    html += fmt::format("<tr><td>{}</td><td>{} of {}</td><td>{}</td><td>{}</td></tr>\n", htmlEscaped(p.respondent),
                        p.answered, set.queries.size(), p.submissions, htmlEscaped(p.lastAnswerAt));
  html += "</table></body></html>\n";
  return html;
}

}  // namespace hscot
