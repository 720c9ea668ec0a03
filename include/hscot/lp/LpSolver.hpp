#pragma once
// LpSolver: a small backend-neutral facade for linear programs.
//
//   minimise (or maximise)   cᵀ x                                   c: n entries
//   subject to               rowLower ≤ A x ≤ rowUpper               A: m × n, dense, row-major; bounds: m entries
//                            columnLower ≤ x ≤ columnUpper           n entries each
//
// Any bound may be ±infinity (kLpInfinity): a free variable has [−∞, +∞], a "≥" row has rowUpper = +∞, an equality
// row has rowLower == rowUpper. m = 0 (bounds only) is allowed; n ≥ 1 is required.
//
// Outcomes: an infeasible or unbounded LP is a result (LpStatus), never an exception; so is a backend that gives up
// (Failed). Bad input — a size mismatch, a NaN or infinite coefficient, a bound of −∞ as upper or +∞ as lower —
// throws std::invalid_argument naming the field and both sizes. Crossed finite bounds (lower > upper) are a valid,
// infeasible LP.
//
// Backends: lp/LpBackends.hpp names them; makeDefaultLpSolver() is the one every algorithm of the library uses. A
// solver object may keep state between calls (a warm start), so use one object per thread.

#include "hscot/core/Types.hpp"

#include <limits>
#include <memory>
#include <string_view>

namespace hscot {

inline constexpr double kLpInfinity = std::numeric_limits<double>::infinity();

enum class LpSense { Minimise, Maximise };

struct LpProblem {
  LpSense sense = LpSense::Minimise;
  Vector objective;    ///< c, n entries (n = number of variables)
  Vector columnLower;  ///< n entries, may be −∞
  Vector columnUpper;  ///< n entries, may be +∞
  Matrix rows;         ///< A, m × n
  Vector rowLower;     ///< m entries, may be −∞
  Vector rowUpper;     ///< m entries, may be +∞

  /// n variables with bounds [lower, upper], zero objective, no rows.
  [[nodiscard]] static LpProblem withVariables(Eigen::Index n, double lower = -kLpInfinity,
                                               double upper = kLpInfinity);

  [[nodiscard]] Eigen::Index numVariables() const { return objective.size(); }
  [[nodiscard]] Eigen::Index numRows() const { return rows.rows(); }

  /// Appends the row lower ≤ a·x ≤ upper.
  void addRow(const Eigen::Ref<const Vector>& a, double lower, double upper);
};

/// Throws std::invalid_argument for a malformed problem (see the header comment). Backends call it first.
void validateLpProblem(const LpProblem& problem);

/// True when some finite lower bound exceeds its upper bound (the LP is then infeasible without solving it).
[[nodiscard]] bool hasCrossedBounds(const LpProblem& problem);

enum class LpStatus {
  Optimal,     ///< x is an optimal solution and objective = cᵀx
  Infeasible,  ///< no x satisfies the bounds and rows
  Unbounded,   ///< the objective is unbounded in the optimisation direction
  Failed,      ///< the backend gave up (numerical trouble, iteration limit); nothing is known
};

[[nodiscard]] constexpr std::string_view toString(LpStatus status) {
  switch (status) {
    case LpStatus::Optimal: return "optimal";
    case LpStatus::Infeasible: return "infeasible";
    case LpStatus::Unbounded: return "unbounded";
    case LpStatus::Failed: return "failed";
  }
  return "unknown";
}

struct LpResult {
  LpStatus status = LpStatus::Failed;
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< cᵀx when Optimal, NaN otherwise
  Vector x;  ///< the optimal point when Optimal (n entries), empty otherwise
  /// Row duals y when Optimal (m entries; empty when the backend does not report them): c − Aᵀy are the reduced
  /// costs, so for a minimisation y_i ≥ 0 on a "≥" row at its lower bound. To the backend's tolerance only.
  Vector duals;
};

class LpSolver {
 public:
  LpSolver() = default;
  LpSolver(const LpSolver&) = delete;
  LpSolver& operator=(const LpSolver&) = delete;
  virtual ~LpSolver() = default;

  /// Solves one LP. Throws std::invalid_argument only for bad input; every solver outcome is an LpStatus.
  [[nodiscard]] virtual LpResult solve(const LpProblem& problem) = 0;

  /// Forgets any state kept between solves (CLP: the loaded model and its basis), so that the next solve starts
  /// from scratch. Callers use it to re-check an answer that looks inconsistent. Backends without state ignore it.
  virtual void reset() {}
};

}  // namespace hscot
