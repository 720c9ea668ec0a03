#pragma once
// Candidate feedback generation: for every training environment, its trajectory pool and its candidate atoms of
// every requested modality — the set 𝒳_k that the constraint universe and the teachers choose from (paper §5.2).
//
// Budgets. Each requested non-demonstration modality gets settings.totalBudget queries, split uniformly over the
// training environments in the given order: ⌊B/K⌋ each, the first B mod K environments one more (10 over 4 →
// 3, 3, 2, 2). A query is one draw of the modality (a pair, a rollout); it yields at most one atom (ties and
// "the teacher lets it run" yield none). Demonstrations are not budgeted (settings.demoCandidates). Only requested
// modalities are generated: no demonstrations unless requested (docs/reference-behaviour.md §12.1).
//
// Streams (core/Rng.hpp), for the environment with index k in the family and modality m (Modality's order):
//   pool:           Rng(seed).child("pool", {k}), then .child("state", {s}) per start state, then one seed per
//                   rollout (TrajectoryPool.hpp)
//   modality m:     Rng(seed).child("feedback", {k, m})
// so every atom depends only on (seed, k, m, settings, its budget share): not on the thread count, not on which
// other modalities are requested, not on the other training environments (its place in the list only sets its
// share, and a larger share extends the atoms of a smaller one). The pool is built only when a requested
// non-demonstration modality has a positive budget in that environment; when built it is always the same.
//
// Order of an environment's atoms: demonstrations, comparisons, E-stops, corrections (modalityRange gives each
// block). Environments are processed in parallel (core/Parallel.hpp), each writing only its own slot.

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hscot {

/// `total` split over `parts` ≥ 1: ⌊total/parts⌋ each, the first (total mod parts) one more.
[[nodiscard]] std::vector<int> splitBudget(int total, int parts);

/// Per-modality numbers, indexed by Modality.
using ModalityCounts = PerModality<std::size_t>;

/// The candidates of one training environment.
struct EnvironmentCandidates {
  int environment = 0;                       ///< position in trainingEnvironments (= Atom::environment)
  int familyIndex = 0;                       ///< index of the MDP in the family
  TrajectoryPool pool;  ///< empty when no requested modality needed it; its rollout data released (redraws only)
  std::vector<Atom> atoms;                   ///< demonstrations, then comparisons, E-stops, corrections
  PerModality<int> queries{};              ///< per modality: the budget share (demonstrations: 0, not budgeted)
  PerModality<PoolRange> modalityRange{};  ///< per modality: its block of `atoms`

  [[nodiscard]] std::span<const Atom> atomsOf(Modality m) const {
    const PoolRange r = modalityRange[m];
    return std::span<const Atom>(atoms).subspan(static_cast<std::size_t>(r.begin), static_cast<std::size_t>(r.size()));
  }
};

/// Seconds spent per stage. Stage times are summed over environments (thread-seconds); `wall` is the whole call.
struct CandidateTimings {
  double pool = 0.0;
  PerModality<double> modality{};
  double wall = 0.0;
};

struct CandidateAtoms {
  std::uint64_t seed = 0;
  FeedbackSettings settings;                        ///< the settings used
  std::vector<EnvironmentCandidates> environments;  ///< in the order of trainingEnvironments
  ModalityCounts atoms{};                           ///< atoms per modality, over all environments
  ModalityCounts rows{};                            ///< rows per modality
  ModalityCounts inconsistentAtoms{};               ///< atoms with consistentWithTruth == false, per modality
  CandidateTimings timings;

  [[nodiscard]] std::size_t totalAtoms() const;
};

/// Generates the candidates (see the header comment). `solved` holds the solution of every family member
/// (solveFamily), `trainingEnvironments` distinct family indices. threads = 0 uses every core. Throws
/// std::invalid_argument for invalid settings, sizes that do not match, or bad/repeated indices.
[[nodiscard]] CandidateAtoms generateCandidateAtoms(const EnvironmentFamily& family,
                                                    const std::vector<SolvedEnvironment>& solved,
                                                    const std::vector<int>& trainingEnvironments,
                                                    const FeedbackSettings& settings, std::uint64_t seed,
                                                    unsigned threads = 0);

}  // namespace hscot
