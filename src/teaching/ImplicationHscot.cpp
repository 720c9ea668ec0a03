#include "hscot/teaching/ImplicationHscot.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

namespace hscot {
namespace {

/// w with ‖w‖∞ = 1 (w ≠ 0).
Vector scaledToBox(const Vector& w) {
  const double m = w.cwiseAbs().maxCoeff();
  return m > 0.0 ? Vector(w / m) : w;
}

/// Every row r of `rows` has r·w ≥ 0.
bool satisfiesAll(const Matrix& rows, const Vector& w) {
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    if (rows.row(i).dot(w) < 0.0) return false;
  return true;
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

  // Step 2: greedy on newly implied elements.
  Matrix D(0, d);
  std::vector<char> implied(static_cast<std::size_t>(n), 0), chosen(pool.size(), 0);
  std::vector<std::optional<Vector>> witness(static_cast<std::size_t>(n));
  for (Eigen::Index u = 0; u < n; ++u) {
    witness[static_cast<std::size_t>(u)] = facetWitness(elements, u, solver);
    ++result.lpsSolved;
    if (!witness[static_cast<std::size_t>(u)]) witness[static_cast<std::size_t>(u)] = Vector(-elements.row(u).transpose());
  }
  int remaining = n;
  std::vector<int> newlyImpliedByBest;
  while (remaining > 0) {
    // Certificates must stay inside C(D); re-derive the ones D has cut off.
    for (Eigen::Index u = 0; u < n; ++u) {
      auto& w = witness[static_cast<std::size_t>(u)];
      if (implied[static_cast<std::size_t>(u)] || (w && satisfiesAll(D, *w))) continue;
      w.reset();
      const ConeImplicationResult test = coneImplies(D, elements.row(u).transpose(), solver, implication);
      ++result.lpsSolved;
      if (test.implied()) {
        implied[static_cast<std::size_t>(u)] = 1;
        --remaining;
      } else if (test.status == ImplicationStatus::NotImplied) {
        w = scaledToBox(test.witness);
        if (!satisfiesAll(D, *w)) w.reset();  // within the LP tolerance only: no certificate, LPs decide
      } else {
        ++result.lpFailures;
      }
    }
    if (remaining == 0) break;

    int best = -1;
    int bestGain = 0;
    std::vector<int> bestList;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (chosen[i]) continue;
      std::vector<int> gained;
      std::optional<Matrix> joint;  // D ∪ a, built on first need
      for (Eigen::Index u = 0; u < n; ++u) {
        const auto ui = static_cast<std::size_t>(u);
        if (implied[ui]) continue;
        if (exact[i][ui]) {
          gained.push_back(static_cast<int>(u));
          continue;
        }
        if (witness[ui] && satisfiesAll(atomRows[i], *witness[ui])) continue;  // w_u ∈ C(D ∪ a), u·w_u < 0
        if (!joint) joint = stackRows(D, atomRows[i]);
        if (implies(*joint, u) == 1) gained.push_back(static_cast<int>(u));
      }
      if (static_cast<int>(gained.size()) > bestGain) {  // strict: ties to the first candidate
        bestGain = static_cast<int>(gained.size());
        best = static_cast<int>(i);
        bestList = std::move(gained);
      }
    }
    if (best < 0) break;  // nothing implies a new element: stop and report
    const auto b = static_cast<std::size_t>(best);
    chosen[b] = 1;
    result.beforePruning.push_back(pool[b]);
    D = stackRows(D, atomRows[b]);
    for (const int u : bestList) {
      implied[static_cast<std::size_t>(u)] = 1;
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
  return {"hscot-implication", "HSCOT (implication)",
          "HSCOT with implication coverage and reverse-delete pruning (beyond the paper)", /*repeated=*/false,
          /*sizedBy=*/"", [](const TeacherInput& in) {
            const ImplicationHscotResult result = teachHscotByImplication(in.candidates, in.universe, in.solver);
            TeacherOutput out;
            out.teaching = result.teaching;
            if (!result.beforePruning.empty()) out.facts["atoms_before_pruning"] = result.beforePruning.size();
            out.lpsSolved = result.lpsSolved;
            return out;
          }};
}

}  // namespace hscot
