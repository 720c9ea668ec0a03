#include "hscot/analysis/TwoMdpAnalysis.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/GridArea.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/ReferenceNumbers.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <cmath>

namespace hscot {
namespace {

using analysis_detail::Json;

/// Every row of `implied` is implied by the cone of `by`.
bool gbecConeInside(const Matrix& by, const Matrix& implied, LpSolver& solver) {
  for (Eigen::Index i = 0; i < implied.rows(); ++i)
    if (!coneImplies(by, implied.row(i).transpose(), solver).implied()) return false;
  return true;
}

/// max over our rows of the distance to the nearest reference row (both unit).
double rowDeviation(const Matrix& ours, const Matrix& reference) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < ours.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < reference.rows(); ++j)
      best = std::min(best, (ours.row(i) - reference.row(j) / reference.row(j).norm()).norm());
    worst = std::max(worst, best);
  }
  if (ours.rows() != reference.rows()) worst = std::numeric_limits<double>::infinity();
  return worst;
}

}  // namespace

TwoMdpResult analyzeTwoMdp(const TwoMdpOptions& options) {
  if (options.gridResolution < 2) throwInvalid("analyzeTwoMdp: gridResolution {} must be at least 2", options.gridResolution);
  const EnvironmentFamily family = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(family, 1);
  const auto solver = makeDefaultLpSolver();
  TwoMdpResult result;
  result.trueReward = family.trueReward;
  result.gridResolution = options.gridResolution;
  const Matrix reference[2] = {Matrix{{0.0, -1.0}, {-0.321, 0.947079}}, Matrix{{0.0, -1.0}, {-0.999559, 0.029688}}};
  const std::vector<double> referenceMargins[2] = {{0.242536, 0.081716}, {0.242536, 0.962515}};
  const std::vector<double> referenceArea = referenceNumbers("/authors/two_mdp/grid_area");  // the authors' grid
  for (std::size_t k = 0; k < family.size(); ++k) {
    TwoMdpMember member{fmt::format("MDP {}", k + 1), family.layouts[k], family.mdps[k], solved[k], {}, 0, 0, {}, {}, {}, 0};
    member.gbec = optimalDemonstrationGbec(member.mdp, member.solved, family.trueReward, *solver);
    member.gridArea = squareGridFraction(member.gbec.keptRows, options.gridResolution);
    member.exactSquareArea = exactSquareFraction(member.gbec.keptRows);
    member.volume = coneVolume2d(member.gbec.keptRows);
    member.referenceRows = reference[k];
    member.referenceMargins = referenceMargins[k];
    member.referenceArea = referenceArea.at(static_cast<std::size_t>(k));
    result.rowDeviation.push_back(rowDeviation(member.gbec.keptRows, member.referenceRows));
    result.members.push_back(std::move(member));
  }
  result.firstInsideSecond = gbecConeInside(result.members[0].gbec.keptRows, result.members[1].gbec.keptRows, *solver);
  result.secondInsideFirst = gbecConeInside(result.members[1].gbec.keptRows, result.members[0].gbec.keptRows, *solver);
  return result;
}

nlohmann::ordered_json toJson(const TwoMdpResult& result) {
  using analysis_detail::gridJson;
  using analysis_detail::toJsonRows;
  using analysis_detail::toJsonVector;
  Json j;
  j["analysis"] = "two-mdp";
  j["true_reward"] = toJsonVector(result.trueReward);
  j["grid_resolution"] = result.gridResolution;
  Json members = Json::array();
  for (std::size_t k = 0; k < result.members.size(); ++k) {
    const TwoMdpMember& m = result.members[k];
    Json mj;
    mj["name"] = m.name;
    mj["grid"] = gridJson(m.layout, m.mdp, m.solved.optimal.optimalActions);
    mj["q"] = toJsonRows(m.solved.optimal.q);
    mj["gbec_rows"] = m.gbec.rows.rows();
    mj["kept_rows"] = toJsonRows(m.gbec.keptRows);
    mj["margins"] = m.gbec.margins;
    mj["true_reward_feasible"] = m.gbec.trueRewardFeasible;
    mj["grid_area"] = m.gridArea;
    mj["exact_square_area"] = m.exactSquareArea;
    mj["volume"] = analysis_detail::toJson(m.volume);
    mj["reference"] = {{"rows", toJsonRows(m.referenceRows)}, {"margins", m.referenceMargins}, {"grid_area", m.referenceArea}};
    mj["row_deviation"] = analysis_detail::number(result.rowDeviation[k]);
    members.push_back(mj);
  }
  j["members"] = members;
  j["gbec1_inside_gbec2"] = result.firstInsideSecond;
  j["gbec2_inside_gbec1"] = result.secondInsideFirst;
  return j;
}

std::string toCsv(const TwoMdpResult& result) {
  using analysis_detail::csvNumber;
  std::string out = "mdp,row,v1,v2,margin,grid_area,exact_square_area,G\n";
  for (std::size_t k = 0; k < result.members.size(); ++k) {
    const TwoMdpMember& m = result.members[k];
    for (Eigen::Index i = 0; i < m.gbec.keptRows.rows(); ++i)
      out += fmt::format("{},{},{},{},{},{},{},{}\n", k + 1, i, csvNumber(m.gbec.keptRows(i, 0)),
                         csvNumber(m.gbec.keptRows(i, 1)), csvNumber(m.gbec.margins[static_cast<std::size_t>(i)]),
                         csvNumber(m.gridArea), csvNumber(m.exactSquareArea), csvNumber(m.volume.value));
  }
  return out;
}

}  // namespace hscot
