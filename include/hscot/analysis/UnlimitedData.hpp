#pragma once
// Unlimited-data feasible regions (the paper's §4, Fig. 3, Propositions 1–3 and Assumption 1) in small MDPs whose
// trajectories can all be enumerated.
//
// Trajectory space. Ξ_H = every episode of the MDP: a path s_0, a_0, s_1, … from a non-terminal start that enters a
// terminal within H steps (every successor with T > 0 is a branch). Episodes are complete, so Φ(ξ) = Σ γ^t φ(s_{t+1})
// is the whole discounted feature count and R*(ξ) = w*·Φ(ξ) its whole return. Two returns closer than kReturnTie are
// a tie (w* states no preference between them). Ξ*(s) = the episodes from s with R* ≥ V*(s) − kReturnTie.
//
// Regions (each a cone { w : v·w ≥ 0 for every row v }, rows exactly as the propositions define them):
//   H_comparison  Φ(ξ_i) − Φ(ξ_j) for all ξ_i, ξ_j ∈ Ξ with R*(ξ_i) > R*(ξ_j). By transitivity it suffices to
//                 compare consecutive return levels: the rows between every member of level ℓ and of level ℓ + 1
//                 (levels = the distinct returns, ascending) describe the same cone.
//   H_demo        Φ(ξ*) − Φ(ξ') for ξ* ∈ Ξ*(s) and every ξ' from the same s (a tied ξ' gives a row w* meets with
//                 equality; both orders appear when both are optimal).
//   H_correction  Φ(ξ_c) − Φ(ξ_R) for same-start pairs with R*(ξ_c) > R*(ξ_R) (consecutive levels per start).
//   H_estop       Φ(ξ_halted,t) − Φ(ξ) for every episode ξ and 0 ≤ t < L with w*·v > kReturnTie: the rational
//                 teacher's halts (feedback/EStop.hpp, Stay semantics: the halted robot re-enters s_t).
// Every region is reduced to its irredundant rows (constraints/Redundancy.hpp).
//
// Checks, for m ∈ {demo, correction, estop}:
//   inclusion    H_comparison ⊆ H_m: every irredundant row of H_m is implied by H_comparison (an LP each,
//                constraints/ConeImplication.hpp);
//   assumption   Assumption 1 for m: some comparison row is not implied by H_m (a w*-consistent ordering H_m leaves
//                open), and H_m ∩ { w : v·w < 0 } has positive measure, i.e. G(H_m) > G(H_comparison);
//   strict       the inclusion is strict (the first half of the assumption);
//   volume       G(H_comparison) < G(H_m) (exact G: d = 2 arcs, d = 3 Girard; estimated otherwise).
// Also H_correction ⊆ H_demo and the paper's Fig. 3 order G_comp ≤ G_corr ≤ G_demo ≤ G_estop.
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

/// Returns closer than this are tied (the discounted returns of distinct paths can agree to rounding).
inline constexpr double kReturnTie = 1e-9;

struct EpisodeSet {
  std::vector<std::vector<StateId>> states;  ///< s_0..s_L of every episode
  Matrix features;                           ///< n × d, Φ(ξ)
  Vector returns;                            ///< n, R*(ξ)
  std::int64_t truncated = 0;                ///< paths that reached H steps without a terminal (not in Ξ_H)
};

struct EnumerationOptions {
  int horizon = 7;
  std::int64_t maxEpisodes = 2'000'000;  ///< refuse larger enumerations (std::invalid_argument)
};

/// Every episode of at most `horizon` steps (see above).
[[nodiscard]] EpisodeSet enumerateEpisodes(const Mdp& mdp, const Vector& trueReward, const EnumerationOptions& options);

enum class UnlimitedRegion { Comparison, Demonstration, Correction, EStop };
[[nodiscard]] std::string_view toString(UnlimitedRegion region);

struct RegionCheck {
  bool inclusion = false;   ///< H_comparison ⊆ H_m
  bool strict = false;      ///< some comparison row is not implied by H_m
  bool assumption = false;  ///< strict and G(H_m) > G(H_comparison)
  bool volumeStrict = false;  ///< G(H_comparison) < G(H_m)
  int notImpliedRows = 0;   ///< irredundant rows of H_m not implied by H_comparison (inclusion failures)
};

struct UnlimitedDataResult {
  std::string name;
  int episodes = 0;
  std::int64_t truncated = 0;
  std::array<int, 4> rawRows{};                ///< per region (order of UnlimitedRegion)
  std::array<Matrix, 4> rows;                  ///< irredundant rows per region
  std::array<VolumeEstimate, 4> volume;        ///< G per region
  std::array<RegionCheck, 3> checks;           ///< demo, correction, estop against comparison
  bool correctionInsideDemo = false;           ///< H_correction ⊆ H_demo
  bool figureOrder = false;                    ///< G_comp ≤ G_corr ≤ G_demo ≤ G_estop
  bool trueRewardFeasible = true;              ///< w* satisfies every region's rows
};

struct UnlimitedDataOptions {
  EnumerationOptions enumeration;
  std::uint64_t seed = 1337;  ///< for the volume estimator when d ≥ 4
};

/// The regions and checks of one MDP (solved = its value-iteration solution under trueReward).
[[nodiscard]] UnlimitedDataResult analyzeUnlimitedData(const std::string& name, const Mdp& mdp,
                                                       const SolvedEnvironment& solved, const Vector& trueReward,
                                                       const UnlimitedDataOptions& options, LpSolver& solver);

struct UnlimitedSuiteOptions {
  UnlimitedDataOptions analysis;
  int layoutsPerK = 4;      ///< 2 × 3 two-colour layouts per k = 1..5 (first ones of each shuffled list)
  int threeColourLayouts = 10;  ///< 2 × 3 layouts with three colours (d = 3)
  unsigned threads = 0;
};

struct UnlimitedSuiteResult {
  UnlimitedSuiteOptions options;
  std::vector<UnlimitedDataResult> mdps;
};

/// The two-MDP example's MDPs, sampled 2 × 3 two-colour layouts and three-colour layouts.
[[nodiscard]] UnlimitedSuiteResult runUnlimitedSuite(const UnlimitedSuiteOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const UnlimitedSuiteResult& result);
[[nodiscard]] std::string toCsv(const UnlimitedSuiteResult& result);

}  // namespace hscot
