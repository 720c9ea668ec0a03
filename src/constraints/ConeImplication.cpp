#include "hscot/constraints/ConeImplication.hpp"

#include "hscot/core/Error.hpp"

namespace hscot {
namespace {

/// The minimiser scaled to the box, if it is a genuine witness (every active row ≥ −kConeWitness, u·w < −tol‖u‖).
bool isWitness(const LpProblem& lp, const Vector& x, double uNorm, double tol, Vector& witness) {
  const double scale = x.lpNorm<Eigen::Infinity>();
  if (!(scale > 0.0)) return false;
  witness = x / scale;
  if (lp.objective.dot(witness) / uNorm >= -tol) return false;
  const Vector activity = lp.rows * witness;
  for (Eigen::Index i = 0; i < lp.numRows(); ++i)
    if (lp.rowLower(i) == 0.0 && activity(i) < -tolerance::kConeWitness) return false;
  return true;
}

}  // namespace

ConeImplicationResult decideImplicationLp(const LpProblem& lp, LpSolver& solver,
                                          const ConeImplicationOptions& options) {
  const Eigen::Index d = lp.numVariables();
  for (Eigen::Index j = 0; j < d; ++j)
    if (lp.columnLower(j) != -1.0 || lp.columnUpper(j) != 1.0)
      throwInvalid("decideImplicationLp: column {} has bounds [{}, {}], expected the box [-1, 1]", j,
                   lp.columnLower(j), lp.columnUpper(j));
  for (Eigen::Index i = 0; i < lp.numRows(); ++i)
    if ((lp.rowLower(i) != 0.0 && lp.rowLower(i) != -kLpInfinity) || lp.rowUpper(i) != kLpInfinity)
      throwInvalid("decideImplicationLp: row {} has bounds [{}, {}], expected [0, inf] or [-inf, inf]", i,
                   lp.rowLower(i), lp.rowUpper(i));
  if (lp.sense != LpSense::Minimise) throwInvalid("decideImplicationLp: the LP must minimise u·w");

  ConeImplicationResult result;
  const double uNorm = lp.objective.norm();
  if (uNorm == 0.0) {
    result.status = ImplicationStatus::Implied;
    result.lpStatus = LpStatus::Optimal;
    result.minimum = 0.0;
    return result;
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt > 0) solver.reset();  // the first answer was inconsistent: once more from scratch
    const LpResult solved = solver.solve(lp);
    result.lpStatus = solved.status;
    if (solved.status != LpStatus::Optimal) continue;
    if (solved.objective / uNorm >= -options.tolerance) {
      result.status = ImplicationStatus::Implied;
      result.minimum = solved.objective;
      result.witness = solved.x;
      return result;
    }
    Vector witness;
    if (isWitness(lp, solved.x, uNorm, options.tolerance, witness)) {
      result.status = ImplicationStatus::NotImplied;
      result.minimum = lp.objective.dot(witness);
      result.witness = std::move(witness);
      return result;
    }
  }
  result.status = ImplicationStatus::SolverFailed;
  result.minimum = std::numeric_limits<double>::quiet_NaN();
  result.witness.resize(0);
  return result;
}

ConeImplicationResult coneImplies(const Matrix& V, const Vector& u, LpSolver& solver,
                                  const ConeImplicationOptions& options) {
  const Eigen::Index d = V.cols();
  if (d < 1) throwInvalid("coneImplies: V has no columns (d = 0)");
  requireEqual(u.size(), d, "coneImplies: size of u vs columns of V (d)");
  if (!V.allFinite()) throwInvalid("coneImplies: V ({} × {}) has a non-finite entry", V.rows(), d);
  if (!u.allFinite()) throwInvalid("coneImplies: u has a non-finite entry");

  // min u·w  s.t.  V w ≥ 0,  −1 ≤ w ≤ 1.
  LpProblem lp = LpProblem::withVariables(d, -1.0, 1.0);
  lp.objective = u;
  lp.rows = V;
  lp.rowLower = Vector::Zero(V.rows());
  lp.rowUpper = Vector::Constant(V.rows(), kLpInfinity);
  return decideImplicationLp(lp, solver, options);
}

}  // namespace hscot
