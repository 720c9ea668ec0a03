#pragma once
// The modality descriptor table: what the pipeline needs to know about each modality, in one place, so that the
// candidate generator, the result files and the analyses treat every modality alike (feedback/Modality.hpp says how
// to add one).
//
//   usesPool        its atoms are drawn from the environment's trajectory pool (feedback/TrajectoryPool.hpp), which
//                   is then built when the modality has a positive budget share there; with feedback.segment_length
//                   the pool's rollouts, hence its atoms' trajectories, are segments of at most L steps
//   budgeted        it gets a share of FeedbackSettings::totalBudget as its queries (demonstrations are not
//                   budgeted: FeedbackSettings::demoCandidates says how many)
//   generate        its candidate atoms in one environment (the modality's header defines them exactly)
//   payloadToJson   its payload as result files record it (docs/feedback-json.md); adds the pool indices it refers
//                   to (their trajectories are written beside the atoms)
//   options         its own integer settings ([feedback.<modality>] keys), e.g. a ranking's size
//   payloadFromJson reads that JSON back, checked against the environment's MDP (indices in range, trajectories
//                   possible); pool trajectories it refers to come from PayloadSource::poolTrajectory. Throws
//                   std::invalid_argument naming `where` and the key
//   cost            bounds on what `generate` makes and does in one environment, known before it runs: the run's
//                   cost estimate adds them up (config/CostEstimate.hpp)

#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/Modality.hpp"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <set>
#include <span>
#include <string_view>
#include <vector>

namespace hscot {

class Mdp;
class TrajectoryPool;
struct SolvedEnvironment;

/// What a generator may use in one training environment.
struct ModalityInput {
  const Mdp& mdp;
  const SolvedEnvironment& solved;
  const TrajectoryPool& pool;  ///< empty unless the modality usesPool
  const Vector& trueReward;    ///< w*
  int environment = 0;         ///< the atoms' Atom::environment
  int queries = 0;             ///< the budget share (0 for a modality that is not budgeted)
  const FeedbackSettings& settings;
};

/// What a payload reader checks against: the environment, and the pool trajectories its file carries.
struct PayloadSource {
  const Mdp& mdp;
  /// The pool trajectory with this index, or nullptr when the file does not carry it (empty: the file carries none).
  std::function<const Trajectory*(int index)> poolTrajectory;
  std::string_view where;  ///< names the payload in error messages, e.g. "atoms[3].payload"
};

/// An integer setting a modality declares: read from the config's [feedback.<modality>] table, echoed there in the
/// result files where the modality is listed, FeedbackSettings::modalityOption(m, name) to a generator.
struct ModalityOption {
  std::string_view name;
  int defaultValue = 0;
  int minimum = 0;
  int maximum = 0;
  std::string_view doc;  ///< one line
};

/// What the cost estimate knows of one training environment before anything is drawn (config/CostEstimate.hpp).
struct ModalityCostInput {
  double states = 0.0;    ///< N, the non-terminal states (at most)
  double actions = 0.0;   ///< A
  double features = 0.0;  ///< d
  double pool = 0.0;      ///< n = N·trajs_per_state when the modality uses the pool, else 0
  double queries = 0.0;   ///< the environment's budget share q (0 for a modality that is not budgeted)
  const FeedbackSettings& settings;
};

/// A setting a cost grows with: its config key, its value, its default, and the power the cost grows with it (the
/// estimate names the setting whose (value / default)^power is largest).
struct CostFactor {
  std::string_view key;
  double value = 0.0;
  double usual = 1.0;
  double power = 1.0;
};

/// One environment's candidates of a modality, from above: atoms, rows per atom, heap bytes of an atom's payload,
/// bytes its generator holds while it runs, and work in steps (a step is about one move of a rollout, ~2 ns).
struct ModalityCost {
  double atoms = 0.0;
  double rowsPerAtom = 0.0;
  double payloadBytes = 0.0;
  double scratchBytes = 0.0;
  double steps = 0.0;
  std::vector<CostFactor> factors;  ///< the modality's own settings it grows with (the budget is added by the caller)
};

struct ModalityDescriptor {
  Modality modality = Modality::Demonstration;
  bool usesPool = false;
  bool budgeted = false;
  std::span<const ModalityOption> options;  ///< its own settings (none for the paper's four)
  std::vector<Atom> (*generate)(const ModalityInput& input, Rng& rng) = nullptr;
  nlohmann::ordered_json (*payloadToJson)(const AtomPayload& payload, std::set<int>& referenced) = nullptr;
  AtomPayload (*payloadFromJson)(const nlohmann::json& json, const PayloadSource& source) = nullptr;
  ModalityCost (*cost)(const ModalityCostInput& input) = nullptr;
};

/// The descriptor of the modality whose payload is `Payload` (defined in src/feedback/<Name>.cpp).
template <typename Payload>
[[nodiscard]] const ModalityDescriptor& modalityDescriptorOf();

/// The descriptor of `modality`.
[[nodiscard]] const ModalityDescriptor& modalityDescriptor(Modality modality);

/// The payload as JSON, by its modality's descriptor; the pool trajectories it refers to are added to `referenced`.
[[nodiscard]] nlohmann::ordered_json payloadJson(const AtomPayload& payload, std::set<int>& referenced);

/// The payload of modality `modality` read from JSON. Throws std::invalid_argument naming source.where.
[[nodiscard]] AtomPayload payloadFromJson(Modality modality, const nlohmann::json& json, const PayloadSource& source);

/// Every modality of the table, in its order: [{"name", "label", "column", "likelihood", "always_listed"}, ...]. What
/// figures read (python/hscot/plots/modalities.py, passed by report/PlotScript.hpp) and Python's hscot.modalities().
[[nodiscard]] nlohmann::ordered_json modalityListingJson();

/// {"states": [...], "actions": [...]}
[[nodiscard]] nlohmann::ordered_json trajectoryJson(std::span<const StateId> states, std::span<const ActionId> actions);

}  // namespace hscot
