#pragma once
// The paper's two-MDP example (Fig. 4; env/TwoMdpExample.hpp): the gBEC of each MDP from all optimal demonstrations
// (analysis/Gbec.hpp), its irredundant rows and their margins w*·v, its area, and whether gBEC_1 ⊊ gBEC_2.
//
// Areas: the authors' measure (fraction of a 400 × 400 grid on [−1, 1]², analysis/GridArea.hpp), its exact value
// area(gBEC ∩ [−1, 1]²)/4, and G = the exact fraction of the unit disk (arcs). Inclusion gBEC_1 ⊆ gBEC_2 holds when
// every irredundant row of MDP 2 is implied by MDP 1's rows (an LP each: constraints/ConeImplication.hpp), strictly
// when some row of MDP 1 is not implied by MDP 2's.
// The authors' stored values (docs/reference-behaviour.md §13.2) are part of the result, for the comparison.
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/analysis/Gbec.hpp"
#include "hscot/env/GridLayout.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hscot {

struct TwoMdpOptions {
  int gridResolution = 400;  ///< the authors' grid: n × n points on [−1, 1]²
};

struct TwoMdpMember {
  std::string name;
  GridLayout layout;
  Mdp mdp;
  SolvedEnvironment solved;
  Gbec gbec;
  double gridArea = 0.0;         ///< the authors' measure: fraction of the n × n grid on [−1, 1]²
  double exactSquareArea = 0.0;  ///< area(gBEC ∩ [−1, 1]²) / 4
  VolumeEstimate volume;         ///< G: exact fraction of the unit disk
  // The authors' values (§13.2).
  Matrix referenceRows;
  std::vector<double> referenceMargins;
  double referenceArea = 0.0;
};

struct TwoMdpResult {
  Vector trueReward;
  std::vector<TwoMdpMember> members;  ///< MDP 1, MDP 2
  bool firstInsideSecond = false;     ///< gBEC_1 ⊆ gBEC_2
  bool secondInsideFirst = false;     ///< gBEC_2 ⊆ gBEC_1
  int gridResolution = 400;
  /// The largest |difference| between our irredundant rows and the authors' (matched by direction), per member.
  std::vector<double> rowDeviation;
};

[[nodiscard]] TwoMdpResult analyzeTwoMdp(const TwoMdpOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const TwoMdpResult& result);
/// One line per irredundant row: mdp, row, v_1, v_2, margin, grid area, exact square area, G.
[[nodiscard]] std::string toCsv(const TwoMdpResult& result);

}  // namespace hscot
