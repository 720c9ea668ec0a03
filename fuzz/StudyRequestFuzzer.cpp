// Fuzz target: the body of the study server's POST /api/answers (include/hscot/study/StudyRequests.hpp), read against
// the fixed export of FuzzExport.hpp (its placeholder EXPORT_ID replaced by the export's id). A body is either refused
// with a StudyRefusal of a 4xx status, or gives a submission whose ids are study ids and whose stored answer (its
// canonical JSON text) is read by the answers reader as the same answer again. Anything else that escapes (another
// exception, a crash, UB, a leak) is a finding.
#include "FuzzExport.hpp"
#include "FuzzSupport.hpp"

#include "hscot/core/JsonInput.hpp"
#include "hscot/study/StudyRequests.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace {
constexpr std::string_view kTarget = "StudyRequestFuzzer";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const hscot::fuzz::Export& e = hscot::fuzz::fixedExport();
  const std::string body = hscot::fuzz::withExportId(hscot::fuzz::inputText(data, size));
  std::optional<hscot::StudySubmission> submission;
  try {
    submission.emplace(hscot::parseStudySubmission(body, e.set));
  } catch (const hscot::StudyRefusal& refusal) {
    if (refusal.status() < 400 || refusal.status() > 499)
      hscot::fuzz::finding(kTarget, "a refusal with status " + std::to_string(refusal.status()));
    hscot::fuzz::rejected(refusal);
    return 0;
  }
  if (!hscot::isStudyId(submission->respondent) || !hscot::isStudyId(submission->submission))
    hscot::fuzz::finding(kTarget, "an accepted submission with a bad id: " + body);
  // The stored answer is an answers.json entry that reads back as itself.
  const std::string sheet = "{\"format\":\"hscot-answers\",\"version\":1,\"export_id\":\"" + e.set.exportId +
                            "\",\"answers\":[" + submission->answer + "]}";
  try {
    const hscot::AnswerSheet read = hscot::answerSheetFromJson(hscot::parseJsonDocument(sheet, "stored"), "stored", e.set);
    if (read.answers.size() != 1 || read.answers.front().id != submission->queryId ||
        hscot::answerJson(read.answers.front()).dump() != submission->answer)
      hscot::fuzz::finding(kTarget, "the stored answer does not read back as itself: " + submission->answer);
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::finding(kTarget, std::string("the stored answer does not read: ") + error.what());
  }
  return 0;
}
