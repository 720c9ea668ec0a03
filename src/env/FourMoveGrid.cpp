#include "hscot/env/FourMoveGrid.hpp"

#include "hscot/core/Error.hpp"

#include <map>

namespace hscot {
namespace {

// (dx, dy) of UP, DOWN, LEFT, RIGHT, and the two moves perpendicular to each.
constexpr int kMoveDx[4] = {0, 0, -1, 1};
constexpr int kMoveDy[4] = {-1, 1, 0, 0};
constexpr ActionId kPerpendicular[4][2] = {{kLeft, kRight}, {kLeft, kRight}, {kUp, kDown}, {kUp, kDown}};

}  // namespace

Mdp buildFourMoveGridMdp(const GridLayout& layout, const Matrix& cellFeatures, const FourMoveGridOptions& options) {
  layout.validate();
  const auto cellCount = static_cast<Eigen::Index>(layout.cells.size());
  if (cellFeatures.rows() != cellCount)
    throwInvalid("buildFourMoveGridMdp: cell features have {} rows, expected width·height = {}", cellFeatures.rows(),
                 cellCount);
  if (!(options.slip >= 0.0 && options.slip < 0.5))
    throwInvalid("buildFourMoveGridMdp: slip must be in [0, 0.5), got {}", options.slip);

  std::vector<int> stateOfCell(layout.cells.size(), -1);
  MdpSpec spec;
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x)
      if (layout.at(x, y) != Cell::Wall) {
        stateOfCell[static_cast<std::size_t>(layout.index(x, y))] = static_cast<int>(spec.labels.size());
        spec.labels.push_back({x, y, -1});
      }
  const int S = static_cast<int>(spec.labels.size());
  if (S == 0) throwInvalid("buildFourMoveGridMdp: the layout has no walkable cell");

  spec.name = options.name;
  spec.numStates = S;
  spec.numActions = 4;
  spec.actionNames = {"up", "down", "left", "right"};
  spec.gamma = options.gamma;
  spec.featureNames = options.featureNames;
  spec.features.resize(S, cellFeatures.cols());
  spec.transitions.resize(static_cast<std::size_t>(S) * 4);

  auto moveTarget = [&](const StateLabel& from, ActionId move) {
    const int nx = from.x + kMoveDx[move];
    const int ny = from.y + kMoveDy[move];
    if (!layout.contains(nx, ny) || layout.at(nx, ny) == Cell::Wall)
      return stateOfCell[static_cast<std::size_t>(layout.index(from.x, from.y))];
    return stateOfCell[static_cast<std::size_t>(layout.index(nx, ny))];
  };

  for (StateId s = 0; s < S; ++s) {
    const StateLabel& label = spec.labels[static_cast<std::size_t>(s)];
    const int cell = layout.index(label.x, label.y);
    spec.features.row(s) = cellFeatures.row(cell);
    const bool terminal = layout.at(label.x, label.y) == Cell::Goal;
    if (terminal) spec.terminals.push_back(s);
    // What a person sees: the goal, passable lava (a hazard), or floor.
    spec.kinds.push_back(terminal ? StateKind::Goal
                         : layout.at(label.x, label.y) == Cell::Lava ? StateKind::Hazard
                                                                     : StateKind::Floor);
    for (ActionId a = 0; a < 4; ++a) {
      auto& list = spec.transitions[static_cast<std::size_t>(s) * 4 + static_cast<std::size_t>(a)];
      if (terminal) {
        list.push_back({s, 1.0});
        continue;
      }
      std::map<StateId, double> successors;  // ordered, so the list is sorted by successor
      successors[moveTarget(label, a)] += 1.0 - 2.0 * options.slip;
      if (options.slip > 0.0)
        for (const ActionId side : kPerpendicular[a]) successors[moveTarget(label, side)] += options.slip;
      for (const auto& [next, p] : successors) list.push_back({next, p});
    }
  }
  return Mdp(std::move(spec));
}

}  // namespace hscot
