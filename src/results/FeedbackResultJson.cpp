#include "hscot/results/FeedbackResultJson.hpp"

#include "hscot/results/ResultJson.hpp"

#include <set>

namespace hscot {

using Json = nlohmann::ordered_json;

Json toJson(const FeedbackRunResult& result) {
  const FeedbackConfig& config = result.config;
  const ConstraintUniverse& universe = result.universe;
  Json out;
  out["job"] = "feedback";
  out["seed"] = config.seed;
  out["family"] = familyName(config);
  out["environment"] = familyRecordJson(config);
  out["true_reward"] = vectorJson(result.family.trueReward);

  out["settings"] = feedbackSettingsJson(config);
  out["training_environments"] = result.split.training;
  out["heldout_environments"] = result.split.heldOut;

  Json environments = Json::array();
  for (std::size_t k = 0; k < result.candidates.environments.size(); ++k) {
    const EnvironmentCandidates& env = result.candidates.environments[k];
    Json e;
    e["environment"] = env.environment;
    e["family_index"] = env.familyIndex;
    e["universe_elements"] = universe.environmentElements[k];
    std::set<int> referenced;
    Json atoms = Json::array();
    for (std::size_t i = 0; i < env.atoms.size(); ++i) {
      const Atom& atom = env.atoms[i];
      Json a;
      a["modality"] = std::string(toString(atom.modality()));
      a["beta"] = betaJson(atom.beta());
      a["teacher"] = toString(atom.teacher);
      a["answer"] = std::string(toString(atom.answer));
      a["consistent_with_truth"] = atom.consistentWithTruth;
      a["payload"] = payloadJson(atom.payload, referenced);
      Json rows = Json::array();
      for (const Vector& row : atom.rows) rows.push_back(vectorJson(row));
      a["rows"] = rows;
      a["universe_elements"] = universe.atomElements[k][i];
      atoms.push_back(std::move(a));
    }
    e["atoms"] = std::move(atoms);
    Json trajectories = Json::array();
    for (const int index : referenced) {
      Json t = trajectoryJson(env.pool.states(index), env.pool.actions(index));
      t["pool_index"] = index;
      trajectories.push_back(std::move(t));
    }
    e["pool_trajectories"] = std::move(trajectories);
    environments.push_back(std::move(e));
  }
  out["environments"] = std::move(environments);

  Json rows = Json::array();
  for (std::size_t r = 0; r < universe.rows.size(); ++r) {
    const RowProvenance& p = universe.rows.provenance()[r];
    Json row;
    row["v"] = vectorJson(universe.rows.row(r));
    row["environment"] = p.environment;
    row["modality"] = std::string(toString(p.modality));
    row["atom"] = p.atom;
    row["atom_row"] = p.atomRow;
    row["element"] = universe.elementOfRow[r];
    rows.push_back(std::move(row));
  }
  out["rows"] = std::move(rows);

  Json u;
  Json elements = Json::array();
  for (const std::size_t r : universe.elements) {
    Json element;
    element["row"] = r;
    element["v"] = vectorJson(universe.rows.row(r));
    elements.push_back(std::move(element));
  }
  u["elements"] = std::move(elements);
  u["kept_because_lp_failed"] = universe.keptBecauseLpFailed;
  Json counts;
  for (const Modality m : kAllModalities)
    if (modalityListed(m, config.feedback.modalities))
      counts[std::string(toString(m))] = countsJson(universe.perModality[m]);
  counts["all"] = countsJson(universe.total);
  u["counts"] = std::move(counts);
  out["universe"] = std::move(u);
  return out;
}

}  // namespace hscot
