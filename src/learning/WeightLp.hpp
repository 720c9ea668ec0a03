#pragma once
// Internal to src/learning: the building blocks of every LP over a weight vector.
//
// Variable layout: x = [ w (d, free) | u (d, ≥ 0) | extras ], and the L1 ball ‖w‖₁ ≤ 1 is the 2d + 1 rows
//     u_j − w_j ≥ 0,   u_j + w_j ≥ 0   (so u_j ≥ |w_j|),     Σ_j u_j ≤ 1.

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpSolver.hpp"

#include "DegenerateFit.hpp"

namespace hscot::detail {

using Index = Eigen::Index;

/// Appends the L1-ball rows for w = x[0..d), u = x[d..2d).
inline void addL1Ball(LpProblem& lp, Index d) {
  const Index n = lp.numVariables();
  Vector row = Vector::Zero(n);
  for (Index j = 0; j < d; ++j) {
    row.setZero();
    row(d + j) = 1.0;
    row(j) = -1.0;
    lp.addRow(row, 0.0, kLpInfinity);  // u_j − w_j ≥ 0
    row(j) = 1.0;
    lp.addRow(row, 0.0, kLpInfinity);  // u_j + w_j ≥ 0
  }
  row.setZero();
  row.segment(d, d).setOnes();
  lp.addRow(row, -kLpInfinity, 1.0);  // Σ u_j ≤ 1
}

/// [w free | u ≥ 0 | `extras` free] with zero objective and no rows.
inline LpProblem weightProblem(Index d, Index extras) {
  LpProblem lp = LpProblem::withVariables(2 * d + extras);
  lp.columnLower.segment(d, d).setZero();
  return lp;
}

/// Soft margin: maximise t − c Σ ξ_i s.t. v̂_i·w − t + ξ_i ≥ 0, ξ ≥ 0, t ≥ τ, ‖w‖₁ ≤ 1, with c = `penalty` per row.
/// x = [w | u | t | ξ].
inline LpResult softMarginLp(const Matrix& unit, double target, double penalty, LpSolver& solve) {
  const Index n = unit.rows();
  const Index d = unit.cols();
  LpProblem lp = weightProblem(d, 1 + n);
  lp.sense = LpSense::Maximise;
  lp.objective(2 * d) = 1.0;
  lp.columnLower(2 * d) = target;
  lp.objective.tail(n).setConstant(-penalty);
  lp.columnLower.tail(n).setZero();
  Vector row = Vector::Zero(lp.numVariables());
  for (Index i = 0; i < n; ++i) {
    row.setZero();
    row.head(d) = unit.row(i).transpose();
    row(2 * d) = -1.0;
    row(2 * d + 1 + i) = 1.0;
    lp.addRow(row, 0.0, kLpInfinity);
  }
  addL1Ball(lp, d);
  return solve.solve(lp);
}

/// The start of every fit: a result with ŵ = 0 and the row counts, and the unit rows (zero rows constrain nothing and
/// are dropped). The status is EmptyInput when no row is left.
inline UnitRows beginFit(const Matrix& rows, LearnerResult& result) {
  result.inputRows = static_cast<std::size_t>(rows.rows());
  result.weights = Vector::Zero(rows.cols());
  UnitRows units = unitRows(rows);
  result.usedRows = units.kept.size();
  result.zeroRows = result.inputRows - result.usedRows;
  if (units.rows.rows() == 0) result.status = LearnerStatus::EmptyInput;
  return units;
}

/// The end of every fit: margin = min_i v̂_i·ŵ and the rows with v̂·ŵ < −violationTolerance·‖ŵ‖₁.
inline void finishFit(LearnerResult& result, const Matrix& unit, const LearnerOptions& options) {
  if (unit.rows() == 0) return;
  const Vector margins = unit * result.weights;
  result.margin = margins.minCoeff();
  const double slack = options.violationTolerance * result.weights.lpNorm<1>();
  result.violatedRows = 0;
  for (Index i = 0; i < margins.size(); ++i)
    if (margins(i) < -slack) ++result.violatedRows;
  markDegenerate(result, margins, slack);
}

}  // namespace hscot::detail
