#include "hscot/config/CostEstimate.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/mdp/ValueIteration.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hscot {
namespace cost_estimate {

// Notation: K members made (environment.count, else the family's), K_t = ⌊K·(1 − f)⌋ of them for training, K_h the
// rest; S states of a member (N ≤ S non-terminal), A actions, B successors per (s, a), d features, γ; T workers
// (threads; a sweep's cells run on one each); P rollouts per state, H the horizon, Q the budget; R the teachers'
// runs (uniform_trials for a repeated teacher, else 1); D a teaching set.
//
// Bytes are counted from the data structures (a heap block costs 16 bytes besides its data, a std::vector 24, an
// Eigen vector 16) and checked against measured peaks (tests/config/CostEstimateTest.cpp, tests/cli/hardening_test.sh
// class cost): the estimate is at most a few times the peak, never far below it.

constexpr double kBlock = 16.0;        ///< a heap block's own bytes
constexpr double kBaseBytes = 32.0 * 1024.0 * 1024.0;  ///< the process: code, libraries, the config, stdio
constexpr double kAtomBytes = 136.0 + kBlock + 24.0;   ///< sizeof(Atom), its rows' block, its slot in U's index
constexpr double kRowBytes = 16.0 + kBlock;            ///< a row's Eigen vector besides its 8d bytes
constexpr double kUniverseRowBytes = 150.0;            ///< a row in U: provenance, key, index (besides 24d)
constexpr double kElementRecordBytes = 300.0;          ///< an element of U in the result file (besides 40d)
constexpr double kEnvironmentRunBytes = 2600.0;        ///< one environment's regret record of one run, with its JSON
constexpr double kRunBytes = 2048.0;                   ///< one run's result besides its environments
constexpr double kAtomRecordBytes = 1500.0;            ///< an atom in the feedback file (besides its rows')
constexpr double kRowRecordBytes = 800.0;              ///< a row in the feedback file (besides 80d)
constexpr double kJsonNumberBytes = 24.0;              ///< a number in a JSON tree, with its share of the text
constexpr double kEvaluationSweeps = 200.0;            ///< a warm-started evaluation's sweeps, at most (assumed)

/// A factor's growth over its default: (value / usual)^power.
double growth(const CostFactor& factor) {
  return factor.usual > 0.0 ? std::pow(factor.value / factor.usual, factor.power) : 0.0;
}

/// The term, named by the factor furthest above its default (the first among equals).
CostTerm term(std::string what, double amount, const std::vector<CostFactor>& factors) {
  CostTerm out{std::move(what), amount, "environment.family", 0.0};
  double best = -1.0;
  for (const CostFactor& factor : factors) {
    if (growth(factor) > best) {
      best = growth(factor);
      out.key = std::string(factor.key);
      out.value = factor.value;
    }
  }
  return out;
}

std::vector<CostFactor> joined(std::vector<CostFactor> a, const std::vector<CostFactor>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// What the formulas use, from the config alone.
struct Sizes {
  double members = 0.0;       ///< K
  double made = 0.0;          ///< the members in memory before the cut to K: K for a kind that generates them one
                              ///< by one (it has `layouts`), all of them for files, two-mdp and a given family
  double training = 0.0;      ///< K_t
  double heldOut = 0.0;       ///< K_h
  double states = 0.0;        ///< S (and N ≤ S)
  double actions = 0.0;       ///< A
  double successors = 0.0;    ///< B
  double features = 0.0;      ///< d
  double sweeps = 0.0;        ///< I, value iteration's sweeps at most
  double workers = 1.0;       ///< T
  double givenMembers = 0.0;  ///< the members of a family given in memory (Python), which the result file records
  std::vector<CostFactor> family;        ///< the keys the family's size grows with
  std::vector<CostFactor> dimensionKey;  ///< the key d grows with (empty when d is not a key)
};

/// I: value iteration stops once ‖V_{k+1} − V_k‖∞ ≤ ε·ρ·(1 − γ)/γ (mdp/ValueIteration.hpp); the sweeps contract by γ
/// and the first is at most ρ·(1 − γ), so γ^{k+1} ≤ ε holds after k = ⌈ln ε / ln γ⌉ sweeps, capped by the solver's
/// own limit.
double sweepsFor(double gamma) {
  const double cap = ValueIterationOptions{}.maxIterations;
  if (gamma <= 0.0) return 2.0;
  return std::min(cap, std::ceil(std::log(tolerance::kValueIteration) / std::log(gamma)) + 1.0);
}

Sizes sizesOf(const FeedbackConfig& config) {
  Sizes z;
  FamilyShape shape = config.given ? familyShapeOf(*config.given) : config.environment.shape;
  const FamilyParameters& parameters = config.environment.parameters;
  const double all = shape.members;
  z.members = config.environments > 0 ? std::min<double>(config.environments, all) : all;
  z.made = !config.given && parameters.has("layouts") ? z.members : all;
  // K·(1 − f) rounded down after absorbing rounding noise, as run/TrainTestSplit.cpp splits; at least 1.
  z.training = std::max(1.0, std::floor(z.members * (1.0 - config.heldoutFraction) + 1e-9));
  z.heldOut = std::max(0.0, z.members - z.training);
  z.states = std::max(shape.states, 1);
  z.actions = std::max(shape.actions, 1);
  z.successors = std::max(shape.successors, 1);
  z.features = config.given ? static_cast<double>(config.given->trueReward.size())
                            : std::max(config.environment.dimension, 1);
  z.sweeps = sweepsFor(shape.gamma);
  z.workers = config.threads == 0 ? static_cast<double>(defaultThreadCount()) : config.threads;
  if (config.given) z.givenMembers = all;

  if (config.environments > 0)
    z.family.push_back({"environment.count", static_cast<double>(config.environments), 50.0});
  else if (config.given)
    z.family.push_back({"environment.family", all, 50.0});
  else if (parameters.has("layouts"))
    z.family.push_back({"environment.layouts", all, static_cast<double>(std::get<std::int64_t>(
                                                      parameters.spec("layouts").defaultValue))});
  else if (parameters.has("paths"))
    z.family.push_back({"environment.paths", all, 50.0});
  if (!config.given && parameters.has("size")) {
    const auto usual = static_cast<double>(std::get<std::int64_t>(parameters.spec("size").defaultValue));
    z.family.push_back({"environment.size", static_cast<double>(parameters.integer("size")), usual, 2.0});
  }
  if (!config.given && config.environment.features == FeatureKind::State) {
    // Tabular features: d is the states the members share (N² for an N×N grid), against the paper's d = 4.
    z.dimensionKey.push_back({"environment.features", z.features, 4.0, 3.0});
  } else if (!config.given && parameters.has("colors")) {
    const auto usual = static_cast<double>(std::get<std::int64_t>(parameters.spec("colors").defaultValue));
    z.dimensionKey.push_back({"environment.colors", static_cast<double>(parameters.integer("colors")), usual, 3.0});
  }
  return z;
}

/// An MDP: its S·A successor lists (a vector, a block and 16 bytes a successor each), Φ, start distribution, labels
/// and flags (8d + 40 a state), the names.
double mdpBytes(const Sizes& z) {
  return z.states * z.actions * (24.0 + kBlock + 16.0 * z.successors) + z.states * (8.0 * z.features + 40.0) +
         64.0 * (z.actions + z.features) + 1024.0;
}

/// A member's solution: V*, Q*, the optimal actions of each state (a vector of A entries), ψ of every (s, a) and s.
double solvedBytes(const Sizes& z) {
  return z.states * (48.0 + 12.0 * z.actions + 8.0 * z.features + 8.0 * z.actions * z.features);
}

/// The sparse LU of a member's policy system (n > 64 non-terminal states; below, a dense one of n² entries): a grid's
/// factors hold about n^1.5 entries of 16 bytes.
double luBytes(const Sizes& z) { return z.states > 64.0 ? 16.0 * std::pow(z.states, 1.5) : 8.0 * z.states * z.states; }

/// E: one regret evaluation of ŵ in a member: value iteration under ŵ from the w*-optimal policy's values (at most
/// kEvaluationSweeps sweeps of S·A·B), the greedy policy's exact evaluation and the worst tie's (two LU solves,
/// ~S^1.5 each), and the reward distance (S·d).
double evaluationSteps(const Sizes& z) {
  return 2.0 * z.states * z.actions * z.successors * std::min(z.sweeps, kEvaluationSweeps) +
         2.0 * std::pow(z.states, 1.5) + z.states * z.features;
}

/// The candidates of one requested modality over the training environments (each environment's share of Q: the
/// first Q mod K_t get ⌈Q/K_t⌉, the others ⌊Q/K_t⌋, feedback/CandidateGenerator.hpp).
struct ModalityTotal {
  Modality modality{};
  double atoms = 0.0;
  double rows = 0.0;
  double payloadBytes = 0.0;
  double scratchBytes = 0.0;  ///< one environment's
  double rowsPerAtom = 0.0;
  double steps = 0.0;
  std::vector<CostFactor> factors;
};

struct Candidates {
  std::vector<ModalityTotal> modalities;
  bool pools = false;  ///< a requested modality draws from the pools
  double atoms = 0.0;
  double rows = 0.0;
  double maxRowsPerAtom = 1.0;
};

Candidates candidatesOf(const FeedbackConfig& config, const Sizes& z) {
  const FeedbackSettings& fb = config.feedback;
  Candidates out;
  const double budget = fb.totalBudget;
  const double large = std::ceil(budget / z.training);
  const double small = std::floor(budget / z.training);
  const double largeCount = budget - small * z.training;  // Q mod K_t environments get ⌈Q/K_t⌉
  for (const Modality m : kAllModalities) {
    if (!fb.requested(m)) continue;
    const ModalityDescriptor& descriptor = modalityDescriptor(m);
    if (descriptor.cost == nullptr) throwInvalid("modality {} declares no cost", toString(m));
    if (descriptor.usesPool && descriptor.budgeted && budget > 0.0) out.pools = true;
    const double pool = descriptor.usesPool ? z.states * fb.trajsPerState : 0.0;
    ModalityTotal total;
    total.modality = m;
    const auto add = [&](double queries, double environments) {
      if (environments <= 0.0) return;
      const ModalityCost c = descriptor.cost(ModalityCostInput{.states = z.states, .actions = z.actions,
                                                               .features = z.features, .pool = pool,
                                                               .queries = descriptor.budgeted ? queries : 0.0,
                                                               .settings = fb});
      total.atoms += environments * c.atoms;
      total.rows += environments * c.atoms * c.rowsPerAtom;
      total.payloadBytes += environments * c.atoms * c.payloadBytes;
      total.steps += environments * c.steps;
      total.scratchBytes = std::max(total.scratchBytes, c.scratchBytes);
      total.rowsPerAtom = std::max(total.rowsPerAtom, c.rowsPerAtom);
      total.factors = c.factors;
    };
    if (descriptor.budgeted) {
      add(large, largeCount);
      add(small, z.training - largeCount);
      total.factors.push_back({"feedback.total_budget", budget, 10000.0});
    } else {
      add(0.0, z.training);
    }
    total.factors = joined(total.factors, z.family);
    out.atoms += total.atoms;
    out.rows += total.rows;
    out.maxRowsPerAtom = std::max(out.maxRowsPerAtom, total.rowsPerAtom);
    out.modalities.push_back(std::move(total));
  }
  return out;
}

/// |U|, at most the candidates' rows and (assumed) d² + 16d: the cone of the rows has that many facets at most in
/// every cell measured (docs/performance.md "Cost curves": at most 0.73·d², E-stops at d = 32).
double elementsOf(const Candidates& c, const Sizes& z) {
  return std::min(c.rows, z.features * z.features + 16.0 * z.features);
}

/// Steps to decide one row of U (Universe.hpp: deduplication, then redundancy removal by LPs): 200 + 20·d³. Measured
/// (docs/performance.md "Cost curves"): from 0.3·d³ a row (10⁶ comparisons at d = 16, mostly repeats) to 15·d³
/// (demonstrations at d = 64) and 55·d³ (E-stops at d = 32, |U| = 746).
double universeRowSteps(const Sizes& z) { return 200.0 + 20.0 * z.features * z.features * z.features; }

/// The key that bounds the pool's rollouts: feedback.segment_length when segments shorten them, else max_horizon.
std::string_view horizonKey(const FeedbackSettings& fb) {
  return fb.rolloutHorizon() < fb.maxHorizon ? "feedback.segment_length" : "feedback.max_horizon";
}

/// The terms of the feedback stage: the family and its solutions, the pools, the candidates, U.
void addFeedbackTerms(CostEstimate& estimate, const FeedbackConfig& config, const Sizes& z, const Candidates& c) {
  const FeedbackSettings& fb = config.feedback;
  const double d = z.features;
  const double trajs = fb.trajsPerState;
  const double horizon = fb.rolloutHorizon();  // segments shorten the pool's rollouts
  const std::vector<CostFactor> poolFactors =
      joined({{"feedback.trajs_per_state", trajs, 500.0}, {horizonKey(fb), horizon, 150.0}}, z.family);

  // Memory. The family: the members made (MDP + layout, 8 bytes a cell) and the K used solved; a family given in
  // memory is there already, and its record (every member as MDP JSON, ~64 bytes a successor) goes into the result
  // file. Solving holds one LU per worker.
  const double members = z.made * (mdpBytes(z) + 8.0 * z.states) + z.members * solvedBytes(z) +
                         z.givenMembers * (mdpBytes(z) + z.states * z.actions * z.successors * 64.0) +
                         std::min(z.workers, z.members) * luBytes(z);
  estimate.memory.push_back(term("the family and its solutions", kBaseBytes + members, z.family));
  // The pools: one per worker at once, N·P rollouts of 8d + 21 bytes (Φ row, return, seed, length, end flag), plus
  // the MDP copy every training environment's pool keeps once released.
  const double workers = std::min(z.workers, z.training);
  if (c.pools)
    estimate.memory.push_back(term("the trajectory pools",
                                   workers * (z.states * trajs * (8.0 * d + 21.0) + 16.0 * z.states) +
                                       z.training * mdpBytes(z),
                                   poolFactors));
  // The candidates: an atom (kAtomBytes), its payload, its rows (8d + 32 each); U: every row again, unit length, with
  // its key and provenance (24d + 150); each worker's generator scratch (draws, shuffles, walks).
  for (const ModalityTotal& m : c.modalities)
    estimate.memory.push_back(term(fmt::format("the {} candidates", toString(m.modality)),
                                   m.atoms * kAtomBytes + m.payloadBytes + m.rows * (8.0 * d + kRowBytes) +
                                       workers * m.scratchBytes,
                                   m.factors));
  std::vector<CostFactor> universeFactors;
  for (const ModalityTotal& m : c.modalities) universeFactors = joined(universeFactors, m.factors);
  estimate.memory.push_back(
      term("the constraint universe", c.rows * (24.0 * d + kUniverseRowBytes), joined(universeFactors, z.dimensionKey)));

  // Work. The family: building each member made (8 steps a successor); for the K used, value iteration (I sweeps
  // of S·A·B) and ψ (an LU solve, S^1.5, and S·A·d for the action rows).
  const double solve = z.states * z.actions * z.successors * z.sweeps + 4.0 * z.states * z.actions * d +
                       std::pow(z.states, 1.5);
  estimate.work.push_back(term("making and solving the family",
                               z.made * 8.0 * z.states * z.actions * z.successors + z.members * solve, z.family));
  // The pools: K_t·N·P rollouts of at most H moves, each move a draw and d sums ((1 + d/8) steps).
  if (c.pools)
    estimate.work.push_back(
        term("the trajectory pools", z.training * z.states * trajs * horizon * (1.0 + d / 8.0), poolFactors));
  for (const ModalityTotal& m : c.modalities)
    estimate.work.push_back(term(fmt::format("the {} candidates", toString(m.modality)), m.steps, m.factors));
  // U: every row deduplicated and decided, by the extreme rays or an LP in d unknowns over the elements found so far.
  estimate.work.push_back(term("the constraint universe", c.rows * universeRowSteps(z),
                               joined(universeFactors, z.dimensionKey)));
}

/// A teaching set's atoms and rows: at most the candidates, and at most |U|·k atoms (each covers a new element of U
/// k times over at least).
struct Teaching {
  double atoms = 0.0;
  double rows = 0.0;
};

Teaching teachingOf(const Candidates& c, const Sizes& z, double k) {
  Teaching t;
  t.atoms = std::min(c.atoms, elementsOf(c, z) * k);
  t.rows = t.atoms * c.maxRowsPerAtom;
  return t;
}

/// k from expected_mistake_rate for at most `elements` elements of U (the largest k when none is enough: the run then
/// fails once it knows |U|, or takes a smaller k for a smaller U).
double multiplicityFor(double mistakeRate, double elements) {
  try {
    return coverMultiplicityFor(mistakeRate, static_cast<std::size_t>(elements));
  } catch (const std::invalid_argument&) {
    return kMaxCoverMultiplicity;
  }
}

bool declares(std::span<const OptionSpec<TeacherOptions>> options, std::string_view name) {
  return std::any_of(options.begin(), options.end(), [&](const auto& o) { return o.name == name; });
}

bool declaresLearnerOption(std::span<const OptionSpec<LearnerOptions>> options, std::string_view name) {
  return std::any_of(options.begin(), options.end(), [&](const auto& o) { return o.name == name; });
}

}  // namespace cost_estimate

using namespace cost_estimate;

double CostEstimate::memoryBytes() const {
  double total = 0.0;
  for (const CostTerm& t : memory) total += t.amount;
  return total;
}

double CostEstimate::workSteps() const {
  double total = 0.0;
  for (const CostTerm& t : work) total += t.amount;
  return total;
}

const CostTerm& CostEstimate::largestMemory() const {
  return *std::max_element(memory.begin(), memory.end(),
                           [](const CostTerm& a, const CostTerm& b) { return a.amount < b.amount; });
}

const CostTerm& CostEstimate::largestWork() const {
  return *std::max_element(work.begin(), work.end(),
                           [](const CostTerm& a, const CostTerm& b) { return a.amount < b.amount; });
}

CostEstimate estimateFeedbackCost(const FeedbackConfig& config, bool atomsFile) {
  const Sizes z = sizesOf(config);
  const Candidates c = candidatesOf(config, z);
  CostEstimate estimate;
  addFeedbackTerms(estimate, config, z, c);
  if (atomsFile) {
    // The file's JSON tree and text: every atom (kAtomRecordBytes), its rows (800 + 80d), the pool trajectories the
    // atoms refer to (at most 2 an atom, ≤ 2H + 1 numbers each).
    std::vector<CostFactor> factors;
    for (const ModalityTotal& m : c.modalities) factors = joined(factors, m.factors);
    const double trajectories = std::min(2.0 * c.atoms, z.training * z.states * config.feedback.trajsPerState);
    estimate.memory.push_back(term("the atoms' file",
                                   c.atoms * kAtomRecordBytes + c.rows * (kRowRecordBytes + 80.0 * z.features) +
                                       trajectories * (2.0 * config.feedback.rolloutHorizon() + 1.0) * kJsonNumberBytes,
                                   factors));
  }
  return estimate;
}

CostEstimate estimateCellCost(const CellConfig& config) {
  const FeedbackConfig& base = config.base;
  const Sizes z = sizesOf(base);
  const Candidates c = candidatesOf(base, z);
  CostEstimate estimate;
  addFeedbackTerms(estimate, base, z, c);
  const double d = z.features;

  // The runs: R = Σ over the methods (uniform_trials for a repeated teacher, else 1).
  double runs = 0.0;
  bool repeated = false;
  double k = 1.0;
  const TeacherOptions& teaching = config.teaching;
  for (const std::string& method : config.methods) {
    const TeacherEntry& teacher = teacherNamed(method);
    runs += teacher.repeated ? teaching.uniformTrials : 1.0;
    repeated = repeated || teacher.repeated;
    if (declares(teacher.options, "cover_multiplicity"))
      k = std::max(k, teaching.expectedMistakeRate ? multiplicityFor(*teaching.expectedMistakeRate, elementsOf(c, z))
                                                   : static_cast<double>(teaching.coverMultiplicity));
  }
  const Teaching taught = teachingOf(c, z, k);
  std::vector<CostFactor> runFactors = z.family;
  if (repeated)
    runFactors.insert(runFactors.begin(), {"teaching.uniform_trials", static_cast<double>(teaching.uniformTrials), 10.0});

  // Memory. Every run's result: its teaching set, and per environment (K of them: training and held out) its regret
  // record with the policies (8S) and its part of the result file's JSON (kEnvironmentRunBytes).
  estimate.memory.push_back(term("the runs' results",
                                 runs * (kRunBytes + 16.0 * taught.atoms +
                                         z.members * (8.0 * z.states + kEnvironmentRunBytes)),
                                 runFactors));
  // The learners' LPs, one per worker at once (a repeated teacher's trials run in parallel): D's rows in d + 1
  // columns, with the solver's copies and factors (~20 of them), and 8 MiB of the solver's and the thread's own.
  estimate.memory.push_back(term("the learners' LPs", std::min(z.workers, std::max(runs, 1.0)) *
                                                          (8.0 * 1024.0 * 1024.0 + 160.0 * taught.rows * (d + 1.0)),
                                 joined(runFactors, z.dimensionKey)));
  // The result file: U's elements (300 + 40d each), the layouts (a number a cell), the trajectories of the atoms
  // taught (each once: ≤ 2 an atom, ≤ 2H + 1 numbers each).
  std::vector<CostFactor> candidateFactors;
  for (const ModalityTotal& m : c.modalities) candidateFactors = joined(candidateFactors, m.factors);
  const double recorded = std::min(c.atoms, runs * taught.atoms) * 2.0;
  estimate.memory.push_back(
      term("the result file",
           elementsOf(c, z) * (kElementRecordBytes + 40.0 * d) + z.members * z.states * kJsonNumberBytes +
               recorded * (2.0 * base.feedback.rolloutHorizon() + 1.0) * kJsonNumberBytes,
           joined(joined({{horizonKey(base.feedback), static_cast<double>(base.feedback.rolloutHorizon()), 150.0}},
                         candidateFactors),
                  runFactors)));

  // Work. Learning from D: an LP learner solves LPs of |D|'s rows in d + 1 unknowns, about 30·d³ steps a row (the
  // optimal face's centre takes ~2d more LPs); a sampler (a learner with chains) evaluates the likelihood of D's rows
  // chains·(samples + burn_in) times, (d + 10)·2 steps a row.
  const LearnerEntry& learner = learnerNamed(config.learnerName);
  const LearnerOptions& lo = config.learner;
  const bool sampler = declaresLearnerOption(learner.options, "chains");
  const double draws = static_cast<double>(lo.bayesChains) * (static_cast<double>(lo.bayesSamples) + lo.bayesBurnIn);
  const double learn = sampler ? draws * taught.rows * (d + 10.0) * 2.0 : taught.rows * (30.0 * d * d * d + 100.0);
  std::vector<CostFactor> learnFactors = runFactors;
  if (sampler)
    learnFactors = joined({{"learner.burn_in", static_cast<double>(lo.bayesBurnIn), 1000.0},
                           {"learner.samples", static_cast<double>(lo.bayesSamples), 1000.0},
                           {"learner.chains", static_cast<double>(lo.bayesChains), 4.0}},
                          learnFactors);
  learnFactors = joined(learnFactors, z.dimensionKey);
  estimate.work.push_back(term("learning", runs * learn, learnFactors));

  // Teaching: a repeated teacher draws its atoms (10 steps an atom); any other covers U with the candidates' atoms
  // (k·20 + 200 steps a row); one with universeLps solves as many LPs as building U again (implication checks,
  // per-environment universes); an oracle also learns and evaluates one teaching set per training environment
  // (K_t·(learn + K_h·E)).
  double teach = 0.0;
  for (const std::string& method : config.methods) {
    const TeacherEntry& teacher = teacherNamed(method);
    if (teacher.repeated) {
      teach += teaching.uniformTrials * 10.0 * taught.atoms;
      continue;
    }
    teach += c.rows * (20.0 * k + 200.0 + (teacher.universeLps ? universeRowSteps(z) : 0.0));
    if (teacher.oracle) teach += z.training * (learn + z.heldOut * evaluationSteps(z));
  }
  estimate.work.push_back(term("teaching", teach, joined(joined(runFactors, candidateFactors), z.dimensionKey)));

  // Evaluation: every run's ŵ in all K members (E each); with single_flips, every atom of D relearned and evaluated
  // in the K_h held-out members.
  estimate.work.push_back(term("evaluation", runs * z.members * evaluationSteps(z), runFactors));
  if (config.singleFlips) {
    std::vector<CostFactor> flipFactors = joined({{"evaluation.single_flips", 1.0, 0.01}}, runFactors);
    estimate.work.push_back(term("the single flips", runs * taught.atoms * (learn + z.heldOut * evaluationSteps(z)),
                                 flipFactors));
  }
  return estimate;
}

std::string formatBytes(double bytes) {
  constexpr double kKiB = 1024.0;
  if (bytes < kKiB * kKiB) return fmt::format("{:.3g} KiB", bytes / kKiB);
  if (bytes < kKiB * kKiB * kKiB) return fmt::format("{:.3g} MiB", bytes / (kKiB * kKiB));
  return fmt::format("{:.3g} GiB", bytes / (kKiB * kKiB * kKiB));
}

void requireWithinLimits(const CostEstimate& estimate, const CostLimits& limits, std::string_view source) {
  if (estimate.memoryBytes() > limits.memoryBytes) {
    const CostTerm& lead = estimate.largestMemory();
    throwInvalid("{}: {}: {:.6g}: about {} of memory, {} of it for {}, more than the {} a run may use (raise it with "
                 "{})",
                 source, lead.key, lead.value, formatBytes(estimate.memoryBytes()), formatBytes(lead.amount),
                 lead.what, formatBytes(limits.memoryBytes), limits.memoryOption);
  }
  if (estimate.workSteps() > limits.workSteps) {
    const CostTerm& lead = estimate.largestWork();
    throwInvalid("{}: {}: {:.6g}: about {:.3g} steps of work, {:.3g} of them for {}, more than the {:.3g} a run may do "
                 "(raise it with {})",
                 source, lead.key, lead.value, estimate.workSteps(), lead.amount, lead.what, limits.workSteps,
                 limits.workOption);
  }
}

void requireAffordable(const CellConfig& config) {
  requireWithinLimits(estimateCellCost(config), config.base.limits, config.base.source);
}

void requireAffordable(const FeedbackConfig& config, bool atomsFile) {
  requireWithinLimits(estimateFeedbackCost(config, atomsFile), config.limits, config.source);
}

}  // namespace hscot
