#include "hscot/analysis/FiniteFeedback.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/Comparison.hpp"
#include "hscot/feedback/Correction.hpp"
#include "hscot/feedback/Demonstration.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace hscot {
namespace {

Matrix stackUnit(const std::vector<Vector>& rows, Eigen::Index d) {
  Matrix stacked(static_cast<Eigen::Index>(rows.size()), d);
  for (std::size_t i = 0; i < rows.size(); ++i) stacked.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return unitRows(stacked).rows;
}

Matrix paperRows(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& w, Modality modality, int budget,
                 const FiniteFeedbackOptions& options, Rng& rng) {
  FeedbackSettings settings;  // the rational teacher of every modality
  settings.modalities = {modality};
  const ModalityDescriptor& descriptor = modalityDescriptor(modality);
  if (modality == Modality::Demonstration) {  // budget demonstrations of demoLength steps each
    settings.demoCandidates = DemonstrationCandidates::Trajectories;
    settings.demoCount = budget;
    settings.demoLength = options.demoLength;
  }
  const TrajectoryPool pool = descriptor.usesPool ? TrajectoryPool::build(mdp, w, {options.poolTrajsPerState, options.horizon},
                                                                          rng.child("pool"))
                                                  : TrajectoryPool();
  Rng stream = rng.child(toString(modality));
  const ModalityInput input{mdp, solved, pool, w, 0, budget, settings};
  const std::vector<Atom> atoms = descriptor.generate(input, stream);
  std::vector<Vector> rows;
  for (const Atom& atom : atoms) rows.insert(rows.end(), atom.rows.begin(), atom.rows.end());
  return stackUnit(rows, w.size());
}

// --- the reference protocol: undiscounted sums of entered-state features ---

Vector undiscountedSum(const Mdp& mdp, const Trajectory& t) {
  Vector f = Vector::Zero(mdp.featureDim());
  for (std::size_t k = 1; k < t.states().size(); ++k) f += mdp.features().row(t.states()[k]).transpose();
  return f;
}

StateId uniformStart(const std::vector<StateId>& starts, Rng& rng) {
  return starts[static_cast<std::size_t>(rng.below(starts.size()))];
}

Matrix referenceRows(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& w, Modality modality, int budget,
                     const FiniteFeedbackOptions& options, Rng& rng, LpSolver& solver) {
  std::vector<StateId> starts;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) starts.push_back(s);
  if (starts.empty()) return Matrix(0, w.size());
  const int horizon = options.horizon;
  std::vector<Vector> rows;
  switch (modality) {
    case Modality::Demonstration:
      for (int b = 0; b < budget; ++b) {
        const StateId s = uniformStart(starts, rng);
        std::vector<Vector> optimal, random;
        for (int k = 0; k < 10; ++k) optimal.push_back(undiscountedSum(mdp, optimalRollout(mdp, solved.optimal, s, 100, rng)));
        for (int k = 0; k < 100; ++k) random.push_back(undiscountedSum(mdp, randomRollout(mdp, s, horizon, rng)));
        for (const Vector& fo : optimal)
          for (const Vector& fr : random)
            if (w.dot(fo - fr) > 0.0) rows.push_back(fo - fr);
      }
      break;
    case Modality::Comparison: {
      const int n = std::max(2 * budget + 2, 6);
      std::vector<Vector> f;
      std::vector<double> r;
      for (int k = 0; k < n; ++k) {
        f.push_back(undiscountedSum(mdp, randomRollout(mdp, uniformStart(starts, rng), horizon, rng)));
        r.push_back(w.dot(f.back()));
      }
      std::set<std::pair<std::size_t, std::size_t>> used;
      int found = 0;
      for (int attempt = 0; attempt < 20 * budget && found < budget; ++attempt) {
        const auto pick = rng.sampleWithoutReplacement(static_cast<std::size_t>(n), 2);
        const auto key = std::minmax(pick[0], pick[1]);
        if (!used.insert(key).second) continue;
        if (r[pick[0]] == r[pick[1]]) continue;
        const auto [better, worse] = r[pick[0]] > r[pick[1]] ? std::pair(pick[0], pick[1]) : std::pair(pick[1], pick[0]);
        rows.push_back(f[better] - f[worse]);
        ++found;
      }
      break;
    }
    case Modality::Correction:
      for (int b = 0; b < budget; ++b) {
        const StateId s = uniformStart(starts, rng);
        const Vector original = undiscountedSum(mdp, randomRollout(mdp, s, horizon, rng));
        Vector best;
        double bestReturn = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < 10; ++k) {
          const Vector alt = undiscountedSum(mdp, randomRollout(mdp, s, horizon, rng));
          if (w.dot(alt) > bestReturn) {
            bestReturn = w.dot(alt);
            best = alt;
          }
        }
        rows.push_back(bestReturn > w.dot(original) ? Vector(best - original) : Vector(original - best));
      }
      break;
    case Modality::EStop:
      for (int b = 0; b < budget; ++b) {
        const Trajectory t = randomRollout(mdp, uniformStart(starts, rng), horizon, rng);
        if (t.length() < 1) continue;
        std::vector<double> stepRewards;
        for (std::size_t k = 1; k < t.states().size(); ++k)
          stepRewards.push_back(mdp.features().row(t.states()[k]).dot(w));
        const int halt = referenceHaltTime(stepRewards, 100.0);
        Vector v = Vector::Zero(w.size());
        for (std::size_t k = static_cast<std::size_t>(halt) + 1; k < t.states().size(); ++k)
          v -= mdp.features().row(t.states()[k]).transpose();
        rows.push_back(v);
      }
      break;
    default:  // the appendix analyses are the paper's: they cover its four modalities only
      throwInvalid("the appendix analyses cover the paper's four modalities, not {}", toString(modality));
  }
  // Deduplicate by 6-decimal rounding of the unit rows, then remove redundant rows.
  Matrix unit = stackUnit(rows, w.size());
  std::set<std::vector<long long>> seen;
  std::vector<Vector> distinct;
  for (Eigen::Index i = 0; i < unit.rows(); ++i) {
    std::vector<long long> key;
    for (Eigen::Index j = 0; j < unit.cols(); ++j) key.push_back(std::llround(unit(i, j) * 1e6));
    if (seen.insert(key).second) distinct.push_back(unit.row(i).transpose());
  }
  Matrix candidates = stackUnit(distinct, w.size());
  if (candidates.rows() == 0) return candidates;
  const RedundancyResult reduced = removeRedundantRows(candidates, solver);
  Matrix out(static_cast<Eigen::Index>(reduced.kept.size()), w.size());
  for (std::size_t k = 0; k < reduced.kept.size(); ++k)
    out.row(static_cast<Eigen::Index>(k)) = candidates.row(static_cast<Eigen::Index>(reduced.kept[k]));
  return out;
}

}  // namespace

std::string_view toString(FeedbackProtocol protocol) {
  return protocol == FeedbackProtocol::Paper ? "paper" : "reference";
}

void FiniteFeedbackOptions::validate() const {
  if (horizon < 1) throwInvalid("FiniteFeedbackOptions: horizon {} must be at least 1", horizon);
  if (poolTrajsPerState < 1) throwInvalid("FiniteFeedbackOptions: poolTrajsPerState {} must be at least 1", poolTrajsPerState);
  if (demoLength < 1) throwInvalid("FiniteFeedbackOptions: demoLength {} must be at least 1", demoLength);
}

Matrix drawFeedbackRows(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward, Modality modality,
                        int budget, const FiniteFeedbackOptions& options, Rng& rng, LpSolver& solver) {
  options.validate();
  requireRewardWeights(mdp, trueReward, "drawFeedbackRows");
  if (budget < 1) throwInvalid("drawFeedbackRows: budget {} must be at least 1", budget);
  if (options.protocol == FeedbackProtocol::Paper)
    return paperRows(mdp, solved, trueReward, modality, budget, options, rng);
  return referenceRows(mdp, solved, trueReward, modality, budget, options, rng, solver);
}

FeedbackDraws drawFeedbackSets(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                               const std::vector<Modality>& modalities, const std::vector<int>& budgets,
                               int repetitions, const FiniteFeedbackOptions& options, const Rng& rng,
                               unsigned threads) {
  options.validate();
  if (repetitions < 1) throwInvalid("drawFeedbackSets: repetitions {} must be at least 1", repetitions);
  for (const int b : budgets)
    if (b < 1) throwInvalid("drawFeedbackSets: budget {} must be at least 1", b);
  FeedbackDraws draws;
  draws.modalities = modalities;
  draws.budgets = budgets;
  draws.repetitions = repetitions;
  draws.sets.assign(modalities.size(),
                    std::vector<std::vector<Matrix>>(budgets.size(), std::vector<Matrix>(static_cast<std::size_t>(repetitions))));
  const std::size_t perModality = budgets.size() * static_cast<std::size_t>(repetitions);
  parallelFor(modalities.size() * perModality, threads, [&](std::size_t task) {
    const std::size_t m = task / perModality;
    const std::size_t b = (task % perModality) / static_cast<std::size_t>(repetitions);
    const std::size_t r = task % static_cast<std::size_t>(repetitions);
    Rng stream = rng.child("feedback-set", {static_cast<std::uint64_t>(modalities[m]),
                                            static_cast<std::uint64_t>(budgets[b]), r});
    const auto solver = makeDefaultLpSolver();
    draws.sets[m][b][r] = drawFeedbackRows(mdp, solved, trueReward, modalities[m], budgets[b], options, stream, *solver);
  });
  return draws;
}

}  // namespace hscot
