// Blind spots of one experiment cell; what is computed is in include/hscot/run/CellBlindSpots.hpp.

#include "hscot/run/CellBlindSpots.hpp"

#include "hscot/core/Parallel.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <fmt/format.h>


namespace hscot {
namespace {

/// A set to analyse: its row of the table and its rows.
struct PendingSet {
  BlindSpotRow row;
  Matrix rows;
};

Matrix rowsAsMatrix(const std::vector<const Vector*>& rows, Eigen::Index d) {
  Matrix out(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = rows[i]->transpose();
  return out;
}

Matrix elementRowsOf(const ConstraintUniverse& universe, const std::vector<int>& elements, Eigen::Index d) {
  Matrix out(static_cast<Eigen::Index>(elements.size()), d);
  for (std::size_t i = 0; i < elements.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) =
        universe.rows.row(universe.elements[static_cast<std::size_t>(elements[i])]).transpose();
  return out;
}

std::vector<PendingSet> setsOf(const CellResult& cell, const BlindSpotOptions& options) {
  const Eigen::Index d = cell.family.trueReward.size();
  std::vector<PendingSet> sets;
  const auto add = [&](std::string set, std::string modality, int environment, std::string method, Matrix rows) {
    PendingSet pending;
    pending.row.set = std::move(set);
    pending.row.modality = std::move(modality);
    pending.row.environment = environment;
    pending.row.method = std::move(method);
    pending.rows = std::move(rows);
    sets.push_back(std::move(pending));
  };
  if (options.candidates) {
    for (const EnvironmentCandidates& env : cell.candidates.environments) {
      std::vector<const Vector*> all;
      int modalities = 0;
      for (const Modality m : kAllModalities) {
        std::vector<const Vector*> rows;
        for (const Atom& atom : env.atoms)
          if (atom.modality() == m)
            for (const Vector& v : atom.rows) rows.push_back(&v);
        if (rows.empty()) continue;
        all.insert(all.end(), rows.begin(), rows.end());
        add("candidates", std::string(toString(m)), env.familyIndex, "", rowsAsMatrix(rows, d));
        ++modalities;
      }
      if (modalities > 1) add("candidates", "all", env.familyIndex, "", rowsAsMatrix(all, d));
    }
  }
  for (std::size_t k = 0; k < cell.universe.environmentElements.size(); ++k)
    add("U_k", "all", cell.split.training[k], "", elementRowsOf(cell.universe, cell.universe.environmentElements[k], d));
  add("U", "all", -1, "", cell.universe.elementRows());
  for (const MethodResult& method : cell.methods) {
    for (std::size_t t = 0; t < method.runs.size(); ++t) {
      const std::string name = method.repeated ? fmt::format("{}#{}", method.method, t) : method.method;
      add("teaching", "all", -1, name, teachingRows(method.runs[t].teaching, cell.candidates, static_cast<int>(d)));
    }
  }
  return sets;
}

}  // namespace

BlindSpotAnalysis analyzeCellBlindSpots(const CellResult& cell, const BlindSpotOptions& options) {
  BlindSpotAnalysis analysis;
  analysis.cell = cellName(cell.config);
  analysis.seed = cell.config.base.seed;
  analysis.trueReward = cell.family.trueReward;
  const std::vector<SolvedEnvironment> solved = solveFamily(cell.family, options.threads);
  std::vector<PendingSet> sets = setsOf(cell, options);
  // One slot per set, each with its own solver: the result does not depend on the thread count.
  parallelFor(sets.size(), options.threads, [&](std::size_t i) {
    const auto solver = makeDefaultLpSolver();
    BlindSpotRow& row = sets[i].row;
    row.spots = findBlindSpots(sets[i].rows, *solver, &cell.family.trueReward);
    for (std::size_t e = 0; e < row.spots.extremes.size(); ++e) {
      const Vector& w = row.spots.extremes[e].weights;
      const double regret =
          evaluateRegrets(cell.family, solved, cell.split.heldOut, w, cell.config.evaluation, 1).meanRegret;
      if (static_cast<int>(e) == row.spots.largest) row.largestRegret = regret;
      if (row.worstReward.size() == 0 || regret > row.worstRegret) {
        row.worstRegret = regret;
        row.worstReward = w;
      }
    }
  });
  for (PendingSet& set : sets) analysis.rows.push_back(std::move(set.row));
  return analysis;
}

}  // namespace hscot
