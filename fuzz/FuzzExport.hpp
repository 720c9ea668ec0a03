#pragma once
// The fixed export the answer fuzzers read against: a 3×3 grid (actions up, down, left, right; three colours; the goal
// at the bottom right) with one query of each of demonstration, comparison, E-stop and correction, and the grid solved
// under w* = (1, 1, 1). An input's placeholder EXPORT_ID is replaced by the export's id (withExportId), so a corpus
// reaches past the id check.

#include "hscot/env/SolvedFamily.hpp"
#include "hscot/queries/QueryJson.hpp"

#include <string>
#include <string_view>

namespace hscot::fuzz {

inline Mdp gridMdp() {
  MdpSpec spec;
  spec.name = "grid3";
  spec.numStates = 9;
  spec.numActions = 4;
  spec.actionNames = {"up", "down", "left", "right"};
  spec.features = Matrix::Zero(9, 3);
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
  return Mdp(spec);
}

struct Export {
  QuerySet set;
  SolvedEnvironment solved;
};

inline const Export& fixedExport() {
  static const Export e = [] {
    Export out{QuerySet{}, {}};
    QuerySet& set = out.set;
    set.title = "fuzz";
    set.featureNames = {"c0", "c1", "c2"};
    set.environments.push_back({0, 0, gridMdp()});
    const Trajectory a({0, 1, 2, 5}, {3, 3, 1}, false);
    const Trajectory b({0, 3, 6, 7}, {1, 1, 3}, false);
    Query demo{"q1", Modality::Demonstration, 0, "", 4, {}, 6};
    Query comparison{"q2", Modality::Comparison, 0, "", -1, {{"A", a}, {"B", b}}, 0};
    Query estop{"q3", Modality::EStop, 0, "", -1, {{"rollout", a}}, 0};
    Query correction{"q4", Modality::Correction, 0, "", -1, {{"rollout", b}}, 6};
    set.queries = {demo, comparison, estop, correction};
    set.exportId = queriesExportId(set);
    EnvironmentFamily family;
    family.trueReward = Vector::Ones(3);
    family.mdps.push_back(set.environments.front().mdp);
    out.solved = solveFamily(family, 1).front();
    return out;
  }();
  return e;
}


/// `text` with every EXPORT_ID replaced by the fixed export's id.
inline std::string withExportId(std::string_view input) {
  std::string text(input);
  const std::string& id = fixedExport().set.exportId;
  for (std::size_t at = text.find("EXPORT_ID"); at != std::string::npos; at = text.find("EXPORT_ID", at + id.size()))
    text.replace(at, 9, id);
  return text;
}

}  // namespace hscot::fuzz
