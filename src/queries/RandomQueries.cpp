// The random strategy (include/hscot/queries/ActiveQueries.hpp): B unanswered pool queries, uniformly.

#include "hscot/queries/ActiveQueries.hpp"

namespace hscot::detail {

QueryStrategyEntry randomQueries() {
  return {"random", "unanswered queries drawn uniformly (the uniform-queries baseline)",
          [](const ActiveState& state) { return randomUnanswered(state, state.batch); }, /*informed=*/false};
}

}  // namespace hscot::detail
