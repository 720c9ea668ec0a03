// Fuzz target: the text of an answers file (docs/queries.md), read against the fixed export of FuzzExport.hpp (its
// placeholder EXPORT_ID replaced by the export's id). An answers file that reads is written back and must read back
// the same (answers, respondent, the shown order and its seed); every answer's rows must be finite.
// Bad input is std::invalid_argument; anything else that escapes (another exception, a crash, UB, a leak) is a finding.
#include "FuzzExport.hpp"
#include "FuzzSupport.hpp"

#include "hscot/core/JsonInput.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/QueryJson.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace {

constexpr std::string_view kTarget = "AnswersFuzzer";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const hscot::fuzz::Export& e = hscot::fuzz::fixedExport();
  const std::string text = hscot::fuzz::withExportId(hscot::fuzz::inputText(data, size));
  std::optional<hscot::AnswerSheet> sheet;
  try {
    sheet.emplace(hscot::answerSheetFromJson(hscot::parseJsonDocument(text, "fuzz"), "fuzz", e.set));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::rejected(error);
    return 0;
  }
  const std::string written = hscot::answerSheetJson(*sheet).dump();
  std::optional<hscot::AnswerSheet> reread;
  try {
    reread.emplace(hscot::answerSheetFromJson(hscot::parseJsonDocument(written, "written"), "written", e.set));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::finding(kTarget, std::string("the written answers do not read back: ") + error.what());
  }
  if (reread->answers != sheet->answers || reread->respondent != sheet->respondent ||
      reread->shownOrder != sheet->shownOrder || reread->orderSeed != sheet->orderSeed)
    hscot::fuzz::finding(kTarget, "the written answers read back different: " + written);
  for (const hscot::QueryAnswer& answer : sheet->answers)
    for (const hscot::Vector& row : hscot::answerRows(answer, *e.set.find(answer.id), e.set, &e.solved))
      if (!row.allFinite()) hscot::fuzz::finding(kTarget, "a non-finite row from " + written);
  return 0;
}
