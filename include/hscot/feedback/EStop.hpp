#pragma once
// E-stop atoms (paper §2.2): the teacher watches a rollout ξ_R = s_0, a_0, …, s_L and may halt it.
//
// Halting at time t (0 ≤ t < L) means: the robot has reached s_t and moves no further. The halted trajectory
// (EStopHalt):
//   Stay (the paper's ξ_halted = ξ_R^{0:t} ξ_R^t … ξ_R^t, "of equal length that remains at ξ_R^t"): the prefix
//     s_0..s_t, then L − t steps that each re-enter s_t. Under the entering convention each such step earns φ(s_t):
//       Φ(ξ_halted) = Σ_{k<t} γ^k φ(s_{k+1}) + Σ_{k=t}^{L−1} γ^k φ(s_t).
//     (A feature-level construct: staying need not be an action of the MDP. t = 0 stays at the start.)
//   Truncate (the authors' code, docs/reference-behaviour.md §5.4): the prefix s_0..s_t only,
//       Φ(ξ_halted) = Σ_{k<t} γ^k φ(s_{k+1}).
// The atom's single row, formed directly as a sum of differences (no cancellation of two large sums):
//   Stay:      v = Φ(ξ_halted) − Φ(ξ_R) = Σ_{k=t}^{L−1} γ^k (φ(s_t) − φ(s_{k+1}))
//   Truncate:  v = −Σ_{k=t}^{L−1} γ^k φ(s_{k+1})
// Either way v ∈ span{φ(s_k) : s_k on ξ_R} (the paper's Lemma "E-stop constraints are trajectory-local").
//
// The halt time (EStopRule):
//   BestHaltedReturn: the teacher considers t* = the first t maximising R(ξ_halted,t) (returns under w*, the
//     halt semantics above), with gain g = w*·v(t*) = R(ξ_halted,t*) − R(ξ_R). It halts with probability σ(β g)
//     (rational: iff g > 0; "continuing is at least as good" gives no atom); g == 0 exactly gives no atom for any
//     teacher. A halt is an atom; not halting gives none. Other teacher models (feedback/TeacherModel.hpp), with the
//     answers "never" and "halt at t" for t ∈ [0, L): mistake:p replaces the rational answer with probability p by
//     one of the L others, uniformly; skip:δ gives none when |g| < δ; equal:δ halts at t* with the rows ±v(t*)
//     when |g| < δ; myopic:γ' picks t* and decides by the returns under γ' (the row stays in γ).
//   Reference: the authors' rule (docs/reference-behaviour.md §4.6), deterministic with its own β = estopReferenceBeta:
//     with undiscounted prefix returns c_u = Σ_{k≤u} r(s_{k+1}) and F = c_{L−1},
//       u* = the first argmax over u ∈ [0, L−1] of  ℓ_u = β c_u − logsumexp(β F, β c_u),
//     evaluated as scipy does in double precision (logsumexp(a, b) = log(e^{a−m} + e^{b−m}) + m, m = max(a, b)), so
//     ℓ_u saturates to exactly 0 once β(c_u − F) ≳ 36.7 and u* is the first u reaching that. The halt time is
//     t = u* + 1 (the authors halt after entering s_{u*+1}); t = L gives no atom. The row follows estopHalt (the
//     authors' profile: Truncate); it may be violated by w* (discounted rows, undiscounted rule: docs/reference-behaviour.md §5.5).
//
// Queries: min(budget, n) distinct pool rollouts drawn without replacement (a lazy Fisher–Yates shuffle: one
// Rng::below per query, interleaved with the teacher's draws, so a larger budget extends a smaller one).

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <span>
#include <vector>

namespace hscot {

/// Φ(ξ_halted) of halting s_0..s_L at t (0 ≤ t ≤ L; t = L is ξ_R itself).
[[nodiscard]] Vector haltedFeatureCount(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt);

/// v = Φ(ξ_halted) − Φ(ξ_R) (see above; 0 ≤ t ≤ L, zero at t = L).
[[nodiscard]] Vector estopRow(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt);

/// max(‖Φ(ξ_halted)‖₂, ‖Φ(ξ_R)‖₂): the scale of the two sums estopRow subtracts, against which a row that is
/// rounding noise is recognised (core/Cancellation.hpp).
[[nodiscard]] double estopRowOperandNorm(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt);

struct HaltChoice {
  int haltTime = 0;   ///< t*, the first maximiser of the halted return over t ∈ [0, L−1]
  double gain = 0.0;  ///< w·estopRow(t*) = R(ξ_halted) − R(ξ_R)
};

/// The best halt time of a rollout of length L ≥ 1 under w (O(L) with suffix sums, then the exact row at t*).
[[nodiscard]] HaltChoice bestHalt(const Mdp& mdp, std::span<const StateId> states, const Vector& w, EStopHalt halt);

/// The authors' halt time t = u* + 1 ∈ [1, L] from the per-step rewards r_k = r(s_{k+1}), k < L (see above).
/// L ≥ 1 and β > 0 finite.
[[nodiscard]] int referenceHaltTime(std::span<const double> stepRewards, double beta);

/// The E-stop atoms of one environment from `queries` rollouts of its pool. Throws when the pool was drawn in
/// another MDP or `queries` is negative.
[[nodiscard]] std::vector<Atom> generateEStopAtoms(const Mdp& mdp, const TrajectoryPool& pool, const Vector& trueReward,
                                                   int environment, int queries, const FeedbackSettings& settings,
                                                   Rng& rng);

}  // namespace hscot
