#include "hscot/feedback/Correction.hpp"

#include "DistinctDraws.hpp"
#include "FeatureSum.hpp"
#include "JudgedReturn.hpp"
#include "PayloadJson.hpp"
#include "RolloutKernel.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <algorithm>
#include <optional>

namespace hscot {
namespace {

// The best and second-best pool trajectories of each start state (by return, first in pool order among equals),
// computed once per environment: bestPoolAlternative(i) is best unless i is best itself.
struct GroupLeaders {
  int best = -1;
  int second = -1;
};

GroupLeaders leadersOf(const TrajectoryPool& pool, PoolRange range) {
  GroupLeaders leaders;
  for (int i = range.begin; i < range.end; ++i) {
    if (leaders.best < 0 || pool.returnOf(i) > pool.returnOf(leaders.best)) {
      leaders.second = leaders.best;
      leaders.best = i;
    } else if (leaders.second < 0 || pool.returnOf(i) > pool.returnOf(leaders.second)) {
      leaders.second = i;
    }
  }
  return leaders;
}

}  // namespace

int bestPoolAlternative(const TrajectoryPool& pool, int rollout) {
  if (rollout < 0 || rollout >= pool.size())
    throwInvalid("bestPoolAlternative: rollout {} is out of range [0, {})", rollout, pool.size());
  const GroupLeaders leaders = leadersOf(pool, pool.byStart(pool.start(rollout)));
  return leaders.best == rollout ? leaders.second : leaders.best;
}

std::vector<Atom> generateCorrectionAtoms(const Mdp& mdp, const TrajectoryPool& pool, const Vector& trueReward,
                                          int environment, int queries, const FeedbackSettings& settings, Rng& rng) {
  if (queries < 0) throwInvalid("generateCorrectionAtoms: queries is {}, expected ≥ 0", queries);
  requireRewardWeights(mdp, trueReward, "generateCorrectionAtoms (true reward)");
  std::vector<Atom> atoms;
  if (pool.empty() || queries == 0) return atoms;
  if (!(pool.mdp() == mdp))
    throwInvalid("generateCorrectionAtoms: the pool was drawn in Mdp '{}', not in the given Mdp '{}'",
                 pool.mdp().name(), mdp.name());
  const TeacherModel& teacher = settings.teacher[Modality::Correction];
  const bool myopic = teacher.kind == TeacherModelKind::Myopic;
  const bool mistakes = teacher.kind == TeacherModelKind::Mistake;

  std::vector<GroupLeaders> leaders(static_cast<std::size_t>(mdp.numStates()));
  for (const StateId s : pool.startStates()) leaders[static_cast<std::size_t>(s)] = leadersOf(pool, pool.byStart(s));

  const detail::RolloutKernel kernel(mdp);
  Vector phi(mdp.featureDim());
  // A myopic teacher judges a trajectory by its return with γ' (the pool stores returns with γ).
  const auto myopicReturn = [&](const std::vector<StateId>& states) {
    return detail::discountedReturn(mdp, states, trueReward, teacher.parameter);
  };
  const auto count = std::min(static_cast<std::size_t>(queries), static_cast<std::size_t>(pool.size()));
  detail::DistinctDraws draws(static_cast<std::size_t>(pool.size()));
  for (std::size_t query = 0; query < count; ++query) {
    const int i = static_cast<int>(draws.next(rng));
    const StateId start = pool.start(i);
    const int length = pool.length(i);
    const GroupLeaders& group = leaders[static_cast<std::size_t>(start)];
    const int poolBest = group.best == i ? group.second : group.best;

    // The alternatives offered, numbered 0..K−1: the pool's best other trajectory from the same start (when there is
    // one), then the correctionTrials fresh rollouts. The best by return under w* and the best as the teacher judges
    // (the same unless myopic), first among equals; a fresh one is kept as the stream state it was drawn from and
    // its Φ, so that only the answer is materialised.
    const int offered = (poolBest >= 0 ? 1 : 0) + settings.correctionTrials;
    if (offered == 0) continue;
    struct Best {
      int alternative = -1;
      double value = -std::numeric_limits<double>::infinity();
      std::optional<Rng> stream;
      Vector features;
    };
    Best best;
    Best judged;
    if (poolBest >= 0) {
      best = {0, pool.returnOf(poolBest), std::nullopt, pool.feature(poolBest).transpose()};
      judged = best;
      if (myopic) judged.value = myopicReturn(pool.states(poolBest));
    }
    // Only a mistake can pick an alternative that is not the best: then the trials are replayed from here.
    const std::optional<Rng> trialsStart = mistakes ? std::optional<Rng>(rng) : std::nullopt;
    for (int trial = 0; trial < settings.correctionTrials; ++trial) {
      const Rng before = rng;
      kernel.run(start, length, rng, phi.data());
      const int alternative = (poolBest >= 0 ? 1 : 0) + trial;
      const double r = detail::orderedDot(trueReward, phi.data());
      if (best.alternative < 0 || r > best.value) best = {alternative, r, before, phi};  // strictly better replaces
      if (myopic) {
        Rng replay = before;
        const double j = myopicReturn(randomRollout(mdp, start, length, replay).states());
        if (judged.alternative < 0 || j > judged.value) judged = {alternative, j, before, phi};
      }
    }
    if (!myopic) judged = best;
    const double gain = best.value - pool.returnOf(i);
    const double judgedGain = myopic ? judged.value - myopicReturn(pool.states(i)) : gain;
    // A mistake replaces the rational answer below; every other model decides correct-versus-keep itself.
    const BinaryDecision decision =
        decideBinary(mistakes ? TeacherModel::rational() : teacher, gain, judgedGain, rng);
    const int rationalAnswer = gain > 0.0 ? best.alternative : -1;  // −1: keep ξ_R
    const bool corrects = decision.answer == BinaryAnswer::First || decision.answer == BinaryAnswer::Equal;
    int answer = corrects ? judged.alternative : -1;
    if (mistakes && mistakeStrikes(teacher, rng)) {
      // Another of the K + 1 answers, uniformly: k ∈ [0, K) over {−1, 0, …, K−1} without the rational one.
      int k = static_cast<int>(rng.below(static_cast<std::uint64_t>(offered))) - 1;
      if (k >= rationalAnswer) ++k;
      answer = k;
    }
    if (answer < 0) continue;  // the teacher keeps ξ_R
    if (decision.answer == BinaryAnswer::Equal && settings.equalAnswers == EqualAnswers::None) continue;

    // Materialise alternative `answer`: the pool's, or fresh trial t replayed from the trials' first stream state.
    int poolIndex = -1;
    Vector features;
    std::optional<Rng> stream;
    if (answer == best.alternative || answer == judged.alternative) {
      const Best& chosen = answer == best.alternative ? best : judged;
      features = chosen.features;
      stream = chosen.stream;
      if (!stream) poolIndex = poolBest;
    } else if (poolBest >= 0 && answer == 0) {
      poolIndex = poolBest;
      features = pool.feature(poolBest).transpose();
    } else {
      Rng replay = *trialsStart;
      for (int t = 0; t < answer - (poolBest >= 0 ? 1 : 0); ++t) kernel.run(start, length, replay, phi.data());
      stream = replay;
      kernel.run(start, length, replay, phi.data());
      features = phi;
    }
    if (isCancellationOf(features, pool.feature(i).transpose())) continue;  // the same Φ, up to rounding
    Vector v = features - pool.feature(i).transpose();
    Atom atom;
    atom.environment = environment;
    if (poolIndex >= 0) {
      atom.payload = CorrectionAtom{i, pool.trajectory(poolIndex), poolIndex};
    } else {
      Rng replay = *stream;
      atom.payload = CorrectionAtom{i, randomRollout(mdp, start, length, replay), -1};
    }
    atom.rows.push_back(v);
    if (decision.answer == BinaryAnswer::Equal) atom.rows.push_back(-v);
    detail::stampTeacher(atom, teacher,
                         decision.answer == BinaryAnswer::Equal ? TeacherAnswer::Equal
                         : answer == rationalAnswer             ? TeacherAnswer::AsRational
                                                                : TeacherAnswer::Changed);
    atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

namespace {

std::vector<Atom> correctionAtomsFromTable(const ModalityInput& in, Rng& rng) {
  return generateCorrectionAtoms(in.mdp, in.pool, in.trueReward, in.environment, in.queries, in.settings, rng);
}

nlohmann::ordered_json correctionToJson(const AtomPayload& payload, std::set<int>& referenced) {
  const auto& correction = std::get<CorrectionAtom>(payload);
  nlohmann::ordered_json out;
  out["rollout"] = correction.rollout;
  referenced.insert(correction.rollout);
  if (correction.correctedPoolIndex >= 0) {
    out["corrected_pool_index"] = correction.correctedPoolIndex;
    referenced.insert(correction.correctedPoolIndex);
  } else {
    out["corrected"] = trajectoryJson(correction.corrected.states(), correction.corrected.actions());
  }
  return out;
}

AtomPayload correctionFromJson(const nlohmann::json& json, const PayloadSource& source) {
  const int rollout = payload::memberIndex(json, "rollout", -1, source);
  (void)payload::poolTrajectory(rollout, "rollout", source);
  if (json.contains("corrected_pool_index")) {
    const int index = payload::memberIndex(json, "corrected_pool_index", -1, source);
    return CorrectionAtom{rollout, payload::poolTrajectory(index, "corrected_pool_index", source), index};
  }
  return CorrectionAtom{rollout, payload::trajectory(payload::member(json, "corrected", source), "corrected", source),
                        -1};
}

/// One environment's corrections, from above: min(q, n) atoms (distinct pool draws), 1 row each (2 for an equal:δ
/// teacher), each holding its corrected trajectory (at most H + 1 states and H actions, 4 bytes each). A query rolls
/// out the correction_trials fresh trajectories and replays the one answered: (trials + 2)·H·(1 + d/8) steps (twice
/// for a myopic teacher); the draws hold n indices, 8n bytes.
ModalityCost correctionCost(const ModalityCostInput& in) {
  const FeedbackSettings& s = in.settings;
  const TeacherModel& teacher = s.teacher[Modality::Correction];
  const double horizon = s.rolloutHorizon();
  ModalityCost cost;
  cost.atoms = std::min(in.queries, in.pool);
  cost.rowsPerAtom = teacher.kind == TeacherModelKind::Equal ? 2.0 : 1.0;
  cost.payloadBytes = 32.0 + 8.0 * (horizon + 1.0);
  cost.steps = cost.atoms * (s.correctionTrials + 2.0) * horizon * (1.0 + in.features / 8.0) *
               (teacher.kind == TeacherModelKind::Myopic ? 2.0 : 1.0);
  cost.scratchBytes = 8.0 * in.pool;
  cost.factors.push_back({"feedback.correction_trials", static_cast<double>(s.correctionTrials), 5.0});
  return cost;
}

}  // namespace

template <>
const ModalityDescriptor& modalityDescriptorOf<CorrectionAtom>() {
  static const ModalityDescriptor descriptor{.modality = Modality::Correction,
                                             .usesPool = true,
                                             .budgeted = true,
                                             .options = {},
                                             .generate = &correctionAtomsFromTable,
                                             .payloadToJson = &correctionToJson,
                                             .payloadFromJson = &correctionFromJson,
                                             .cost = &correctionCost};
  return descriptor;
}

}  // namespace hscot
