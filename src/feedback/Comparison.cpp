#include "hscot/feedback/Comparison.hpp"

#include "JudgedReturn.hpp"
#include "PayloadJson.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Teacher.hpp"

namespace hscot {

std::vector<Atom> generateComparisonAtoms(const TrajectoryPool& pool, const Vector& trueReward, int environment,
                                          int queries, const TeacherModel& teacher, EqualAnswers equalAnswers,
                                          Rng& rng) {
  if (queries < 0) throwInvalid("generateComparisonAtoms: queries is {}, expected ≥ 0", queries);
  validateTeacherModel(teacher);
  if (!pool.empty())
    requireEqual(trueReward.size(), static_cast<Eigen::Index>(pool.featureDim()),
                 "generateComparisonAtoms: true reward entries");
  std::vector<Atom> atoms;
  const auto n = static_cast<std::uint64_t>(pool.size());
  if (n < 2) return atoms;
  const bool myopic = teacher.kind == TeacherModelKind::Myopic;
  for (int q = 0; q < queries; ++q) {
    // i uniform on [0, n); j uniform on the other n − 1 indices.
    const auto i = static_cast<int>(rng.below(n));
    auto j = static_cast<int>(rng.below(n - 1));
    if (j >= i) ++j;
    const double gain = pool.returnOf(i) - pool.returnOf(j);
    const double judged =
        myopic ? detail::discountedReturn(pool.mdp(), pool.states(i), trueReward, teacher.parameter) -
                     detail::discountedReturn(pool.mdp(), pool.states(j), trueReward, teacher.parameter)
               : gain;
    const BinaryDecision decision = decideBinary(teacher, gain, judged, rng);
    if (decision.answer == BinaryAnswer::None) continue;  // no preference (an exact tie, a skip): the query is used
    if (decision.answer == BinaryAnswer::Equal && equalAnswers == EqualAnswers::None) continue;
    const bool first = decision.answer != BinaryAnswer::Second;  // Equal: rows ±(Φ_i − Φ_j)
    const int preferred = first ? i : j;
    const int other = first ? j : i;
    if (isCancellationOf(pool.feature(preferred), pool.feature(other))) continue;  // the same Φ, up to rounding
    Vector v = (pool.feature(preferred) - pool.feature(other)).transpose();
    Atom atom;
    atom.environment = environment;
    atom.payload = ComparisonAtom{preferred, other};
    if (decision.answer == BinaryAnswer::Equal) atom.rows.push_back(-v);
    atom.rows.insert(atom.rows.begin(), std::move(v));
    detail::stampTeacher(atom, teacher, decision.provenance);
    atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

namespace {

std::vector<Atom> comparisonAtomsFromTable(const ModalityInput& in, Rng& rng) {
  return generateComparisonAtoms(in.pool, in.trueReward, in.environment, in.queries,
                                 in.settings.teacher[Modality::Comparison], in.settings.equalAnswers, rng);
}

nlohmann::ordered_json comparisonToJson(const AtomPayload& payload, std::set<int>& referenced) {
  const auto& comparison = std::get<ComparisonAtom>(payload);
  nlohmann::ordered_json out;
  out["preferred"] = comparison.preferred;
  out["other"] = comparison.other;
  referenced.insert({comparison.preferred, comparison.other});
  return out;
}

AtomPayload comparisonFromJson(const nlohmann::json& json, const PayloadSource& source) {
  ComparisonAtom comparison{payload::memberIndex(json, "preferred", -1, source),
                            payload::memberIndex(json, "other", -1, source)};
  if (comparison.preferred == comparison.other)
    throwInvalid("{}: preferred and other are both {}, expected two trajectories", source.where, comparison.other);
  (void)payload::poolTrajectory(comparison.preferred, "preferred", source);
  (void)payload::poolTrajectory(comparison.other, "other", source);
  return comparison;
}

/// One environment's comparisons, from above: q atoms (one per query), 1 row each (2 for an equal:δ teacher);
/// 50 + 4d steps a query (two pool draws, a row); a myopic teacher also redraws both trajectories, 2H·(1 + d).
ModalityCost comparisonCost(const ModalityCostInput& in) {
  const TeacherModel& teacher = in.settings.teacher[Modality::Comparison];
  ModalityCost cost;
  cost.atoms = in.pool >= 2.0 ? in.queries : 0.0;
  cost.rowsPerAtom = teacher.kind == TeacherModelKind::Equal ? 2.0 : 1.0;
  const double redraw = teacher.kind == TeacherModelKind::Myopic
                            ? 2.0 * in.settings.rolloutHorizon() * (1.0 + in.features)
                            : 0.0;
  cost.steps = in.queries * (50.0 + 4.0 * in.features + redraw);
  return cost;
}

}  // namespace

template <>
const ModalityDescriptor& modalityDescriptorOf<ComparisonAtom>() {
  static const ModalityDescriptor descriptor{.modality = Modality::Comparison,
                                             .usesPool = true,
                                             .budgeted = true,
                                             .options = {},
                                             .generate = &comparisonAtomsFromTable,
                                             .payloadToJson = &comparisonToJson,
                                             .payloadFromJson = &comparisonFromJson,
                                             .cost = &comparisonCost};
  return descriptor;
}

}  // namespace hscot
