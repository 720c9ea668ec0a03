#pragma once
// Random feedback sets of a fixed budget B in one MDP (the finite-data regime of the paper's §3.2 and Appendix
// "Per-budget feasible region analysis"): the raw material of the feasibility heatmaps and the budget sweep.
//
// Paper protocol (default; the library's feedback generators, rational teacher, discounted sums Φ(τ) of the entering
// convention, feedback/*.hpp). A set of budget B is B queries:
//   demonstration  B optimal rollouts (at most demoLength steps) from uniform non-terminal starts; each one gives the
//                  rows ψ(s,a*) − ψ(s,b) of every state it visits (DemonstrationCandidates::Trajectories);
//   comparison     B comparison queries on a fresh trajectory pool (poolTrajsPerState random rollouts of at most
//                  `horizon` steps from every non-terminal state); exact ties give no row;
//   E-stop         B pool rollouts watched by the rational teacher (halt at the best halted return, Stay semantics);
//   correction     B pool rollouts corrected by the best same-start alternative (feedback/Correction.hpp).
// Reference protocol (docs/reference-behaviour.md §11.2, the authors' notebook): undiscounted sums of entered-state features,
// random rollouts with uniform non-terminal starts and horizon 20:
//   demonstration  B starts drawn with replacement; per start 10 optimal rollouts (≤ 100 steps, random tie breaking)
//                  against 100 random rollouts from the same start: F_opt − F_rand when w*·(F_opt − F_rand) > 0;
//   comparison     max(2B + 2, 6) random rollouts; distinct index pairs drawn (at most 20B attempts) until B pairs
//                  with different returns: F_better − F_worse;
//   correction     B random rollouts, each against the best of 10 random alternatives from its start (same horizon):
//                  F_best − F_orig if the alternative is better, else F_orig − F_best;
//   E-stop         B random rollouts halted by the authors' rule with β = 100 (feedback/EStop.hpp referenceHaltTime):
//                  F_prefix − F_full;
//   then rows rounded to 6 decimals are deduplicated and redundant rows removed (constraints/Redundancy.hpp).
// The authors' numpy streams are not reproduced: the reference protocol matches theirs in distribution only.
// Rows are returned normalised, zero rows dropped.
#include "hscot/core/Rng.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <string_view>
#include <vector>

namespace hscot {

enum class FeedbackProtocol { Paper, Reference };
[[nodiscard]] std::string_view toString(FeedbackProtocol protocol);

struct FiniteFeedbackOptions {
  FeedbackProtocol protocol = FeedbackProtocol::Paper;
  int horizon = 20;            ///< random rollouts take at most this many steps
  int poolTrajsPerState = 20;  ///< paper protocol: pool rollouts per non-terminal state
  int demoLength = 100;        ///< paper protocol: steps of a demonstrated optimal rollout at most
  void validate() const;
};

/// One random feedback set of budget B ≥ 1 (see above): n × d unit rows. `solver` is used by the reference protocol's
/// redundancy removal only.
[[nodiscard]] Matrix drawFeedbackRows(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                      Modality modality, int budget, const FiniteFeedbackOptions& options, Rng& rng,
                                      LpSolver& solver);

/// Sets for every (modality, budget, repetition): sets[m][b][r], drawn from stream
/// rng.child("feedback-set", {modality, budget value, r}), in parallel over all sets (results do not depend on
/// `threads`).
struct FeedbackDraws {
  std::vector<Modality> modalities;
  std::vector<int> budgets;
  int repetitions = 0;
  std::vector<std::vector<std::vector<Matrix>>> sets;
};
[[nodiscard]] FeedbackDraws drawFeedbackSets(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                             const std::vector<Modality>& modalities, const std::vector<int>& budgets,
                                             int repetitions, const FiniteFeedbackOptions& options, const Rng& rng,
                                             unsigned threads);

}  // namespace hscot
