// The max-min strategy (include/hscot/queries/ActiveQueries.hpp): the queries closest to halving the cone through its
// centre ĉ = ŵ/‖ŵ‖, i.e. the smallest margin min_{v ∈ rows_o*} v̂·ĉ of the answer o* that ĉ would give.

#include "hscot/queries/ActiveQueries.hpp"

#include <algorithm>
#include <limits>

namespace hscot::detail {
namespace {

std::vector<std::size_t> pickByMaxMin(const ActiveState& state) {
  const Vector centre = state.estimate / state.estimate.norm();
  std::vector<std::pair<double, std::size_t>> scored;
  for (std::size_t i = 0; i < state.options.size(); ++i) {
    if (state.answered[i]) continue;
    const AnswerOption& best = state.options[i][rationalOption(state.options[i], centre)];
    double margin = std::numeric_limits<double>::infinity();  // no row: it cuts nothing, last
    for (const Vector& v : best.rows) margin = std::min(margin, v.dot(centre) / v.norm());
    scored.emplace_back(margin, i);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < scored.size() && out.size() < state.batch; ++k) out.push_back(scored[k].second);
  return out;
}

}  // namespace

QueryStrategyEntry maxMinQueries() {
  return {"max-min", "the queries whose hyperplane passes closest to the cone's centre (the estimate)", pickByMaxMin};
}

}  // namespace hscot::detail
