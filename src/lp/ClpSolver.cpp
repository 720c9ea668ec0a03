// The CLP backend of the LP facade: the only file of the library that includes a CLP header.
//
// Speed, 1: memory. Every CLP solve allocates and frees its factorization areas (160–320 KB even for a 5-variable
// LP). With glibc's defaults such blocks are mmap'ed, or trimmed off the top of the heap when freed, so every solve
// page-faults them back in: in the redundancy tests that tripled the run time, mostly in the kernel
// (measured at 2.5–5× per LP). The first solver object therefore tunes glibc
// malloc for the process, once: M_MMAP_THRESHOLD 32 MB (the maximum), M_TRIM_THRESHOLD 64 MB, M_TOP_PAD 16 MB — the
// process keeps up to 64 MB of freed heap instead of returning it at once. (Keeping CLP's work areas between solves,
// startFinishOptions bit 1, is not an alternative: it corrupts the heap when the next problem has another size.)
//
// Speed, 2: reuse. CLP allocates its work arrays per model, and building a new model for every tiny LP costs several
// times the solve. So one ClpSimplex lives as long as the solver object, and consecutive problems are diffed against
// the one it holds:
//   same n, and the held rows are a prefix of the new rows (bit-identical)  →  update in place:
//       changed column/row bounds and objective coefficients are set, new rows are appended, and CLP re-solves from
//       its last basis — primal simplex when the change keeps that basis primal feasible (only the objective
//       changed, or bounds were only relaxed), dual simplex otherwise (rows added, bounds tightened);
//   anything else (other n, fewer rows, a changed row, or the last solve was not optimal)  →  reload the model.
// That matches how the cone algorithms use the facade: Clarkson's redundancy removal appends one row at a time and
// changes the objective per candidate; leave-one-out tests relax one row's bound.
//
// Scaling is off by default. The LPs of this library are built from unit rows and unit boxes and need none, and
// CLP's automatic scaling misbehaves on rounding-noise coefficients (~1e-17, as projections produce): it reported
// min{h·u : Xu ≥ 0, −1 ≤ u ≤ 1}, which u = 0 satisfies, as infeasible; unscaled it solves correctly.
//
// Determinism: a solve depends only on its problem and, for a warm start, on the problems solved since the last
// reload. CLP keeps a random number stream and an adaptive perturbation setting per model, which degenerate problems
// consume; left alone, they would make a reloaded problem's optimum (among several) depend on how many LPs the solver
// object ran before. Every reload therefore restores both to their initial values, so adding or removing LPs earlier
// in a cell (another teacher, a cheaper prefilter) changes no later result that starts from a reload.
//
// Robustness: a warm start that does not end optimal is repeated from a freshly loaded model; a cold solve that
// fails (numerical trouble, or optimal only with unscaled infeasibilities, secondary status 2–4) is repeated once
// with CLP's automatic scaling. Only then is the outcome reported, so Failed means CLP failed from scratch twice.

#include "hscot/lp/ClpSolver.hpp"

#include "hscot/core/Tolerances.hpp"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinFinite.hpp>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstring>
#include <mutex>
#include <vector>

namespace hscot {
namespace {

/// See "Speed, 1" above.
void tuneMallocOnce() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
  });
#endif
}

double clpBound(double value) {
  if (value == kLpInfinity) return COIN_DBL_MAX;
  if (value == -kLpInfinity) return -COIN_DBL_MAX;
  return value;
}

bool sameRow(const Matrix& a, Eigen::Index i, const Matrix& b, Eigen::Index k) {
  return std::memcmp(a.row(i).data(), b.row(k).data(), static_cast<std::size_t>(a.cols()) * sizeof(double)) == 0;
}

class ClpSolver final : public LpSolver {
 public:
  ClpSolver() {
    tuneMallocOnce();
    configure();
  }

  void reset() override { loaded_ = false; }

  LpResult solve(const LpProblem& problem) override {
    validateLpProblem(problem);
    if (hasCrossedBounds(problem)) return {LpStatus::Infeasible, std::numeric_limits<double>::quiet_NaN(), {}, {}};

    bool keepsPrimalFeasibility = false;
    const bool warm = loaded_ && lastOptimal_ && updateInPlace(problem, keepsPrimalFeasibility);
    if (!warm) load(problem);
    run(warm && keepsPrimalFeasibility);
    LpResult result = read(problem);
    if (result.status != LpStatus::Optimal && warm) {  // distrust a warm start that did not end optimal
      load(problem);
      run(false);
      result = read(problem);
    }
    if (result.status == LpStatus::Failed) {  // last resort: from scratch, with CLP's automatic scaling
      load(problem);
      model_.scaling(kAutomaticScaling);
      run(false);
      result = read(problem);
      model_.scaling(kNoScaling);
    }
    lastOptimal_ = result.status == LpStatus::Optimal;
    return result;
  }

 private:
  static constexpr int kNoScaling = 0;
  static constexpr int kAutomaticScaling = 3;  // CLP's default
  static constexpr int kClpRandomSeed = 12345678;  // CoinThreadRandom's own initial seed

  void configure() {
    model_.setLogLevel(0);
    model_.messageHandler()->setLogLevel(0);
    model_.setPrimalTolerance(tolerance::kLpFeasibility);
    model_.setDualTolerance(tolerance::kLpFeasibility);
    model_.scaling(kNoScaling);
    initialPerturbation_ = model_.perturbation();
  }

  /// Loads `p` from scratch (column-major copy of the dense rows, zeros skipped).
  void load(const LpProblem& p) {
    const auto n = static_cast<int>(p.numVariables());
    const auto m = static_cast<int>(p.numRows());
    std::vector<CoinBigIndex> start(static_cast<std::size_t>(n) + 1, 0);
    std::vector<int> index;
    std::vector<double> value;
    index.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
    value.reserve(index.capacity());
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < m; ++i) {
        const double a = p.rows(i, j);
        if (a != 0.0) {
          index.push_back(i);
          value.push_back(a);
        }
      }
      start[static_cast<std::size_t>(j) + 1] = static_cast<CoinBigIndex>(index.size());
    }
    std::vector<double> colLower(static_cast<std::size_t>(n)), colUpper(colLower.size()), objective(colLower.size());
    for (int j = 0; j < n; ++j) {
      colLower[static_cast<std::size_t>(j)] = clpBound(p.columnLower(j));
      colUpper[static_cast<std::size_t>(j)] = clpBound(p.columnUpper(j));
      objective[static_cast<std::size_t>(j)] = p.objective(j);
    }
    std::vector<double> rowLower(static_cast<std::size_t>(m)), rowUpper(rowLower.size());
    for (int i = 0; i < m; ++i) {
      rowLower[static_cast<std::size_t>(i)] = clpBound(p.rowLower(i));
      rowUpper[static_cast<std::size_t>(i)] = clpBound(p.rowUpper(i));
    }
    model_.loadProblem(n, m, start.data(), index.data(), value.data(), colLower.data(), colUpper.data(),
                       objective.data(), rowLower.data(), rowUpper.data());
    model_.setRandomSeed(kClpRandomSeed);  // see "Determinism" above
    model_.setPerturbation(initialPerturbation_);
    model_.setOptimizationDirection(p.sense == LpSense::Maximise ? -1.0 : 1.0);
    held_ = p;
    loaded_ = true;
  }

  /// Brings the held model to `p` when the held rows are a prefix of p's rows; false (model untouched) otherwise.
  bool updateInPlace(const LpProblem& p, bool& keepsPrimalFeasibility) {
    const Eigen::Index n = p.numVariables();
    const Eigen::Index mOld = held_.numRows();
    const Eigen::Index mNew = p.numRows();
    if (n != held_.numVariables() || mNew < mOld) return false;
    for (Eigen::Index i = 0; i < mOld; ++i)
      if (!sameRow(p.rows, i, held_.rows, i)) return false;

    bool relaxOnly = true;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double lo = p.columnLower(j), hi = p.columnUpper(j);
      if (lo != held_.columnLower(j) || hi != held_.columnUpper(j)) {
        relaxOnly = relaxOnly && lo <= held_.columnLower(j) && hi >= held_.columnUpper(j);
        model_.setColumnBounds(static_cast<int>(j), clpBound(lo), clpBound(hi));
      }
      if (p.objective(j) != held_.objective(j)) model_.setObjectiveCoefficient(static_cast<int>(j), p.objective(j));
    }
    for (Eigen::Index i = 0; i < mOld; ++i) {
      const double lo = p.rowLower(i), hi = p.rowUpper(i);
      if (lo != held_.rowLower(i) || hi != held_.rowUpper(i)) {
        relaxOnly = relaxOnly && lo <= held_.rowLower(i) && hi >= held_.rowUpper(i);
        model_.setRowBounds(static_cast<int>(i), clpBound(lo), clpBound(hi));
      }
    }
    if (mNew > mOld) {
      relaxOnly = false;
      std::vector<CoinBigIndex> start{0};
      std::vector<int> column;
      std::vector<double> value, lower, upper;
      for (Eigen::Index i = mOld; i < mNew; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
          if (p.rows(i, j) != 0.0) {
            column.push_back(static_cast<int>(j));
            value.push_back(p.rows(i, j));
          }
        }
        start.push_back(static_cast<CoinBigIndex>(column.size()));
        lower.push_back(clpBound(p.rowLower(i)));
        upper.push_back(clpBound(p.rowUpper(i)));
      }
      model_.addRows(static_cast<int>(mNew - mOld), lower.data(), upper.data(), start.data(), column.data(),
                     value.data());
    }
    if (p.sense != held_.sense) model_.setOptimizationDirection(p.sense == LpSense::Maximise ? -1.0 : 1.0);
    keepsPrimalFeasibility = relaxOnly;
    held_ = p;
    return true;
  }

  void run(bool primal) {
    if (primal) {
      model_.primal();
    } else {
      model_.dual();
    }
  }

  LpResult read(const LpProblem& p) const {
    LpResult result;
    switch (model_.status()) {
      case 0: {
        const int secondary = model_.secondaryStatus();
        if (secondary >= 2 && secondary <= 4) return result;  // optimal only when scaled: Failed
        const auto n = p.numVariables();
        result.x = Eigen::Map<const Vector>(model_.primalColumnSolution(), n);
        if (!result.x.allFinite()) return LpResult{};
        result.duals = Eigen::Map<const Vector>(model_.dualRowSolution(), p.numRows());
        result.status = LpStatus::Optimal;
        result.objective = p.objective.dot(result.x);
        return result;
      }
      case 1: result.status = LpStatus::Infeasible; return result;
      case 2: result.status = LpStatus::Unbounded; return result;
      default: return result;
    }
  }

  ClpSimplex model_;
  LpProblem held_;  ///< the problem model_ currently holds
  bool loaded_ = false;
  bool lastOptimal_ = false;
  int initialPerturbation_ = 50;
};

}  // namespace

std::unique_ptr<LpSolver> makeClpSolver() { return std::make_unique<ClpSolver>(); }

}  // namespace hscot
