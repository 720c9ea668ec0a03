#include "hscot/feedback/EStop.hpp"

#include "DistinctDraws.hpp"
#include "FeatureSum.hpp"
#include "JudgedReturn.hpp"
#include "PayloadJson.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace hscot {
namespace {

void requireHaltTime(std::span<const StateId> states, int haltTime, std::string_view where) {
  if (states.empty()) throwInvalid("{}: the state sequence is empty, expected s_0..s_L", where);
  const int length = static_cast<int>(states.size()) - 1;
  if (haltTime < 0 || haltTime > length)
    throwInvalid("{}: halt time {} is outside [0, L = {}]", where, haltTime, length);
}

}  // namespace

Vector haltedFeatureCount(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt) {
  requireHaltTime(states, haltTime, "haltedFeatureCount");
  const auto t = static_cast<std::size_t>(haltTime);
  Vector phi = discountedFeatureCount(mdp, states.subspan(0, t + 1));  // Σ_{k<t} γ^k φ(s_{k+1})
  if (halt == EStopHalt::Stay) {
    double discount = std::pow(mdp.gamma(), haltTime);
    for (std::size_t k = t; k + 1 < states.size(); ++k, discount *= mdp.gamma())
      phi += discount * mdp.features().row(states[t]).transpose();  // re-entering s_t earns φ(s_t)
  }
  return phi;
}

Vector estopRow(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt) {
  requireHaltTime(states, haltTime, "estopRow");
  const auto t = static_cast<std::size_t>(haltTime);
  for (const StateId s : states)
    if (s < 0 || s >= mdp.numStates()) throwInvalid("estopRow: state {} is out of range [0, {})", s, mdp.numStates());
  const Matrix& features = mdp.features();
  Vector v = Vector::Zero(mdp.featureDim());
  double discount = std::pow(mdp.gamma(), haltTime);  // γ^k for k = t, t+1, …
  for (std::size_t k = t; k + 1 < states.size(); ++k, discount *= mdp.gamma()) {
    if (halt == EStopHalt::Stay)
      v += discount * (features.row(states[t]) - features.row(states[k + 1])).transpose();
    else
      v -= discount * features.row(states[k + 1]).transpose();
  }
  return v;
}

double estopRowOperandNorm(const Mdp& mdp, std::span<const StateId> states, int haltTime, EStopHalt halt) {
  const int length = static_cast<int>(states.size()) - 1;
  return std::max(haltedFeatureCount(mdp, states, haltTime, halt).norm(),
                  haltedFeatureCount(mdp, states, length, halt).norm());
}

HaltChoice bestHalt(const Mdp& mdp, std::span<const StateId> states, const Vector& w, EStopHalt halt) {
  requireRewardWeights(mdp, w, "bestHalt");
  if (states.size() < 2) throwInvalid("bestHalt: the rollout has length {}, expected ≥ 1", states.size() - 1);
  const auto length = states.size() - 1;
  const Matrix& features = mdp.features();
  auto reward = [&](StateId s) {
    return detail::orderedDot(w, features.data() + static_cast<std::size_t>(s) * w.size());
  };
  // Suffix sums from the end: G_t = Σ_{k=t}^{L−1} γ^k r(s_{k+1}), Γ_t = Σ_{k=t}^{L−1} γ^k, so that
  //   Stay:     R(halted_t) − R(ξ_R) = r(s_t) Γ_t − G_t,     Truncate:  −G_t.
  std::vector<double> discount(length);
  double g = 1.0;
  for (std::size_t k = 0; k < length; ++k, g *= mdp.gamma()) discount[k] = g;
  double suffixReward = 0.0;
  double suffixDiscount = 0.0;
  HaltChoice best{static_cast<int>(length) - 1, -std::numeric_limits<double>::infinity()};
  for (std::size_t k = length; k-- > 0;) {
    suffixReward += discount[k] * reward(states[k + 1]);
    suffixDiscount += discount[k];
    const double gain = halt == EStopHalt::Stay ? reward(states[k]) * suffixDiscount - suffixReward : -suffixReward;
    if (gain >= best.gain) best = {static_cast<int>(k), gain};  // ≥ while going backwards: the first maximiser
  }
  const Vector v = estopRow(mdp, states, best.haltTime, halt);
  best.gain = detail::orderedDot(w, v.data());
  return best;
}

int referenceHaltTime(std::span<const double> stepRewards, double beta) {
  if (stepRewards.empty()) throwInvalid("referenceHaltTime: no step rewards, expected a rollout of length ≥ 1");
  if (!(beta > 0.0) || !std::isfinite(beta)) throwInvalid("referenceHaltTime: β is {}, expected a finite β > 0", beta);
  double full = 0.0;  // F = Σ_k r_k (sequentially; equal to the last prefix return)
  for (const double r : stepRewards) full += r;
  const double a = beta * full;
  double prefix = 0.0;
  double bestScore = -std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (std::size_t u = 0; u < stepRewards.size(); ++u) {
    prefix += stepRewards[u];  // c_u
    const double b = beta * prefix;
    // scipy.special.logsumexp([a, b]) = log(e^{a−m} + e^{b−m}) + m, m = max(a, b), in double precision.
    const double m = std::max(a, b);
    const double lse = std::log(std::exp(a - m) + std::exp(b - m)) + m;
    const double score = b - lse;
    if (score > bestScore) {  // strict: numpy's argmax returns the first maximiser
      bestScore = score;
      best = u;
    }
  }
  return static_cast<int>(best) + 1;
}

std::vector<Atom> generateEStopAtoms(const Mdp& mdp, const TrajectoryPool& pool, const Vector& trueReward,
                                     int environment, int queries, const FeedbackSettings& settings, Rng& rng) {
  if (queries < 0) throwInvalid("generateEStopAtoms: queries is {}, expected ≥ 0", queries);
  requireRewardWeights(mdp, trueReward, "generateEStopAtoms (true reward)");
  std::vector<Atom> atoms;
  if (pool.empty() || queries == 0) return atoms;
  if (!(pool.mdp() == mdp))
    throwInvalid("generateEStopAtoms: the pool was drawn in Mdp '{}', not in the given Mdp '{}'", pool.mdp().name(),
                 mdp.name());
  const bool reference = settings.estopRule == EStopRule::Reference;
  const TeacherModel& teacher = settings.teacher[Modality::EStop];
  // A myopic teacher judges halting on the same MDP with its own discount.
  std::optional<Mdp> judging;
  if (teacher.kind == TeacherModelKind::Myopic) judging.emplace(withDiscount(mdp, teacher.parameter));
  const bool mistakes = teacher.kind == TeacherModelKind::Mistake;
  const auto count = std::min(static_cast<std::size_t>(queries), static_cast<std::size_t>(pool.size()));
  std::vector<double> stepRewards;
  detail::DistinctDraws draws(static_cast<std::size_t>(pool.size()));
  for (std::size_t query = 0; query < count; ++query) {
    const int i = static_cast<int>(draws.next(rng));
    if (pool.length(i) < 1) continue;
    const Trajectory rollout = pool.trajectory(i);
    const std::span<const StateId> states(rollout.states());
    const int length = pool.length(i);
    Atom atom;
    atom.environment = environment;
    if (reference) {
      stepRewards.clear();
      for (std::size_t k = 1; k < states.size(); ++k)
        stepRewards.push_back(detail::orderedDot(
            trueReward, mdp.features().data() + static_cast<std::size_t>(states[k]) * trueReward.size()));
      const int haltTime = referenceHaltTime(stepRewards, settings.estopReferenceBeta);
      if (haltTime >= length) continue;  // the authors' "no constraint"
      const HaltChoice rational = bestHalt(mdp, states, trueReward, settings.estopHalt);
      atom.payload = EStopAtom{i, haltTime, settings.estopHalt};
      atom.rows.push_back(estopRow(mdp, states, haltTime, settings.estopHalt));
      detail::stampTeacher(atom, TeacherModel::boltzmann(settings.estopReferenceBeta),
                           rational.gain > 0.0 && rational.haltTime == haltTime ? TeacherAnswer::AsRational
                                                                                : TeacherAnswer::Changed);
    } else {
      // The answers: "never" (−1) or a halt time t ∈ [0, L). The rational one halts at the best t iff that gains.
      const HaltChoice best = bestHalt(mdp, states, trueReward, settings.estopHalt);
      const int rationalAnswer = best.gain > 0.0 ? best.haltTime : -1;
      // bestHalt on the judging MDP: the halt time and gain under γ'.
      const HaltChoice judged = judging ? bestHalt(*judging, states, trueReward, settings.estopHalt) : best;
      // A mistake replaces the rational answer below; every other model decides halt-versus-continue itself.
      const BinaryDecision decision =
          decideBinary(mistakes ? TeacherModel::rational() : teacher, best.gain, judged.gain, rng);
      const bool halts = decision.answer == BinaryAnswer::First || decision.answer == BinaryAnswer::Equal;
      int answer = halts ? judged.haltTime : -1;
      if (mistakes && mistakeStrikes(teacher, rng)) {
        // Another of the L + 1 answers, uniformly: k ∈ [0, L) over {−1, 0, …, L−1} without the rational one.
        int k = static_cast<int>(rng.below(static_cast<std::uint64_t>(length))) - 1;
        if (k >= rationalAnswer) ++k;
        answer = k;
      }
      if (answer < 0) continue;  // the teacher lets it run: no atom
      if (decision.answer == BinaryAnswer::Equal && settings.equalAnswers == EqualAnswers::None) continue;
      atom.payload = EStopAtom{i, answer, settings.estopHalt};
      atom.rows.push_back(estopRow(mdp, states, answer, settings.estopHalt));
      if (decision.answer == BinaryAnswer::Equal) atom.rows.push_back(-atom.rows.front());
      detail::stampTeacher(atom, teacher,
                           decision.answer == BinaryAnswer::Equal ? TeacherAnswer::Equal
                           : answer == rationalAnswer             ? TeacherAnswer::AsRational
                                                                  : TeacherAnswer::Changed);
    }
    if (isCancellation(atom.rows.front().norm(),
                       estopRowOperandNorm(mdp, states, std::get<EStopAtom>(atom.payload).haltTime, settings.estopHalt)))
      continue;  // halting changes Φ only by rounding
    atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

namespace {

std::vector<Atom> estopAtomsFromTable(const ModalityInput& in, Rng& rng) {
  return generateEStopAtoms(in.mdp, in.pool, in.trueReward, in.environment, in.queries, in.settings, rng);
}

nlohmann::ordered_json estopToJson(const AtomPayload& payload, std::set<int>& referenced) {
  const auto& estop = std::get<EStopAtom>(payload);
  nlohmann::ordered_json out;
  out["rollout"] = estop.rollout;
  out["halt_time"] = estop.haltTime;
  out["halt"] = nameOf(kEStopHaltNames, estop.halt);
  referenced.insert(estop.rollout);
  return out;
}

AtomPayload estopFromJson(const nlohmann::json& json, const PayloadSource& source) {
  EStopAtom estop;
  estop.rollout = payload::memberIndex(json, "rollout", -1, source);
  const Trajectory& rollout = payload::poolTrajectory(estop.rollout, "rollout", source);
  estop.haltTime = payload::memberIndex(json, "halt_time", std::max(rollout.length(), 1), source);
  const nlohmann::json& halt = payload::member(json, "halt", source);
  const auto value = halt.is_string() ? valueNamed(kEStopHaltNames, halt.get<std::string>()) : std::nullopt;
  if (!value) throwInvalid("{}.halt: expected one of {}", source.where, namesOf(kEStopHaltNames));
  estop.halt = *value;
  return estop;
}

/// One environment's E-stops, from above: min(q, n) atoms (distinct pool draws), 1 row each (2 for an equal:δ
/// teacher); a query redraws its rollout and scans its halt times, H·(2 + d) steps (twice for a myopic teacher,
/// who judges with γ' too); the draws hold n indices, 8n bytes.
ModalityCost estopCost(const ModalityCostInput& in) {
  const TeacherModel& teacher = in.settings.teacher[Modality::EStop];
  ModalityCost cost;
  cost.atoms = std::min(in.queries, in.pool);
  cost.rowsPerAtom = teacher.kind == TeacherModelKind::Equal ? 2.0 : 1.0;
  cost.steps = cost.atoms * in.settings.rolloutHorizon() * (2.0 + in.features) *
               (teacher.kind == TeacherModelKind::Myopic ? 2.0 : 1.0);
  cost.scratchBytes = 8.0 * in.pool;
  return cost;
}

}  // namespace

template <>
const ModalityDescriptor& modalityDescriptorOf<EStopAtom>() {
  static const ModalityDescriptor descriptor{.modality = Modality::EStop,
                                             .usesPool = true,
                                             .budgeted = true,
                                             .options = {},
                                             .generate = &estopAtomsFromTable,
                                             .payloadToJson = &estopToJson,
                                             .payloadFromJson = &estopFromJson,
                                             .cost = &estopCost};
  return descriptor;
}

}  // namespace hscot
