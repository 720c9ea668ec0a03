#pragma once
// Rollouts: trajectories drawn by running a policy in an MDP.
//
// A rollout from `start` with horizon H takes steps t = 0, 1, … while t < H and s_t is not terminal:
//   a_t ~ policy(s_t),   s_{t+1} ~ T(·|s_t, a_t);
// the step that enters a terminal is included (it earns w·φ(terminal) once), and the rollout stops there
// (endedInTerminal = true) or after H steps. A start at a terminal gives the length-0 trajectory [start].
//
// Random-number use, so that streams are reproducible and documented: a choice among n > 1 options draws one
// number (one Rng::nextU64 for a uniform action, one Rng::uniform for a successor or a Boltzmann action,
// Rng::below for a tied optimal action); a choice among one option (a deterministic transition, a single optimal
// action, A = 1) draws none.

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Trajectory.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <functional>

namespace hscot {

/// s' ~ T(·|s,a) by inversion of the cumulative probabilities in list order (no draw for a single successor).
[[nodiscard]] StateId sampleSuccessor(const Mdp& mdp, StateId s, ActionId a, Rng& rng);

/// a ~ U{0..A−1}, exactly uniform, by Lemire's multiply-and-shift: a = ⌊r·A / 2^64⌋ for r = Rng::nextU64(),
/// rejecting the (2^64 mod A) low products (never for A a power of two; in general with probability < A/2^64).
/// Unlike Rng::below it needs no division: this is the inner loop of the trajectory pool (inline for it). None
/// drawn when A = 1. `uniformAction(A, rng)` is the same draw for a known A ≥ 1.
[[nodiscard]] inline ActionId uniformAction(std::uint64_t numActions, Rng& rng) {
  __extension__ using Wide = unsigned __int128;  // GCC/Clang; __extension__ keeps -Wpedantic quiet
  const std::uint64_t n = numActions;
  if (n == 1) return 0;
  // Lemire (2019), "Fast random integer generation in an interval": the high word of r·n is uniform on [0, n) once
  // the low words below 2^64 mod n are rejected; the threshold (a division) is only formed when l < n.
  Wide product = static_cast<Wide>(rng.nextU64()) * n;
  auto low = static_cast<std::uint64_t>(product);
  if (low < n) [[unlikely]] {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      product = static_cast<Wide>(rng.nextU64()) * n;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<ActionId>(product >> 64);
}
[[nodiscard]] inline ActionId sampleUniformAction(const Mdp& mdp, Rng& rng) {
  return uniformAction(static_cast<std::uint64_t>(mdp.numActions()), rng);
}

/// Chooses a_t at a non-terminal state.
using ActionChooser = std::function<ActionId(StateId state, Rng& rng)>;

/// A rollout of any policy given as an action chooser. Throws for a start out of range, a negative horizon, or a
/// chooser that returns an action out of range.
[[nodiscard]] Trajectory policyRollout(const Mdp& mdp, StateId start, int horizon, Rng& rng,
                                       const ActionChooser& chooseAction);

/// Uniformly random actions; successors drawn from T.
[[nodiscard]] Trajectory randomRollout(const Mdp& mdp, StateId start, int horizon, Rng& rng);

/// The optimal policy of `solution`, uniform among the tied optimal actions of each state (optimalActions).
/// Throws when the solution does not belong to the MDP (sizes).
[[nodiscard]] Trajectory optimalRollout(const Mdp& mdp, const ValueIterationResult& solution, StateId start,
                                        int horizon, Rng& rng);

}  // namespace hscot
