#include "BlindSpotsAnalysis.hpp"

#include "Format.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/results/BlindSpotJson.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace hscot::cli {
namespace {

std::string directionText(const BlindSpots& spots) {
  if (spots.constantShiftInvisible && spots.linealityDimension == 1) return "1 (constant shift)";
  if (const std::optional<Vector> direction = singleBlindDirection(spots)) return formatVector(*direction, 3);
  if (spots.linealityDimension <= 0) return "-";
  return fmt::format("{}-dim{}", spots.linealityDimension, spots.constantShiftInvisible ? " incl. 1" : "");
}

void printAnalysis(const BlindSpotAnalysis& analysis) {
  fmt::print("{} seed {}: w* = {}\n", analysis.cell, analysis.seed, formatVector(analysis.trueReward, 4));
  fmt::print("{:<10} {:<13} {:>4} {:<17} {:>5} {:>5} {:>5} {:<6}  {:<28} {:>7} {:>9} {:>9}\n", "set", "modality", "env",
             "method", "rows", "dim C", "blind", "pinned", "blind directions", "angle°", "regret", "worst");
  for (const BlindSpotRow& row : analysis.rows) {
    const BlindSpots& s = row.spots;
    const AmbiguousReward* largest = s.largest < 0 ? nullptr : &s.extremes[static_cast<std::size_t>(s.largest)];
    const std::string angle =
        largest == nullptr ? "0" : fmt::format("{}{:.2f}", largest->capped ? "≥" : "", largest->angleDegrees);
    fmt::print("{:<10} {:<13} {:>4} {:<17} {:>5} {:>5} {:>5} {:<6}  {:<28} {:>7} {:>9.4f} {:>9.4f}{}\n", row.set,
               row.modality, row.environment < 0 ? std::string("-") : std::to_string(row.environment),
               row.method.empty() ? "-" : row.method, s.rows, s.coneDimension, s.linealityDimension,
               !s.truthFeasible ? "w*out" : s.pinned ? "yes" : "no", directionText(s), angle, row.largestRegret,
               row.worstRegret, s.complete ? "" : "  (an LP failed)");
  }
}

}  // namespace

void runBlindSpots(const BlindSpotRequest& request, const std::string& out) {
  const std::vector<BlindSpotAnalysis> analyses = analyzeBlindSpots(request);
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  for (const BlindSpotAnalysis& analysis : analyses) {
    printAnalysis(analysis);
    json.push_back(toJson(analysis));
  }
  const std::filesystem::path folder(out);
  writeFilesAtomically(
      {{folder / "blind-spots.json", json.dump(1) + "\n"}, {folder / "blind-spots.csv", toCsv(analyses)}});
  fmt::print("wrote {} and {}\n", (folder / "blind-spots.json").string(), (folder / "blind-spots.csv").string());
}

}  // namespace hscot::cli
