#include "hscot/constraints/ConeImplication.hpp"

#include "hscot/core/Error.hpp"

namespace hscot {

ConeImplicationResult coneImplies(const Matrix& V, const Vector& u, LpSolver& solver,
                                  const ConeImplicationOptions& options) {
  const Eigen::Index d = V.cols();
  if (d < 1) throwInvalid("coneImplies: V has no columns (d = 0)");
  requireEqual(u.size(), d, "coneImplies: size of u vs columns of V (d)");
  if (!V.allFinite()) throwInvalid("coneImplies: V ({} × {}) has a non-finite entry", V.rows(), d);
  if (!u.allFinite()) throwInvalid("coneImplies: u has a non-finite entry");

  ConeImplicationResult result;
  const double norm = u.norm();
  if (norm == 0.0) {
    result.status = ImplicationStatus::Implied;
    result.lpStatus = LpStatus::Optimal;
    result.minimum = 0.0;
    return result;
  }

  // min u·w  s.t.  V w ≥ 0,  −1 ≤ w ≤ 1.
  LpProblem lp = LpProblem::withVariables(d, -1.0, 1.0);
  lp.objective = u;
  lp.rows = V;
  lp.rowLower = Vector::Zero(V.rows());
  lp.rowUpper = Vector::Constant(V.rows(), kLpInfinity);
  const LpResult solved = solver.solve(lp);
  result.lpStatus = solved.status;
  if (solved.status != LpStatus::Optimal) return result;  // SolverFailed
  result.minimum = solved.objective;
  result.witness = solved.x;
  result.status = solved.objective / norm >= -options.tolerance ? ImplicationStatus::Implied
                                                                : ImplicationStatus::NotImplied;
  return result;
}

}  // namespace hscot
