// Blind spots of a constraint set; the definitions and the LPs are in include/hscot/constraints/BlindSpots.hpp.

#include "hscot/constraints/BlindSpots.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <cmath>
#include <numbers>

namespace hscot {
namespace {

using Index = Eigen::Index;

/// An optimum moves when ‖u‖₂ exceeds this (u = w − ŵ*): below it, it is ŵ* up to the LP's tolerance.
constexpr double kAmbiguityMove = 1e-7;

/// max { c·w : Û w ≥ 0, t·w = 1, t − 1 ≤ w ≤ t + 1 } (t = ŵ*).
LpResult sliceLp(const Matrix& unit, const Vector& truth, const Vector& c, LpSolver& solver) {
  const Index d = truth.size();
  LpProblem lp = LpProblem::withVariables(d);
  lp.sense = LpSense::Maximise;
  lp.objective = c;
  lp.columnLower = truth.array() - 1.0;
  lp.columnUpper = truth.array() + 1.0;
  for (Index i = 0; i < unit.rows(); ++i) lp.addRow(unit.row(i).transpose(), 0.0, kLpInfinity);
  lp.addRow(truth, 1.0, 1.0);
  return solver.solve(lp);
}

}  // namespace

BlindSpots findBlindSpots(const Matrix& V, LpSolver& solver, const Vector* trueReward, bool ambiguity) {
  const Index d = V.cols();
  if (d < 1) throwInvalid("blind spots: the rows ({} × {}) have no columns", V.rows(), d);
  if (!V.allFinite()) throwInvalid("blind spots: the rows ({} × {}) have a non-finite entry", V.rows(), d);
  if (trueReward != nullptr &&
      (trueReward->size() != d || !trueReward->allFinite() || trueReward->norm() < tolerance::kZeroRow))
    throwInvalid("blind spots: w* needs {} finite entries, not all zero (got {})", d, trueReward->size());

  BlindSpots out;
  out.dimension = static_cast<int>(d);
  const UnitRows unit = unitRows(V);
  out.rows = static_cast<std::size_t>(unit.rows.rows());

  // L = null(V̂): the directions no row sees.
  const SpaceSplit split = splitSpace(unit.rows, d);
  out.lineality = split.nullSpace;
  out.linealityDimension = static_cast<int>(split.nullSpace.cols());
  const Vector ones = Vector::Ones(d) / std::sqrt(static_cast<double>(d));
  out.constantShiftInvisible =
      out.linealityDimension > 0 && (split.nullSpace.transpose() * ones).norm() >= 1.0 - tolerance::kRank * 1e3;

  const ConeShape shape = coneShape(unit.rows, solver);
  out.complete = shape.ok;
  if (shape.ok) {
    out.coneDimension = shape.coneDimension;
    out.onlyZero = shape.coneDimension == 0;
  }

  if (trueReward == nullptr) return out;
  out.truthKnown = true;
  const Vector truth = trueReward->normalized();
  out.truthFeasible = unit.rows.rows() == 0 || (unit.rows * truth).minCoeff() >= -tolerance::kConeImplication;
  if (!out.truthFeasible) return out;
  out.pinned = shape.ok && out.coneDimension == 1 && out.linealityDimension == 0;
  if (d == 1 || !ambiguity) return out;

  // Orthonormal basis of w*^⊥, then the 2(d − 1) slice LPs.
  const Matrix orthogonal = splitSpace(truth.transpose(), d).nullSpace;
  for (Index j = 0; j < orthogonal.cols(); ++j) {
    for (const double sign : {1.0, -1.0}) {
      const LpResult solved = sliceLp(unit.rows, truth, sign * orthogonal.col(j), solver);
      if (solved.status != LpStatus::Optimal) {
        out.complete = false;
        continue;
      }
      const Vector u = solved.x - truth;
      const double move = u.norm();
      if (move <= kAmbiguityMove) continue;
      bool seen = false;
      for (const AmbiguousReward& e : out.extremes) seen = seen || (e.weights - solved.x).norm() <= kAmbiguityMove;
      if (seen) continue;
      const bool capped = u.cwiseAbs().maxCoeff() >= 1.0 - kAmbiguityMove;
      out.extremes.push_back({solved.x, u / move, std::atan(move) * 180.0 / std::numbers::pi, capped});
    }
  }
  for (std::size_t k = 0; k < out.extremes.size(); ++k)
    if (out.largest < 0 || out.extremes[k].angleDegrees > out.extremes[static_cast<std::size_t>(out.largest)].angleDegrees)
      out.largest = static_cast<int>(k);
  return out;
}

std::optional<Vector> singleBlindDirection(const BlindSpots& spots) {
  if (spots.linealityDimension != 1) return std::nullopt;
  return canonicalNullVector(spots.lineality);
}

}  // namespace hscot
