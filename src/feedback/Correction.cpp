#include "hscot/feedback/Correction.hpp"

#include "DistinctDraws.hpp"
#include "FeatureSum.hpp"
#include "PayloadJson.hpp"
#include "RolloutKernel.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/Teacher.hpp"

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
  const double beta = settings.betaOf(Modality::Correction);

  std::vector<GroupLeaders> leaders(static_cast<std::size_t>(mdp.numStates()));
  for (const StateId s : pool.startStates()) leaders[static_cast<std::size_t>(s)] = leadersOf(pool, pool.byStart(s));

  const detail::RolloutKernel kernel(mdp);
  Vector phi(mdp.featureDim());
  Vector bestFeatures(mdp.featureDim());
  const auto count = std::min(static_cast<std::size_t>(queries), static_cast<std::size_t>(pool.size()));
  detail::DistinctDraws draws(static_cast<std::size_t>(pool.size()));
  for (std::size_t query = 0; query < count; ++query) {
    const int i = static_cast<int>(draws.next(rng));
    const StateId start = pool.start(i);
    const GroupLeaders& group = leaders[static_cast<std::size_t>(start)];
    const int poolBest = group.best == i ? group.second : group.best;

    // The best alternative so far: a pool index, or a fresh rollout (its Φ, and the stream state it was drawn
    // from, so that only the winner is materialised).
    int bestIndex = poolBest;
    std::optional<Rng> bestFreshStream;
    double bestReturn = poolBest >= 0 ? pool.returnOf(poolBest) : -std::numeric_limits<double>::infinity();
    bool haveBest = poolBest >= 0;
    for (int trial = 0; trial < settings.correctionTrials; ++trial) {
      const Rng before = rng;
      kernel.run(start, pool.length(i), rng, phi.data());
      const double r = detail::orderedDot(trueReward, phi.data());
      if (!haveBest || r > bestReturn) {  // strictly better replaces
        haveBest = true;
        bestReturn = r;
        bestIndex = -1;
        bestFreshStream = before;
        bestFeatures = phi;
      }
    }
    if (!haveBest) continue;
    const double gain = bestReturn - pool.returnOf(i);
    if (gain == 0.0) continue;                                                 // nothing to prefer
    if (sampleBinaryChoice(beta, gain, rng) != BinaryChoice::First) continue;  // the teacher keeps ξ_R
    if (bestIndex >= 0) bestFeatures = pool.feature(bestIndex).transpose();
    Vector v = bestFeatures - pool.feature(i).transpose();
    if (v.norm() < tolerance::kZeroRow) continue;
    Atom atom;
    atom.environment = environment;
    atom.payload = CorrectionAtom{
        i, bestIndex >= 0 ? pool.trajectory(bestIndex) : randomRollout(mdp, start, pool.length(i), *bestFreshStream),
        bestIndex};
    atom.rows.push_back(std::move(v));
    atom.beta = beta;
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

}  // namespace

const ModalityDescriptor& correctionModality() {
  static const ModalityDescriptor descriptor{Modality::Correction, /*usesPool=*/true, /*budgeted=*/true,
                                             &correctionAtomsFromTable, &correctionToJson, &correctionFromJson};
  return descriptor;
}

}  // namespace hscot
