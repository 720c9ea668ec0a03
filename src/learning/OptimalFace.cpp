// The centre of the max-margin optimal face in the face's own coordinates; the maths is in OptimalFace.hpp.

#include "OptimalFace.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Tolerances.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hscot::detail {

using Index = Eigen::Index;  // as src/learning/WeightLp.hpp declares it (a unity batch may hold both)

namespace {

/// The rows of P in x = (p, q): inequalities g_r·x ≥ h_r (margins, signs, ball) and the equalities E x = 0.
struct LiftedFace {
  Matrix g;          ///< |R| × 2d
  Vector h;          ///< |R|, margins at (1 − s)·t*
  Vector hAtFace;    ///< |R|, margins at t* (the value a tight row has on the face)
  Matrix equalities; ///< |E| × 2d
};

/// 1/t* to the LP's relative accuracy: min { Σ_k x_k : [v̂_i, −v̂_i]·x ≥ 1 (i ∈ I), [v̂_e, −v̂_e]·x = 0, x ≥ 0 }, the
/// max-margin LP in the scale y = w/t* (t* from the max-margin LP itself is accurate to 1e-9 absolute only, which is
/// 1e-5 of a margin of 1e-4). NaN when the LP is not optimal.
double inverseMargin(const Matrix& unit, const std::vector<char>& inequality, LpSolver& solve) {
  const Index d = unit.cols();
  LpProblem lp = LpProblem::withVariables(2 * d, 0.0);
  lp.objective.setOnes();
  Vector row(2 * d);
  for (Index i = 0; i < unit.rows(); ++i) {
    row.head(d) = unit.row(i).transpose();
    row.tail(d) = -unit.row(i).transpose();
    const bool margin = inequality[static_cast<std::size_t>(i)] != 0;
    lp.addRow(row, margin ? 1.0 : 0.0, margin ? kLpInfinity : 0.0);
  }
  const LpResult result = solve.solve(lp);
  return result.status == LpStatus::Optimal && result.objective > 0.0 ? result.objective
                                                                      : std::numeric_limits<double>::quiet_NaN();
}

/// P with its margin rows in units of t* = 1/inverse, each asked for 1 − slack.
LiftedFace liftedFace(const Matrix& unit, const std::vector<char>& inequality, double inverse, double slack) {
  const Index d = unit.cols();
  Index margins = 0;
  for (const char isInequality : inequality) margins += isInequality != 0 ? 1 : 0;
  const Index equalities = unit.rows() - margins;
  LiftedFace face;
  face.g = Matrix::Zero(margins + 2 * d + 1, 2 * d);
  face.h = Vector::Zero(face.g.rows());
  face.equalities = Matrix::Zero(equalities, 2 * d);
  Index r = 0;
  Index e = 0;
  for (Index i = 0; i < unit.rows(); ++i) {
    Matrix& target = inequality[static_cast<std::size_t>(i)] != 0 ? face.g : face.equalities;
    const Index row = inequality[static_cast<std::size_t>(i)] != 0 ? r++ : e++;
    // Margin rows in units of t*: [v̂, −v̂]·x / t* ≥ 1 − s, so that the LPs' absolute tolerance is relative to the
    // margin (an absolute 1e-9 below t* = 2e-4 would let ‖w‖₁ shrink by 5e-6 and every sign row look slack).
    const double unitOfMargin = inequality[static_cast<std::size_t>(i)] != 0 ? inverse : 1.0;
    target.row(row).head(d) = unit.row(i) * unitOfMargin;
    target.row(row).tail(d) = -unit.row(i) * unitOfMargin;
  }
  face.hAtFace = face.h;
  face.h.head(margins).setConstant(1.0 - slack);
  face.hAtFace.head(margins).setConstant(1.0);
  for (Index k = 0; k < 2 * d; ++k) face.g(margins + k, k) = 1.0;  // x_k ≥ 0
  face.g.row(margins + 2 * d).setConstant(-1.0);                    // −Σ x ≥ −1
  face.h(margins + 2 * d) = -1.0;
  face.hAtFace(margins + 2 * d) = -1.0;
  return face;
}

/// Step 1: which rows of R are tight on P, and a point of P. False when an LP was not optimal.
bool findTightRows(const LiftedFace& face, std::vector<char>& tight, Vector& point, LpSolver& solve) {
  const Index n = face.g.cols();
  const auto rows = static_cast<std::size_t>(face.g.rows());
  tight.assign(rows, 1);  // C: the rows not yet shown to be slack
  for (std::size_t round = 0; round <= rows; ++round) {
    std::vector<Index> candidates;
    for (std::size_t r = 0; r < rows; ++r)
      if (tight[r] != 0) candidates.push_back(static_cast<Index>(r));
    const auto c = static_cast<Index>(candidates.size());
    LpProblem lp = LpProblem::withVariables(n + c);
    lp.sense = LpSense::Maximise;
    lp.objective.tail(c).setOnes();
    lp.columnLower.tail(c).setZero();
    lp.columnUpper.tail(c).setOnes();
    Vector row = Vector::Zero(n + c);
    for (Index r = 0, k = 0; r < face.g.rows(); ++r) {
      row.setZero();
      row.head(n) = face.g.row(r).transpose();
      if (k < c && candidates[static_cast<std::size_t>(k)] == r) row(n + k++) = -1.0;  // g_r·x − ξ_r ≥ h_r
      lp.addRow(row, face.h(r), kLpInfinity);
    }
    row.setZero();
    for (Index e = 0; e < face.equalities.rows(); ++e) {
      row.head(n) = face.equalities.row(e).transpose();
      lp.addRow(row, 0.0, 0.0);
    }
    const LpResult result = solve.solve(lp);
    if (result.status != LpStatus::Optimal) return false;
    point = result.x.head(n);
    bool moved = false;
    for (Index k = 0; k < c; ++k)
      if (result.x(n + k) > tolerance::kFaceTight) {
        tight[static_cast<std::size_t>(candidates[static_cast<std::size_t>(k)])] = 0;
        moved = true;
      }
    if (!moved) return true;
  }
  return true;
}

/// The search for one slack s of the margin rows.
FaceCentre centreWithSlack(const Matrix& unit, const std::vector<char>& inequality, double inverse, double slack,
                           LpSolver& solve) {
  const Index d = unit.cols();
  const Index n = 2 * d;
  FaceCentre out;
  const LiftedFace face = liftedFace(unit, inequality, inverse, slack);
  std::vector<char> tight;
  Vector x;
  if (!findTightRows(face, tight, x, solve)) return out;

  // H = x₀ + span N: the tight rows at their value on the face, and E.
  std::vector<Index> slackRows;
  Index tightCount = 0;
  for (Index r = 0; r < face.g.rows(); ++r) {
    if (tight[static_cast<std::size_t>(r)] != 0) ++tightCount;
    else slackRows.push_back(r);
  }
  Matrix a(tightCount + face.equalities.rows(), n);
  Vector b = Vector::Zero(a.rows());
  for (Index r = 0, k = 0; r < face.g.rows(); ++r) {
    if (tight[static_cast<std::size_t>(r)] == 0) continue;
    a.row(k) = face.g.row(r);
    b(k++) = face.hAtFace(r);
  }
  a.bottomRows(face.equalities.rows()) = face.equalities;
  const SpaceSplit split = splitSpace(a, n);
  Matrix basis = split.nullSpace;  // N: n × k
  if (a.rows() > 0) {              // x₀ = the point of H nearest the LP's point
    Eigen::JacobiSVD<Matrix> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(tolerance::kRank);
    x -= svd.solve(a * x - b);
  }
  out.dimension = static_cast<int>(basis.cols());
  // A slack row that x₀ misses (a face thinner than kFaceTight taken as flat moves x₀ off P by up to about that
  // much) keeps x₀'s value as its floor, so that every slice below contains x₀'s line and is never empty.
  Vector floors(face.g.rows());
  for (const Index r : slackRows) floors(r) = std::min(face.h(r), face.g.row(r).dot(x));

  // Step 2: coordinate by coordinate, in H's coordinates (only the slack rows can bind there).
  for (Index j = 0; j < d && basis.cols() > 0; ++j) {
    const Vector m = (basis.row(j) - basis.row(d + j)).transpose();  // w_j = (x₀ + N z)_j − (x₀ + N z)_{d+j}
    if (m.norm() <= tolerance::kRank) continue;                      // w_j is fixed on this slice already
    const Index k = basis.cols();
    LpProblem lp = LpProblem::withVariables(k);
    for (const Index r : slackRows) {
      const Vector row = (face.g.row(r) * basis).transpose();
      lp.addRow(row, floors(r) - face.g.row(r).dot(x), kLpInfinity);
    }
    lp.objective = m;
    Vector ends[2];
    for (const LpSense sense : {LpSense::Minimise, LpSense::Maximise}) {
      lp.sense = sense;
      const LpResult end = solve.solve(lp);
      if (end.status != LpStatus::Optimal) {
        out.dimension = -1;
        return out;
      }
      ends[sense == LpSense::Minimise ? 0 : 1] = end.x;
    }
    x += basis * (0.5 * (ends[0] + ends[1]));  // w_j = c_j, the midpoint of its range
    Matrix mRow(1, k);
    mRow.row(0) = m.transpose();
    basis = basis * splitSpace(mRow, k).nullSpace;  // the slice w_j = c_j
  }
  out.centre = x.head(d) - x.tail(d);
  return out;
}

}  // namespace

FaceCentre optimalFaceCentre(const Matrix& unit, const std::vector<char>& inequality, LpSolver& solve) {
  const double inverse = inverseMargin(unit, inequality, solve);
  if (!std::isfinite(inverse)) return {};
  // A face that is a point leaves a slab 2s thick; where the backend calls that infeasible, a tenfold wider one
  // (still ten times thinner than kFaceTight) is searched instead.
  FaceCentre face = centreWithSlack(unit, inequality, inverse, tolerance::kOptimalFaceSlack, solve);
  if (!face.centre) face = centreWithSlack(unit, inequality, inverse, 10.0 * tolerance::kOptimalFaceSlack, solve);
  return face;
}

}  // namespace hscot::detail
