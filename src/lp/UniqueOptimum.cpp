// The unique-optimum certificate of an LP's solution; the argument is in lp/UniqueOptimum.hpp.

#include "hscot/lp/UniqueOptimum.hpp"

#include <cmath>
#include <limits>

namespace hscot {

namespace unique_optimum {

/// True when `value` is within `tolerance` of a finite `lower` or `upper`.
bool atBound(double value, double lower, double upper, double tolerance) {
  return (std::isfinite(lower) && std::abs(value - lower) <= tolerance) ||
         (std::isfinite(upper) && std::abs(value - upper) <= tolerance);
}

}  // namespace unique_optimum

UniqueOptimumCertificate certifyUniqueOptimum(const LpProblem& problem, const LpResult& result, double floor,
                                              double boundTolerance) {
  UniqueOptimumCertificate out;
  const Eigen::Index n = problem.numVariables();
  const Eigen::Index m = problem.numRows();
  if (result.status != LpStatus::Optimal || result.x.size() != n || result.duals.size() != m) return out;
  const Vector activity = problem.rows * result.x;
  const Vector reduced = problem.objective - problem.rows.transpose() * result.duals;
  double smallest = std::numeric_limits<double>::infinity();
  const auto count = [&](double multiplier, bool atBound) {
    if (!atBound || !(std::abs(multiplier) > floor)) return;
    ++out.priced;
    smallest = std::min(smallest, std::abs(multiplier));
  };
  for (Eigen::Index i = 0; i < m; ++i)
    count(result.duals(i),
          unique_optimum::atBound(activity(i), problem.rowLower(i), problem.rowUpper(i), boundTolerance));
  for (Eigen::Index j = 0; j < n; ++j)
    count(reduced(j),
          unique_optimum::atBound(result.x(j), problem.columnLower(j), problem.columnUpper(j), boundTolerance));
  out.smallestPriced = out.priced > 0 ? smallest : 0.0;
  out.unique = out.priced == n;
  return out;
}

}  // namespace hscot
