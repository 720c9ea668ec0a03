#include "hscot/feedback/Demonstration.hpp"

#include "PayloadJson.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hscot {
namespace {

bool isOptimal(const SolvedEnvironment& solved, StateId s, ActionId a) {
  const auto& optimal = solved.optimal.optimalActions[static_cast<std::size_t>(s)];
  return std::find(optimal.begin(), optimal.end(), a) != optimal.end();
}

std::span<const double> qRow(const SolvedEnvironment& solved, StateId s) {
  const auto A = static_cast<std::size_t>(solved.optimal.q.cols());
  return {solved.optimal.q.data() + static_cast<std::size_t>(s) * A, A};
}

void requireSolvedFor(const Mdp& mdp, const SolvedEnvironment& solved) {
  const std::string where = fmt::format("demonstrations in Mdp '{}'", mdp.name());
  requireEqual(solved.optimal.q.rows(), static_cast<Eigen::Index>(mdp.numStates()), where + ": Q* rows");
  requireEqual(solved.optimal.q.cols(), static_cast<Eigen::Index>(mdp.numActions()), where + ": Q* columns");
  requireEqual(solved.optimal.optimalActions.size(), static_cast<std::size_t>(mdp.numStates()),
               where + ": optimal-action lists");
  requireEqual(solved.successorFeatures.action.rows(), static_cast<Eigen::Index>(mdp.numStates()) * mdp.numActions(),
               where + ": ψ(s,a) rows");
  requireEqual(solved.successorFeatures.action.cols(), static_cast<Eigen::Index>(mdp.featureDim()),
               where + ": ψ(s,a) columns");
  requireEqual(solved.successorFeatures.numActions, mdp.numActions(), where + ": ψ action count");
}

// One atom from the demonstrated (state, action) pairs; nothing when they give no row.
void emitAtom(std::vector<Atom>& atoms, const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
              int environment, const FeedbackSettings& settings, DemonstrationAtom demo) {
  Atom atom;
  atom.environment = environment;
  atom.beta = settings.betaOf(Modality::Demonstration);
  for (std::size_t k = 0; k < demo.states.size(); ++k) {
    std::vector<Vector> rows = demonstrationRows(mdp, solved, demo.states[k], demo.actions[k], settings.demoTieRows);
    for (Vector& row : rows) atom.rows.push_back(std::move(row));
  }
  if (atom.rows.empty()) return;
  atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
  atom.payload = std::move(demo);
  atoms.push_back(std::move(atom));
}

}  // namespace

bool demonstrationTied(const SolvedEnvironment& solved, StateId s, ActionId demonstrated, ActionId b) {
  if (isOptimal(solved, s, demonstrated)) return isOptimal(solved, s, b);
  return std::abs(solved.optimal.q(s, demonstrated) - solved.optimal.q(s, b)) <= tolerance::kOptimalActionTie;
}

std::vector<Vector> demonstrationRows(const Mdp& mdp, const SolvedEnvironment& solved, StateId s, ActionId demonstrated,
                                      bool tieRows) {
  if (s < 0 || s >= mdp.numStates() || mdp.isTerminal(s))
    throwInvalid("demonstrationRows in Mdp '{}': state {} is not a non-terminal state of the {} states", mdp.name(), s,
                 mdp.numStates());
  if (demonstrated < 0 || demonstrated >= mdp.numActions())
    throwInvalid("demonstrationRows in Mdp '{}': action {} is out of range [0, {})", mdp.name(), demonstrated,
                 mdp.numActions());
  const SuccessorFeatures& psi = solved.successorFeatures;
  std::vector<Vector> rows;
  for (ActionId b = 0; b < mdp.numActions(); ++b) {
    if (b == demonstrated) continue;
    if (!tieRows && demonstrationTied(solved, s, demonstrated, b)) continue;
    Vector v = (psi.at(s, demonstrated) - psi.at(s, b)).transpose();
    if (v.norm() < tolerance::kZeroRow) continue;
    rows.push_back(std::move(v));
  }
  return rows;
}

std::vector<Atom> generateDemonstrationAtoms(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                             int environment, const FeedbackSettings& settings, Rng& rng) {
  requireSolvedFor(mdp, solved);
  requireRewardWeights(mdp, trueReward, "demonstrations (true reward)");
  const double beta = settings.betaOf(Modality::Demonstration);
  std::vector<StateId> nonTerminal;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) nonTerminal.push_back(s);
  std::vector<Atom> atoms;
  if (nonTerminal.empty()) return atoms;

  auto chooseAction = [&](StateId s, Rng& r) {
    return sampleDemonstratorAction(beta, qRow(solved, s), solved.optimal.optimalActions[static_cast<std::size_t>(s)],
                                    r);
  };
  auto demonstrateState = [&](StateId s) {
    const ActionId a = chooseAction(s, rng);
    emitAtom(atoms, mdp, solved, trueReward, environment, settings, DemonstrationAtom{{s}, {a}});
  };

  switch (settings.demoCandidates) {
    case DemonstrationCandidates::EveryState:
      for (const StateId s : nonTerminal) demonstrateState(s);
      break;
    case DemonstrationCandidates::SampledStates: {
      const auto count = std::min(static_cast<std::size_t>(settings.demoCount), nonTerminal.size());
      for (const std::size_t k : rng.sampleWithoutReplacement(nonTerminal.size(), count))
        demonstrateState(nonTerminal[k]);
      break;
    }
    case DemonstrationCandidates::Trajectories:
      for (int k = 0; k < settings.demoCount; ++k) {
        const StateId start = nonTerminal[static_cast<std::size_t>(rng.below(nonTerminal.size()))];
        const Trajectory shown = policyRollout(mdp, start, settings.demoLength, rng, chooseAction);
        DemonstrationAtom demo;
        for (int t = 0; t < shown.length(); ++t) {
          const StateId s = shown.states()[static_cast<std::size_t>(t)];
          const ActionId a = shown.actions()[static_cast<std::size_t>(t)];
          bool seen = false;
          for (std::size_t j = 0; j < demo.states.size() && !seen; ++j)
            seen = demo.states[j] == s && demo.actions[j] == a;
          if (seen) continue;
          demo.states.push_back(s);
          demo.actions.push_back(a);
        }
        emitAtom(atoms, mdp, solved, trueReward, environment, settings, std::move(demo));
      }
      break;
  }
  return atoms;
}

namespace {

std::vector<Atom> demonstrationAtomsFromTable(const ModalityInput& in, Rng& rng) {
  return generateDemonstrationAtoms(in.mdp, in.solved, in.trueReward, in.environment, in.settings, rng);
}

nlohmann::ordered_json demonstrationToJson(const AtomPayload& payload, std::set<int>& /*referenced*/) {
  const auto& demo = std::get<DemonstrationAtom>(payload);
  nlohmann::ordered_json out;
  out["states"] = demo.states;
  out["actions"] = demo.actions;
  return out;
}

AtomPayload demonstrationFromJson(const nlohmann::json& json, const PayloadSource& source) {
  DemonstrationAtom demo;
  for (const int s : payload::indices(json, "states", source.mdp.numStates(), source)) demo.states.push_back(s);
  for (const int a : payload::indices(json, "actions", source.mdp.numActions(), source)) demo.actions.push_back(a);
  if (demo.states.empty() || demo.states.size() != demo.actions.size())
    throwInvalid("{}: {} states and {} actions, expected as many of each (at least one)", source.where,
                 demo.states.size(), demo.actions.size());
  return demo;
}

}  // namespace

const ModalityDescriptor& demonstrationModality() {
  static const ModalityDescriptor descriptor{Modality::Demonstration, /*usesPool=*/false, /*budgeted=*/false,
                                             &demonstrationAtomsFromTable, &demonstrationToJson, &demonstrationFromJson};
  return descriptor;
}

}  // namespace hscot
