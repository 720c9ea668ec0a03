#include "hscot/experiment/CellRun.hpp"

#include "hscot/constraints/CanonicalKey.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/experiment/FeedbackRun.hpp"
#include "hscot/experiment/ResultJson.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"
#include "hscot/teaching/Scot.hpp"
#include "hscot/teaching/UniformTeacher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>

namespace hscot {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// What every teacher run needs from the cell.
struct CellContext {
  const CellConfig& config;
  const EnvironmentFamily& family;
  const std::vector<SolvedEnvironment>& solved;
  const TrainTestSplit& split;
  const CandidateAtoms& candidates;
  const ConstraintUniverse& universe;
  int dimension;
};

/// The rows the learner sees: D's rows deduplicated, and for the reference objectives their non-redundant subset.
Matrix learnerRows(const Matrix& rows, const LearnerOptions& options, LpSolver& solver) {
  if (rows.rows() == 0) return rows;
  const std::vector<std::size_t> distinct = deduplicateRows(rows);
  Matrix out(static_cast<Eigen::Index>(distinct.size()), rows.cols());
  for (std::size_t i = 0; i < distinct.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) = rows.row(static_cast<Eigen::Index>(distinct[i]));
  if (options.objective == LearnerObjective::MaxMargin) return out;
  const RedundancyResult reduced = removeRedundantRows(out, solver);
  Matrix kept(static_cast<Eigen::Index>(reduced.kept.size()), rows.cols());
  for (std::size_t i = 0; i < reduced.kept.size(); ++i)
    kept.row(static_cast<Eigen::Index>(i)) = out.row(static_cast<Eigen::Index>(reduced.kept[i]));
  return kept;
}

/// Learn from `run.teaching` and evaluate; `threads` for the regret evaluations.
void learnAndEvaluate(MethodRun& run, const CellContext& cell, const LearnerOptions& learner, LpSolver& solver,
                      unsigned threads) {
  auto start = Clock::now();
  const Matrix rows = teachingRows(run.teaching, cell.candidates, cell.dimension);
  run.teachingRows = static_cast<std::size_t>(rows.rows());
  const Matrix seen = learnerRows(rows, learner, solver);
  run.learnerRows = static_cast<std::size_t>(seen.rows());
  run.learned = learnReward(seen, solver, learner);
  run.seconds.learn = secondsSince(start);

  start = Clock::now();
  run.coverage = measureCoverage(run.teaching, rows, cell.universe, solver);
  run.train = evaluateRegrets(cell.family, cell.solved, cell.split.training, run.learned.weights,
                              cell.config.evaluation, threads);
  run.heldOut = evaluateRegrets(cell.family, cell.solved, cell.split.heldOut, run.learned.weights,
                                cell.config.evaluation, threads);
  run.seconds.evaluate = secondsSince(start);
}

/// The run of one deterministic teacher (everything but uniform).
MethodRun runTeacher(TeachingMethod method, const CellContext& cell, LpSolver& solver, unsigned threads) {
  MethodRun run;
  const auto start = Clock::now();
  switch (method) {
    case TeachingMethod::Hscot:
      run.teaching = teachHscot(cell.candidates, cell.universe).teaching;
      break;
    case TeachingMethod::HscotImplication: {
      const ImplicationHscotResult result = teachHscotByImplication(cell.candidates, cell.universe, solver);
      run.teaching = result.teaching;
      run.atomsBeforePruning = result.beforePruning.size();
      run.teacherLps = result.lpsSolved;
      break;
    }
    case TeachingMethod::ScotLargest:
    case TeachingMethod::ScotRandom: {
      int k = 0;
      if (method == TeachingMethod::ScotLargest) {
        k = largestUniverseEnvironment(cell.universe);
      } else {
        Rng rng = Rng(cell.config.base.seed).child("scot-environment");
        k = randomTrainingEnvironment(cell.candidates, rng);
      }
      const ScotResult result = teachScotInEnvironment(cell.candidates, k, solver);
      run.teaching = result.teaching;
      run.scotEnvironment = k;
      run.scotUniverseSize = result.ownUniverseSize;
      break;
    }
    case TeachingMethod::Uniform:
      break;  // runUniform
  }
  run.seconds.teach = secondsSince(start);
  learnAndEvaluate(run, cell, cell.config.learner, solver, threads);
  return run;
}

std::vector<MethodRun> runUniform(std::size_t count, const CellContext& cell, unsigned threads) {
  const auto trials = static_cast<std::size_t>(cell.config.uniformTrials);
  std::vector<MethodRun> runs(trials);
  LearnerOptions learner = cell.config.learner;
  if (cell.config.uniformEpsilon) learner.referenceEpsilon = *cell.config.uniformEpsilon;
  parallelFor(trials, threads, [&](std::size_t t) {
    const auto solver = makeClpSolver();
    MethodRun& run = runs[t];
    const auto start = Clock::now();
    Rng rng = Rng(cell.config.base.seed).child("uniform", {static_cast<std::uint64_t>(t)});
    run.teaching = teachUniform(cell.candidates, count, rng);
    run.seconds.teach = secondsSince(start);
    learnAndEvaluate(run, cell, learner, *solver, 1);
  });
  return runs;
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::nan("");
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

}  // namespace

CellResult runCell(const CellConfig& config) {
  config.base.feedback.validate();
  const auto cellStart = Clock::now();
  CellResult result;
  result.config = config;
  const unsigned threads = config.base.threads;

  auto start = Clock::now();
  result.family = makeConfiguredFamily(config.base);
  result.seconds.family = secondsSince(start);
  start = Clock::now();
  const std::vector<SolvedEnvironment> solved = solveFamily(result.family, threads);
  result.seconds.solve = secondsSince(start);

  result.split = splitEnvironments(static_cast<int>(result.family.size()), config.base.heldoutFraction, config.base.seed);
  start = Clock::now();
  result.candidates = generateCandidateAtoms(result.family, solved, result.split.training, config.base.feedback,
                                             config.base.seed, threads);
  result.seconds.candidates = secondsSince(start);

  const int d = static_cast<int>(result.family.trueReward.size());
  const auto solver = makeClpSolver();
  start = Clock::now();
  result.universe = buildConstraintUniverse(result.candidates, d, *solver);
  result.seconds.universe = secondsSince(start);

  const CellContext cell{config, result.family, solved, result.split, result.candidates, result.universe, d};
  // HSCOT runs first whatever its place in the list: uniform draws as many atoms as it chose.
  std::optional<MethodRun> hscot;
  if (std::find(config.methods.begin(), config.methods.end(), TeachingMethod::Hscot) != config.methods.end())
    hscot = runTeacher(TeachingMethod::Hscot, cell, *solver, threads);
  for (const TeachingMethod method : config.methods) {
    MethodResult entry;
    entry.method = method;
    if (method == TeachingMethod::Uniform) {
      if (!hscot) throwInvalid("teaching.methods: \"uniform\" draws as many atoms as HSCOT chose: list \"hscot\" too");
      entry.runs = runUniform(hscot->teaching.size(), cell, threads);
    } else if (method == TeachingMethod::Hscot) {
      entry.runs.push_back(*hscot);
    } else {
      entry.runs.push_back(runTeacher(method, cell, *solver, threads));
    }
    result.methods.push_back(std::move(entry));
  }
  result.seconds.total = secondsSince(cellStart);
  return result;
}

MethodSummary summarize(const MethodResult& method) {
  MethodSummary s;
  s.runs = method.runs.size();
  std::vector<double> heldOut, heldOutWorst, train, exact, implied, envs, atoms;
  for (const MethodRun& run : method.runs) {
    heldOut.push_back(run.heldOut.meanRegret);
    heldOutWorst.push_back(run.heldOut.meanWorstTieRegret);
    train.push_back(run.train.meanRegret);
    exact.push_back(run.coverage.exactFraction);
    implied.push_back(run.coverage.impliedFraction);
    envs.push_back(static_cast<double>(environmentsUsed(run.teaching).size()));
    atoms.push_back(static_cast<double>(run.teaching.size()));
  }
  s.heldOutRegret = mean(heldOut);
  s.heldOutWorstTieRegret = mean(heldOutWorst);
  s.trainRegret = mean(train);
  s.exactCoverage = mean(exact);
  s.impliedCoverage = mean(implied);
  s.environmentsUsed = mean(envs);
  s.atoms = mean(atoms);
  return s;
}

namespace {

/// Family indices of training positions.
std::vector<int> toFamilyIndices(const std::vector<int>& training, const TrainTestSplit& split) {
  std::vector<int> out;
  out.reserve(training.size());
  for (const int k : training) out.push_back(split.training[static_cast<std::size_t>(k)]);
  return out;
}

Json regretJson(const RegretSummary& summary) {
  Json out;
  out["environments"] = summary.environments;
  out["regret"] = summary.regrets;
  out["worst_tie_regret"] = summary.worstTieRegrets;
  out["mean_regret"] = summary.meanRegret;
  out["mean_worst_tie_regret"] = summary.meanWorstTieRegret;
  out["environments_with_ties"] = summary.environmentsWithTies;
  return out;
}

Json runJson(const MethodRun& run, const CellResult& cell) {
  Json out;
  const std::vector<int> used = environmentsUsed(run.teaching);
  out["num_atoms"] = run.teaching.size();
  out["num_rows"] = run.teachingRows;
  out["num_environments"] = used.size();
  out["environments_used"] = toFamilyIndices(used, cell.split);
  out["selected_environments"] = toFamilyIndices(run.teaching.selectedEnvironments, cell.split);
  out["complete"] = run.teaching.complete;
  out["uncovered_elements"] = run.teaching.uncoveredElements;
  if (run.scotEnvironment >= 0) {
    out["scot_environment"] = cell.split.training[static_cast<std::size_t>(run.scotEnvironment)];
    out["scot_universe_size"] = run.scotUniverseSize;
  }
  if (run.atomsBeforePruning > 0) out["atoms_before_pruning"] = run.atomsBeforePruning;

  Json coverage;
  coverage["exact"] = run.coverage.exactFraction;
  coverage["implied"] = run.coverage.impliedFraction;
  coverage["exact_elements"] = run.coverage.exact;
  coverage["implied_elements"] = run.coverage.implied;
  coverage["implication_lp_failures"] = run.coverage.impliedUnknown;
  out["coverage"] = coverage;

  Json learner;
  learner["status"] = std::string(toString(run.learned.status));
  learner["weights"] = vectorJson(run.learned.weights);
  learner["margin"] = run.learned.margin;
  learner["objective_value"] = run.learned.primaryObjective;
  learner["fell_back"] = run.learned.primaryFellBack;
  learner["rows"] = run.learnerRows;
  learner["violated_rows"] = run.learned.violatedRows;
  out["learner"] = learner;
  out["train"] = regretJson(run.train);
  out["heldout"] = regretJson(run.heldOut);

  Json atoms = Json::array();
  for (const ChosenAtom& chosen : run.teaching.atoms) {
    const Atom& atom = atomOf(cell.candidates, chosen);
    const EnvironmentCandidates& env = cell.candidates.environments[static_cast<std::size_t>(chosen.environment)];
    Json a;
    a["environment"] = env.familyIndex;
    a["modality"] = std::string(toString(atom.modality));
    a["atom"] = chosen.atom;
    std::set<int> referenced;
    a["payload"] = payloadJson(atom.payload, referenced);
    Json trajectories = Json::array();
    for (const int index : referenced) {
      const Trajectory t = env.pool.trajectory(index);
      Json tj = trajectoryJson(t.states(), t.actions());
      tj["pool_index"] = index;
      trajectories.push_back(std::move(tj));
    }
    if (!trajectories.empty()) a["trajectories"] = std::move(trajectories);
    Json rows = Json::array();
    for (const Vector& row : atom.rows) rows.push_back(vectorJson(row));
    a["rows"] = rows;
    a["universe_elements"] =
        cell.universe.atomElements[static_cast<std::size_t>(chosen.environment)][static_cast<std::size_t>(chosen.atom)];
    a["consistent_with_truth"] = atom.consistentWithTruth;
    atoms.push_back(std::move(a));
  }
  out["atoms"] = std::move(atoms);
  return out;
}

Json summaryJson(const MethodSummary& s) {
  Json out;
  out["runs"] = s.runs;
  out["mean_heldout_regret"] = s.heldOutRegret;
  out["mean_heldout_worst_tie_regret"] = s.heldOutWorstTieRegret;
  out["mean_train_regret"] = s.trainRegret;
  out["mean_exact_coverage"] = s.exactCoverage;
  out["mean_implied_coverage"] = s.impliedCoverage;
  out["mean_environments"] = s.environmentsUsed;
  out["mean_atoms"] = s.atoms;
  return out;
}

}  // namespace

Json cellConfigJson(const CellConfig& config) {
  Json echo;
  echo["family"] = familyName(config.base);
  echo["environment"] = familyRecordJson(config.base);
  echo["settings"] = feedbackSettingsJson(config.base);
  Json methods = Json::array();
  for (const TeachingMethod m : config.methods) methods.push_back(std::string(toString(m)));
  echo["methods"] = methods;
  echo["uniform_trials"] = config.uniformTrials;
  Json learner;
  learner["objective"] = std::string(toString(config.learner.objective));
  learner["epsilon"] = config.learner.referenceEpsilon;
  learner["uniform_epsilon"] = config.uniformEpsilon ? Json(*config.uniformEpsilon) : Json(nullptr);
  learner["zero_on_failure"] = config.learner.referenceZeroOnFailure;
  echo["learner"] = learner;
  Json evaluation;
  evaluation["start"] = std::string(toString(config.evaluation.start));
  evaluation["worst_case_ties"] = config.evaluation.worstCaseTies;
  echo["evaluation"] = evaluation;
  return echo;
}

std::string cellConfigHash(const CellConfig& config) {
  // FNV-1a (64 bit) of the version, the cell, the seed and the config echo: any change of a setting or of hscot
  // changes it.
  return contentDigest(fmt::format("{}\n{}\n{}\n{}", HSCOT_VERSION, cellName(config), config.base.seed,
                                   cellConfigJson(config).dump()));
}

Json toJson(const CellResult& result) {
  const CellConfig& config = result.config;
  Json out;
  out["job"] = "run";
  out["version"] = HSCOT_VERSION;
  out["cell"] = cellName(config);
  out["seed"] = config.base.seed;

  out["config"] = cellConfigJson(config);
  out["config_hash"] = cellConfigHash(config);

  out["true_reward"] = vectorJson(result.family.trueReward);
  Json layouts = Json::array();  // ASCII (docs/layout-format.md), for the teaching maps of the report
  for (const GridLayout& layout : result.family.layouts)
    layouts.push_back(hasAsciiForm(layout) ? toAsciiLayout(layout) : std::string());
  out["layouts"] = layouts;
  out["training_environments"] = result.split.training;
  out["heldout_environments"] = result.split.heldOut;

  Json universe;
  universe["size"] = result.universe.size();
  Json elements = Json::array();
  const Matrix rows = result.universe.elementRows();
  for (Eigen::Index e = 0; e < rows.rows(); ++e) elements.push_back(vectorJson(rows.row(e).transpose()));
  universe["elements"] = elements;
  Json counts;
  for (const Modality m : kAllModalities)
    counts[std::string(toString(m))] = countsJson(result.universe.perModality[static_cast<std::size_t>(m)]);
  counts["all"] = countsJson(result.universe.total);
  universe["counts"] = counts;
  Json perEnvironment = Json::object();
  for (std::size_t k = 0; k < result.universe.environmentElements.size(); ++k)
    perEnvironment[std::to_string(result.split.training[k])] = result.universe.environmentElements[k];
  universe["environment_elements"] = perEnvironment;
  universe["kept_because_lp_failed"] = result.universe.keptBecauseLpFailed;
  out["universe"] = universe;

  Json candidates;
  for (const Modality m : kAllModalities) {
    Json c;
    c["atoms"] = result.candidates.atoms[static_cast<std::size_t>(m)];
    c["rows"] = result.candidates.rows[static_cast<std::size_t>(m)];
    c["inconsistent_atoms"] = result.candidates.inconsistentAtoms[static_cast<std::size_t>(m)];
    candidates[std::string(toString(m))] = c;
  }
  out["candidates"] = candidates;

  Json methodResults;
  for (const MethodResult& method : result.methods) {
    Json m;
    m["summary"] = summaryJson(summarize(method));
    if (method.method == TeachingMethod::Uniform) {
      Json trials = Json::array();
      for (const MethodRun& run : method.runs) trials.push_back(runJson(run, result));
      m["trials"] = std::move(trials);
    } else {
      m["result"] = runJson(method.runs.front(), result);
    }
    methodResults[std::string(toString(method.method))] = std::move(m);
  }
  out["methods"] = std::move(methodResults);
  return out;
}

Json timingsJson(const CellResult& result) {
  Json out;
  out["cell"] = cellName(result.config);
  out["seed"] = result.config.base.seed;
  out["threads"] = result.config.base.threads;
  Json stages;
  stages["family"] = result.seconds.family;
  stages["solve"] = result.seconds.solve;
  stages["candidates"] = result.seconds.candidates;
  stages["universe"] = result.seconds.universe;
  stages["total"] = result.seconds.total;
  out["stages"] = stages;
  Json methods;
  for (const MethodResult& method : result.methods) {
    Json runs = Json::array();
    for (const MethodRun& run : method.runs) {
      Json r;
      r["teach"] = run.seconds.teach;
      r["learn"] = run.seconds.learn;
      r["evaluate"] = run.seconds.evaluate;
      runs.push_back(std::move(r));
    }
    methods[std::string(toString(method.method))] = std::move(runs);
  }
  out["methods"] = std::move(methods);
  return out;
}

}  // namespace hscot
