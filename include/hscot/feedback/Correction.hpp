#pragma once
// Correction atoms (paper §2.2): the teacher replaces a rollout ξ_R by an improved trajectory ξ_corr.
//
// Queries: min(budget, n) distinct pool rollouts drawn without replacement from the correction stream (a lazy
// Fisher–Yates shuffle, one Rng::below per query, interleaved with the fresh rollouts and the teacher's draws, so a
// larger budget extends a smaller one). The corrected rollouts are spread over the whole pool and do not depend on
// thread timing (the authors' code keeps the "first to finish", which come from one or two start states:
// docs/reference-behaviour.md §4.5, §12.6).
// For a rollout ξ_R of length L from s_0, the teacher's best alternative ξ_c is the highest-return trajectory among
//   the other pool trajectories that start at s_0 (first in pool order among equals), then
//   `correctionTrials` fresh random rollouts from s_0 with horizon L, drawn in order; one replaces the current
//   best only when its return is strictly higher.
// With gain g = R(ξ_c) − R(ξ_R): g == 0 exactly gives no atom; otherwise the teacher offers ξ_c and prefers it with
// Bradley–Terry probability σ(β g) (rational: iff g > 0, i.e. no atom when nothing strictly beats ξ_R). A preferred
// correction is an atom with the single row
//   v = Φ(ξ_c) − Φ(ξ_R).
// Other teacher models (feedback/TeacherModel.hpp), with the answers "keep ξ_R" and each of the K alternatives
// offered (the pool's, then the trials in order): mistake:p replaces the rational answer with probability p by one of
// the K others, uniformly (a trial is replayed from its stream); skip:δ gives none when |g| < δ; equal:δ offers ξ_c
// with the rows ±v when |g| < δ; myopic:γ' picks the alternative with the highest return under γ' and decides by
// that gap (the row stays in γ).

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <vector>

namespace hscot {

/// The highest-return pool trajectory with the same start as `rollout`, other than `rollout` (first in pool order
/// among equal returns); −1 when there is none.
[[nodiscard]] int bestPoolAlternative(const TrajectoryPool& pool, int rollout);

/// The correction atoms of one environment from `queries` rollouts of its pool. Throws when the pool was drawn in
/// another MDP or `queries` is negative.
[[nodiscard]] std::vector<Atom> generateCorrectionAtoms(const Mdp& mdp, const TrajectoryPool& pool,
                                                        const Vector& trueReward, int environment, int queries,
                                                        const FeedbackSettings& settings, Rng& rng);

}  // namespace hscot
