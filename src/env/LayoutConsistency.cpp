#include "hscot/env/LayoutConsistency.hpp"

#include "hscot/core/Error.hpp"

#include <cstdlib>

namespace hscot {

void checkLayoutMatchesMdp(const GridLayout& layout, const Mdp& mdp) {
  layout.validate();
  if (!mdp.hasLabels()) throwInvalid("the MDP has no state labels, so its states cannot be placed on the layout");
  std::vector<int> statesOnCell(layout.cells.size(), 0);
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const StateLabel& label = mdp.label(s);
    if (!layout.contains(label.x, label.y))
      throwInvalid("state {} is labelled ({}, {}), outside the {}×{} layout", s, label.x, label.y, layout.width,
                   layout.height);
    const Cell cell = layout.at(label.x, label.y);
    if (cell == Cell::Wall) throwInvalid("state {} is labelled ({}, {}), a wall cell of the layout", s, label.x, label.y);
    ++statesOnCell[static_cast<std::size_t>(layout.index(label.x, label.y))];
    if (cell == Cell::Goal && !mdp.isTerminal(s))
      throwInvalid("state {} lies on the goal cell ({}, {}) but is not terminal", s, label.x, label.y);
    if (mdp.isTerminal(s) && cell != Cell::Goal && cell != Cell::Lava)
      throwInvalid("state {} is terminal but lies on ({}, {}), which the layout draws as floor", s, label.x, label.y);
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      for (const Transition& tr : mdp.transitions(s, a)) {
        if (tr.probability <= 0.0) continue;
        const StateLabel& to = mdp.label(tr.next);
        if (std::abs(to.x - label.x) + std::abs(to.y - label.y) > 1)
          throwInvalid("state {} at ({}, {}), action {}: moves to state {} at ({}, {}), not a neighbouring cell", s,
                       label.x, label.y, a, tr.next, to.x, to.y);
      }
  }
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x)
      if (layout.at(x, y) != Cell::Wall && statesOnCell[static_cast<std::size_t>(layout.index(x, y))] == 0)
        throwInvalid("cell ({}, {}) is walkable in the layout but no state is labelled there", x, y);
}

}  // namespace hscot
