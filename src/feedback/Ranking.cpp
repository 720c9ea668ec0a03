// Ranking atoms (beyond the paper; the order a person gives K outputs in RLHF practice, Plackett–Luce): the teacher
// orders K pool trajectories, best first.
//
// Each query draws K distinct pool indices uniformly without replacement (K = [feedback.ranking] size, default 3;
// none when the pool has fewer than K), with returns R under w*. An exact tie between two of them gives no atom, for
// every teacher (the query is consumed, as a tied comparison is). The teacher model (feedback/TeacherModel.hpp):
//   rational      by return, highest first
//   boltzmann:β   a Plackett–Luce sample: the first with probability ∝ exp(β R), then the next among the rest, …
//   mistake:p     the rational order, then with probability p one adjacent pair (uniform of the K − 1) swapped
//   skip:δ        no atom when two adjacent returns of the rational order differ by less than δ, else rational
//   equal:δ       the same as skip:δ (an order has no "can't tell")
//   myopic:γ'     ordered by the returns judged with discount γ'
// The atom's rows are the K − 1 adjacent differences  v_i = Φ(τ_(i)) − Φ(τ_(i+1))  (entering-reward Φ of the pool),
// so the rational teacher's rows hold under w* and imply every pairwise preference of the order. The Bayesian learner
// reads them as one Plackett–Luce factor (feedback/Modality.hpp ModalityLikelihood).

#include "JudgedReturn.hpp"
#include "PayloadJson.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Teacher.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hscot {
namespace ranking_feedback {

constexpr std::array kOptions{ModalityOption{.name = "size", .defaultValue = 3, .minimum = 2, .maximum = 8,
                                             .doc = "trajectories the teacher orders per query (K)"}};

/// `picks` ordered by value, highest first (ties by pool index).
std::vector<int> byValue(std::vector<int> picks, const std::vector<double>& value) {
  std::vector<std::size_t> place(picks.size());
  std::iota(place.begin(), place.end(), 0);
  std::stable_sort(place.begin(), place.end(), [&](std::size_t a, std::size_t b) { return value[a] > value[b]; });
  std::vector<int> out;
  for (const std::size_t k : place) out.push_back(picks[k]);
  return out;
}

std::vector<Atom> generate(const ModalityInput& in, Rng& rng) {
  const TrajectoryPool& pool = in.pool;
  const TeacherModel& teacher = in.settings.teacher[Modality::Ranking];
  validateTeacherModel(teacher);
  const int k = in.settings.modalityOption(Modality::Ranking, "size");
  std::vector<Atom> atoms;
  const auto n = static_cast<std::size_t>(pool.size());
  if (n < static_cast<std::size_t>(k)) return atoms;
  std::vector<std::size_t> shuffled(n);
  std::iota(shuffled.begin(), shuffled.end(), std::size_t{0});
  for (int q = 0; q < in.queries; ++q) {
    // K distinct indices by K steps of a Fisher–Yates shuffle of `shuffled` (any permutation of the pool's indices:
    // each step picks uniformly among the positions not yet taken), O(K) per query after one O(n) start.
    std::vector<int> picks;
    for (std::size_t t = 0; t < static_cast<std::size_t>(k); ++t) {
      std::swap(shuffled[t], shuffled[t + static_cast<std::size_t>(rng.below(n - t))]);
      picks.push_back(static_cast<int>(shuffled[t]));
    }
    std::vector<double> returns, judged;
    for (const int i : picks) {
      returns.push_back(pool.returnOf(i));
      judged.push_back(teacher.kind == TeacherModelKind::Myopic
                           ? detail::discountedReturn(pool.mdp(), pool.states(i), in.trueReward, teacher.parameter)
                           : pool.returnOf(i));
    }
    std::vector<double> sorted = returns;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;  // a tie: no order to give
    const std::vector<int> rational = byValue(picks, returns);
    std::vector<int> order = byValue(picks, judged);
    if (teacher.kind == TeacherModelKind::Boltzmann) {
      order.clear();
      for (const int place : samplePlackettLuceOrder(teacher.beta(), returns, rng))
        order.push_back(picks[static_cast<std::size_t>(place)]);
    } else if (teacher.kind == TeacherModelKind::Mistake) {
      if (mistakeStrikes(teacher, rng)) {
        const auto at = static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(k - 1)));
        std::swap(order[at], order[at + 1]);
      }
    } else if (teacher.kind == TeacherModelKind::Skip || teacher.kind == TeacherModelKind::Equal) {
      bool close = false;
      for (std::size_t i = 0; i + 1 < rational.size(); ++i)
        close = close || pool.returnOf(rational[i]) - pool.returnOf(rational[i + 1]) < teacher.parameter;
      if (close) continue;
    }
    Atom atom;
    atom.environment = in.environment;
    bool noise = false;
    for (std::size_t i = 0; i + 1 < order.size() && !noise; ++i) {
      const auto a = pool.feature(order[i]), b = pool.feature(order[i + 1]);
      atom.rows.push_back((a - b).transpose());
      noise = isCancellation(atom.rows.back().norm(), std::max(a.norm(), b.norm()));
    }
    if (noise) continue;  // the same Φ, up to rounding
    detail::stampTeacher(atom, teacher, order == rational ? TeacherAnswer::AsRational : TeacherAnswer::Changed);
    atom.payload = RankingAtom{std::move(order)};
    atom.consistentWithTruth = rowsConsistentWith(atom.rows, in.trueReward);
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

nlohmann::ordered_json toJson(const AtomPayload& payload, std::set<int>& referenced) {
  const auto& ranking = std::get<RankingAtom>(payload);
  referenced.insert(ranking.order.begin(), ranking.order.end());
  return {{"order", ranking.order}};
}

AtomPayload fromJson(const nlohmann::json& json, const PayloadSource& source) {
  RankingAtom ranking{payload::indices(json, "order", -1, source)};
  if (ranking.order.size() < 2) throwInvalid("{}.order: a ranking orders at least two trajectories", source.where);
  std::vector<int> sorted = ranking.order;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throwInvalid("{}.order: a trajectory is ranked twice", source.where);
  for (const int i : ranking.order) (void)payload::poolTrajectory(i, "order", source);
  return ranking;
}

/// One environment's rankings of K trajectories, from above: q atoms, K − 1 rows each, K pool indices of payload; n
/// steps to set up the shuffled indices (8n bytes) and K·(20 + d) a query (a draw, a sort, the rows); a myopic
/// teacher also redraws the K trajectories, K·H·(1 + d).
ModalityCost cost(const ModalityCostInput& in) {
  const double k = in.settings.modalityOption(Modality::Ranking, "size");
  const TeacherModel& teacher = in.settings.teacher[Modality::Ranking];
  ModalityCost out;
  out.atoms = in.pool >= k ? in.queries : 0.0;
  out.rowsPerAtom = k - 1.0;
  out.payloadBytes = 16.0 + 4.0 * k;
  const double redraw =
      teacher.kind == TeacherModelKind::Myopic ? k * in.settings.rolloutHorizon() * (1.0 + in.features) : 0.0;
  out.steps = in.pool + in.queries * (k * (20.0 + in.features) + redraw);
  out.scratchBytes = 8.0 * in.pool;
  out.factors.push_back({"feedback.ranking.size", k, 3.0});
  return out;
}

}  // namespace ranking_feedback

template <>
const ModalityDescriptor& modalityDescriptorOf<RankingAtom>() {
  static const ModalityDescriptor descriptor{.modality = Modality::Ranking,
                                             .usesPool = true,
                                             .budgeted = true,
                                             .options = ranking_feedback::kOptions,
                                             .generate = &ranking_feedback::generate,
                                             .payloadToJson = &ranking_feedback::toJson,
                                             .payloadFromJson = &ranking_feedback::fromJson,
                                             .cost = &ranking_feedback::cost};
  return descriptor;
}

}  // namespace hscot
