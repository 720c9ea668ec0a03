#include "hscot/learning/SoftMarginLearner.hpp"

#include "WeightLp.hpp"
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/CountingLpSolver.hpp"

#include <array>
#include <cmath>

namespace hscot {

LearnerResult learnSoftMargin(const Matrix& rows, LpSolver& solver, const LearnerOptions& options) {
  if (rows.cols() == 0) throwInvalid("learnSoftMargin: the rows have 0 columns, expected the feature dimension d ≥ 1");
  if (!rows.allFinite()) throwInvalid("learnSoftMargin: the rows have a non-finite entry");
  if (!(std::isfinite(options.softMarginPenalty) && options.softMarginPenalty >= 1.0))
    throwInvalid("learnSoftMargin: penalty is {}, expected a finite C ≥ 1", options.softMarginPenalty);
  const Eigen::Index d = rows.cols();
  LearnerResult result;
  const UnitRows units = detail::beginFit(rows, result);
  const Matrix& unit = units.rows;
  if (unit.rows() == 0) return result;
  CountingLpSolver solve(solver);
  const double perRow = options.softMarginPenalty / static_cast<double>(unit.rows());
  const LpResult soft = detail::softMarginLp(unit, options.softMarginTarget, perRow, solve);
  result.primaryLpStatus = soft.status;
  result.lpsSolved = solve.count();
  result.status = LearnerStatus::Failed;
  if (soft.status == LpStatus::Optimal) {
    result.primaryObjective = soft.objective;
    const Vector w = soft.x.head(d);
    const double norm = w.lpNorm<1>();
    if (norm > tolerance::kUnitScaleZero) result.weights = w / norm;
  }
  if (result.weights.lpNorm<1>() > 0.0) {
    detail::finishFit(result, unit, options);
    result.status = result.margin > options.marginTolerance ? LearnerStatus::Separated : LearnerStatus::SoftMargin;
  }
  return result;
}

namespace {

constexpr std::array<LearnerOption, 1> kSoftMarginOptions{{
    {.name = "penalty",
     .field = &LearnerOptions::softMarginPenalty,
     .doc = "C: at most a fraction 1/C of the rows lies inside the margin",
     .min = inclusive(1.0),
     .max = inclusive(1e12),
     .note = "at most a fraction 1/penalty of the rows lies inside the margin",
     .echo = OptionEcho::Always},
}};

LearnerResult softMarginFromInput(const LearnerInput& input, LpSolver& solver, const LearnerOptions& options) {
  return learnSoftMargin(input.rows, solver, options);
}

}  // namespace

LearnerEntry softMarginLearner() {
  return {.name = "soft-margin",
          .description = "an LP with slack: at most a fraction 1/penalty of the rows inside the margin",
          .options = kSoftMarginOptions,
          .learn = &softMarginFromInput};
}

}  // namespace hscot
