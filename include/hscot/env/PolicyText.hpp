#pragma once
// Text pictures of a grid MDP's optimal policy, with every tied optimal action (as in the paper's Fig. 4 and Fig. 9).
//
// Four-move worlds: one grid; each cell shows its terrain character (ASCII layout format) followed by the arrows of
// its optimal actions (^ v < >).  Oriented worlds (Minigrid, states (x, y, dir)): one grid per facing direction,
// each cell showing the letters of its optimal actions (L left, R right, F forward, p d t n for the no-ops); lava
// is drawn as '~' there. Walls are "#", terminal cells show their terrain only. A legend line comes first.

#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <optional>
#include <string>

namespace hscot {

/// The policy picture. `layout` gives the terrain; without it, cells are drawn from the state labels alone.
/// Throws std::invalid_argument when the MDP has no state labels.
[[nodiscard]] std::string renderOptimalPolicy(const Mdp& mdp, const ValueIterationResult& solution,
                                              const std::optional<GridLayout>& layout);

}  // namespace hscot
