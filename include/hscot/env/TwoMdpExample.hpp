#pragma once
// The two-MDP example of the paper's Fig. 4 (docs/environments/two-mdp.md): two 2×3 GridWorlds with red [1, 0]
// and blue [0, 1] cells, γ = 0.99, deterministic moves, w* = [−0.9701425, −0.24253563] (unit norm: red costs
// four times blue).
//   MDP 1: rows "blue red blue" / "blue blue blue", terminal state 2 (top right).
//   MDP 2: rows "blue blue blue" / "blue blue red", terminal state 0 (top left).
// States are numbered row-major (s = 3·y + x).

#include "hscot/env/EnvironmentFamily.hpp"

namespace hscot {

struct FamilyKind;  // env/FamilyKind.hpp

/// The two MDPs (in order MDP 1, MDP 2) and w*. The family has no randomness; `seed` is only recorded.
[[nodiscard]] EnvironmentFamily makeTwoMdpExample(std::uint64_t seed = 0);

/// The family kind "two-mdp" (no parameters).
[[nodiscard]] FamilyKind twoMdpFamilyKind();

}  // namespace hscot
