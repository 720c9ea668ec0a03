// The robust-EM learner: the model, the E- and M-steps and the invariants are in the header
// (include/hscot/learning/RobustEmLearner.hpp).

#include "hscot/learning/RobustEmLearner.hpp"

#include "WeightLp.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/learning/LearnerRegistry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace hscot {
namespace robust_em_detail {

/// log σ(x), stable for large |x|.
double logSigmoid(double x) { return x >= 0.0 ? -std::log1p(std::exp(-x)) : x - std::log1p(std::exp(x)); }

/// The rows of the answers in `trusted` (per unit row: its answer's slot).
Matrix trustedRows(const Matrix& unit, const std::vector<std::size_t>& slotOfRow, const std::vector<char>& trusted) {
  Eigen::Index n = 0;
  for (std::size_t r = 0; r < slotOfRow.size(); ++r) n += trusted[slotOfRow[r]] ? 1 : 0;
  Matrix out(n, unit.cols());
  Eigen::Index k = 0;
  for (std::size_t r = 0; r < slotOfRow.size(); ++r)
    if (trusted[slotOfRow[r]]) out.row(k++) = unit.row(static_cast<Eigen::Index>(r));
  return out;
}

/// The E-step: ρ_a of every answer slot for ŵ (header comment).
std::vector<double> mistakePosteriors(const Matrix& unit, const std::vector<std::size_t>& slotOfRow,
                                      std::size_t slots, const Vector& w, const LearnerOptions& options) {
  const double l1 = w.lpNorm<1>();
  const Vector margins = l1 > 0.0 ? Vector(unit * (w / l1)) : Vector(Vector::Zero(unit.rows()));
  std::vector<double> magnitudes(static_cast<std::size_t>(margins.size()));
  for (Eigen::Index r = 0; r < margins.size(); ++r) magnitudes[static_cast<std::size_t>(r)] = std::abs(margins(r));
  double scale = 1.0;
  if (!magnitudes.empty()) {
    std::sort(magnitudes.begin(), magnitudes.end());
    const std::size_t n = magnitudes.size();
    const double median = n % 2 ? magnitudes[n / 2] : 0.5 * (magnitudes[n / 2 - 1] + magnitudes[n / 2]);
    if (median > 0.0) scale = median;
  }
  std::vector<double> right(slots, 0.0), wrong(slots, 0.0);  // log-likelihoods given z = 0, z = 1
  for (std::size_t r = 0; r < slotOfRow.size(); ++r) {
    right[slotOfRow[r]] += logSigmoid(options.robustBeta * margins(static_cast<Eigen::Index>(r)) / scale);
    wrong[slotOfRow[r]] -= std::log(2.0);
  }
  const double p = options.robustMistakeRate;
  std::vector<double> out(slots, 0.0);
  if (p <= 0.0) return out;
  for (std::size_t a = 0; a < slots; ++a) {
    // ρ = 1 / (1 + exp(log((1 − p) L_right) − log(p L_wrong)))
    const double logOdds = std::log1p(-p) + right[a] - std::log(p) - wrong[a];
    out[a] = logOdds > 0.0 ? std::exp(-logOdds) / (1.0 + std::exp(-logOdds)) : 1.0 / (1.0 + std::exp(logOdds));
  }
  return out;
}

}  // namespace robust_em_detail

LearnerResult learnRobustEm(const LearnerInput& input, LpSolver& solver, const LearnerOptions& options) {
  using namespace robust_em_detail;
  const Matrix& rows = input.rows;
  if (rows.cols() == 0) throwInvalid("learnRobustEm: the rows have 0 columns, expected the feature dimension d ≥ 1");
  if (!rows.allFinite()) throwInvalid("learnRobustEm: the rows have a non-finite entry");
  if (!input.sources.empty() && input.sources.size() != static_cast<std::size_t>(rows.rows()))
    throwInvalid("learnRobustEm: {} sources for {} rows", input.sources.size(), rows.rows());
  if (!(options.robustMistakeRate >= 0.0 && options.robustMistakeRate < 0.5))
    throwInvalid("learnRobustEm: em_mistake_rate is {}, expected p in [0, 0.5)", options.robustMistakeRate);
  if (!(std::isfinite(options.robustBeta) && options.robustBeta > 0.0))
    throwInvalid("learnRobustEm: em_beta is {}, expected a finite β > 0", options.robustBeta);
  if (options.robustIterations < 1)
    throwInvalid("learnRobustEm: em_iterations is {}, expected at least 1", options.robustIterations);

  // Unit rows, grouped by answer (slots in ascending atom order).
  const UnitRows units = unitRows(rows);
  const Matrix& unit = units.rows;
  std::map<std::size_t, std::size_t> slotOf;
  for (const Eigen::Index r : units.kept)
    slotOf.emplace(input.sources.empty() ? static_cast<std::size_t>(r) : input.sources[static_cast<std::size_t>(r)].atom,
                   0);
  std::vector<std::size_t> atoms;
  for (auto& [atom, slot] : slotOf) {
    slot = atoms.size();
    atoms.push_back(atom);
  }
  std::vector<std::size_t> slotOfRow;
  for (const Eigen::Index r : units.kept)
    slotOfRow.push_back(slotOf.at(input.sources.empty() ? static_cast<std::size_t>(r)
                                                        : input.sources[static_cast<std::size_t>(r)].atom));

  LearnerOptions plain = options;
  plain.objective = LearnerObjective::MaxMargin;
  std::vector<char> trusted(atoms.size(), 1);
  LearnerResult fit = learnReward(unit, solver, plain);
  std::size_t lps = fit.lpsSolved;
  RobustSummary summary;
  summary.atoms = atoms;
  summary.mistakeRate = options.robustMistakeRate;
  std::vector<double> posterior = mistakePosteriors(unit, slotOfRow, atoms.size(), fit.weights, options);
  for (int round = 1; round <= options.robustIterations && !atoms.empty(); ++round) {
    summary.iterations = round;
    std::vector<char> next(atoms.size(), 0);
    bool any = false;
    for (std::size_t a = 0; a < atoms.size(); ++a) {
      next[a] = posterior[a] <= 0.5 ? 1 : 0;
      any = any || next[a];
    }
    if (!any || next == trusted) {
      summary.converged = true;
      break;
    }
    trusted = std::move(next);
    fit = learnReward(trustedRows(unit, slotOfRow, trusted), solver, plain);
    lps += fit.lpsSolved;
    posterior = mistakePosteriors(unit, slotOfRow, atoms.size(), fit.weights, options);
  }
  if (atoms.empty()) summary.converged = true;
  for (std::size_t a = 0; a < atoms.size(); ++a)
    if (!trusted[a]) summary.distrusted.push_back(atoms[a]);
  summary.mistakePosterior = std::move(posterior);

  // Report on every row of D (the header comment).
  LearnerResult result = std::move(fit);
  result.inputRows = static_cast<std::size_t>(rows.rows());
  result.usedRows = units.kept.size();
  result.zeroRows = result.inputRows - result.usedRows;
  result.lpsSolved = lps;
  if (result.weights.size() != rows.cols()) result.weights = Vector::Zero(rows.cols());
  if (unit.rows() == 0) {
    result.status = LearnerStatus::EmptyInput;
  } else if (result.weights.lpNorm<1>() > 0.0) {
    detail::finishFit(result, unit, options);
    if (result.violatedRows > 0) result.status = LearnerStatus::SoftMargin;
  }
  result.robust = std::move(summary);
  return result;
}

namespace {

constexpr std::array<LearnerOption, 3> kRobustEmOptions{{
    {.name = "em_mistake_rate",
     .field = &LearnerOptions::robustMistakeRate,
     .doc = "p, the prior chance that an answer is a mistake (robust-em)",
     .min = inclusive(0.0),
     .max = exclusive(0.5),
     .echo = OptionEcho::WhenSet},
    {.name = "em_beta",
     .field = &LearnerOptions::robustBeta,
     .doc = "β of robust-em's margin likelihood σ(β m / median |m|)",
     .min = exclusive(0.0),
     .max = inclusive(1e6),
     .echo = OptionEcho::WhenSet},
    {.name = "em_iterations",
     .field = &LearnerOptions::robustIterations,
     .doc = "the bound on robust-em's E/M rounds",
     .min = inclusive(1.0),
     .max = inclusive(1000.0),
     .echo = OptionEcho::WhenSet},
}};

LearnerResult robustEmFromInput(const LearnerInput& input, LpSolver& solver, const LearnerOptions& options) {
  return learnRobustEm(input, solver, options);
}

}  // namespace

LearnerEntry robustEmLearner() {
  return {.name = "robust-em",
          .description = "classification EM over per-answer mistake indicators: max-margin on the trusted answers",
          .atomRows = true,
          .options = kRobustEmOptions,
          .learn = &robustEmFromInput};
}

}  // namespace hscot
