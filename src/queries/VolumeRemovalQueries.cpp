// The volume-removal strategy (include/hscot/queries/ActiveQueries.hpp): the queries whose answer is expected to cut
// the most of the feasible cone, estimated with points of C ∩ B:
//   removal(q) = Σ_o p_o (1 − r_o),   p_o = share of points answering o,  r_o = share of points satisfying rows_o.

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/queries/ActiveQueries.hpp"

#include <algorithm>
#include <numeric>

namespace hscot::detail {
namespace {

double expectedRemoval(const std::vector<AnswerOption>& options, const std::vector<Vector>& points) {
  std::vector<double> answering(options.size(), 0.0);
  for (const Vector& w : points) answering[rationalOption(options, w)] += 1.0;
  double removal = 0.0;
  const auto n = static_cast<double>(points.size());
  for (std::size_t o = 0; o < options.size(); ++o) {
    if (answering[o] == 0.0 || options[o].rows.empty()) continue;
    double satisfying = 0.0;
    for (const Vector& w : points) {
      bool all = true;
      for (const Vector& v : options[o].rows) all = all && w.dot(v) >= 0.0;
      satisfying += all ? 1.0 : 0.0;
    }
    removal += (answering[o] / n) * (1.0 - satisfying / n);
  }
  return removal;
}

}  // namespace

std::vector<std::size_t> pickByVolumeRemoval(const ActiveState& state) {
  const std::vector<Vector> points = coneSamples(state.rows, static_cast<int>(state.estimate.size()), state.solver,
                                                 state.rng, kVolumeSamples);
  if (points.empty()) return randomUnanswered(state, state.batch);  // a contradictory cone: nothing to cut
  std::vector<std::pair<double, std::size_t>> scored;
  for (std::size_t i = 0; i < state.options.size(); ++i)
    if (!state.answered[i]) scored.emplace_back(-expectedRemoval(state.options[i], points), i);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < scored.size() && out.size() < state.batch; ++k) out.push_back(scored[k].second);
  return out;
}

QueryStrategyEntry volumeRemovalQueries() {
  return {"volume-removal", "the queries expected to remove the most of the feasible cone (sampled)",
          pickByVolumeRemoval};
}

}  // namespace hscot::detail
