#pragma once
// The gBEC of one MDP from all optimal demonstrations (paper §3 and Appendix "How the feasible regions are
// computed"; docs/reference-behaviour.md §11.1): with ψ = ψ^{π*} the action successor features of the tie-averaged optimal
// policy (Q*(s,a) = w*·ψ(s,a)), at every non-terminal state s, for every optimal a* and every non-optimal b,
//
//   v = ψ(s,a*) − ψ(s,b),   normalised (rows with ‖v‖₂ ≤ kZeroRow dropped),   gBEC = { w : v·w ≥ 0 for all v },
//
// followed by redundancy removal (constraints/Redundancy.hpp). The margin of a kept row is w*·v (v unit), the depth
// by which the true reward satisfies it.
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <vector>

namespace hscot {

struct GbecRowSource {
  StateId state = 0;
  ActionId optimal = 0;  ///< a*
  ActionId other = 0;    ///< b
};

struct Gbec {
  Matrix rows;                         ///< all rows (unit), in state, a*, b order
  std::vector<GbecRowSource> sources;  ///< one per row
  std::vector<std::size_t> kept;       ///< the irredundant rows (indices into rows)
  Matrix keptRows;                     ///< rows(kept)
  std::vector<double> margins;         ///< w*·v of each kept row
  bool trueRewardFeasible = true;      ///< w*·v ≥ −kConeImplication for every row
  RedundancyResult redundancy;
};

/// The gBEC of `mdp` solved under `trueReward` (solved = solveFamily's entry for it).
[[nodiscard]] Gbec optimalDemonstrationGbec(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                            LpSolver& solver);

}  // namespace hscot
