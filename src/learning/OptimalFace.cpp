// The centre of the max-margin optimal face in the face's own coordinates; the maths is in OptimalFace.hpp.

#include "OptimalFace.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Tolerances.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hscot::detail {

using Index = Eigen::Index;  // as src/learning/WeightLp.hpp declares it (a unity batch may hold both)

namespace {

/// The rows of P in x = (p, q): inequalities g_r·x ≥ h_r (margins, signs, ball) and the equalities E x = 0.
struct LiftedFace {
  Matrix g;          ///< |R| × 2d: the margin rows, then the signs x_k ≥ 0 (row margins + k is e_k), then the ball
  Vector h;          ///< |R|, margins at (1 − s)·t*
  Vector hAtFace;    ///< |R|, margins at t* (the value a tight row has on the face)
  Matrix equalities; ///< |E| × 2d
  Index margins = 0; ///< |I|

  [[nodiscard]] bool isSign(Index r) const { return r >= margins && r < margins + g.cols(); }
};

/// The max-margin LP in the scale y = w/t*: min { Σ_k x_k : [v̂_i, −v̂_i]·x ≥ 1 (i ∈ I), [v̂_e, −v̂_e]·x = 0, x ≥ 0 }.
/// Its optimum is 1/t* to the LP's relative accuracy (t* from the max-margin LP itself is accurate to 1e-9 absolute
/// only, which is 1e-5 of a margin of 1e-4); its optimal point divided by 1/t* is a point of P, and its row duals
/// bound the rows' slacks on P (`tight_rows::slackBounds`).
struct InverseMargin {
  double inverse = std::numeric_limits<double>::quiet_NaN();  ///< 1/t*; NaN when the LP is not optimal
  Vector x;      ///< its optimal point
  Vector duals;  ///< its row duals, one per row of `unit` (empty when the backend reports none)
};

InverseMargin inverseMargin(const Matrix& unit, const std::vector<char>& inequality, LpSolver& solve) {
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
  LpResult result = solve.solve(lp);
  InverseMargin out;
  if (result.status == LpStatus::Optimal && result.objective > 0.0) {
    out.inverse = result.objective;
    out.x = std::move(result.x);
    if (result.duals.size() == unit.rows()) out.duals = std::move(result.duals);
  }
  return out;
}

/// P with its margin rows in units of t* = 1/inverse, each asked for 1 − slack.
LiftedFace liftedFace(const Matrix& unit, const std::vector<char>& inequality, double inverse, double slack) {
  const Index d = unit.cols();
  Index margins = 0;
  for (const char isInequality : inequality) margins += isInequality != 0 ? 1 : 0;
  const Index equalities = unit.rows() - margins;
  LiftedFace face;
  face.margins = margins;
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

namespace tight_rows {

/// A row counts as shown slack at a point when its slack there exceeds kFaceTight by more than rounding (g_r·x is
/// exact to ~1e-14). Rows whose largest slack on P is kFaceTight itself (the paper sweep has sign rows at kFaceTight
/// to eight digits) are so left to the rounds of `findTightRows`, which decide them as they always did.
constexpr double kShownSlack = tolerance::kFaceTight * (1.0 + 1e-6);

/// ξ's cap in `searchSlackRows`: just above kShownSlack (by far more than the LP's feasibility tolerance), so that a
/// round counts the rows it can make slack by that much, not how much slack one row can take.
constexpr double kSearchCap = 1.1 * tolerance::kFaceTight;

/// Upper bounds on each row's slack g_r·x − h_r over all of P (+∞ where none is known), from the row duals y of the
/// 1/t* LP. Any λ ≥ 0 on the margin rows and μ on E give c̃ = Σ λ_r g_r + Σ μ_e E_e; with β = max_k c̃_k and
/// d = β·1 − c̃ ≥ 0, the identity (Σ λ_r g_r + μE − β·1 + d)·x = 0 reads on P
///     Σ λ_r slack_r + β·slack_ball + Σ_k d_k x_k = β − (1 − s)·Σ λ_r =: γ,
/// every term ≥ 0 (x_k is the slack of the sign row k), so slack_r ≤ γ/λ_r, x_k ≤ γ/d_k and slack_ball ≤ γ/β. The
/// bounds hold for every λ ≥ 0; optimal duals (λ_r = y_r·t*, as P's margin rows are the LP's divided by t*, and
/// μ = y) make γ ≈ s, so a multiplier above 2s/kFaceTight certifies its row to within kFaceTight/2. γ carries the
/// rounding: of c̃ (at most (|I| + |E|)·ε·Σ_r |λ_r g_rk| + … per entry, times Σ x ≤ 1 on P) and of Σ λ_r and γ.
Vector slackBounds(const LiftedFace& face, const std::vector<char>& inequality, const InverseMargin& lp,
                   double slack) {
  const Index n = face.g.cols();
  const Index margins = face.margins;
  Vector bounds = Vector::Constant(face.g.rows(), std::numeric_limits<double>::infinity());
  if (lp.duals.size() != static_cast<Index>(inequality.size())) return bounds;
  Vector lambda(margins);
  Vector mu(face.equalities.rows());
  for (std::size_t i = 0, r = 0, e = 0; i < inequality.size(); ++i) {
    const double y = lp.duals(static_cast<Index>(i));
    if (inequality[i] != 0) lambda(static_cast<Index>(r++)) = std::max(y, 0.0) / lp.inverse;
    else mu(static_cast<Index>(e++)) = y;
  }
  const auto marginRows = face.g.topRows(margins);
  const Vector combined = marginRows.transpose() * lambda + face.equalities.transpose() * mu;
  const Vector magnitude =
      marginRows.cwiseAbs().transpose() * lambda + face.equalities.cwiseAbs().transpose() * mu.cwiseAbs();
  const double beta = combined.maxCoeff();
  if (!(beta > 0.0)) return bounds;
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  const double rounding =
      static_cast<double>(margins + face.equalities.rows() + 2) * kEpsilon * (magnitude.maxCoeff() + lambda.sum()) +
      4.0 * kEpsilon * beta;
  const double gamma = beta - (1.0 - slack) * lambda.sum() + rounding;
  if (!(gamma > 0.0) || !std::isfinite(gamma)) return bounds;  // γ < 0 only when P is empty
  for (Index r = 0; r < margins; ++r)
    if (lambda(r) > 0.0) bounds(r) = gamma / lambda(r);
  for (Index k = 0; k < n; ++k)
    if (beta - combined(k) > 0.0) bounds(margins + k) = gamma / (beta - combined(k));
  bounds(margins + n) = gamma / beta;
  return bounds;
}

/// Takes out of C (tight[r] = 0) every row of C that is not `certain` and is shown slack at x; true when one was.
bool dropSlackAt(const LiftedFace& face, const Vector& x, const std::vector<char>& certain,
                 std::vector<char>& tight) {
  const Vector slacks = face.g * x - face.h;
  bool dropped = false;
  for (Index r = 0; r < slacks.size(); ++r) {
    const auto ur = static_cast<std::size_t>(r);
    if (tight[ur] != 0 && certain[ur] == 0 && slacks(r) > kShownSlack) {
      tight[ur] = 0;
      dropped = true;
    }
  }
  return dropped;
}

/// Shows rows of C slack with points of P' = P ∩ {x_k = 0 : x_k certified at most kFaceTight/2} ⊂ P, by rounds of
///     maximise Σ_{r ∈ U} ξ_r   s.t. g_r·x − ξ_r ≥ h_r, 0 ≤ ξ_r ≤ kSearchCap (r ∈ U),  g_r·x ≥ h_r (r ∉ U),  E rows,
/// in P''s coordinates, U = the rows of C not `certain`. A row shown slack at a round's point leaves C, and U: its
/// ξ_r is fixed at 0, the same LP with one bound moved, so CLP starts from the last basis. A point of P' is one of
/// P, so every row taken out is slack somewhere on P (to the LP's tolerance, as in the rounds); the rows left are
/// only candidates (`findTightRows`). An LP that is not optimal ends the search.
void searchSlackRows(const LiftedFace& face, const std::vector<char>& certain, std::vector<char>& tight,
                     LpSolver& solve) {
  const Index n = face.g.cols();
  std::vector<Index> column;  // P''s coordinates: the x_k not certified zero
  for (Index k = 0; k < n; ++k)
    if (certain[static_cast<std::size_t>(face.margins + k)] == 0) column.push_back(k);
  std::vector<Index> open;  // U
  for (Index r = 0; r < face.g.rows(); ++r)
    if (tight[static_cast<std::size_t>(r)] != 0 && certain[static_cast<std::size_t>(r)] == 0) open.push_back(r);
  if (open.empty() || column.empty()) return;
  const auto kept = static_cast<Index>(column.size());
  const auto u = static_cast<Index>(open.size());
  std::vector<Index> inequalities;  // the rows of R in the LP: x_k ≥ 0 is a column bound (or x_k = 0 in P') unless open
  for (Index r = 0, k = 0; r < face.g.rows(); ++r) {
    const bool isOpen = k < u && open[static_cast<std::size_t>(k)] == r;
    k += isOpen ? 1 : 0;
    if (isOpen || !face.isSign(r)) inequalities.push_back(r);
  }
  const auto m = static_cast<Index>(inequalities.size());
  LpProblem lp = LpProblem::withVariables(kept + u, 0.0);
  lp.sense = LpSense::Maximise;
  lp.objective.tail(u).setOnes();
  lp.columnUpper.tail(u).setConstant(kSearchCap);
  lp.rows = Matrix::Zero(m + face.equalities.rows(), kept + u);
  lp.rowLower.resize(lp.rows.rows());
  lp.rowUpper.resize(lp.rows.rows());
  for (Index i = 0, k = 0; i < m; ++i) {
    const Index r = inequalities[static_cast<std::size_t>(i)];
    for (Index c = 0; c < kept; ++c) lp.rows(i, c) = face.g(r, column[static_cast<std::size_t>(c)]);
    if (k < u && open[static_cast<std::size_t>(k)] == r) lp.rows(i, kept + k++) = -1.0;  // g_r·x − ξ_r ≥ h_r
    lp.rowLower(i) = face.h(r);
    lp.rowUpper(i) = kLpInfinity;
  }
  for (Index e = 0; e < face.equalities.rows(); ++e) {
    for (Index c = 0; c < kept; ++c) lp.rows(m + e, c) = face.equalities(e, column[static_cast<std::size_t>(c)]);
    lp.rowLower(m + e) = 0.0;
    lp.rowUpper(m + e) = 0.0;
  }
  Vector x = Vector::Zero(n);
  for (Index round = 0; round <= u; ++round) {
    const LpResult result = solve.solve(lp);
    if (result.status != LpStatus::Optimal) return;
    for (Index c = 0; c < kept; ++c) x(column[static_cast<std::size_t>(c)]) = result.x(c);
    if (!dropSlackAt(face, x, certain, tight)) return;
    for (Index k = 0; k < u; ++k) {
      if (tight[static_cast<std::size_t>(open[static_cast<std::size_t>(k)])] != 0) continue;
      lp.columnUpper(kept + k) = 0.0;
      lp.objective(kept + k) = 0.0;
    }
  }
}

}  // namespace tight_rows

/// One round of step 1: the header's LP for C = {r : tight[r] ≠ 0}, from a fresh load if the solver has no related
/// problem (each round has another number of columns). Rows with ξ_r > kFaceTight leave C; `point` is the LP's x.
/// False when the LP was not optimal.
bool tightRowRound(const LiftedFace& face, std::vector<char>& tight, Vector& point, bool& freed, LpSolver& solve) {
  const Index n = face.g.cols();
  std::vector<Index> candidates;
  for (Index r = 0; r < face.g.rows(); ++r)
    if (tight[static_cast<std::size_t>(r)] != 0) candidates.push_back(r);
  const auto c = static_cast<Index>(candidates.size());
  LpProblem lp = LpProblem::withVariables(n + c);
  lp.sense = LpSense::Maximise;
  lp.objective.tail(c).setOnes();
  lp.columnLower.tail(c).setZero();
  lp.columnUpper.tail(c).setOnes();
  const Index m = face.g.rows();
  lp.rows = Matrix::Zero(m + face.equalities.rows(), n + c);
  lp.rows.topLeftCorner(m, n) = face.g;
  lp.rows.bottomLeftCorner(face.equalities.rows(), n) = face.equalities;
  for (Index k = 0; k < c; ++k) lp.rows(candidates[static_cast<std::size_t>(k)], n + k) = -1.0;  // g_r·x − ξ_r ≥ h_r
  lp.rowLower.resize(lp.rows.rows());
  lp.rowLower << face.h, Vector::Zero(face.equalities.rows());
  lp.rowUpper.resize(lp.rows.rows());
  lp.rowUpper << Vector::Constant(m, kLpInfinity), Vector::Zero(face.equalities.rows());
  const LpResult result = solve.solve(lp);
  if (result.status != LpStatus::Optimal) return false;
  point = result.x.head(n);
  freed = false;
  for (Index k = 0; k < c; ++k)
    if (result.x(n + k) > tolerance::kFaceTight) {
      tight[static_cast<std::size_t>(candidates[static_cast<std::size_t>(k)])] = 0;
      freed = true;
    }
  return true;
}

/// Step 1: which rows of R are tight on P, and a point of P. False when an LP was not optimal.
///
/// The header's rounds, the first from C = R. After it, instead of a round per row still to free (what a round's
/// vertex usually frees), cheaper evidence takes out of C rows that the rounds would take out: rows shown slack
/// (slack > kShownSlack) at the 1/t* LP's optimum scaled to P or by `searchSlackRows`. The rows that `slackBounds`
/// certifies stay (their ξ_r ≤ slack_r ≤ kFaceTight/2 on P: far below kFaceTight at a round's point, which is
/// within the LP's tolerance of P). Then the rounds go on from that C, each from a fresh load, until one frees no
/// row (usually the first); its point becomes x₀'s start, so it depends on C only. The first round still decides
/// the rows whose largest slack is kFaceTight itself, as it always did. `RoundsOnly` skips the evidence: the
/// straightforward search.
bool findTightRows(const LiftedFace& face, const std::vector<char>& inequality, const InverseMargin& start,
                   double slack, TightRowSearch search, std::vector<char>& tight, Vector& point, LpSolver& solve) {
  const Index n = face.g.cols();
  const auto rows = static_cast<std::size_t>(face.g.rows());
  tight.assign(rows, 1);  // C: the rows not yet shown to be slack
  bool freed = false;
  if (!tightRowRound(face, tight, point, freed, solve)) return false;
  if (freed && search == TightRowSearch::Shortcuts) {
    const Vector bounds = tight_rows::slackBounds(face, inequality, start, slack);
    std::vector<char> certain(rows, 0);
    for (std::size_t r = 0; r < rows; ++r)
      certain[r] = bounds(static_cast<Index>(r)) <= 0.5 * tolerance::kFaceTight ? 1 : 0;
    if (start.x.size() == n) tight_rows::dropSlackAt(face, start.x / start.inverse, certain, tight);
    tight_rows::searchSlackRows(face, certain, tight, solve);
    solve.reset();  // the rounds load their LP afresh, whatever the search left in the solver
  }
  for (std::size_t round = 1; freed && round <= rows; ++round)
    if (!tightRowRound(face, tight, point, freed, solve)) return false;
  return true;
}

/// The step-2 LP of one coordinate in z (x = x₀ + N z): g_r·N z ≥ floor_r − g_r·x₀ for the slack rows r. A sign
/// row's g_r is e_k, so its row is N's row k and g_r·x₀ is x₀_k: copied, the same numbers a product gives (the other
/// terms are ±0), without the product.
LpProblem sliceLp(const LiftedFace& face, const std::vector<Index>& slackRows, const Vector& floors,
                  const Matrix& basis, const Vector& x) {
  LpProblem lp = LpProblem::withVariables(basis.cols());
  lp.rows.resize(static_cast<Index>(slackRows.size()), basis.cols());
  lp.rowLower.resize(lp.rows.rows());
  lp.rowUpper = Vector::Constant(lp.rows.rows(), kLpInfinity);
  for (Index i = 0; i < lp.rows.rows(); ++i) {
    const Index r = slackRows[static_cast<std::size_t>(i)];
    if (face.isSign(r)) {
      lp.rows.row(i) = basis.row(r - face.margins);
      lp.rowLower(i) = floors(r) - x(r - face.margins);
    } else {
      const Vector row = (face.g.row(r) * basis).transpose();
      lp.rows.row(i) = row.transpose();
      lp.rowLower(i) = floors(r) - face.g.row(r).dot(x);
    }
  }
  return lp;
}

/// The search for one slack s of the margin rows.
FaceCentre centreWithSlack(const Matrix& unit, const std::vector<char>& inequality, const InverseMargin& start,
                           double slack, TightRowSearch search, LpSolver& solve) {
  const Index d = unit.cols();
  const Index n = 2 * d;
  FaceCentre out;
  const LiftedFace face = liftedFace(unit, inequality, start.inverse, slack);
  std::vector<char> tight;
  Vector x;
  if (!findTightRows(face, inequality, start, slack, search, tight, x, solve)) return out;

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
    LpProblem lp = sliceLp(face, slackRows, floors, basis, x);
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

FaceCentre optimalFaceCentre(const Matrix& unit, const std::vector<char>& inequality, LpSolver& solve,
                             TightRowSearch search) {
  const InverseMargin start = inverseMargin(unit, inequality, solve);
  if (!std::isfinite(start.inverse)) return {};
  // A face that is a point leaves a slab 2s thick; where the backend calls that infeasible, a tenfold wider one
  // (still ten times thinner than kFaceTight) is searched instead.
  FaceCentre face = centreWithSlack(unit, inequality, start, tolerance::kOptimalFaceSlack, search, solve);
  if (!face.centre)
    face = centreWithSlack(unit, inequality, start, 10.0 * tolerance::kOptimalFaceSlack, search, solve);
  return face;
}

}  // namespace hscot::detail
