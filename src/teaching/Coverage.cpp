#include "hscot/teaching/Coverage.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Error.hpp"

#include <algorithm>

namespace hscot {
namespace {

/// Points of C = {w : D w ≥ 0, −1 ≤ w ≤ 1} already known, which refute "u is implied" without an LP whenever
/// u·w < −kWitnessMargin·‖u‖₂ for one of them: the implication LP minimises u·w over C, so its minimum is at most
/// that and its answer is "not implied" too. They are the lineality space of C (±N, N an orthonormal basis of
/// null(D), scaled into the box: D(±n) = 0) and the witnesses of earlier LPs. With few rows in high d (a uniform
/// teaching set at d = 64) almost every element has a component off D's row space, and the LPs go.
class ConeWitnesses {
 public:
  explicit ConeWitnesses(const Matrix& rows) {
    if (rows.rows() == 0) return;
    const Matrix lineality = splitSpace(unitRows(rows).rows, rows.cols()).nullSpace;
    for (Eigen::Index k = 0; k < lineality.cols(); ++k) {
      const Vector n = lineality.col(k) / lineality.col(k).cwiseAbs().maxCoeff();
      points_.push_back(n);
      points_.push_back(-n);
    }
  }
  [[nodiscard]] bool refutes(const Vector& u) const {
    const double cut = -kWitnessMargin * u.norm();
    return std::any_of(points_.begin(), points_.end(), [&](const Vector& w) { return u.dot(w) < cut; });
  }
  void add(const Vector& witness) {
    if (witness.size() > 0) points_.push_back(witness);
  }

 private:
  /// 100 times the implication LP's own cut (tolerance::kConeImplication), so that rounding cannot make the two
  /// decisions differ.
  static constexpr double kWitnessMargin = 100.0 * tolerance::kConeImplication;
  std::vector<Vector> points_;
};

}  // namespace

std::vector<int> exactlyCoveredElements(const TeachingSet& set, const ConstraintUniverse& universe) {
  std::vector<char> covered(universe.size(), 0);
  for (const ChosenAtom& chosen : set.atoms) {
    if (chosen.environment < 0 || static_cast<std::size_t>(chosen.environment) >= universe.atomElements.size())
      throwInvalid("coverage: environment {} is outside the universe's {} environments", chosen.environment,
                   universe.atomElements.size());
    const auto& atoms = universe.atomElements[static_cast<std::size_t>(chosen.environment)];
    if (chosen.atom < 0 || static_cast<std::size_t>(chosen.atom) >= atoms.size())
      throwInvalid("coverage: atom {} of environment {} is outside its {} atoms", chosen.atom, chosen.environment,
                   atoms.size());
    for (const int e : atoms[static_cast<std::size_t>(chosen.atom)]) covered[static_cast<std::size_t>(e)] = 1;
  }
  std::vector<int> out;
  for (std::size_t e = 0; e < covered.size(); ++e)
    if (covered[e]) out.push_back(static_cast<int>(e));
  return out;
}

CoverageResult measureCoverage(const TeachingSet& set, const Matrix& rows, const ConstraintUniverse& universe,
                               LpSolver& solver) {
  if (rows.cols() != universe.rows.dimension())
    throwInvalid("coverage: the teaching rows have {} columns, the universe {}", rows.cols(), universe.rows.dimension());
  CoverageResult result;
  result.exact = exactlyCoveredElements(set, universe);
  std::vector<char> exact(universe.size(), 0);
  for (const int e : result.exact) exact[static_cast<std::size_t>(e)] = 1;

  // One LP with D's rows; only the objective (the element) changes, so the solver warm-starts.
  LpProblem lp = LpProblem::withVariables(rows.cols(), -1.0, 1.0);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) lp.addRow(rows.row(i).transpose(), 0.0, kLpInfinity);
  ConeWitnesses witnesses(rows);
  for (std::size_t e = 0; e < universe.size(); ++e) {
    if (exact[e]) {
      result.implied.push_back(static_cast<int>(e));
      continue;
    }
    if (rows.rows() == 0) continue;  // C = R^d implies no non-zero row
    lp.objective = universe.rows.row(universe.elements[e]).transpose();
    if (witnesses.refutes(lp.objective)) continue;  // a known point of C violates u: not implied, no LP
    const ConeImplicationResult test = decideImplicationLp(lp, solver);
    ++result.lpsSolved;
    if (test.implied()) {
      result.implied.push_back(static_cast<int>(e));
    } else if (test.status == ImplicationStatus::SolverFailed) {
      result.impliedUnknown.push_back(static_cast<int>(e));
    } else {
      witnesses.add(test.witness);
    }
  }
  const double n = static_cast<double>(universe.size());
  result.exactFraction = universe.size() == 0 ? 1.0 : static_cast<double>(result.exact.size()) / n;
  result.impliedFraction = universe.size() == 0 ? 1.0 : static_cast<double>(result.implied.size()) / n;
  return result;
}

}  // namespace hscot
