#include "hscot/results/CellResultJson.hpp"

#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilySpec.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/results/ResultJson.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace hscot {

using Json = nlohmann::ordered_json;

TrajectoryRecord parseTrajectoryRecord(std::string_view name, std::string_view where) {
  for (const TrajectoryRecord record : {TrajectoryRecord::Once, TrajectoryRecord::Seeds})
    if (name == toString(record)) return record;
  throw std::invalid_argument(fmt::format("{}: trajectories must be 'once' or 'seeds', not '{}'", where, name));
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

/// The taught cone's blind spots, summarised (docs/analysis.md "Blind spots"; `hscot analyze blind-spots` has more).
Json blindSpotSummaryJson(const BlindSpots& spots) {
  Json out;
  out["blind_directions"] = spots.linealityDimension;
  out["cone_dimension"] = spots.coneDimension;
  out["pinned"] = spots.pinned;
  out["true_reward_consistent"] = spots.truthFeasible;
  out["constant_shift_invisible"] = spots.constantShiftInvisible;
  out["complete"] = spots.complete;
  return out;
}

Json learnerResultJson(const LearnerResult& learned, std::size_t rows) {
  Json learner;
  learner["status"] = std::string(toString(learned.status));
  learner["weights"] = vectorJson(learned.weights);
  learner["margin"] = learned.margin;
  learner["objective_value"] = learned.primaryObjective;
  learner["fell_back"] = learned.primaryFellBack;
  learner["rows"] = rows;
  learner["violated_rows"] = learned.violatedRows;
  learner["degenerate"] = learned.degenerate;
  learner["centred"] = learned.centred;
  learner["face_dimension"] = learned.faceDimension;
  if (const auto& posterior = learned.posterior) {
    Json p;
    p["mean"] = vectorJson(posterior->mean);
    p["map"] = vectorJson(posterior->map);
    p["mean_resultant_length"] = posterior->meanResultantLength;
    p["credible_angle_degrees"] = posterior->credibleAngleDegrees;
    p["acceptance_rate"] = posterior->acceptanceRate;
    p["samples"] = posterior->samples;
    p["seed"] = posterior->seed;
    learner["posterior"] = std::move(p);
  }
  if (const auto& robust = learned.robust) {
    Json r;
    r["mistake_rate"] = robust->mistakeRate;
    r["iterations"] = robust->iterations;
    r["converged"] = robust->converged;
    r["atoms"] = robust->atoms;
    r["mistake_posterior"] = robust->mistakePosterior;
    r["distrusted"] = robust->distrusted;
    learner["robust"] = std::move(r);
  }
  return learner;
}

namespace {

/// The trajectories the atoms of a cell refer to, each stored once, numbered in order of first reference (methods in
/// the result's order, atoms in D's order, a payload's pool indices ascending).
class TrajectoryTable {
 public:
  TrajectoryTable(const CellResult& cell, TrajectoryRecord record) : cell_(cell), record_(record) {}

  /// The id of trajectory `poolIndex` of training position `environment`, stored on first use.
  int idOf(int environment, int poolIndex) {
    const auto [it, inserted] = ids_.try_emplace({environment, poolIndex}, static_cast<int>(entries_.size()));
    if (inserted) {
      const EnvironmentCandidates& env = cell_.candidates.environments[static_cast<std::size_t>(environment)];
      Json entry;
      entry["environment"] = env.familyIndex;
      entry["pool_index"] = poolIndex;
      entry["seed"] = env.pool.rolloutSeed(poolIndex);
      if (record_ == TrajectoryRecord::Once) {
        const Trajectory t = env.pool.trajectory(poolIndex);
        const Json path = trajectoryJson(t.states(), t.actions());
        for (const auto& [key, value] : path.items()) entry[key] = value;
      }
      entries_.push_back(std::move(entry));
    }
    return it->second;
  }

  [[nodiscard]] Json take() { return std::move(entries_); }

 private:
  const CellResult& cell_;
  TrajectoryRecord record_;
  std::map<std::pair<int, int>, int> ids_;
  Json entries_ = Json::array();
};

/// Family indices of training positions.
std::vector<int> toFamilyIndices(const std::vector<int>& training, const TrainTestSplit& split) {
  std::vector<int> out;
  out.reserve(training.size());
  for (const int k : training) out.push_back(split.training[static_cast<std::size_t>(k)]);
  return out;
}

Json runJson(const MethodRun& run, const CellResult& cell, TrajectoryTable& trajectories) {
  Json out;
  const std::vector<int> used = environmentsUsed(run.teaching);
  out["num_atoms"] = run.teaching.size();
  out["num_rows"] = run.teachingRows;
  out["num_environments"] = used.size();
  out["environments_used"] = toFamilyIndices(used, cell.split);
  out["selected_environments"] = toFamilyIndices(run.teaching.selectedEnvironments, cell.split);
  out["complete"] = run.teaching.complete;
  out["uncovered_elements"] = run.teaching.uncoveredElements;
  for (const auto& [key, value] : run.teacherFacts.items()) out[key] = value;  // the teacher's own fields

  Json coverage;
  coverage["exact"] = run.coverage.exactFraction;
  coverage["implied"] = run.coverage.impliedFraction;
  coverage["exact_elements"] = run.coverage.exact;
  coverage["implied_elements"] = run.coverage.implied;
  coverage["implication_lp_failures"] = run.coverage.impliedUnknown;
  out["coverage"] = coverage;

  Json learner = learnerResultJson(run.learned, run.learnerRows);
  out["learner"] = learner;
  out["blind_spots"] = blindSpotSummaryJson(run.blindSpots);
  out["train"] = regretJson(run.train);
  out["heldout"] = regretJson(run.heldOut);
  Json distance;
  distance["cosine_similarity"] = run.heldOutDistance.cosine;
  distance["heldout_epic"] = run.heldOutDistance.epic;
  distance["mean_heldout_epic"] = run.heldOutDistance.meanEpic;
  out["reward_distance"] = std::move(distance);
  if (run.singleFlips.computed) {
    Json flips;
    flips["atoms"] = run.singleFlips.atoms;
    flips["changes_reward"] = run.singleFlips.changesReward;
    flips["raises_regret"] = run.singleFlips.raisesRegret;
    flips["heldout_regret"] = run.singleFlips.heldOutRegret;
    flips["mean_heldout_regret"] = run.singleFlips.meanHeldOutRegret;
    flips["max_heldout_regret"] = run.singleFlips.maxHeldOutRegret;
    out["single_flips"] = std::move(flips);
  }

  Json atoms = Json::array();
  for (const ChosenAtom& chosen : run.teaching.atoms) {
    const Atom& atom = atomOf(cell.candidates, chosen);
    const EnvironmentCandidates& env = cell.candidates.environments[static_cast<std::size_t>(chosen.environment)];
    Json a;
    a["environment"] = env.familyIndex;
    a["modality"] = std::string(toString(atom.modality()));
    a["atom"] = chosen.atom;
    std::set<int> referenced;
    a["payload"] = payloadJson(atom.payload, referenced);
    if (!referenced.empty()) {
      Json ids = Json::array();
      for (const int index : referenced) ids.push_back(trajectories.idOf(chosen.environment, index));
      a["trajectory_ids"] = std::move(ids);
    }
    Json rows = Json::array();
    for (const Vector& row : atom.rows) rows.push_back(vectorJson(row));
    a["rows"] = rows;
    a["universe_elements"] =
        cell.universe.atomElements[static_cast<std::size_t>(chosen.environment)][static_cast<std::size_t>(chosen.atom)];
    a["teacher"] = toString(atom.teacher);
    a["answer"] = std::string(toString(atom.answer));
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
  out["mean_blind_directions"] = s.blindDirections;
  out["degenerate_runs"] = s.degenerateRuns;
  out["mean_cosine_similarity"] = s.cosineSimilarity;
  out["mean_heldout_epic"] = s.heldOutEpic;
  if (!std::isnan(s.flipDependentAtoms)) {
    out["mean_flip_dependent_atoms"] = s.flipDependentAtoms;
    out["mean_flip_max_heldout_regret"] = s.flipMaxHeldOutRegret;
  }
  return out;
}

}  // namespace

Json cellConfigJson(const CellConfig& config, const CellOptionLists& options) {
  Json echo;
  echo["family"] = familyName(config.base);
  echo["environment"] = familyRecordJson(config.base);
  echo["settings"] = feedbackSettingsJson(config.base);
  const Json tables = cellTablesJson(config, options);  // teaching, learner, evaluation
  for (const auto& [table, value] : tables.items()) echo[table] = value;
  return echo;
}

std::string cellConfigHash(const CellConfig& config, const CellOptionLists& options) {
  // FNV-1a (64 bit) of the version, the layout of the result file, the cell, the seed and the config echo: any change
  // of a setting, of hscot or of the file's layout changes it, so a resumed folder never mixes layouts. Layout 2:
  // trajectories stored once per cell (the "trajectories" list).
  constexpr int kResultLayout = 2;
  return contentDigest(fmt::format("{}\nlayout {}\n{}\n{}\n{}", HSCOT_VERSION, kResultLayout, cellName(config),
                                   config.base.seed, cellConfigJson(config, options).dump()));
}

Json toJson(const CellResult& result, const CellResultJsonOptions& options) {
  const CellConfig& config = result.config;
  Json out;
  out["job"] = "run";
  out["version"] = HSCOT_VERSION;
  out["cell"] = cellName(config);
  out["seed"] = config.base.seed;

  out["config"] = cellConfigJson(config);
  out["config_hash"] = cellConfigHash(config);
  // A family read from files: its members as built, so that the result is read wherever the files are not
  // (results/ResultConfig.hpp). Outside the hash: they follow from the files' digests, which it covers; their own
  // digest tells an edited member.
  if (Json& record = out["config"]["environment"]; record.at("kind") == "files") {
    record["members"] = familyMembersJson(result.family);
    record["members_digest"] = contentDigest(nlohmann::json(record["members"]).dump());  // keys sorted, as read
  }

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
  const std::vector<Modality>& requested = result.config.base.feedback.modalities;
  for (const Modality m : kAllModalities)
    if (modalityListed(m, requested)) counts[std::string(toString(m))] = countsJson(result.universe.perModality[m]);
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
    if (!modalityListed(m, requested)) continue;
    Json c;
    c["atoms"] = result.candidates.atoms[m];
    c["rows"] = result.candidates.rows[m];
    c["inconsistent_atoms"] = result.candidates.inconsistentAtoms[m];
    candidates[std::string(toString(m))] = c;
  }
  out["candidates"] = candidates;

  TrajectoryTable trajectories(result, options.trajectories);
  Json methodResults;
  for (const MethodResult& method : result.methods) {
    Json m;
    m["summary"] = summaryJson(summarize(method));
    if (method.repeated) {
      Json trials = Json::array();
      for (const MethodRun& run : method.runs) trials.push_back(runJson(run, result, trajectories));
      m["trials"] = std::move(trials);
    } else {
      m["result"] = runJson(method.runs.front(), result, trajectories);
    }
    methodResults[method.method] = std::move(m);
  }
  out["trajectory_record"] = std::string(toString(options.trajectories));
  out["trajectories"] = trajectories.take();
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
    methods[method.method] = std::move(runs);
  }
  out["methods"] = std::move(methods);
  return out;
}

}  // namespace hscot
