#pragma once
// Atom: one unit of teacher feedback that a teaching algorithm may select (paper §5: x = (k, f, c)), with the
// linear preference constraints it implies.
//
// Every row v of an atom means w·v ≥ 0: "the features of what the teacher preferred minus those of the
// alternative", in the entering-reward convention (Φ(τ) = Σ_{t<L} γ^t φ(s_{t+1}); ψ(s,a) as in
// mdp/SuccessorFeatures.hpp). Rows are NOT normalised (constraints/ConstraintSet normalises them); rows with
// ‖v‖₂ < tolerance::kZeroRow are never emitted, and an atom has at least one row.
//
// Payload per modality (pool indices refer to the environment's TrajectoryPool):
//   Demonstration  states s and the teacher's actions a* at them;  rows ψ(s,a*) − ψ(s,b)
//   Comparison     (preferred, other) pool indices;                  row  Φ(τ+) − Φ(τ−)
//   EStop          pool index of ξ_R, halt time t, halt semantics;   row  Φ(ξ_halted) − Φ(ξ_R)
//   Correction     pool index of ξ_R and the corrected trajectory;   row  Φ(ξ_corr) − Φ(ξ_R)
//   Ranking        K pool indices, best first;                        rows Φ(τ_i) − Φ(τ_{i+1}), i < K
// (feedback/Demonstration.hpp, Comparison.hpp, EStop.hpp and Correction.hpp define the rows exactly.)

#include "hscot/core/Types.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/feedback/Trajectory.hpp"

#include <cstddef>
#include <utility>
#include <variant>
#include <vector>

namespace hscot {

/// A row v counts as satisfied by w when w·v ≥ −kTruthConsistencySlack·‖w‖₂‖v‖₂ (a cosine threshold, so it does
/// not depend on the rows' scale): it absorbs the rounding of w·v for rows that w satisfies with equality.
inline constexpr double kTruthConsistencySlack = 1e-9;

/// The demonstrated (state, action) pairs, in the order demonstrated; equal sizes. One pair in the paper's setting
/// (DemonstrationCandidates::EveryState / SampledStates); every distinct (s_t, a_t) of a demonstrated trajectory
/// for DemonstrationCandidates::Trajectories.
struct DemonstrationAtom {
  static constexpr Modality kModality = Modality::Demonstration;
  std::vector<StateId> states;
  std::vector<ActionId> actions;
  bool operator==(const DemonstrationAtom&) const = default;
};

/// Two distinct pool trajectories, the one the teacher preferred first.
struct ComparisonAtom {
  static constexpr Modality kModality = Modality::Comparison;
  int preferred = 0;
  int other = 0;
  bool operator==(const ComparisonAtom&) const = default;
};

/// The teacher halted rollout `rollout` (a pool index) at time t: after s_0..s_t, 0 ≤ t < L.
struct EStopAtom {
  static constexpr Modality kModality = Modality::EStop;
  int rollout = 0;
  int haltTime = 0;
  EStopHalt halt = EStopHalt::Stay;  ///< what the halted trajectory does after s_t (feedback/EStop.hpp)
  bool operator==(const EStopAtom&) const = default;
};

/// The teacher replaced rollout `rollout` (a pool index) by `corrected`, a trajectory from the same start.
struct CorrectionAtom {
  static constexpr Modality kModality = Modality::Correction;
  int rollout = 0;
  Trajectory corrected;
  int correctedPoolIndex = -1;  ///< the pool index of `corrected`, or −1 for a fresh rollout
  bool operator==(const CorrectionAtom&) const = default;
};

/// K ≥ 2 distinct pool trajectories in the teacher's order, best first (src/feedback/Ranking.cpp).
struct RankingAtom {
  static constexpr Modality kModality = Modality::Ranking;
  std::vector<int> order;
  bool operator==(const RankingAtom&) const = default;
};

/// One alternative per modality, in Modality's order: the payload says which modality an atom is.
using AtomPayload = std::variant<DemonstrationAtom, ComparisonAtom, EStopAtom, CorrectionAtom, RankingAtom>;

namespace detail {
template <std::size_t... I>
constexpr bool payloadsInModalityOrder(std::index_sequence<I...>) {
  return ((modalityIndex(std::variant_alternative_t<I, AtomPayload>::kModality) == I) && ...);
}
}  // namespace detail
static_assert(std::variant_size_v<AtomPayload> == kModalityCount, "AtomPayload needs one alternative per modality");
static_assert(detail::payloadsInModalityOrder(std::make_index_sequence<kModalityCount>{}),
              "AtomPayload's alternatives must follow Modality's order");

/// The modality of a payload.
[[nodiscard]] inline Modality modalityOf(const AtomPayload& payload) { return static_cast<Modality>(payload.index()); }

struct Atom {
  int environment = 0;  ///< index in the list of training environments given to the generator
  AtomPayload payload;  ///< what the teacher said; its alternative is the atom's modality
  std::vector<Vector> rows;  ///< each v means w·v ≥ 0 (preferred minus other), not normalised, never zero
  /// The model of the teacher who gave it (feedback/TeacherModel.hpp); the authors' E-stop rule (EStopRule::Reference)
  /// is recorded as boltzmann with its β.
  TeacherModel teacher;
  /// How the answer relates to the rational teacher's: as rational, changed (a Boltzmann sample, a mistake, a myopic
  /// judgement that differs), or "can't tell" (an equal:δ teacher's ± pair of rows).
  TeacherAnswer answer = TeacherAnswer::AsRational;
  /// Every row satisfies w*·v ≥ −slack (rowsConsistentWith). Always true for the rational teacher's comparisons,
  /// corrections, demonstrations and best-halted-return E-stops; a noisy teacher's atom may be false (the teacher
  /// made a mistake, or said "equal" to options that differ), as may an E-stop of the authors' rule.
  bool consistentWithTruth = true;

  [[nodiscard]] Modality modality() const { return modalityOf(payload); }
  /// The rationality of the teacher who gave it: its Boltzmann β, +∞ for every other model.
  [[nodiscard]] double beta() const { return teacher.beta(); }
  bool operator==(const Atom&) const = default;
};

/// Whether w satisfies every row within kTruthConsistencySlack (see above).
[[nodiscard]] bool rowsConsistentWith(const std::vector<Vector>& rows, const Vector& w);

}  // namespace hscot
