// The verify strategy (include/hscot/queries/ActiveQueries.hpp): volume removal that spends every second question on
// checking an answer the estimate hangs on. People make mistakes, and a learner that trusts every answer lets one
// wrong answer cut the true reward out of the cone for good; an answer that nothing else supports is the one whose
// mistake would cost the most, so it is the one to check.
//
// The rule. With answers a_1..a_m so far, ŵ learnt from all of them and ŵ_{−i} from all but a_i (nextQueries
// computes them with the same learner; QueryStrategyEntry::dependence), the single-answer dependence of a_i is
//     δ_i = ∠(ŵ, ŵ_{−i})                                   (90° when nothing is learnt without a_i)
// and a_i is suspect when δ_i > kVerifyAngleDegrees: ŵ hangs on it alone. (A max-margin ŵ depends only on its
// support rows, so only answers with a row at the smallest margin can be suspect; a repeated or corroborated answer
// is not, since the rows that agree with it keep ŵ where it is when it is left out.)
// Slot k of a batch asked after n answers (k = 0..B−1) verifies when n + k is odd, so at most every second question
// checks an answer; the suspects are taken in decreasing δ_i (earlier answer first among equals), one per verifying
// slot. For suspect a_i with rows R_i, the points w_1..w_N of C_{−i} ∩ B (the cone of every other answer,
// analysis/ConeVolume.hpp coneSamples, N = kVolumeSamples) are split by s(w) = [w·v ≥ 0 for all v ∈ R_i], the side
// a_i says w* lies on. For every unanswered pool question q with options o and rational answer o(w),
//     agreement(q, o) = ( #{j : s(w_j), o(w_j) = o} + #{j : ¬s(w_j), o(w_j) ≠ o} ) / N,
// how well "q is answered o" predicts a_i over the rewards the other answers still allow. (q, o) is implied by a_i
// when o(w_j) = o at every point with s(w_j), i.e. on the samples of the current cone C = C_{−i} ∩ {s}: answering
// anything else then contradicts a_i (up to the sampling), so a disagreement is a contradiction the learner sees, not
// a thin sliver of the cone that it would trust. The corroborating question is the unanswered q of an implied (q, o)
// of highest agreement, or, when no (q, o) is implied, the q of highest agreement (lowest pool index among equals).
// It is asked when that agreement is at least kVerifyAgreement and both sides hold at least kVerifySide of the points
// (else a_i cuts nothing the other answers leave open, and the slot goes to the next suspect). A corroborating answer that agrees with a_i backs it (a_i stops
// being suspect); one that disagrees makes the answers contradict each other, and the learner decides by the rest
// (soft-margin, or robust-em: learning/RobustEmLearner.hpp) — the next verifying slot then asks about the suspect
// again, so a one-against-one conflict gets a third answer. Slots without a suspect, and the non-verifying ones, get
// volume removal's queries (those not already taken). A repeat of the very question is never asked: the pool's
// questions are asked once (answered.json keeps one answer per question and respondent), and a person asked the
// same question twice tends to repeat their answer rather than give an independent one.
//
// Deterministic: the suspects and their order come from the answers; the samples from the strategy's stream.

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/queries/ActiveQueries.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hscot::detail {
namespace verify_queries_detail {

inline constexpr double kVerifyAgreement = 0.75;
inline constexpr double kVerifySide = 0.05;

double angleDegrees(const Vector& a, const Vector& b) {
  const double na = a.norm(), nb = b.norm();
  if (na == 0.0 || nb == 0.0) return 90.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

/// The corroborating question for answer `suspect` (the header comment), or state.options.size() when none.
std::size_t corroborate(const ActiveState& state, std::size_t suspect, const std::vector<std::size_t>& taken) {
  const auto d = static_cast<Eigen::Index>(state.estimate.size());
  std::vector<Vector> own;
  Eigen::Index others = 0;
  for (std::size_t r = 0; r < state.rowAnswer.size(); ++r) {
    if (state.rowAnswer[r] == suspect) own.push_back(state.rows.row(static_cast<Eigen::Index>(r)).transpose());
    else ++others;
  }
  const std::size_t none = state.options.size();
  if (own.empty()) return none;
  Matrix rest(others, d);
  Eigen::Index k = 0;
  for (std::size_t r = 0; r < state.rowAnswer.size(); ++r)
    if (state.rowAnswer[r] != suspect) rest.row(k++) = state.rows.row(static_cast<Eigen::Index>(r));
  const std::vector<Vector> points = coneSamples(rest, static_cast<int>(d), state.solver, state.rng, kVolumeSamples);
  if (points.empty()) return none;
  std::vector<char> side;
  std::size_t sideCount = 0;
  for (const Vector& w : points) {
    bool all = true;
    for (const Vector& v : own) all = all && w.dot(v) >= 0.0;
    side.push_back(all ? 1 : 0);
    sideCount += all ? 1 : 0;
  }
  const auto n = static_cast<double>(points.size());
  const double share = static_cast<double>(sideCount) / n;
  if (share < kVerifySide || share > 1.0 - kVerifySide) return none;
  std::size_t best = none;
  double bestAgreement = -1.0;
  bool bestImplied = false;
  for (std::size_t q = 0; q < state.options.size(); ++q) {
    if (state.answered[q] || state.options[q].empty() || std::find(taken.begin(), taken.end(), q) != taken.end())
      continue;
    const std::size_t m = state.options[q].size();
    std::vector<double> onSide(m, 0.0), offSide(m, 0.0);
    for (std::size_t j = 0; j < points.size(); ++j)
      (side[j] ? onSide : offSide)[rationalOption(state.options[q], points[j])] += 1.0;
    const double totalOff = n - static_cast<double>(sideCount);
    for (std::size_t o = 0; o < m; ++o) {
      const double agreement = (onSide[o] + (totalOff - offSide[o])) / n;
      const bool implied = onSide[o] == static_cast<double>(sideCount);
      if ((implied && !bestImplied) || (implied == bestImplied && agreement > bestAgreement)) {
        bestAgreement = agreement;
        best = q;
        bestImplied = implied;
      }
    }
  }
  return bestAgreement >= kVerifyAgreement ? best : none;
}

std::vector<std::size_t> pickByVerifying(const ActiveState& state) {
  // The suspects, most dependent first.
  std::vector<std::pair<double, std::size_t>> suspects;
  for (std::size_t i = 0; i < state.withoutAnswer.size(); ++i) {
    const double delta = angleDegrees(state.estimate, state.withoutAnswer[i]);
    if (delta > kVerifyAngleDegrees) suspects.emplace_back(-delta, i);
  }
  std::stable_sort(suspects.begin(), suspects.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t answered = state.answerQuery.size();
  std::vector<std::size_t> out;
  std::vector<char> slotVerifies(state.batch, 0);
  std::size_t next = 0;
  for (std::size_t slot = 0; slot < state.batch; ++slot) {
    if ((answered + slot) % 2 == 0) continue;
    while (next < suspects.size()) {
      const std::size_t q = corroborate(state, suspects[next++].second, out);
      if (q < state.options.size()) {
        out.push_back(q);
        slotVerifies[slot] = 1;
        break;
      }
    }
  }
  // The other slots: volume removal's best queries not already taken, in its order.
  std::vector<char> taken(state.answered.begin(), state.answered.end());
  for (const std::size_t q : out) taken[q] = 1;
  ActiveState base{state.pool, state.options, taken, state.rows, state.estimate, state.batch - out.size(),
                   state.rng, state.solver, state.rowAnswer, state.answerQuery, state.withoutAnswer};
  const std::vector<std::size_t> removal = base.batch ? pickByVolumeRemoval(base) : std::vector<std::size_t>{};
  // Asking order: slot by slot, a verifying slot its corroborating question, the others volume removal's next.
  std::vector<std::size_t> ordered;
  std::size_t v = 0, r = 0;
  for (std::size_t slot = 0; slot < state.batch; ++slot) {
    if (slotVerifies[slot]) ordered.push_back(out[v++]);
    else if (r < removal.size()) ordered.push_back(removal[r++]);
  }
  return ordered;
}

}  // namespace verify_queries_detail

QueryStrategyEntry verifyQueries() {
  return {.name = "verify",
          .description = "volume removal that spends every second question corroborating an answer the estimate "
                         "hangs on alone",
          .pick = verify_queries_detail::pickByVerifying,
          .informed = true,
          .dependence = true};
}

}  // namespace hscot::detail
