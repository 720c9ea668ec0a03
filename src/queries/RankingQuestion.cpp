// The ranking question (queries/QuestionDescriptor.hpp): "Put these in order, best first" of K trajectories A, B, ….
//
//   shows    the atom's K pool trajectories in a random order (a uniform permutation of the atom's)
//   answer   an order of the labels, best first, each once
//   rows     Φ(τ_(i)) − Φ(τ_(i+1)) of adjacent places (src/feedback/Ranking.cpp)
//   options  every order (K ≤ 6; for a larger K the K orders that put one trajectory first and keep the shown order
//            of the rest), with value Σ_i (K − i) Φ(τ_(i)): by the rearrangement inequality w·value is largest for
//            the order by w's returns, so the rational option is the rational order
//   respond  rational: by return, highest first (ties in the shown order); boltzmann:β: a Plackett–Luce sample;
//            mistake:p: the rational order with, with probability p, one adjacent pair swapped

#include "hscot/core/Error.hpp"
#include "hscot/feedback/Teacher.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hscot {
namespace ranking_question {

using Kind = QueryAnswer::Kind;
constexpr std::size_t kAllOrdersUpTo = 6;

std::vector<QuestionDraft> drafts(const DraftInput& in) {
  const auto& payload = std::get<RankingAtom>(in.atom.payload);
  QuestionDraft draft{emptyQuery(Modality::Ranking, in.environment), {}};
  const std::size_t k = payload.order.size();
  const std::vector<std::size_t> shown = in.order.sampleWithoutReplacement(k, k);  // place p shows payload[shown[p]]
  const std::vector<std::string> labels = trajectoryLabels(Modality::Ranking, k);
  for (std::size_t p = 0; p < k; ++p)
    draft.query.trajectories.push_back({labels[p], in.pool.trajectory(payload.order[shown[p]])});
  draft.designed.kind = Kind::Order;
  for (std::size_t rank = 0; rank < k; ++rank)
    draft.designed.order.push_back(static_cast<int>(std::find(shown.begin(), shown.end(), rank) - shown.begin()));
  return {std::move(draft)};
}

nlohmann::ordered_json answerShape(const Query& q) {
  nlohmann::ordered_json labels = nlohmann::ordered_json::array();
  for (const LabelledTrajectory& t : q.trajectories) labels.push_back(t.label);
  return {{"kind", "order"}, {"labels", std::move(labels)}};
}

void validate(const QueryAnswer& a, const Query& q, const Mdp&, std::string_view where) {
  if (a.kind != Kind::Order) throwInvalid("{} ({}): a ranking query takes \"order\": its labels, best first", where, q.id);
  std::vector<int> sorted = a.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(q.trajectories.size());
  std::iota(all.begin(), all.end(), 0);
  if (sorted != all)
    throwInvalid("{} ({}): the order must name each of the {} trajectories once", where, q.id, q.trajectories.size());
}

/// Φ of each trajectory the query shows, in its order.
std::vector<Vector> shownFeatures(const Query& query, const Mdp& mdp) {
  std::vector<Vector> phi;
  for (const LabelledTrajectory& t : query.trajectories) phi.push_back(discountedFeatureCount(mdp, t.trajectory));
  return phi;
}

/// The rows of an order (positions, best first) of trajectories with features `phi`.
std::vector<Vector> orderRows(const std::vector<Vector>& phi, const std::vector<int>& order) {
  std::vector<Vector> out;
  for (std::size_t i = 0; i + 1 < order.size(); ++i)
    addPreferenceRow(out, phi[static_cast<std::size_t>(order[i])], phi[static_cast<std::size_t>(order[i + 1])]);
  return out;
}

std::vector<Vector> rows(const QueryAnswer& answer, const Query& query, const AnswerContext& context) {
  return orderRows(shownFeatures(query, context.mdp), answer.order);
}

std::vector<AnswerOption> options(const Query& q, const AnswerContext& context) {
  const std::size_t k = q.trajectories.size();
  const std::vector<Vector> phi = shownFeatures(q, context.mdp);
  std::vector<std::vector<int>> orders;
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  if (k <= kAllOrdersUpTo) {
    do orders.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
  } else {
    for (std::size_t first = 0; first < k; ++first) {
      std::vector<int> o{static_cast<int>(first)};
      for (std::size_t i = 0; i < k; ++i)
        if (i != first) o.push_back(static_cast<int>(i));
      orders.push_back(std::move(o));
    }
  }
  std::vector<AnswerOption> out;
  for (std::vector<int>& o : orders) {
    QueryAnswer a;
    a.id = q.id;
    a.kind = Kind::Order;
    a.order = std::move(o);
    Vector value = Vector::Zero(context.mdp.featureDim());
    for (std::size_t i = 0; i < k; ++i)
      value += static_cast<double>(k - i) * phi[static_cast<std::size_t>(a.order[i])];
    std::vector<Vector> r = orderRows(phi, a.order);
    out.push_back({std::move(a), std::move(value), std::move(r)});
  }
  return out;
}

QueryAnswer simulate(const Query& q, const RespondentInput& in, Rng& rng) {
  const std::size_t k = q.trajectories.size();
  std::vector<double> returns;
  for (const LabelledTrajectory& t : q.trajectories)
    returns.push_back(in.trueReward.dot(discountedFeatureCount(in.mdp, t.trajectory)));
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Order;
  a.order.resize(k);
  std::iota(a.order.begin(), a.order.end(), 0);
  if (in.teacher.kind == TeacherModelKind::Boltzmann) {
    a.order = samplePlackettLuceOrder(in.teacher.beta(), returns, rng);
    return a;
  }
  std::stable_sort(a.order.begin(), a.order.end(), [&](int x, int y) {
    return returns[static_cast<std::size_t>(x)] > returns[static_cast<std::size_t>(y)];
  });
  if (mistakeStrikes(in.teacher, rng) && k > 1) {
    const auto at = static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(k - 1)));
    std::swap(a.order[at], a.order[at + 1]);
  }
  return a;
}

}  // namespace ranking_question

template <>
const QuestionDescriptor& questionDescriptorOf<RankingAtom>() {
  static const QuestionDescriptor descriptor{
      .modality = Modality::Ranking,
      .prompt = "Put these in order, best first",
      .title = "Ranking",
      .instructions = "Several paths of the robot. Put them in order, best first: drag a path, use its Move buttons, "
                      "or press its number and the arrow keys; then save the order.",
      .answerKind = "order",
      .askedAtState = false,
      .minTrajectories = 2,
      .maxTrajectories = 26,
      .letteredTrajectories = true,
      .maxLength = false,
      .drafts = &ranking_question::drafts,
      .answerShape = &ranking_question::answerShape,
      .validate = &ranking_question::validate,
      .rows = &ranking_question::rows,
      .demonstrated = nullptr,
      .options = &ranking_question::options,
      .simulate = &ranking_question::simulate,
  };
  return descriptor;
}

}  // namespace hscot
