#pragma once
// Minigrid's LavaGap and LavaCrossing worlds, rule for rule (Farama Minigrid 3.1.0; docs/environments/minigrid-lava.md),
// as finite MDPs over (x, y, direction).
//
// Layout rules (our own Rng; Minigrid's numpy streams are not reproduced — import a layout to replay one):
//   LavaGap S:       walls on the border, agent (1, 1) facing right, goal (S−2, S−2); a lava column at
//                    gap_x ~ U{2..S−3} over rows 1..S−2 with one gap at gap_y ~ U{1..S−2} (x drawn first).
//   LavaCrossing S,N: walls, agent and goal as above; candidate rivers are the vertical lines at even columns and the
//                    horizontal lines at even rows strictly inside; N of them are kept (shuffle, take N); every kept
//                    river is lava end to end (crossings are lava); then a shuffled sequence of "h"/"v" moves walks
//                    from the agent's room to the goal's room and opens one cell of each river it crosses, never an
//                    intersection, so the goal is always reachable.
// MDP: states (x, y, dir) for every non-wall cell and dir ∈ {0 right, 1 down, 2 left, 3 up}: 4·(S−2)² states. Actions
//   0 left (dir − 1), 1 right (dir + 1), 2 forward (move unless the cell ahead is a wall), and optionally Minigrid's
//   unused 3 pickup, 4 drop, 5 toggle, 6 done as self-loops that still cost a step. Goal states, and by default lava
//   states, are absorbing terminals (Minigrid ends the episode there); lavaIsTerminal = false makes lava passable. The start distribution is Minigrid's start: (1, 1) facing right.
// Reward: hscot's feature reward w·φ(s') with the lava features of the cell entered (env/LavaFeatures.hpp).
//   Minigrid's own time-dependent reward 1 − 0.9·t/max_steps is not Markov in (x, y, dir) and is not modelled; the
//   default w* (minigridTaskTrueReward) poses Minigrid's task instead: reach the goal, never enter lava. With lava
//   terminal, entering lava costs its cell's reward once; a lava-free route of any length costs less than
//   c_max/(1 − γ), c_max = 0.02·D + 0.05·4 + 0.1 the dearest step (D the largest distance to the goal). So lava
//   (weight 100) never pays while 100 > c_max/(1 − γ): for γ = 0.99, in every room up to 20×20. The LavaWorld w*
//   (reward = LavaWorld) shares the paper's reward, under which stepping into lava usually beats the long way round.

#include "hscot/core/Rng.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridLayout.hpp"

#include <string>

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

enum class MinigridLavaKind { LavaGap, LavaCrossing };

/// Which w* the family carries.
enum class MinigridReward {
  Task,       ///< minigridTaskTrueReward(): the Minigrid task is optimal (the default)
  LavaWorld,  ///< lavaTrueReward(), the paper's LavaWorld w*, for mixing these layouts with LavaWorld's
};

/// w* = [−0.02, −100, −0.05, −0.1] / ‖·‖₂ over the lava features (distance, on lava, adjacent lava, step).
[[nodiscard]] Vector minigridTaskTrueReward();

struct MinigridLavaParams {
  MinigridLavaKind kind = MinigridLavaKind::LavaGap;
  int size = 5;               ///< grid side, walls included (LavaGap ≥ 5; LavaCrossing odd ≥ 5)
  int numCrossings = 1;       ///< LavaCrossing only: number of lava rivers N
  bool includeNoOps = false;  ///< add Minigrid's actions 3..6 as self-loops (A = 7 instead of 3)
  /// Minigrid ends the episode on lava (true, the default). false makes lava a passable, penalised cell as in
  /// LavaWorld. With every reward negative and lava terminal, stepping into lava can beat a long detour.
  bool lavaIsTerminal = true;
  MinigridReward reward = MinigridReward::Task;
  double gamma = 0.99;
  int numLayouts = 50;

  void validate() const;
};

[[nodiscard]] GridLayout sampleLavaGapLayout(int size, Rng& rng);
[[nodiscard]] GridLayout sampleLavaCrossingLayout(int size, int numCrossings, Rng& rng);
[[nodiscard]] GridLayout sampleMinigridLavaLayout(const MinigridLavaParams& params, Rng& rng);

/// The (x, y, dir) MDP of a Minigrid layout: walls block, lava and goal cells are terminal. The layout needs exactly
/// one goal; the start distribution is the layout's agent pose (Minigrid's (1, 1) facing right when it has none).
[[nodiscard]] Mdp buildMinigridLavaMdp(const GridLayout& layout, const MinigridLavaParams& params,
                                       std::string name = {});

/// The state index of (x, y, dir) in an MDP built by buildMinigridLavaMdp, or -1 for a wall cell.
[[nodiscard]] StateId minigridStateOf(const Mdp& mdp, int x, int y, int direction);

/// K layouts from streams ("layout", i) of `seed`; w* as params.reward says. `members` > 0 makes only the first
/// min(members, K).
[[nodiscard]] EnvironmentFamily makeMinigridLavaFamily(const MinigridLavaParams& params, std::uint64_t seed,
                                                       std::string name, int members = 0);

/// The family kind "minigrid-lava": parameters kind, size, crossings, layouts, reward, lava_terminal, no_ops, gamma.
[[nodiscard]] FamilyKind minigridLavaFamilyKind();

}  // namespace hscot
