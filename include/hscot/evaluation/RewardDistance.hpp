#pragma once
// Distances between a learned reward ŵ and the true w*, beside regret (docs/evaluation.md "Reward distances").
//
// Cosine similarity  cos(ŵ, w*) = ŵ·w* / (‖ŵ‖₂ ‖w*‖₂): 1 for the same direction; NaN when ŵ = 0.
//
// EPIC distance (Gleave, Dennis, Legg, Russell and Leike, "Quantifying Differences in Reward Functions", ICLR 2021),
// computed exactly on a tabular MDP. With a coverage distribution D over transitions (s, a, s') and distributions
// D_S over states and D_A over actions,
//   C(R)(s, a, s') = R(s, a, s') + E[γ R(s', A, S') − R(s, A, S') − γ R(S, A, S')],   S, S' ~ D_S, A ~ D_A,
//   EPIC(R_A, R_B) = √((1 − ρ_D(C(R_A), C(R_B))) / 2)   ∈ [0, 1],
// ρ_D the Pearson correlation under D. It is 0 exactly when the rewards differ by potential shaping and positive
// scale, and 1 for R_B = −R_A.
// hscot's rewards depend on the state entered only, R(s, a, s') = w·φ(s') =: r(s'). Then every expectation above is
// E_{D_S}[r] =: r̄ and C(R)(s, a, s') = r(s') − r̄: canonicalisation only shifts r, and since ρ ignores shifts,
//   EPIC = √((1 − ρ_q(r_A, r_B)) / 2),   q(s') = Σ_{s,a} D(s, a, s') the distribution of the state entered.
// Coverage distribution D (documented choice): s uniform over the non-terminal states that have an action with a
// successor, a uniform over those actions, s' ~ T(·|s, a); D_S and D_A uniform (they do not change the result).
// A reward that is constant under q (for example ŵ = 0) has no correlation: EPIC is NaN.
//
// Note what EPIC does not see: a constant shift r + c is a potential shaping (Φ ≡ c/(γ − 1)) and leaves EPIC at 0,
// while with an absorbing terminal it can change every optimal policy (docs/feedback.md "What E-stops cannot see").

#include "hscot/core/Types.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <vector>

namespace hscot {

/// cos(a, b); NaN when either is zero. Throws std::invalid_argument for sizes that differ or non-finite entries.
[[nodiscard]] double cosineSimilarity(const Vector& a, const Vector& b);

/// q: the distribution of the state entered under the coverage distribution D (S entries, sums to 1; all zero when
/// no non-terminal state has an action).
[[nodiscard]] Vector coverageStateDistribution(const Mdp& mdp);

/// EPIC(Φa, Φb) on `mdp` (see above); NaN when either reward is constant under q. Throws std::invalid_argument for
/// weights of the wrong size or non-finite.
[[nodiscard]] double epicDistance(const Mdp& mdp, const Vector& a, const Vector& b);

struct RewardDistances {
  double cosine = 0.0;               ///< cos(ŵ, w*)
  std::vector<double> epic;          ///< per listed environment
  double meanEpic = 0.0;             ///< mean over the environments with a defined EPIC; NaN when none
};

/// The distances of ŵ from the family's w* on the listed environments (family indices).
[[nodiscard]] RewardDistances rewardDistances(const EnvironmentFamily& family, const std::vector<int>& environments,
                                              const Vector& learnedReward);

}  // namespace hscot
