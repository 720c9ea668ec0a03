#pragma once
// Demonstration atoms (paper §2.2): the teacher shows the action a* it takes at a state s.
//
// Rows, with ψ(s,a) = ψ^{π*}(s,a) the action successor features of the tie-averaged optimal policy
// (SolvedEnvironment::successorFeatures, so that Q*(s,a) = w*·ψ(s,a)):
//   v_b = ψ(s,a*) − ψ(s,b)   for every action b ≠ a* that is not tied with a*,
// i.e. "a* is at least as good as b". Tied actions give no row: the demonstration says nothing about their order.
// With demoTieRows (the authors' code, docs/reference-behaviour.md §5.2 and §12.7) rows for the tied b ≠ a* are emitted too;
// w* satisfies them with equality (up to the 1e-8 accuracy of ψ·w* = Q*).
//
// Ties. b is tied with a* at s when
//   a* is optimal (a* ∈ optimalActions(s)):  b is optimal too;
//   a* is not optimal (a noisy teacher):     |Q*(s,a*) − Q*(s,b)| ≤ tolerance::kOptimalActionTie·ρ(w*).
// So the rational teacher's rows are exactly ψ(s,a*) − ψ(s,b) for the non-optimal b, and w*·v_b > 0.
//
// The teacher's action: rational (β = +∞) uniform among the tied optimal actions (as the authors' GridWorld code);
// Boltzmann a* ~ softmax(β Q*(s,·)). A noisy demonstrator's choice is read the way a learner reads any demonstration:
// as a claim that a* is optimal, hence the same rows; when a* is not optimal the rows for the better actions b are
// violated by w* (the atom's consistentWithTruth is false). Other teacher models (feedback/TeacherModel.hpp):
// mistake:p shows, with probability p, another action drawn uniformly; skip:δ shows nothing at a state where the best
// action leads the best non-optimal one by less than δ; equal:δ says the actions within δ of the best are "as good"
// (their rows as ± pairs, or none); myopic:γ' acts optimally in the MDP solved at γ' (the rows use ψ at γ).
//
// Candidates (FeedbackSettings::demoCandidates):
//   EveryState     one atom per non-terminal state, in state order (the paper's setting);
//   SampledStates  min(demoCount, #non-terminal) states drawn without replacement, in the order drawn;
//   Trajectories   demoCount rollouts of the teacher's policy of at most demoLength steps from uniformly drawn
//                  non-terminal starts; the atom holds every distinct (s_t, a_t), t < L, in visiting order.
// An atom whose states give no row (every action tied) is not emitted.

#include "hscot/core/Rng.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <vector>

namespace hscot {

/// Whether b is tied with the demonstrated a* at s (see above).
[[nodiscard]] bool demonstrationTied(const SolvedEnvironment& solved, StateId s, ActionId demonstrated, ActionId b);

/// The rows of demonstrating a* at the non-terminal state s (see above), zero rows dropped.
[[nodiscard]] std::vector<Vector> demonstrationRows(const Mdp& mdp, const SolvedEnvironment& solved, StateId s,
                                                    ActionId demonstrated, bool tieRows);

/// The demonstration atoms of one environment. `environment` is recorded in the atoms; `rng` is the
/// environment's demonstration stream.
[[nodiscard]] std::vector<Atom> generateDemonstrationAtoms(const Mdp& mdp, const SolvedEnvironment& solved,
                                                           const Vector& trueReward, int environment,
                                                           const FeedbackSettings& settings, Rng& rng);

}  // namespace hscot
