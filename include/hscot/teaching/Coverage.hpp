#pragma once
// Coverage of the constraint universe U by a teaching set D — one definition for every method (the authors computed
// it three different ways: docs/reference-behaviour.md §7.4, §12.4).
//
//   exact:     u ∈ U is covered when some row of D has u's canonical key (the element's own direction);
//              in the universe this is atomElements (constraints/Universe.hpp).
//   implied:   u ∈ U is covered when every w with D w ≥ 0 satisfies u·w ≥ 0, i.e. u ∈ cone(rows of D)
//              (Farkas; one LP, constraints/ConeImplication.hpp). Exact coverage implies it.
//
// What implication adds. Every element u of U is a facet normal of the feasible cone of all candidate rows V, i.e.
// an extreme ray of cone(V) when that cone is pointed (the feasible cone is full-dimensional). An extreme ray is a
// non-negative combination of rows of cone(V) only through its own positive multiples, so when D's rows are
// candidate rows, u ∈ cone(D) ⇔ D holds a row parallel to u: implied coverage then equals exact coverage, up to
// rows that are parallel within the LP tolerance but got different keys. It differs when the feasible cone is lower
// dimensional (implicit equalities: −v can be a combination of other equality rows), and for rows from outside
// the candidates. Both are reported.

#include "hscot/constraints/Universe.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <vector>

namespace hscot {

struct CoverageResult {
  std::vector<int> exact;     ///< elements of U with an exact key match in D, ascending
  std::vector<int> implied;   ///< elements of U implied by cone(D), ascending (⊇ exact)
  std::vector<int> impliedUnknown;  ///< elements whose implication LP failed (counted as not implied)
  double exactFraction = 0.0;    ///< |exact| / |U|  (1 when U is empty)
  double impliedFraction = 0.0;  ///< |implied| / |U|
  std::size_t lpsSolved = 0;
};

/// Exact coverage only (no LP).
[[nodiscard]] std::vector<int> exactlyCoveredElements(const TeachingSet& set, const ConstraintUniverse& universe);

/// Exact and implied coverage. `rows` are D's rows (teachingRows); implication is decided for each element that is
/// not exactly covered.
[[nodiscard]] CoverageResult measureCoverage(const TeachingSet& set, const Matrix& rows,
                                             const ConstraintUniverse& universe, LpSolver& solver);

}  // namespace hscot
