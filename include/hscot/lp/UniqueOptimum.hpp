#pragma once
// A certificate that an LP's optimum is unique, read from the optimal point and its row duals.
//
// With row duals y, the reduced costs are r = c − Aᵀy. Call a constraint *priced* when it is at a finite bound at x
// and its multiplier (y_i for row i, r_j for the bound of column j) exceeds `floor` in magnitude. Every optimal x′
// satisfies the priced constraints with equality (complementary slackness with y: cᵀx′ − cᵀx = Σ multiplier·slack′
// over them, each term of one sign, so all are 0). A basic dual solution (what a simplex backend returns) prices
// only constraints that are nonbasic, and these are linearly independent; so when n of them are priced they fix
// x′ = x, and the optimum is unique. To a backend's accuracy: an x′ within ε of the optimal value has each priced
// slack at most ε / |multiplier|, so `floor` states how far a near-optimal point can lie from x.

#include "hscot/lp/LpSolver.hpp"

namespace hscot {

struct UniqueOptimumCertificate {
  bool unique = false;          ///< n constraints are priced (and none more): the optimum is x alone
  Eigen::Index priced = 0;      ///< how many constraints are priced
  double smallestPriced = 0.0;  ///< the smallest priced multiplier's magnitude (0 when none)
};

/// Reads the certificate of `result` (Optimal, with duals) for `problem`; a constraint is at its bound when within
/// `boundTolerance` of it. unique = false when the result has no duals.
[[nodiscard]] UniqueOptimumCertificate certifyUniqueOptimum(const LpProblem& problem, const LpResult& result,
                                                            double floor, double boundTolerance);

}  // namespace hscot
