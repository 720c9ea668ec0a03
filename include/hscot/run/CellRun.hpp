#pragma once
// One experiment cell end to end (`hscot run CONFIG`): generate and solve the family, split it, generate the
// training environments' candidate atoms, build the constraint universe U, then for every configured teacher:
// teach (a teaching set D), learn ŵ from D's rows (learning/MaxMarginLearner.hpp, the same learner and settings for
// every method), and evaluate ŵ on the training and held-out environments (evaluation/Regret.hpp), with coverage of
// U measured one way for all (teaching/Coverage.hpp). Teachers and learners are looked up by name in their
// registries (teaching/TeacherRegistry.hpp, learning/LearnerRegistry.hpp).
//
// Streams (core/Rng.hpp, root = the cell's seed): layouts and feedback as in `hscot feedback` (FeedbackRun.hpp);
// each teacher's own (its header), e.g. uniform trial t: child("uniform", {t}). The trials of a repeated teacher run
// in parallel, one slot each, so the result does not depend on the thread count.
//
// The learner sees D's rows deduplicated by canonical key (duplicates change no constraint; the max-margin optimum
// does not depend on them). The authors' reference objectives additionally see D's non-redundant rows, as in their
// code (docs/reference-behaviour.md §9.1), since their mean-margin objective depends on which rows are present.

#include "hscot/config/CellConfig.hpp"
#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/constraints/Universe.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/evaluation/RewardDistance.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/run/TrainTestSplit.hpp"
#include "hscot/teaching/Coverage.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hscot {

/// Seconds per stage of one teacher run.
struct MethodSeconds {
  double teach = 0.0;
  double learn = 0.0;     ///< learner LPs
  double evaluate = 0.0;  ///< regrets + coverage
};

/// How many of D's atoms a single wrong answer makes the learned reward depend on (evaluation.single_flips): D is
/// relearned with each atom's answer flipped in turn (every row v of that atom replaced by −v, the opposite claim),
/// and the held-out regret of each flipped ŵ measured.
struct SingleFlips {
  bool computed = false;
  std::size_t atoms = 0;          ///< |D|
  std::size_t changesReward = 0;  ///< atoms whose flip changes ŵ's direction (cosine below 1 − 1e-9)
  std::size_t raisesRegret = 0;   ///< atoms whose flip raises the held-out regret (by more than 1e-9)
  std::vector<double> heldOutRegret;  ///< per atom of D, in D's order
  double meanHeldOutRegret = 0.0;
  double maxHeldOutRegret = 0.0;
};

/// One run of one teacher (a uniform trial is one run).
struct MethodRun {
  TeachingSet teaching;
  std::size_t teachingRows = 0;  ///< rows of D (all atoms' rows)
  std::size_t learnerRows = 0;   ///< the rows the learner saw (after deduplication, and redundancy removal for the
                                 ///< reference objectives)
  CoverageResult coverage;
  BlindSpots blindSpots;  ///< of D's rows, without the ambiguity LPs (constraints/BlindSpots.hpp)
  LearnerResult learned;
  RegretSummary train;
  RegretSummary heldOut;
  RewardDistances heldOutDistance;  ///< cosine to w* and EPIC on the held-out environments (evaluation/RewardDistance)
  SingleFlips singleFlips;          ///< computed when evaluation.single_flips is set
  nlohmann::ordered_json teacherFacts = nlohmann::ordered_json::object();  ///< the teacher's own result fields
  std::size_t teacherLps = 0;  ///< LPs the teacher itself solved
  MethodSeconds seconds;
};

struct MethodResult {
  std::string method;           ///< the teacher's name
  bool repeated = false;        ///< the teacher's trials (uniform): `runs` holds them in trial order
  std::vector<MethodRun> runs;  ///< one run, or R trials
};

struct CellSeconds {
  double family = 0.0, solve = 0.0, candidates = 0.0, universe = 0.0, total = 0.0;
};

struct CellResult {
  CellConfig config;
  EnvironmentFamily family;
  TrainTestSplit split;
  CandidateAtoms candidates;
  ConstraintUniverse universe{1};
  std::vector<MethodResult> methods;  ///< in the configured order
  CellSeconds seconds;
};

/// Runs the cell. Throws std::invalid_argument for an invalid config, and, before anything is allocated, for one whose
/// cost estimate exceeds config.base.limits (config/CostEstimate.hpp).
[[nodiscard]] CellResult runCell(const CellConfig& config);

/// Means over a method's runs (for uniform: over trials) of the headline numbers.
struct MethodSummary {
  double heldOutRegret = 0.0;
  double heldOutWorstTieRegret = 0.0;
  double trainRegret = 0.0;
  double exactCoverage = 0.0;
  double impliedCoverage = 0.0;
  double environmentsUsed = 0.0;
  double atoms = 0.0;
  double blindDirections = 0.0;  ///< dim of the taught cone's lineality space (constraints/BlindSpots.hpp)
  std::size_t degenerateRuns = 0;  ///< runs whose ŵ lies in that lineality space (LearnerResult::degenerate)
  double cosineSimilarity = 0.0;  ///< cos(ŵ, w*), over the runs where it is defined (ŵ ≠ 0)
  double heldOutEpic = 0.0;       ///< EPIC distance on the held-out environments, over the runs where defined
  double flipDependentAtoms = 0.0;  ///< mean SingleFlips::raisesRegret (NaN without evaluation.single_flips)
  double flipMaxHeldOutRegret = 0.0;  ///< mean SingleFlips::maxHeldOutRegret (NaN without it)
  std::size_t runs = 0;
};
[[nodiscard]] MethodSummary summarize(const MethodResult& method);

}  // namespace hscot
