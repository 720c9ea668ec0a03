#pragma once
// Identifiability across environments (the paper's Theorem 1, "single-MDP ambiguity").
//
// Trajectory span. V_k = span{ Φ(ξ⁺) − Φ(ξ⁻) : ξ⁺, ξ⁻ feasible trajectories of M_k } over trajectories of length ≥ 1
// from non-terminal starts. With N the non-terminal states, E = succ(N) the states a first step can enter and
// succ(·) the successors with T > 0:
//   V_k = span( { φ(a) − φ(b) : a, b ∈ E }  ∪  { φ(c) : c ∈ succ(E ∩ N) } ),
// because Φ(ξ) = φ(s_1) + Σ_{t≥1} γ^t φ(s_{t+1}) with s_1 ∈ E and every later state in succ(E ∩ N); conversely
// φ(a) − φ(b) is the difference of two one-step trajectories and γ φ(c) that of a two-step trajectory and its
// one-step prefix. Those generators are actual trajectory differences (used as the Δ′ of the proof).
// Demonstration span. U_k = span of the rows of the gBEC from all optimal demonstrations (analysis/Gbec.hpp): the
// directions the optimal-demonstration constraints of M_k actually constrain.
// Ranks: singular values above tolerance::kRank·σ_max.
//
// Theorem 1 witness for an ordered pair (M_1, M_2) with S_1 ⊊ span(S_1 ∪ S_2) (S = V or U), following the proof:
//   z ∈ S_2 \ S_1 (a generator of S_2 whose projection off S_1 is largest), u = (z − P_{S_1} z)/‖·‖ ⊥ S_1;
//   Δ′ ∈ C_2 (generators oriented so that w*·Δ′ ≥ 0) with u·Δ′ ≠ 0, u's sign chosen so that u·Δ′ < 0, minimising
//   w*·Δ′/|u·Δ′|;  ε = 2·w*·Δ′/|u·Δ′| (or ½ when that is 0);  w̃ = w* + εu.
// Verified numerically: w̃ ∈ W(M_1) (|u·b| ≤ kRank for an orthonormal basis b of S_1, so w̃·Δ = w*·Δ ≥ 0 for every
// Δ ∈ C_1; for U also every gBEC_1 row checked directly) and w̃ ∉ W(M_2) (w̃·Δ′ < 0).
#include "hscot/core/Types.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct SpanGenerators {
  Matrix generators;  ///< actual trajectory (or constraint) differences, one per row
  Matrix basis;       ///< orthonormal basis of their span, one per row
  int rank = 0;
};

/// V_k of one MDP (see above).
[[nodiscard]] SpanGenerators trajectoryDifferenceSpan(const Mdp& mdp);
/// The span of the given rows.
[[nodiscard]] SpanGenerators rowSpan(const Matrix& rows);

enum class SpanKind { Trajectory, Demonstration };

struct TheoremWitness {
  bool found = false;
  SpanKind kind = SpanKind::Trajectory;
  int first = -1, second = -1;  ///< environment indices (M_1, M_2)
  Vector u, wTilde, deltaPrime;
  double epsilon = 0.0;
  double orthogonalityResidual = 0.0;  ///< max |u·b| over the basis of S_1
  double firstMinimum = 0.0;           ///< min over C_1's rows (U) of w̃·Δ; +∞ for V (checked by orthogonality)
  double violation = 0.0;              ///< w̃·Δ′ (< 0)
  bool inFirst = false;                ///< w̃ ∈ W(M_1)
  bool notInSecond = false;            ///< w̃ ∉ W(M_2)
};

/// The witness for the ordered pair (M_1, M_2) if S_1 ⊊ span(S_1 ∪ S_2); rows1/rows2 are the gBEC rows (used for U
/// and for the direct check). found = false when the condition fails.
[[nodiscard]] TheoremWitness theoremWitness(const SpanGenerators& s1, const SpanGenerators& s2, const Matrix& rows1,
                                            const Vector& trueReward, SpanKind kind);

struct FamilyIdentifiability {
  std::string family;
  int dimension = 0;
  int environments = 0;
  std::vector<int> trajectoryRanks, demonstrationRanks;
  int trajectoryEnvsToFull = -1;     ///< first j with span(V_1..V_j) = R^d (index order), −1 if never
  int demonstrationEnvsToFull = -1;  ///< the same for U
  int demonstrationGreedyToFull = -1;  ///< greedy (largest rank gain first)
  int trajectoryPairs = 0;     ///< ordered pairs (i, j) with V_i ⊊ span(V_i ∪ V_j)
  int demonstrationPairs = 0;  ///< the same for U
  TheoremWitness trajectoryWitness, demonstrationWitness;
};

struct IdentifiabilityOptions {
  std::vector<std::string> families{"gridworld", "lavaworld"};
  bool illustration = true;  ///< add a constructed pair (2 × 3, colours {0, 1} versus {0, 1, 2}) where V differs
  std::uint64_t seed = 1337;
  unsigned threads = 0;
};

struct IdentifiabilityResult {
  IdentifiabilityOptions options;
  std::vector<FamilyIdentifiability> families;
};

[[nodiscard]] FamilyIdentifiability analyzeFamilyIdentifiability(const EnvironmentFamily& family, unsigned threads);
/// The constructed three-colour pair (see IdentifiabilityOptions::illustration).
[[nodiscard]] EnvironmentFamily identifiabilityIllustration();
[[nodiscard]] IdentifiabilityResult runIdentifiability(const IdentifiabilityOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const IdentifiabilityResult& result);
[[nodiscard]] std::string toCsv(const IdentifiabilityResult& result);

}  // namespace hscot
