#pragma once
// Discounted sums of entered-state quantities under a fixed policy: the one linear system behind both policy
// evaluation (k = 1 column, R = Φw) and successor features (k = d columns, R = Φ).
//
// For an S × k matrix R of per-state quantities (row s' is what entering s' earns):
//   X(s)   = Σ_a π(a|s) Σ_s' T(s'|s,a) (R(s') + γ X(s'))   for non-terminal s,   X(t) = 0 at terminals,
//   Y(s,a) = Σ_s' T(s'|s,a) (R(s') + γ X(s'))               for non-terminal s,   Y(t,·) = 0.
// Over the n non-terminal states this is (I − γ P) X = B with P(s,s') = Σ_a π(a|s) T(s'|s,a) restricted to
// non-terminal s', and B(s) = Σ_a π(a|s) Σ_s' T(s'|s,a) R(s'). (I − γP) is strictly diagonally dominant for γ < 1.

#include "hscot/core/Status.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/Policy.hpp"

#include <string_view>

namespace hscot {

enum class LinearSolveMethod {
  Auto,       ///< Exact up to kExactSolveMaxStates non-terminal states, Iterative above
  Exact,      ///< LU factorisation (dense for small n, sparse LU otherwise)
  Iterative,  ///< BiCGSTAB with an incomplete-LU preconditioner, to a relative residual
};

/// Largest number of non-terminal states for which Auto chooses the exact solve.
inline constexpr int kExactSolveMaxStates = 50'000;

[[nodiscard]] std::string_view toString(LinearSolveMethod method);

struct LinearSolveOptions {
  LinearSolveMethod method = LinearSolveMethod::Auto;
  double tolerance = tolerance::kIterativeSolve;  ///< relative residual, Iterative only
  int maxIterations = 10'000;                     ///< Iterative only
};

struct DiscountedSums {
  Matrix perState;        ///< X: S × k
  Matrix perStateAction;  ///< Y: (S·A) × k, row s·A + a
  LinearSolveMethod methodUsed = LinearSolveMethod::Exact;
  double residual = 0.0;  ///< max-norm of (I − γP)X − B relative to max-norm of B (0 when B = 0)
  int iterations = 0;     ///< 0 for exact solves
  SolveStatus status = SolveStatus::Converged;
};

/// Solves the system above. R must be S × k with finite entries.
[[nodiscard]] DiscountedSums computeDiscountedSums(const Mdp& mdp, const Policy& policy, const Matrix& enteringValue,
                                                   const LinearSolveOptions& options = {});

}  // namespace hscot
