#pragma once
// Cone implication: does every w with V w ≥ 0 also satisfy u·w ≥ 0?
//
//   C = { w ∈ R^d : V w ≥ 0 }  (V: n × d, row i = v_i; homogeneous, so C is a cone),   C ⊆ { w : u·w ≥ 0 } ?
//
// By Farkas' lemma this holds iff u is a non-negative combination of the rows of V. It is decided by one LP:
//
//   μ = min { u·w : V w ≥ 0, −1 ≤ w_j ≤ 1 }.
//
// w = 0 is feasible, so μ ≤ 0, and the box makes the LP bounded. Homogeneity makes the box harmless: if some w ∈ C
// has u·w < 0 then so does w/‖w‖∞, which lies in the box, so μ < 0 ⇔ u is not implied. Numerically u is implied
// when μ / ‖u‖₂ ≥ −tolerance (default tolerance::kConeImplication): dropping the row u from V ∪ {u} then loosens
// the box-truncated cone by at most that depth. u = 0 is implied without an LP (with n = 0 rows, C = R^d and only
// u = 0 is implied).
//
// Checking the LP's answer. When μ < −tol the minimiser must be a genuine witness: by homogeneity an optimal w with
// u·w < 0 has ‖w‖∞ = 1 (otherwise w/‖w‖∞ would be better), so w/‖w‖∞ has to satisfy every row up to
// tolerance::kConeWitness. Simplex answers on nearly degenerate cones can fail this — a tiny w, feasible only within
// the LP tolerance, whose objective −3e-8 is an artefact (seen with CLP warm starts when C is almost {0}) — and are
// then re-solved from scratch (LpSolver::reset) once; if the answer is still not a witness, the status is
// SolverFailed. A solver failure (or a solver claiming this always-feasible, bounded LP is infeasible or unbounded)
// is SolverFailed too: the caller decides what that means (redundancy removal keeps the row).

#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <limits>
#include <string_view>

namespace hscot {

enum class ImplicationStatus {
  Implied,       ///< μ ≥ −tolerance·‖u‖₂: every w with V w ≥ 0 has u·w ≥ 0 (up to the tolerance)
  NotImplied,    ///< witness w has V w ≥ 0 (up to the LP tolerance) and u·w < −tolerance·‖u‖₂
  SolverFailed,  ///< the LP did not end Optimal; nothing is known
};

[[nodiscard]] constexpr std::string_view toString(ImplicationStatus status) {
  switch (status) {
    case ImplicationStatus::Implied: return "implied";
    case ImplicationStatus::NotImplied: return "not-implied";
    case ImplicationStatus::SolverFailed: return "solver-failed";
  }
  return "unknown";
}

struct ConeImplicationOptions {
  double tolerance = tolerance::kConeImplication;  ///< on μ / ‖u‖₂
};

struct ConeImplicationResult {
  ImplicationStatus status = ImplicationStatus::SolverFailed;
  LpStatus lpStatus = LpStatus::Failed;  ///< of the LP (Optimal when no LP was needed)
  double minimum = std::numeric_limits<double>::quiet_NaN();  ///< μ (NaN when the solver failed)
  Vector witness;  ///< the minimiser w (d entries) when the LP was solved; empty otherwise

  [[nodiscard]] bool implied() const { return status == ImplicationStatus::Implied; }
};

/// Decides C(V) ⊆ {w : u·w ≥ 0}. Throws std::invalid_argument when u.size() ≠ V.cols(), d = 0, or an entry is not
/// finite.
[[nodiscard]] ConeImplicationResult coneImplies(const Matrix& V, const Vector& u, LpSolver& solver,
                                                const ConeImplicationOptions& options = {});

/// The same decision for an implication LP the caller has built (to reuse one LP object across many tests and keep
/// the solver's warm start): minimise u·w (u = lp.objective) over −1 ≤ w ≤ 1 and rows with rowLower ∈ {0, −∞} and
/// rowUpper = +∞ (a row with rowLower = −∞ is switched off). Throws std::invalid_argument for another shape.
[[nodiscard]] ConeImplicationResult decideImplicationLp(const LpProblem& lp, LpSolver& solver,
                                                        const ConeImplicationOptions& options = {});

}  // namespace hscot
