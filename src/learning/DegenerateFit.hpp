#pragma once
// Internal to src/learning: a fit whose ŵ no row sees. With V̂ the unit rows, ŵ ≠ 0 and |v̂_i·ŵ| ≤ slack for every i,
// ŵ lies (to the tolerance) in null(V̂), the lineality space L of the rows' cone C = {w : V̂w ≥ 0}: the rows cannot
// tell ŵ from −ŵ, so ŵ carries nothing they taught (a constant reward under E-stops of one-hot features). Such a ŵ is
// never reported as a consistent fit, whatever learner found it.

#include "hscot/core/Types.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"

namespace hscot::detail {

/// Sets result.degenerate from ŵ's row values `margins` = V̂ŵ; a fit that would be reported consistent (Separated,
/// ZeroMarginOnly) becomes NotIdentified.
inline void markDegenerate(LearnerResult& result, const Vector& margins, double slack) {
  result.degenerate = margins.size() > 0 && result.weights.lpNorm<1>() > 0.0 && margins.cwiseAbs().maxCoeff() <= slack;
  if (result.degenerate &&
      (result.status == LearnerStatus::Separated || result.status == LearnerStatus::ZeroMarginOnly))
    result.status = LearnerStatus::NotIdentified;
}

}  // namespace hscot::detail
