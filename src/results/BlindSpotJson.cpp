// JSON and CSV of a cell's blind spots (include/hscot/results/BlindSpotJson.hpp).

#include "hscot/results/BlindSpotJson.hpp"

#include "hscot/core/CsvField.hpp"
#include "hscot/core/CsvNumber.hpp"
#include "hscot/results/ResultJson.hpp"

#include <sstream>

namespace hscot {
namespace {

nlohmann::ordered_json rowJson(const BlindSpotRow& row) {
  nlohmann::ordered_json out;
  out["set"] = row.set;
  out["modality"] = row.modality;
  out["environment"] = row.environment < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(row.environment);
  if (!row.method.empty()) out["method"] = row.method;
  const nlohmann::ordered_json spots = blindSpotsJson(row.spots);  // a named object: items() only refers to it
  for (const auto& [key, value] : spots.items()) out[key] = value;
  out["largest_regret"] = row.largestRegret;
  out["worst_regret"] = row.worstRegret;
  out["worst_reward"] = row.worstReward.size() == 0 ? nlohmann::ordered_json(nullptr) : vectorJson(row.worstReward);
  return out;
}

}  // namespace

nlohmann::ordered_json blindSpotsJson(const BlindSpots& spots) {
  nlohmann::ordered_json out;
  out["rows"] = spots.rows;
  out["complete"] = spots.complete;
  out["cone_dimension"] = spots.coneDimension;
  out["blind_directions"] = spots.linealityDimension;
  nlohmann::ordered_json lineality = nlohmann::ordered_json::array();
  for (Eigen::Index c = 0; c < spots.lineality.cols(); ++c) lineality.push_back(vectorJson(spots.lineality.col(c)));
  out["lineality_basis"] = std::move(lineality);
  out["only_zero"] = spots.onlyZero;
  out["constant_shift_invisible"] = spots.constantShiftInvisible;
  out["true_reward_consistent"] = spots.truthKnown ? nlohmann::ordered_json(spots.truthFeasible) : nlohmann::ordered_json(nullptr);
  out["pinned"] = spots.pinned;
  nlohmann::ordered_json extremes = nlohmann::ordered_json::array();
  for (const AmbiguousReward& e : spots.extremes)
    extremes.push_back({{"weights", vectorJson(e.weights)},
                        {"direction", vectorJson(e.direction)},
                        {"angle_degrees", e.angleDegrees},
                        {"capped", e.capped}});
  out["extremes"] = std::move(extremes);
  out["largest"] = spots.largest < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(spots.largest);
  return out;
}

nlohmann::ordered_json toJson(const BlindSpotAnalysis& analysis) {
  nlohmann::ordered_json out;
  out["cell"] = analysis.cell;
  out["seed"] = analysis.seed;
  out["true_reward"] = vectorJson(analysis.trueReward);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const BlindSpotRow& row : analysis.rows) rows.push_back(rowJson(row));
  out["sets"] = std::move(rows);
  return out;
}

std::string toCsv(const std::vector<BlindSpotAnalysis>& analyses) {
  std::ostringstream csv;
  csv << "cell,seed,set,modality,environment,method,rows,cone_dimension,blind_directions,pinned,"
         "constant_shift_invisible,largest_ambiguity_degrees,largest_regret,worst_regret\n";
  for (const BlindSpotAnalysis& analysis : analyses) {
    for (const BlindSpotRow& row : analysis.rows) {
      const BlindSpots& s = row.spots;
      const double angle = s.largest < 0 ? 0.0 : s.extremes[static_cast<std::size_t>(s.largest)].angleDegrees;
      csv << csvField(analysis.cell) << ',' << analysis.seed << ',' << csvField(row.set) << ',' << row.modality << ','
          << (row.environment < 0 ? std::string() : std::to_string(row.environment)) << ','
          << csvField(row.method) << ','
          << s.rows << ',' << s.coneDimension << ',' << s.linealityDimension << ','
          << (s.pinned ? "true" : "false") << ',' << (s.constantShiftInvisible ? "true" : "false") << ','
          << csvNumber(angle) << ',' << csvNumber(row.largestRegret) << ',' << csvNumber(row.worstRegret) << '\n';
    }
  }
  return csv.str();
}

}  // namespace hscot
