#include "hscot/report/LearnerOutcomes.hpp"

#include "hscot/core/MarkdownText.hpp"

#include <fmt/format.h>

#include <set>
#include <sstream>

namespace hscot {
namespace {

/// Counts one run's learner record.
void addRun(MethodOutcomes& method, const nlohmann::json& learner, bool centring) {
  ++method.runs;
  const std::string status = learner.value("status", std::string("unknown"));
  ++method.statuses[status];
  if (learner.value("degenerate", false)) ++method.degenerate;
  if (!centring || (status != "separated" && status != "zero-margin-only")) return;
  ++method.centredEligible;
  if (!learner.value("centred", false)) ++method.notCentred;
  if (learner.value("face_dimension", -1) == 0) ++method.uniqueOptimum;
}

}  // namespace

void LearnerOutcomes::add(const nlohmann::json& result) {
  ++files;
  const nlohmann::json& config = result.at("config");
  const nlohmann::json learner = config.value("learner", nlohmann::json::object());
  // The centre is asked for by the max-margin learner with learner.unique (on by default).
  const bool centring =
      learner.value("objective", std::string("max-margin")) == "max-margin" && learner.value("unique", true);
  for (const auto& [name, entry] : result.at("methods").items()) {
    MethodOutcomes& method = methods[name];  // runs without a learner record (files of older versions) are skipped
    const auto addIfRecorded = [&](const nlohmann::json& run) {
      if (run.is_object() && run.contains("learner")) addRun(method, run.at("learner"), centring);
    };
    if (entry.contains("trials"))
      for (const nlohmann::json& trial : entry.at("trials")) addIfRecorded(trial);
    else if (entry.contains("result"))
      addIfRecorded(entry.at("result"));
  }
  const nlohmann::json& settings = config.at("settings");
  const nlohmann::json& feedback = settings.contains("feedback") ? settings.at("feedback") : settings;
  const nlohmann::json teachers = feedback.value("teacher", nlohmann::json::object());
  if (!result.contains("candidates")) return;
  for (const auto& [modality, candidates] : result.at("candidates").items()) {
    if (!candidates.is_object() || teachers.value(modality, std::string("rational")) != "rational") continue;
    const bool referenceRule =
        modality == "estop" &&
        feedback.value("estop", nlohmann::json::object()).value("rule", std::string("paper")) == "reference";
    (referenceRule ? referenceRuleAtoms : rationalAtoms) += candidates.value("atoms", std::size_t{0});
    (referenceRule ? referenceRuleInconsistent : rationalInconsistent) +=
        candidates.value("inconsistent_atoms", std::size_t{0});
  }
}

std::string LearnerOutcomes::section() const {
  std::set<std::string> statusNames;
  for (const auto& [name, method] : methods)
    for (const auto& [status, count] : method.statuses) statusNames.insert(status);
  std::ostringstream md;
  md << "\n## Learner outcomes (runs over all cells and seeds)\n\n| method | runs |";
  for (const std::string& status : statusNames) md << " " << markdownText(status) << " |";
  md << " degenerate ŵ | not centred | unique optimum |\n|---|---|";
  for (std::size_t i = 0; i < statusNames.size(); ++i) md << "---|";
  md << "---|---|---|\n";
  for (const auto& [name, method] : methods) {
    md << "| " << markdownText(name) << " | " << method.runs << " |";
    for (const std::string& status : statusNames) {
      const auto it = method.statuses.find(status);
      md << " " << (it == method.statuses.end() ? std::size_t{0} : it->second) << " |";
    }
    md << " " << method.degenerate << " |";
    if (method.centredEligible == 0) md << " – | – |\n";
    else md << " " << method.notCentred << " of " << method.centredEligible << " | " << method.uniqueOptimum << " |\n";
  }
  md << "\n*Degenerate ŵ*: fits whose ŵ no row sees (it lies in the lineality space of the taught cone, e.g. a "
        "constant reward under E-stops); they are never counted as consistent (status not-identified for the "
        "max-margin learner). *Not centred*: consistent max-margin fits whose optimal face's centre was not found, so ŵ is the LP "
        "backend's vertex (docs/learning.md); *unique optimum*: fits whose optimal face is a point. Candidate atoms of "
        "rational teachers that w* violates: "
     << rationalInconsistent << " of " << rationalAtoms << " in " << files << " result files";
  if (referenceRuleAtoms > 0)
    md << "; besides, E-stops halted by the authors' saturating rule (undiscounted returns, "
          "docs/reference-behaviour.md §4.6) that w* violates: "
       << referenceRuleInconsistent << " of " << referenceRuleAtoms;
  md << ".\n";
  return md.str();
}

}  // namespace hscot
