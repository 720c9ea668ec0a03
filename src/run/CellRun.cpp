#include "hscot/run/CellRun.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/constraints/CanonicalKey.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/core/Stopwatch.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/run/FeedbackRun.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <map>
#include <optional>

namespace hscot {
namespace {

/// Two learned rewards point the same way when their cosine is within this of 1.
constexpr double kSameDirectionSlack = 1e-9;
/// A flip raises the held-out regret when it grows by more than this.
constexpr double kRegretChangeSlack = 1e-9;


/// What every teacher run needs from the cell.
struct CellContext {
  const CellConfig& config;
  const EnvironmentFamily& family;
  const std::vector<SolvedEnvironment>& solved;
  const TrainTestSplit& split;
  const CandidateAtoms& candidates;
  const ConstraintUniverse& universe;
  int dimension;
  const LearnerEntry& learner;
  KeySign keySign;  ///< constraints.merge_opposite_rows
  TeacherOptions teaching;  ///< the [teaching] options, k chosen (cover_multiplicity, or from expected_mistake_rate)
};

/// The rows the learner sees: D's rows deduplicated, and for a learner that asks for it their non-redundant subset.
Matrix learnerRows(const Matrix& rows, const LearnerEntry& learner, KeySign sign, LpSolver& solver) {
  if (rows.rows() == 0) return rows;
  const std::vector<std::size_t> distinct = deduplicateRows(rows, sign);
  Matrix out(static_cast<Eigen::Index>(distinct.size()), rows.cols());
  for (std::size_t i = 0; i < distinct.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) = rows.row(static_cast<Eigen::Index>(distinct[i]));
  if (!learner.irredundantRows) return out;
  const RedundancyResult reduced = removeRedundantRows(out, solver);
  Matrix kept(static_cast<Eigen::Index>(reduced.kept.size()), rows.cols());
  for (std::size_t i = 0; i < reduced.kept.size(); ++i)
    kept.row(static_cast<Eigen::Index>(i)) = out.row(static_cast<Eigen::Index>(reduced.kept[i]));
  return kept;
}

/// Every row of D's atoms as the teacher gave them (not normalised), with each row's source: what an atomRows learner
/// sees (learning/LearnerRegistry.hpp).
struct AtomRows {
  Matrix rows;
  std::vector<LearnerRowSource> sources;
};

AtomRows atomRowsOf(const TeachingSet& teaching, const CandidateAtoms& candidates, int dimension) {
  AtomRows out;
  std::size_t count = 0;
  for (const ChosenAtom& chosen : teaching.atoms) count += atomOf(candidates, chosen).rows.size();
  out.rows.resize(static_cast<Eigen::Index>(count), dimension);
  Eigen::Index r = 0;
  for (std::size_t a = 0; a < teaching.atoms.size(); ++a) {
    const Atom& atom = atomOf(candidates, teaching.atoms[a]);
    for (const Vector& v : atom.rows) {
      out.rows.row(r++) = v.transpose();
      out.sources.push_back({a, atom.modality()});
    }
  }
  return out;
}

/// ŵ from D, as every method (and the oracle's candidates) learns it; `unit` = teachingRows(D), `seenRows`: the rows
/// the learner saw. A stochastic learner's streams come from `seed`. `flipped`: the atom of D (by position) whose
/// answer is flipped, all its rows negated (run/CellRun.hpp SingleFlips).
LearnerResult learnFromTeaching(const TeachingSet& teaching, const Matrix& unit, const CellContext& cell,
                                const LearnerOptions& options, LpSolver& solver, std::uint64_t seed,
                                std::size_t& seenRows, std::optional<std::size_t> flipped = std::nullopt) {
  if (cell.learner.atomRows) {
    AtomRows given = atomRowsOf(teaching, cell.candidates, cell.dimension);
    if (flipped)
      for (std::size_t i = 0; i < given.sources.size(); ++i)
        if (given.sources[i].atom == *flipped) given.rows.row(static_cast<Eigen::Index>(i)) *= -1.0;
    seenRows = static_cast<std::size_t>(given.rows.rows());
    return cell.learner.learn(LearnerInput{given.rows, given.sources, seed, 1}, solver, options);
  }
  Matrix rows = unit;
  if (flipped) {
    Eigen::Index begin = 0;
    for (std::size_t a = 0; a < *flipped; ++a)
      begin += static_cast<Eigen::Index>(atomOf(cell.candidates, teaching.atoms[a]).rows.size());
    const auto count = static_cast<Eigen::Index>(atomOf(cell.candidates, teaching.atoms[*flipped]).rows.size());
    rows.middleRows(begin, count) *= -1.0;
  }
  const Matrix seen = learnerRows(rows, cell.learner, cell.keySign, solver);
  seenRows = static_cast<std::size_t>(seen.rows());
  return cell.learner.learn(LearnerInput{seen, {}, seed, 1}, solver, options);
}

/// How far one wrong answer moves the learned reward: D relearned with each atom flipped in turn.
SingleFlips singleFlipsOf(const MethodRun& run, const Matrix& unit, const CellContext& cell,
                          const LearnerOptions& options, LpSolver& solver, std::uint64_t seed, unsigned threads) {
  SingleFlips flips;
  flips.computed = true;
  flips.atoms = run.teaching.size();
  const Vector& base = run.learned.weights;
  const double baseNorm = base.norm();
  double total = 0.0;
  for (std::size_t a = 0; a < run.teaching.size(); ++a) {
    std::size_t seenRows = 0;
    const LearnerResult flipped = learnFromTeaching(run.teaching, unit, cell, options, solver, seed, seenRows, a);
    const double regret = evaluateRegrets(cell.family, cell.solved, cell.split.heldOut, flipped.weights,
                                          cell.config.evaluation, threads)
                              .meanRegret;
    const double flippedNorm = flipped.weights.norm();
    const bool same = baseNorm > 0.0 && flippedNorm > 0.0
                          ? base.dot(flipped.weights) / (baseNorm * flippedNorm) >= 1.0 - kSameDirectionSlack
                          : baseNorm == flippedNorm;
    if (!same) ++flips.changesReward;
    if (regret > run.heldOut.meanRegret + kRegretChangeSlack) ++flips.raisesRegret;
    flips.heldOutRegret.push_back(regret);
    flips.maxHeldOutRegret = std::max(flips.maxHeldOutRegret, regret);
    total += regret;
  }
  flips.meanHeldOutRegret = flips.atoms > 0 ? total / static_cast<double>(flips.atoms) : std::nan("");
  return flips;
}

/// The seed of a learner's streams in one run of a teacher: the first number of the stream
/// Rng(cell seed).child("learner", {teacher's rank in the registry, trial}).
std::uint64_t learnerSeed(const CellContext& cell, std::string_view teacher, std::size_t trial) {
  return Rng(cell.config.base.seed).child("learner", {teacherRank(teacher), trial}).nextU64();
}

/// Learn from `run.teaching` and evaluate; `threads` for the regret evaluations.
void learnAndEvaluate(MethodRun& run, const CellContext& cell, const LearnerOptions& options, LpSolver& solver,
                      std::uint64_t seed, unsigned threads) {
  auto start = StopwatchClock::now();
  const Matrix rows = teachingRows(run.teaching, cell.candidates, cell.dimension);
  run.teachingRows = static_cast<std::size_t>(rows.rows());
  run.learned = learnFromTeaching(run.teaching, rows, cell, options, solver, seed, run.learnerRows);
  run.seconds.learn = secondsSince(start);

  start = StopwatchClock::now();
  // Its own solver: an LP solver keeps state between solves, and the cell's results must not depend on whether the
  // summary was computed. No ambiguity LPs here (hscot analyze blind-spots has them).
  const auto blindSpotSolver = makeDefaultLpSolver();
  run.blindSpots = findBlindSpots(rows, *blindSpotSolver, &cell.family.trueReward, /*ambiguity=*/false);
  run.coverage = measureCoverage(run.teaching, rows, cell.universe, solver);
  run.train = evaluateRegrets(cell.family, cell.solved, cell.split.training, run.learned.weights,
                              cell.config.evaluation, threads);
  run.heldOut = evaluateRegrets(cell.family, cell.solved, cell.split.heldOut, run.learned.weights,
                                cell.config.evaluation, threads);
  run.heldOutDistance = rewardDistances(cell.family, cell.split.heldOut, run.learned.weights);
  if (cell.config.singleFlips) run.singleFlips = singleFlipsOf(run, rows, cell, options, solver, seed, threads);
  run.seconds.evaluate = secondsSince(start);
}

/// One run of a teacher: teach, learn, evaluate.
MethodRun runTeacher(const TeacherEntry& teacher, const CellContext& cell, std::size_t trial, std::size_t atomCount,
                     const LearnerOptions& learner, LpSolver& solver, unsigned threads) {
  MethodRun run;
  const auto start = StopwatchClock::now();
  // An oracle baseline's view of the held-out environments: learn from a teaching set as every method does, and
  // evaluate on the held-out environments.
  const std::uint64_t seed = learnerSeed(cell, teacher.name, trial);
  const HeldOutRegretOracle heldOutRegret = [&](const TeachingSet& teaching, LpSolver& oracleSolver) {
    std::size_t seenRows = 0;
    const Matrix unit = teachingRows(teaching, cell.candidates, cell.dimension);
    const LearnerResult learned = learnFromTeaching(teaching, unit, cell, learner, oracleSolver, seed, seenRows);
    return evaluateRegrets(cell.family, cell.solved, cell.split.heldOut, learned.weights, cell.config.evaluation, threads)
        .meanRegret;
  };
  TeacherOutput taught = teacher.teach(TeacherInput{.candidates = cell.candidates,
                                                    .universe = cell.universe,
                                                    .solver = solver,
                                                    .seed = cell.config.base.seed,
                                                    .trial = trial,
                                                    .atomCount = atomCount,
                                                    .heldOutRegret = teacher.oracle ? &heldOutRegret : nullptr,
                                                    .options = cell.teaching});
  run.teaching = std::move(taught.teaching);
  run.teacherFacts = std::move(taught.facts);
  run.teacherLps = taught.lpsSolved;
  run.seconds.teach = secondsSince(start);
  learnAndEvaluate(run, cell, learner, solver, seed, threads);
  return run;
}

/// Every run of a teacher: one, or (repeated) uniform_trials trials in parallel, one solver and slot each.
std::vector<MethodRun> runsOf(const TeacherEntry& teacher, const CellContext& cell, std::size_t atomCount,
                              LpSolver& solver, unsigned threads) {
  LearnerOptions learner = cell.config.learner;
  // learner.uniform_epsilon: ε of the reference objectives for the uniform baseline only (the reference profile).
  if (teacher.name == "uniform" && learner.uniformEpsilon) learner.referenceEpsilon = *learner.uniformEpsilon;
  if (!teacher.repeated) return {runTeacher(teacher, cell, 0, atomCount, learner, solver, threads)};
  std::vector<MethodRun> runs(static_cast<std::size_t>(cell.teaching.uniformTrials));
  parallelFor(runs.size(), threads, [&](std::size_t t) {
    const auto trialSolver = makeDefaultLpSolver();
    runs[t] = runTeacher(teacher, cell, t, atomCount, learner, *trialSolver, 1);
  });
  return runs;
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::nan("");
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

/// The mean of the values that are defined (a distance is NaN for ŵ = 0); NaN when none is.
double meanOfDefined(const std::vector<double>& values) {
  std::vector<double> defined;
  for (const double v : values)
    if (!std::isnan(v)) defined.push_back(v);
  return mean(defined);
}

}  // namespace

namespace cell_run {

CellResult computeCell(const CellConfig& config) {
  config.base.feedback.validate();
  const auto cellStart = StopwatchClock::now();
  CellResult result;
  result.config = config;
  const unsigned threads = config.base.threads;

  auto start = StopwatchClock::now();
  result.family = makeConfiguredFamily(config.base);
  result.seconds.family = secondsSince(start);
  start = StopwatchClock::now();
  const std::vector<SolvedEnvironment> solved = solveFamily(result.family, threads);
  result.seconds.solve = secondsSince(start);

  result.split = configuredSplit(static_cast<int>(result.family.size()), config.base);
  start = StopwatchClock::now();
  result.candidates = generateCandidateAtoms(result.family, solved, result.split.training, config.base.feedback,
                                             config.base.seed, threads);
  result.seconds.candidates = secondsSince(start);

  const int d = static_cast<int>(result.family.trueReward.size());
  const auto solver = makeDefaultLpSolver();
  start = StopwatchClock::now();
  const KeySign keySign = config.mergeOppositeRows ? KeySign::MergeOpposite : KeySign::Signed;
  result.universe = buildConstraintUniverse(result.candidates, d, *solver, keySign);
  result.seconds.universe = secondsSince(start);

  TeacherOptions teaching = config.teaching;
  if (teaching.expectedMistakeRate) try {
      teaching.coverMultiplicity = coverMultiplicityFor(*teaching.expectedMistakeRate, result.universe.size());
    } catch (const std::invalid_argument& error) {
      throwInvalid("teaching.expected_mistake_rate: {} (|U| = {})", error.what(), result.universe.size());
    }
  const CellContext cell{config,          result.family, solved,  result.split, result.candidates, result.universe,
                         d,               learnerNamed(config.learnerName), keySign, teaching};
  // A teacher sized by another (uniform draws as many atoms as HSCOT chose) needs that one's runs: a listed size
  // reference runs first, whatever its place in the list (the LP solver's warm starts make the order part of the
  // result); each teacher runs once.
  std::map<std::string, std::vector<MethodRun>> done;
  const auto runsOfTeacher = [&](const std::string& name, auto& self) -> const std::vector<MethodRun>& {
    if (const auto it = done.find(name); it != done.end()) return it->second;
    const TeacherEntry& teacher = teacherNamed(name);
    std::size_t atomCount = 0;
    if (!teacher.sizedBy.empty()) {
      if (std::find(config.methods.begin(), config.methods.end(), teacher.sizedBy) == config.methods.end())
        throwInvalid("teaching.methods: \"{}\" draws as many atoms as \"{}\" chose: list \"{}\" too", name,
                     teacher.sizedBy, teacher.sizedBy);
      atomCount = self(std::string(teacher.sizedBy), self).front().teaching.size();
    }
    return done.emplace(name, runsOf(teacher, cell, atomCount, *solver, threads)).first->second;
  };
  for (const TeacherEntry& teacher : teacherRegistry()) {  // a listed size reference runs first (HSCOT)
    const std::string reference(teacher.sizedBy);
    if (!reference.empty() && std::find(config.methods.begin(), config.methods.end(), reference) != config.methods.end())
      (void)runsOfTeacher(reference, runsOfTeacher);
  }
  for (const std::string& method : config.methods) {
    MethodResult entry;
    entry.method = method;
    entry.repeated = teacherNamed(method).repeated;
    entry.runs = runsOfTeacher(method, runsOfTeacher);
    result.methods.push_back(std::move(entry));
  }
  result.seconds.total = secondsSince(cellStart);
  return result;
}

}  // namespace cell_run

CellResult runCell(const CellConfig& config) {
  requireAffordable(config);  // before anything is allocated; its error names the config and the key
  // An error raised while the cell runs names the config and the cell (errors of the config itself were raised, with
  // their key, where it was read).
  try {
    return cell_run::computeCell(config);
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: cell {} seed {}: {}", config.base.source.empty() ? "<config>" : config.base.source,
                 cellName(config), config.base.seed, error.what());
  }
}

MethodSummary summarize(const MethodResult& method) {
  MethodSummary s;
  s.runs = method.runs.size();
  std::vector<double> heldOut, heldOutWorst, train, exact, implied, envs, atoms, blind, cosine, epic, flipAtoms,
      flipMax;
  for (const MethodRun& run : method.runs) {
    heldOut.push_back(run.heldOut.meanRegret);
    heldOutWorst.push_back(run.heldOut.meanWorstTieRegret);
    train.push_back(run.train.meanRegret);
    exact.push_back(run.coverage.exactFraction);
    implied.push_back(run.coverage.impliedFraction);
    envs.push_back(static_cast<double>(environmentsUsed(run.teaching).size()));
    atoms.push_back(static_cast<double>(run.teaching.size()));
    blind.push_back(static_cast<double>(run.blindSpots.linealityDimension));
    s.degenerateRuns += run.learned.degenerate ? 1 : 0;
    cosine.push_back(run.heldOutDistance.cosine);
    epic.push_back(run.heldOutDistance.meanEpic);
    if (run.singleFlips.computed) {
      flipAtoms.push_back(static_cast<double>(run.singleFlips.raisesRegret));
      flipMax.push_back(run.singleFlips.maxHeldOutRegret);
    }
  }
  s.heldOutRegret = mean(heldOut);
  s.heldOutWorstTieRegret = mean(heldOutWorst);
  s.trainRegret = mean(train);
  s.exactCoverage = mean(exact);
  s.impliedCoverage = mean(implied);
  s.environmentsUsed = mean(envs);
  s.atoms = mean(atoms);
  s.blindDirections = mean(blind);
  s.cosineSimilarity = meanOfDefined(cosine);
  s.heldOutEpic = meanOfDefined(epic);
  s.flipDependentAtoms = mean(flipAtoms);
  s.flipMaxHeldOutRegret = mean(flipMax);
  return s;
}

}  // namespace hscot
