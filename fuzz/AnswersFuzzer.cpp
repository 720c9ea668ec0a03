// Fuzz target: the text of an answers file (docs/queries.md), read against a fixed export built here: a 3×3 grid
// (actions up, down, left, right; three colours; the goal at the bottom right) with one query of each modality. The
// placeholder EXPORT_ID in an input is replaced by the export's id, so the corpus reaches past the id check. An
// answers file that reads is written back and must read back the same; every answer's rows must be finite.
// Bad input is std::invalid_argument; anything else that escapes (another exception, a crash, UB, a leak) is a finding.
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

hscot::Mdp gridMdp() {
  hscot::MdpSpec spec;
  spec.name = "grid3";
  spec.numStates = 9;
  spec.numActions = 4;
  spec.actionNames = {"up", "down", "left", "right"};
  spec.features = hscot::Matrix::Zero(9, 3);
  const int dx[4] = {0, 0, -1, 1}, dy[4] = {-1, 1, 0, 0};
  for (int s = 0; s < 9; ++s) {
    const int x = s % 3, y = s / 3;
    spec.features(s, (x + 2 * y) % 3) = 1.0;
    spec.labels.push_back({x, y, -1});
    for (int a = 0; a < 4; ++a) {
      const int nx = x + dx[a], ny = y + dy[a];
      const bool inside = s != 8 && nx >= 0 && nx < 3 && ny >= 0 && ny < 3;
      spec.transitions.push_back({{inside ? ny * 3 + nx : s, 1.0}});
    }
  }
  spec.terminals = {8};
  return hscot::Mdp(spec);
}

struct Export {
  hscot::QuerySet set;
  hscot::SolvedEnvironment solved;
};

const Export& fixedExport() {
  static const Export e = [] {
    Export out{hscot::QuerySet{}, {}};
    hscot::QuerySet& set = out.set;
    set.title = "fuzz";
    set.featureNames = {"c0", "c1", "c2"};
    set.environments.push_back({0, 0, gridMdp()});
    const hscot::Trajectory a({0, 1, 2, 5}, {3, 3, 1}, false);
    const hscot::Trajectory b({0, 3, 6, 7}, {1, 1, 3}, false);
    hscot::Query demo{"q1", hscot::Modality::Demonstration, 0, "", 4, {}, 6};
    hscot::Query comparison{"q2", hscot::Modality::Comparison, 0, "", -1, {{"A", a}, {"B", b}}, 0};
    hscot::Query estop{"q3", hscot::Modality::EStop, 0, "", -1, {{"rollout", a}}, 0};
    hscot::Query correction{"q4", hscot::Modality::Correction, 0, "", -1, {{"rollout", b}}, 6};
    set.queries = {demo, comparison, estop, correction};
    set.exportId = hscot::queriesExportId(set);
    hscot::EnvironmentFamily family;
    family.trueReward = hscot::Vector::Ones(3);
    family.mdps.push_back(set.environments.front().mdp);
    out.solved = hscot::solveFamily(family, 1).front();
    return out;
  }();
  return e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Export& e = fixedExport();
  std::string text(hscot::fuzz::inputText(data, size));
  for (std::size_t at = text.find("EXPORT_ID"); at != std::string::npos; at = text.find("EXPORT_ID", at))
    text.replace(at, 9, e.set.exportId);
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
  if (reread->answers != sheet->answers || reread->respondent != sheet->respondent)
    hscot::fuzz::finding(kTarget, "the written answers read back different: " + written);
  for (const hscot::QueryAnswer& answer : sheet->answers)
    for (const hscot::Vector& row : hscot::answerRows(answer, *e.set.find(answer.id), e.set, &e.solved))
      if (!row.allFinite()) hscot::fuzz::finding(kTarget, "a non-finite row from " + written);
  return 0;
}
