// Reward learning by linear programs; the objectives, the chain of fallbacks and the maths are in the header
// (include/hscot/learning/MaxMarginLearner.hpp). This file builds the LPs.
//
// Variable layout of every LP with a weight vector: x = [ w (d, free) | u (d, ≥ 0) | extras ], and the L1 ball
// ‖w‖₁ ≤ 1 is the 2d + 1 rows
//     u_j − w_j ≥ 0,   u_j + w_j ≥ 0   (so u_j ≥ |w_j|),     Σ_j u_j ≤ 1.
// (The authors write Σ_j a_j = 1 with a_j ≥ ±w_j; since a_j may exceed |w_j| that is the same set of w.)

#include "hscot/learning/MaxMarginLearner.hpp"

#include "OptimalFace.hpp"
#include "UniqueVertex.hpp"
#include "WeightLp.hpp"

#include "hscot/learning/LearnerRegistry.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/lp/CountingLpSolver.hpp"
#include "hscot/lp/UniqueOptimum.hpp"

#include <array>
#include <optional>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace hscot {
namespace {

using Index = Eigen::Index;
using detail::addL1Ball;
using detail::softMarginLp;
using detail::weightProblem;

/// max { t : v̂_i·w ≥ t (inequality[i]), v̂_i·w = 0 (otherwise), ‖w‖₁ ≤ 1 }, t = x[2d].
LpProblem marginProblem(const Matrix& unit, const std::vector<char>& inequality) {
  const Index d = unit.cols();
  LpProblem lp = weightProblem(d, 1);
  lp.sense = LpSense::Maximise;
  lp.objective(2 * d) = 1.0;
  Vector row = Vector::Zero(lp.numVariables());
  for (Index i = 0; i < unit.rows(); ++i) {
    row.head(d) = unit.row(i).transpose();
    if (inequality[static_cast<std::size_t>(i)] != 0) {
      row(2 * d) = -1.0;
      lp.addRow(row, 0.0, kLpInfinity);  // v̂_i·w − t ≥ 0
    } else {
      row(2 * d) = 0.0;
      lp.addRow(row, 0.0, 0.0);  // v̂_e·w = 0
    }
  }
  addL1Ball(lp, d);
  return lp;
}

/// True when the margin LP's duals certify that its optimum is unique (lp/UniqueOptimum.hpp): 2d + 1 constraints
/// priced by more than the floor max(kUniqueOptimumMultiplier·t*, kUniqueOptimumFloor). The margin rows' duals sum
/// to 1 and those of the ball's rows to t*, so the floor is relative to the smaller scale, and far above the
/// backend's dual tolerance: a multiplier above it is nonzero in the exact dual of the same basis too.
bool uniqueMarginOptimum(const LpProblem& lp, const LpResult& margin) {
  const double floor =
      std::max(tolerance::kUniqueOptimumMultiplier * margin.objective, tolerance::kUniqueOptimumFloor);
  return certifyUniqueOptimum(lp, margin, floor, tolerance::kUniqueOptimumActive).unique;
}

/// The authors' GridWorld LP (docs/reference-behaviour.md §9.1): max (1/n) Σ v̂_i·w s.t. v̂_i·w ≥ ε, ‖w‖₁ ≤ 1.
LpResult referenceMeanMarginLp(const Matrix& unit, double epsilon, LpSolver& solve) {
  const Index n = unit.rows();
  const Index d = unit.cols();
  LpProblem lp = weightProblem(d, 0);
  lp.sense = LpSense::Maximise;
  lp.objective.head(d) = unit.colwise().sum().transpose() / static_cast<double>(n);
  Vector row = Vector::Zero(lp.numVariables());
  for (Index i = 0; i < n; ++i) {
    row.head(d) = unit.row(i).transpose();
    lp.addRow(row, epsilon, kLpInfinity);
  }
  addL1Ball(lp, d);
  return solve.solve(lp);
}

/// The authors' LavaWorld LP (docs/reference-behaviour.md §9.2): max m s.t. v̂_i·w ≥ m, m ≥ ε, ‖w‖₁ ≤ 1.  x = [w | u | m].
LpResult referenceMaximinLp(const Matrix& unit, double epsilon, LpSolver& solve) {
  const Index d = unit.cols();
  LpProblem lp = weightProblem(d, 1);
  lp.sense = LpSense::Maximise;
  lp.objective(2 * d) = 1.0;
  lp.columnLower(2 * d) = epsilon;
  Vector row = Vector::Zero(lp.numVariables());
  row(2 * d) = -1.0;
  for (Index i = 0; i < unit.rows(); ++i) {
    row.head(d) = unit.row(i).transpose();
    lp.addRow(row, 0.0, kLpInfinity);
  }
  addL1Ball(lp, d);
  return solve.solve(lp);
}

/// Rank of the rows of `unit` marked as equalities, and (when it is below d) the canonical unit vector of their null
/// space (constraints/ConeGeometry.hpp).
struct EqualitySpan {
  Index rank = 0;
  Vector nullVector;  ///< empty when rank = d
};

EqualitySpan equalitySpan(const Matrix& unit, const std::vector<char>& inequality) {
  std::vector<Index> rows;
  for (Index i = 0; i < unit.rows(); ++i)
    if (inequality[static_cast<std::size_t>(i)] == 0) rows.push_back(i);
  Matrix e(static_cast<Index>(rows.size()), unit.cols());
  for (Index k = 0; k < e.rows(); ++k) e.row(k) = unit.row(rows[static_cast<std::size_t>(k)]);
  const SpaceSplit split = splitSpace(e, unit.cols());
  EqualitySpan span;
  span.rank = split.rank;
  if (span.rank < unit.cols()) span.nullVector = canonicalNullVector(split.nullSpace);
  return span;
}

void validate(const Matrix& rows, const LearnerOptions& options) {
  if (rows.cols() == 0) throwInvalid("learnReward: the rows have 0 columns, expected the feature dimension d ≥ 1");
  for (Index i = 0; i < rows.rows(); ++i)
    for (Index j = 0; j < rows.cols(); ++j)
      if (!std::isfinite(rows(i, j)))
        throwInvalid("learnReward: row {} has a non-finite entry {} in column {}", i, rows(i, j), j);
  const bool reference = options.objective != LearnerObjective::MaxMargin;
  if (reference && !(std::isfinite(options.referenceEpsilon) && options.referenceEpsilon > 0.0 &&
                     options.referenceEpsilon < 1.0))
    throwInvalid("learnReward: referenceEpsilon is {}, expected 0 < ε < 1", options.referenceEpsilon);
  if (!(options.marginTolerance >= 0.0 && options.marginTolerance < 1.0))
    throwInvalid("learnReward: marginTolerance is {}, expected 0 ≤ tol < 1", options.marginTolerance);
  if (!(options.violationTolerance >= 0.0 && options.violationTolerance < 1.0))
    throwInvalid("learnReward: violationTolerance is {}, expected 0 ≤ tol < 1", options.violationTolerance);
  if (!(options.softMarginTarget > 0.0 && options.softMarginTarget < 1.0))
    throwInvalid("learnReward: softMarginTarget is {}, expected 0 < τ < 1", options.softMarginTarget);
}

/// Steps 1–3 of the header comment.
void maxMarginChain(LearnerResult& result, const Matrix& unit, const LearnerOptions& options, LpSolver& solve,
                    bool recordPrimary) {
  const Index n = unit.rows();
  const Index d = unit.cols();
  std::vector<char> inequality(static_cast<std::size_t>(n), 1);

  // Step 1 and the rounds of step 2 (each round moves ≥ 1 row to E, so at most n rounds).
  bool lpFailed = false;
  for (Index round = 0; round <= n; ++round) {
    const bool anyInequality = std::find(inequality.begin(), inequality.end(), 1) != inequality.end();
    if (!anyInequality) break;
    const LpProblem marginLp = marginProblem(unit, inequality);
    const LpResult margin = solve.solve(marginLp);
    if (round == 0 && recordPrimary) {
      result.primaryLpStatus = margin.status;
      if (margin.status == LpStatus::Optimal) result.primaryObjective = margin.objective;
    }
    if (margin.status != LpStatus::Optimal) {
      lpFailed = true;
      break;
    }
    if (margin.objective > options.marginTolerance) {
      result.weights = margin.x.head(d);
      result.status = round == 0 ? LearnerStatus::Separated : LearnerStatus::ZeroMarginOnly;
      // A unique ŵ: the centre of the optimal face (else the LP's w).
      if (options.uniqueOptimum) {
        // The LP's own duals may show that its vertex is the only optimum: then it is the centre (header).
        if (uniqueMarginOptimum(marginLp, margin)) {
          result.weights = detail::polishedUniqueVertex(unit, inequality, result.weights, margin.objective);
          result.faceDimension = 0;
          result.centred = true;
          return;
        }
        const detail::FaceCentre face = detail::optimalFaceCentre(unit, inequality, solve);
        result.faceDimension = face.dimension;
        if (face.centre) {
          result.weights = *face.centre;
          result.centred = true;
        }
      }
      return;
    }
    const GordanCertificate gordan = gordanCertificate(unit, inequality, solve);
    if (gordan.status != LpStatus::Optimal) {  // thin but (numerically) not flat, or a failure: soft margin decides
      lpFailed = true;
      break;
    }
    for (const Index i : gordan.support) inequality[static_cast<std::size_t>(i)] = 0;
    const std::size_t moved = gordan.support.size();
    result.equalityRows += moved;
    if (moved == 0) {
      lpFailed = true;
      break;
    }
    if (equalitySpan(unit, inequality).rank == d) break;  // C = {0}: contradictory (step 2c)
  }

  if (!lpFailed) {
    const EqualitySpan span = equalitySpan(unit, inequality);
    if (span.rank < d) {  // step 2b: every row an equality, C = null(V̂_E) ≠ {0}
      result.weights = span.nullVector;
      result.status = LearnerStatus::ZeroMarginOnly;
      return;
    }
  }

  // Step 3: soft margin.
  const LpResult soft = softMarginLp(unit, options.softMarginTarget, 1.0, solve);
  if (soft.status == LpStatus::Optimal) {
    const Vector w = soft.x.head(d);
    const double norm = w.lpNorm<1>();
    if (norm > tolerance::kUnitScaleZero) {
      result.weights = w / norm;
      result.status = LearnerStatus::SoftMargin;
      return;
    }
  }
  result.weights = Vector::Zero(d);
  result.status = LearnerStatus::Failed;
}

}  // namespace

LearnerResult learnReward(const Matrix& rows, LpSolver& solver, const LearnerOptions& options) {
  validate(rows, options);
  const Index d = rows.cols();
  LearnerResult result;
  const UnitRows units = detail::beginFit(rows, result);
  const Matrix& unit = units.rows;
  if (unit.rows() == 0) return result;

  CountingLpSolver solve(solver);
  if (options.objective == LearnerObjective::MaxMargin) {
    maxMarginChain(result, unit, options, solve, true);
  } else {
    const LpResult primary = options.objective == LearnerObjective::ReferenceMeanMargin
                                 ? referenceMeanMarginLp(unit, options.referenceEpsilon, solve)
                                 : referenceMaximinLp(unit, options.referenceEpsilon, solve);
    result.primaryLpStatus = primary.status;
    if (primary.status == LpStatus::Optimal) {
      result.primaryObjective = primary.objective;
      result.weights = primary.x.head(d);
      result.status = LearnerStatus::Separated;  // every row ≥ ε > 0 (to the LP's feasibility tolerance)
    } else if (options.referenceZeroOnFailure) {
      result.status = LearnerStatus::ReferenceZero;  // docs/reference-behaviour.md §9.1–9.3: w = 0
    } else {
      result.primaryFellBack = true;
      maxMarginChain(result, unit, options, solve, false);
    }
  }
  result.lpsSolved = solve.count();
  detail::finishFit(result, unit, options);
  return result;
}

namespace {

template <LearnerObjective Objective>
LearnerResult learnWith(const LearnerInput& input, LpSolver& solver, const LearnerOptions& options) {
  LearnerOptions chosen = options;
  chosen.objective = Objective;
  return learnReward(input.rows, solver, chosen);
}

/// The reference objectives' options (both read the same ones).
constexpr std::array<LearnerOption, 3> kReferenceOptions{{
    {.name = "epsilon",
     .field = &LearnerOptions::referenceEpsilon,
     .doc = "ε of the two reference objectives",
     .min = exclusive(0.0),
     .max = exclusive(1.0),
     .echo = OptionEcho::Always},
    {.name = "uniform_epsilon",
     .field = &LearnerOptions::uniformEpsilon,
     .doc = "ε of the reference objectives for the uniform baseline only (the authors' GridWorld baseline: 1e-3, "
            "§12.3); unset = the same learner for every method",
     .min = exclusive(0.0),
     .max = exclusive(1.0),
     .echo = OptionEcho::Always,
     .keyword = false},
    {.name = "zero_on_failure",
     .field = &LearnerOptions::referenceZeroOnFailure,
     .doc = "the authors' rule: a failed reference LP gives ŵ = 0 (for reproducing their figures only)",
     .echo = OptionEcho::Always},
}};

constexpr std::array<LearnerOption, 1> kMaxMarginOptions{{
    {.name = "unique",
     .field = &LearnerOptions::uniqueOptimum,
     .doc = "ŵ is the centre of the optimal face (the same whatever the LP backend), not the backend's vertex",
     .echo = OptionEcho::Always},
}};

}  // namespace

LearnerEntry maxMarginLearner() {
  return {.name = toString(LearnerObjective::MaxMargin),
          .description = "the paper's max-margin LP (ŵ the centre of its optimal face), with the zero-margin and "
                         "soft-margin chain",
          .options = kMaxMarginOptions,
          .learn = &learnWith<LearnerObjective::MaxMargin>};
}

LearnerEntry referenceMeanMarginLearner() {
  return {.name = toString(LearnerObjective::ReferenceMeanMargin),
          .description = "the authors' GridWorld LP: mean margin subject to every margin ≥ ε",
          .irredundantRows = true,
          .options = kReferenceOptions,
          .learn = &learnWith<LearnerObjective::ReferenceMeanMargin>};
}

LearnerEntry referenceMaximinLearner() {
  return {.name = toString(LearnerObjective::ReferenceMaximin),
          .description = "the authors' LavaWorld LP: max-min margin m with m ≥ ε",
          .irredundantRows = true,
          .options = kReferenceOptions,
          .learn = &learnWith<LearnerObjective::ReferenceMaximin>};
}

}  // namespace hscot
