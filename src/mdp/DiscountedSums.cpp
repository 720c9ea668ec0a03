#include "hscot/mdp/DiscountedSums.hpp"

#include "hscot/core/Error.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <cmath>

namespace hscot {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor>;

/// Below this many non-terminal states a dense LU is faster than a sparse one.
constexpr int kDenseSolveMaxStates = 64;

}  // namespace

std::string_view toString(LinearSolveMethod method) {
  switch (method) {
    case LinearSolveMethod::Auto: return "auto";
    case LinearSolveMethod::Exact: return "exact";
    case LinearSolveMethod::Iterative: return "iterative";
  }
  return "unknown";
}

DiscountedSums computeDiscountedSums(const Mdp& mdp, const Policy& policy, const Matrix& enteringValue,
                                     const LinearSolveOptions& options) {
  const int S = mdp.numStates();
  const int A = mdp.numActions();
  if (enteringValue.rows() != S)
    throwInvalid("computeDiscountedSums: entering values have {} rows, expected S = {}", enteringValue.rows(), S);
  if (!enteringValue.allFinite()) throwInvalid("computeDiscountedSums: entering values contain a non-finite number");
  if (policy.probabilities().rows() != S || policy.probabilities().cols() != A)
    throwInvalid("computeDiscountedSums: policy is {}×{}, expected S×A = {}×{}", policy.probabilities().rows(),
                 policy.probabilities().cols(), S, A);
  const Eigen::Index k = enteringValue.cols();
  const double gamma = mdp.gamma();

  // Compact indices of the non-terminal states.
  std::vector<int> compact(static_cast<std::size_t>(S), -1);
  std::vector<StateId> expand;
  for (StateId s = 0; s < S; ++s)
    if (!mdp.isTerminal(s)) {
      compact[static_cast<std::size_t>(s)] = static_cast<int>(expand.size());
      expand.push_back(s);
    }
  const auto n = static_cast<Eigen::Index>(expand.size());

  // Assemble M = I − γP and B.
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, k);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(n) * 5);
  for (Eigen::Index i = 0; i < n; ++i) {
    const StateId s = expand[static_cast<std::size_t>(i)];
    triplets.emplace_back(i, i, 1.0);
    for (ActionId a = 0; a < A; ++a) {
      const double pa = policy(s, a);
      if (pa == 0.0) continue;
      for (const Transition& tr : mdp.transitions(s, a)) {
        const double p = pa * tr.probability;
        b.row(i) += p * enteringValue.row(tr.next);
        const int j = compact[static_cast<std::size_t>(tr.next)];
        if (j >= 0 && gamma > 0.0) triplets.emplace_back(i, j, -gamma * p);
      }
    }
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(triplets.begin(), triplets.end());  // sums duplicates

  DiscountedSums result;
  LinearSolveMethod method = options.method;
  if (method == LinearSolveMethod::Auto)
    method = n <= kExactSolveMaxStates ? LinearSolveMethod::Exact : LinearSolveMethod::Iterative;
  result.methodUsed = method;

  Eigen::MatrixXd x(n, k);
  if (n == 0) {
    x.resize(0, k);
  } else if (method == LinearSolveMethod::Exact && n <= kDenseSolveMaxStates) {
    x = Eigen::MatrixXd(m).partialPivLu().solve(b);
  } else if (method == LinearSolveMethod::Exact) {
    Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
    lu.analyzePattern(m);
    lu.factorize(m);
    if (lu.info() != Eigen::Success) throwInvalid("computeDiscountedSums: sparse LU failed: {}", lu.lastErrorMessage());
    x = lu.solve(b);
  } else {
    if (!(options.tolerance > 0.0))
      throwInvalid("computeDiscountedSums: tolerance must be positive, got {}", options.tolerance);
    if (options.maxIterations < 1)
      throwInvalid("computeDiscountedSums: maxIterations must be at least 1, got {}", options.maxIterations);
    Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>> solver;
    solver.setTolerance(options.tolerance);
    solver.setMaxIterations(options.maxIterations);
    solver.compute(m);
    for (Eigen::Index c = 0; c < k; ++c) {
      x.col(c) = solver.solve(b.col(c));
      result.iterations = std::max(result.iterations, static_cast<int>(solver.iterations()));
      if (solver.info() != Eigen::Success) result.status = SolveStatus::IterationLimit;
    }
  }
  const double scale = n > 0 ? b.lpNorm<Eigen::Infinity>() : 0.0;
  result.residual = scale > 0.0 ? (m * x - b).lpNorm<Eigen::Infinity>() / scale : 0.0;

  result.perState = Matrix::Zero(S, k);
  for (Eigen::Index i = 0; i < n; ++i) result.perState.row(expand[static_cast<std::size_t>(i)]) = x.row(i);
  result.perStateAction = Matrix::Zero(static_cast<Eigen::Index>(S) * A, k);
  for (StateId s = 0; s < S; ++s) {
    if (mdp.isTerminal(s)) continue;
    for (ActionId a = 0; a < A; ++a) {
      auto row = result.perStateAction.row(static_cast<Eigen::Index>(s) * A + a);
      for (const Transition& tr : mdp.transitions(s, a))
        row += tr.probability * (enteringValue.row(tr.next) + gamma * result.perState.row(tr.next));
    }
  }
  // Finite entering values can still sum beyond a double; an infinity or a NaN is never returned as a result.
  if (!result.perState.allFinite() || !result.perStateAction.allFinite() || !std::isfinite(result.residual))
    throwInvalid("{}the discounted sums overflow a double (entering values up to {:.3g}); scale the features or "
                 "the weights down",
                 mdpPrefix(mdp), enteringValue.cwiseAbs().maxCoeff());
  return result;
}

}  // namespace hscot
