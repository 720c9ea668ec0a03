#include "hscot/teaching/ImplicationHscot.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/constraints/DoubleDescription.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"
#include "hscot/lp/CountingLpSolver.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>

namespace hscot {
namespace {

/// The round's implication LP is rebuilt from D when it has more switched-off rows than this.
constexpr Eigen::Index kMaxSwitchedOffRows = 64;

/// w with ‖w‖∞ = 1 (w ≠ 0).
Vector scaledToBox(const Vector& w) {
  const double m = w.cwiseAbs().maxCoeff();
  return m > 0.0 ? Vector(w / m) : w;
}

/// Every row r of `rows` has r·w ≥ −slack.
bool satisfiesAll(const Matrix& rows, const Vector& w, double slack) {
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    if (rows.row(i).dot(w) < -slack) return false;
  return true;
}

/// A point w_u of C(D) with u·w_u < 0 (see the header): D w_u ≥ −slack. Facet and LP certificates are exact
/// (slack 0); double-description ones carry u·w_u ≤ −kRayWitnessMargin·‖u‖ and slack kRayWitnessSlack.
struct ImplicationCertificate {
  Vector point;
  double slack = 0.0;
};

/// The deepest point against u of the cone of every pool row that does not come from an atom producing u:
///   max t  s.t.  r·w ≥ 0 (those rows r),  u·w + t ≤ 0,  −1 ≤ w ≤ 1,  t ≤ 1,
/// by constraint generation (solved on the elements and the rows found violated so far, until every row holds to
/// kRayWitnessSlack). Every D ∪ a without an atom producing u lies in those rows, so when t* ≥ kRayWitnessMargin the
/// point proves at once, for every such D ∪ a, that u is not implied (the LP of coneImplies would reach at most −t*).
/// Nothing when t* is smaller (u is then close to the cone of the other rows: the per-pair tests decide).
std::optional<Vector> poolWitness(const Matrix& elements, Eigen::Index u, const Matrix& poolRows,
                                  const std::vector<char>& excluded, LpSolver& solver) {
  const Eigen::Index d = elements.cols();
  LpProblem lp = LpProblem::withVariables(d + 1, -1.0, 1.0);  // (w, t)
  lp.columnLower(d) = -kLpInfinity;
  lp.sense = LpSense::Maximise;
  lp.objective(d) = 1.0;
  Vector row = Vector::Zero(d + 1);
  row.head(d) = elements.row(u).transpose();
  row(d) = 1.0;
  lp.addRow(row, -kLpInfinity, 0.0);
  row(d) = 0.0;
  for (Eigen::Index j = 0; j < elements.rows(); ++j) {
    if (j == u) continue;
    row.head(d) = elements.row(j).transpose();
    lp.addRow(row, 0.0, kLpInfinity);
  }
  std::vector<char> inLp(excluded.size(), 0);
  std::vector<std::pair<double, Eigen::Index>> violated;
  const auto batch = static_cast<std::size_t>(std::max<Eigen::Index>(8, 2 * d));
  for (int round = 0; round < 64; ++round) {
    const LpResult solved = solver.solve(lp);
    if (solved.status != LpStatus::Optimal || !(solved.x(d) >= kRayWitnessMargin)) return std::nullopt;
    const Vector w = solved.x.head(d);
    const Vector products = poolRows * w;
    violated.clear();
    for (Eigen::Index r = 0; r < poolRows.rows(); ++r)
      if (!excluded[static_cast<std::size_t>(r)] && products(r) < -kRayWitnessSlack)
        violated.emplace_back(products(r), r);
    if (violated.empty()) return w;
    const std::size_t take = std::min(batch, violated.size());
    std::partial_sort(violated.begin(), violated.begin() + static_cast<std::ptrdiff_t>(take), violated.end());
    bool added = false;
    for (std::size_t k = 0; k < take; ++k) {
      const Eigen::Index r = violated[k].second;
      if (inLp[static_cast<std::size_t>(r)]) continue;  // in the LP and still violated: numerically stuck
      inLp[static_cast<std::size_t>(r)] = 1;
      row.head(d) = poolRows.row(r).transpose();
      lp.addRow(row, 0.0, kLpInfinity);
      added = true;
    }
    if (!added) return std::nullopt;
  }
  return std::nullopt;
}

/// A point just across u's facet of C(U): max t s.t. e·w ≥ t (other elements e), u·w = −δ, −1 ≤ w ≤ 1, t ≤ 1.
/// Returns it when t > 0 (u is a proper facet there), nothing otherwise.
std::optional<Vector> facetWitness(const Matrix& elements, Eigen::Index u, LpSolver& solver) {
  const Eigen::Index d = elements.cols();
  LpProblem lp = LpProblem::withVariables(d + 1, -1.0, 1.0);  // (w, t)
  lp.columnLower(d) = -kLpInfinity;
  lp.sense = LpSense::Maximise;
  lp.objective(d) = 1.0;
  for (Eigen::Index j = 0; j < elements.rows(); ++j) {
    Vector row = Vector::Zero(d + 1);
    row.head(d) = elements.row(j).transpose();
    if (j == u) {
      lp.addRow(row, -kImplicationWitnessDepth, -kImplicationWitnessDepth);
    } else {
      row(d) = -1.0;
      lp.addRow(row, 0.0, kLpInfinity);
    }
  }
  const LpResult result = solver.solve(lp);
  if (result.status != LpStatus::Optimal || !(result.x(d) > tolerance::kConeWitness)) return std::nullopt;
  return Vector(result.x.head(d));
}

}  // namespace

ImplicationHscotResult teachHscotByImplication(const CandidateAtoms& candidates, const ConstraintUniverse& universe,
                                               LpSolver& solver, const ImplicationHscotOptions& options) {
  checkUniverseMatches(candidates, universe);
  const int d = universe.rows.dimension();
  const auto n = static_cast<int>(universe.size());
  const Matrix elements = universe.elementRows();
  ImplicationHscotResult result;

  // Stage 1, as HSCOT.
  std::vector<int> everything(static_cast<std::size_t>(n));
  std::iota(everything.begin(), everything.end(), 0);
  result.environmentCover = greedySetCover(universe.environmentElements, everything, n);
  result.teaching.selectedEnvironments = result.environmentCover.chosen;
  const std::vector<ChosenAtom> pool = atomsOfEnvironments(candidates, result.teaching.selectedEnvironments);

  std::vector<Matrix> atomRows;  // unit rows of each pool atom
  std::vector<std::vector<char>> exact;  // [pool atom][element]: an exact key match
  atomRows.reserve(pool.size());
  for (const ChosenAtom& a : pool) {
    TeachingSet single;
    single.atoms = {a};
    atomRows.push_back(teachingRows(single, candidates, d));
    std::vector<char> mask(static_cast<std::size_t>(n), 0);
    for (const int e : universe.atomElements[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)])
      mask[static_cast<std::size_t>(e)] = 1;
    exact.push_back(std::move(mask));
  }

  // Two LP solvers. An LP solver keeps state between solves (CLP: its model, basis and the random numbers of its
  // perturbations), so what later stages get from the caller's `solver` depends on which LPs it solved here. The
  // LPs whose number the shortcuts change (certificates against the pool, re-derived certificates, (atom, element)
  // tests) go to a solver of their own; the facet certificates and the pruning LPs, the same problems in the same
  // order whatever the shortcuts decide, go to `solver`.
  const std::unique_ptr<LpSolver> own = makeDefaultLpSolver();
  LpSolver& work = *own;
  const ConeImplicationOptions implication{options.tolerance};
  // u ∈ cone(rows)? 1 implied, 0 not, −1 failed.
  const auto implies = [&](const Matrix& rows, Eigen::Index u) -> int {
    const ConeImplicationResult test = coneImplies(rows, elements.row(u).transpose(), solver, implication);
    ++result.lpsSolved;
    if (test.status == ImplicationStatus::SolverFailed) {
      ++result.lpFailures;
      return -1;
    }
    return test.implied() ? 1 : 0;
  };

  // Every pool atom's rows in one matrix (atom i: rows firstRow[i] .. firstRow[i + 1]).
  std::vector<Eigen::Index> firstRow(pool.size() + 1, 0);
  for (std::size_t i = 0; i < pool.size(); ++i) firstRow[i + 1] = firstRow[i] + atomRows[i].rows();
  Matrix poolRows(firstRow.back(), d);
  for (std::size_t i = 0; i < pool.size(); ++i) poolRows.middleRows(firstRow[i], atomRows[i].rows()) = atomRows[i];

  // Step 2: greedy on newly implied elements.
  Matrix D(0, d);
  std::vector<char> implied(static_cast<std::size_t>(n), 0), chosen(pool.size(), 0);
  std::vector<std::optional<ImplicationCertificate>> witness(static_cast<std::size_t>(n));
  // open[u][i]: pool atom i is still a candidate for u (it produces u exactly, or its rows cut w_u off, or u has no
  // certificate); gainBound[i] = Σ over the elements not yet implied of open[u][i], an upper bound on atom i's gain.
  std::vector<std::vector<char>> open(static_cast<std::size_t>(n), std::vector<char>(pool.size(), 1));
  std::vector<int> gainBound(pool.size(), 0);
  const auto refreshOpen = [&](Eigen::Index u) {
    const auto ui = static_cast<std::size_t>(u);
    std::vector<char>& column = open[ui];
    if (!implied[ui])
      for (std::size_t i = 0; i < pool.size(); ++i) gainBound[i] -= column[i];
    const auto& w = witness[ui];
    if (w) {
      const Vector products = poolRows * w->point;
      for (std::size_t i = 0; i < pool.size(); ++i) {
        bool cut = exact[i][ui] != 0;
        for (Eigen::Index r = firstRow[i]; r < firstRow[i + 1] && !cut; ++r) cut = products(r) < -w->slack;
        column[i] = cut ? 1 : 0;
      }
    } else {
      std::fill(column.begin(), column.end(), char{1});
    }
    if (!implied[ui])
      for (std::size_t i = 0; i < pool.size(); ++i) gainBound[i] += column[i];
  };
  const auto markImplied = [&](int u) {
    const auto ui = static_cast<std::size_t>(u);
    if (implied[ui]) return;
    for (std::size_t i = 0; i < pool.size(); ++i) gainBound[i] -= open[ui][i];
    implied[ui] = 1;
  };
  for (std::size_t i = 0; i < pool.size(); ++i) gainBound[i] = n;
  std::vector<std::optional<Vector>> facets(static_cast<std::size_t>(n));
  for (Eigen::Index u = 0; u < n; ++u) {
    facets[static_cast<std::size_t>(u)] = facetWitness(elements, u, solver);
    ++result.lpsSolved;
  }
  for (Eigen::Index u = 0; u < n; ++u) {
    const auto ui = static_cast<std::size_t>(u);
    if (options.poolCertificates) {
      std::vector<char> excluded(static_cast<std::size_t>(poolRows.rows()), 0);
      for (std::size_t i = 0; i < pool.size(); ++i)
        if (exact[i][ui])
          for (Eigen::Index r = firstRow[i]; r < firstRow[i + 1]; ++r) excluded[static_cast<std::size_t>(r)] = 1;
      CountingLpSolver counting(work);
      std::optional<Vector> point = poolWitness(elements, u, poolRows, excluded, counting);
      result.lpsSolved += counting.count();
      if (point) {
        witness[ui] = ImplicationCertificate{std::move(*point), kRayWitnessSlack};
        refreshOpen(u);
        continue;
      }
    }
    std::optional<Vector>& facet = facets[ui];
    witness[ui] = ImplicationCertificate{facet ? std::move(*facet) : Vector(-elements.row(u).transpose()), 0.0};
    refreshOpen(u);
  }

  // The double description of C(D) (constraints/DoubleDescription.hpp): generators of C(D ∪ a) that prove "a does not
  // help with u" without an LP. It only ever rules pairs out; every such point is checked against D and a's rows.
  // It is brought up to date with D only when a pair needs it (with certificates against the whole pool, most runs
  // never do).
  std::optional<DoubleDescription> cone;
  if (options.useRays) cone.emplace(d, options.maxRays);
  const auto upToDate = [&]() -> bool {
    if (!cone) return false;
    for (auto r = static_cast<Eigen::Index>(cone->rowCount()); r < D.rows() && cone->active(); ++r)
      cone->addRow(D.row(r).transpose());
    return cone->active();
  };
  std::vector<std::optional<RayProducts>> products(static_cast<std::size_t>(n));

  int remaining = n;
  while (remaining > 0) {
    // Certificates must stay inside C(D); re-derive the ones D has cut off.
    for (Eigen::Index u = 0; u < n; ++u) {
      const auto ui = static_cast<std::size_t>(u);
      auto& w = witness[ui];
      if (implied[ui] || (w && satisfiesAll(D, w->point, w->slack))) continue;
      w.reset();
      const Vector uRow = elements.row(u).transpose();
      if (upToDate()) {
        if (std::optional<Vector> point = coneWitness(*cone, D, uRow)) {  // not implied by D, as the LP would find
          w = ImplicationCertificate{std::move(*point), kRayWitnessSlack};
          refreshOpen(u);
          continue;
        }
      }
      const ConeImplicationResult test = coneImplies(D, uRow, work, implication);
      ++result.lpsSolved;
      if (test.implied()) {
        markImplied(static_cast<int>(u));
        --remaining;
        continue;
      }
      if (test.status == ImplicationStatus::NotImplied) {
        Vector point = scaledToBox(test.witness);
        if (satisfiesAll(D, point, 0.0)) w = ImplicationCertificate{std::move(point), 0.0};
        // otherwise within the LP tolerance only: no certificate, LPs decide
      } else {
        ++result.lpFailures;
      }
      refreshOpen(u);
    }
    if (remaining == 0) break;

    std::fill(products.begin(), products.end(), std::nullopt);
    // The round's implication LP, one object for every atom (the solver keeps its model and basis between solves,
    // lp/ClpSolver.hpp): rows D, then the rows of the atoms tested so far, all switched off (row lower bound −∞)
    // except the current atom's, so that moving to the next atom only relaxes bounds and appends rows. It is the LP
    // of coneImplies(D ∪ a, u) with extra free rows, so it decides the same way.
    LpProblem roundLp = LpProblem::withVariables(d, -1.0, 1.0);
    std::size_t lpAtom = pool.size();
    Eigen::Index lpAtomFirst = 0;
    const auto impliesWithAtom = [&](std::size_t i, int u) -> int {
      if (lpAtom != i) {
        if (roundLp.numRows() - D.rows() > kMaxSwitchedOffRows || lpAtom == pool.size()) {
          roundLp.rows = D;
          roundLp.rowLower = Vector::Zero(D.rows());
          roundLp.rowUpper = Vector::Constant(D.rows(), kLpInfinity);
        } else {
          for (Eigen::Index r = lpAtomFirst; r < roundLp.numRows(); ++r) roundLp.rowLower(r) = -kLpInfinity;
        }
        lpAtomFirst = roundLp.numRows();
        for (Eigen::Index r = 0; r < atomRows[i].rows(); ++r) roundLp.addRow(atomRows[i].row(r).transpose(), 0.0,
                                                                           kLpInfinity);
        lpAtom = i;
      }
      roundLp.objective = elements.row(u).transpose();
      const ConeImplicationResult test = decideImplicationLp(roundLp, work, implication);
      ++result.lpsSolved;
      if (test.status == ImplicationStatus::SolverFailed) {
        ++result.lpFailures;
        return -1;
      }
      return test.implied() ? 1 : 0;
    };
    int best = -1;
    int bestGain = 0;
    std::vector<int> bestList, gained, candidatesOfAtom;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (chosen[i]) continue;
      // gainBound[i] ≤ bestGain: atom i cannot be strictly better than the best so far (ties go to the first).
      if (options.boundCandidates && gainBound[i] <= bestGain) continue;
      gained.clear();
      candidatesOfAtom.clear();
      for (Eigen::Index u = 0; u < n; ++u) {
        const auto ui = static_cast<std::size_t>(u);
        if (implied[ui] || !open[ui][i]) continue;  // not open: w_u ∈ C(D ∪ a) with u·w_u < 0
        (exact[i][ui] ? gained : candidatesOfAtom).push_back(static_cast<int>(u));
      }
      auto potential = static_cast<int>(gained.size() + candidatesOfAtom.size());
      std::optional<ExtendedCone> extended;
      for (const int u : candidatesOfAtom) {
        if (options.boundCandidates && potential <= bestGain) break;  // cannot win any more
        const auto ui = static_cast<std::size_t>(u);
        const Vector uRow = elements.row(u).transpose();
        if (upToDate()) {
          if (!extended) extended.emplace(*cone, D, atomRows[i]);
          if (!products[ui]) products[ui] = rayProducts(*cone, uRow);
          if (extended->witnessAgainst(uRow, products[ui]->rays, products[ui]->lineality)) {
            --potential;
            continue;
          }
        }
        if (impliesWithAtom(i, u) == 1) {
          gained.push_back(u);
        } else {
          --potential;
        }
      }
      if (static_cast<int>(gained.size()) > bestGain) {  // strict: ties to the first candidate
        bestGain = static_cast<int>(gained.size());
        best = static_cast<int>(i);
        bestList = gained;
      }
    }
    if (best < 0) break;  // nothing implies a new element: stop and report
    const auto b = static_cast<std::size_t>(best);
    chosen[b] = 1;
    result.beforePruning.push_back(pool[b]);
    D = stackRows(D, atomRows[b]);
    for (const int u : bestList) {
      markImplied(u);
      --remaining;
    }
  }

  // Step 3: reverse deletion, keeping every implied element implied.
  std::vector<std::size_t> kept;  // pool indices, in pick order
  for (const ChosenAtom& a : result.beforePruning)
    kept.push_back(static_cast<std::size_t>(std::find(pool.begin(), pool.end(), a) - pool.begin()));
  if (options.prune) {
    for (std::size_t r = kept.size(); r-- > 0;) {
      std::vector<std::size_t> rest = kept;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(r));
      Matrix rows(0, d);
      for (const std::size_t i : rest) rows = stackRows(rows, atomRows[i]);
      bool stillImplied = true;
      for (Eigen::Index u = 0; u < n && stillImplied; ++u) {
        const auto ui = static_cast<std::size_t>(u);
        if (!implied[ui]) continue;
        const bool exactly = std::any_of(rest.begin(), rest.end(), [&](std::size_t i) { return exact[i][ui] != 0; });
        stillImplied = exactly || implies(rows, u) == 1;  // a failed LP keeps the atom
      }
      if (stillImplied) kept = std::move(rest);
    }
  }
  for (const std::size_t i : kept) result.teaching.atoms.push_back(pool[i]);
  for (Eigen::Index u = 0; u < n; ++u) {
    if (implied[static_cast<std::size_t>(u)]) {
      result.implied.push_back(static_cast<int>(u));
    } else {
      result.teaching.uncoveredElements.push_back(static_cast<int>(u));
    }
  }
  result.teaching.complete = result.teaching.uncoveredElements.empty();
  return result;
}

TeacherEntry implicationHscotTeacher() {
  return {.name = "hscot-implication",
          .label = "HSCOT (implication)",
          .description = "HSCOT with implication coverage and reverse-delete pruning (beyond the paper)",
          .universeLps = true,
          .teach = [](const TeacherInput& in) {
            const ImplicationHscotResult result = teachHscotByImplication(in.candidates, in.universe, in.solver);
            TeacherOutput out;
            out.teaching = result.teaching;
            if (!result.beforePruning.empty()) out.facts["atoms_before_pruning"] = result.beforePruning.size();
            out.lpsSolved = result.lpsSolved;
            return out;
          }};
}

}  // namespace hscot
