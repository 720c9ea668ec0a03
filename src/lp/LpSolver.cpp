#include "hscot/lp/LpSolver.hpp"

#include "hscot/core/Error.hpp"

#include <cmath>
#include <string_view>

namespace hscot {

LpProblem LpProblem::withVariables(Eigen::Index n, double lower, double upper) {
  if (n < 1) throwInvalid("LpProblem::withVariables: needs at least one variable, got n = {}", n);
  LpProblem problem;
  problem.objective = Vector::Zero(n);
  problem.columnLower = Vector::Constant(n, lower);
  problem.columnUpper = Vector::Constant(n, upper);
  problem.rows.resize(0, n);
  return problem;
}

void LpProblem::addRow(const Eigen::Ref<const Vector>& a, double lower, double upper) {
  if (a.size() != numVariables())
    throwInvalid("LpProblem::addRow: row has {} entries, expected n = {}", a.size(), numVariables());
  const Eigen::Index m = rows.rows();
  rows.conservativeResize(m + 1, numVariables());
  rows.row(m) = a.transpose();
  rowLower.conservativeResize(m + 1);
  rowUpper.conservativeResize(m + 1);
  rowLower(m) = lower;
  rowUpper(m) = upper;
}

namespace {

void checkBounds(const Vector& lower, const Vector& upper, std::string_view what) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (std::isnan(lower(i)) || std::isnan(upper(i)))
      throwInvalid("LpProblem: {} bound {} is NaN (lower {}, upper {})", what, i, lower(i), upper(i));
    if (lower(i) == kLpInfinity) throwInvalid("LpProblem: {} {} has lower bound +infinity", what, i);
    if (upper(i) == -kLpInfinity) throwInvalid("LpProblem: {} {} has upper bound -infinity", what, i);
  }
}

}  // namespace

void validateLpProblem(const LpProblem& p) {
  const Eigen::Index n = p.objective.size();
  if (n < 1) throwInvalid("LpProblem: needs at least one variable, got n = 0 (objective is empty)");
  requireEqual(p.columnLower.size(), n, "LpProblem: columnLower size vs objective size n");
  requireEqual(p.columnUpper.size(), n, "LpProblem: columnUpper size vs objective size n");
  requireEqual(p.rows.cols(), n, "LpProblem: columns of the row matrix A vs objective size n");
  requireEqual(p.rowLower.size(), p.rows.rows(), "LpProblem: rowLower size vs rows of A (m)");
  requireEqual(p.rowUpper.size(), p.rows.rows(), "LpProblem: rowUpper size vs rows of A (m)");
  if (!p.objective.allFinite()) throwInvalid("LpProblem: the objective has a NaN or infinite entry");
  if (!p.rows.allFinite()) throwInvalid("LpProblem: the row matrix A has a NaN or infinite entry");
  checkBounds(p.columnLower, p.columnUpper, "column");
  checkBounds(p.rowLower, p.rowUpper, "row");
}

bool hasCrossedBounds(const LpProblem& p) {
  for (Eigen::Index j = 0; j < p.columnLower.size(); ++j)
    if (p.columnLower(j) > p.columnUpper(j)) return true;
  for (Eigen::Index i = 0; i < p.rowLower.size(); ++i)
    if (p.rowLower(i) > p.rowUpper(i)) return true;
  return false;
}

}  // namespace hscot
