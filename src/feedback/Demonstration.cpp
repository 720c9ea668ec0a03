#include "hscot/feedback/Demonstration.hpp"

#include "JudgedReturn.hpp"
#include "PayloadJson.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/Teacher.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hscot {
namespace {

constexpr double kRationalBeta = std::numeric_limits<double>::infinity();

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

/// What the teacher model says at one state: the action shown, whether the state is skipped (skip:δ), and how the
/// answer relates to the rational teacher's.
struct StateAnswer {
  ActionId action = 0;
  bool skipped = false;
  TeacherAnswer provenance = TeacherAnswer::AsRational;
};

/// The gap between the best action value and the best value of an action that is not optimal; +∞ when every action
/// is optimal.
double optimalityGap(const SolvedEnvironment& solved, StateId s) {
  const std::span<const double> q = qRow(solved, s);
  double best = -std::numeric_limits<double>::infinity();
  double second = -std::numeric_limits<double>::infinity();
  for (ActionId a = 0; a < static_cast<ActionId>(q.size()); ++a) {
    const double value = q[static_cast<std::size_t>(a)];
    if (isOptimal(solved, s, a)) best = std::max(best, value);
    else second = std::max(second, value);
  }
  return best - second;
}

/// One row of a demonstrated pair (s, a): v = ψ(s,a) − ψ(s,b) and the alternative b it is against.
struct AlternativeRow {
  ActionId against = 0;
  Vector row;
};

/// demonstrationRows with each row's alternative b (see the header): b ≠ a, not tied unless tieRows, v not zero.
std::vector<AlternativeRow> alternativeRows(const Mdp& mdp, const SolvedEnvironment& solved, StateId s,
                                            ActionId demonstrated, bool tieRows) {
  if (s < 0 || s >= mdp.numStates() || mdp.isTerminal(s))
    throwInvalid("demonstrationRows in Mdp '{}': state {} is not a non-terminal state of the {} states", mdp.name(), s,
                 mdp.numStates());
  if (demonstrated < 0 || demonstrated >= mdp.numActions())
    throwInvalid("demonstrationRows in Mdp '{}': action {} is out of range [0, {})", mdp.name(), demonstrated,
                 mdp.numActions());
  const SuccessorFeatures& psi = solved.successorFeatures;
  std::vector<AlternativeRow> rows;
  for (ActionId b = 0; b < mdp.numActions(); ++b) {
    if (b == demonstrated) continue;
    if (!tieRows && demonstrationTied(solved, s, demonstrated, b)) continue;
    if (isCancellationOf(psi.at(s, demonstrated), psi.at(s, b))) continue;  // tied ψ, up to rounding
    Vector v = (psi.at(s, demonstrated) - psi.at(s, b)).transpose();
    rows.push_back({b, std::move(v)});
  }
  return rows;
}

// One atom from the demonstrated (state, action) pairs; nothing when they give no row. An equal:δ teacher calls the
// actions b with Q*(s,b) ≥ max Q*(s,·) − δ (not tied) "as good" as the one shown: their rows come as the pair
// ±(ψ(s,a) − ψ(s,b)) (EqualAnswers::Pair) or not at all (None).
void emitAtom(std::vector<Atom>& atoms, const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
              int environment, const FeedbackSettings& settings, DemonstrationAtom demo, TeacherAnswer provenance) {
  const TeacherModel& teacher = settings.teacher[Modality::Demonstration];
  const bool equal = teacher.kind == TeacherModelKind::Equal;
  Atom atom;
  atom.environment = environment;
  for (std::size_t k = 0; k < demo.states.size(); ++k) {
    const StateId s = demo.states[k];
    const std::span<const double> q = qRow(solved, s);
    const double best = *std::max_element(q.begin(), q.end());
    for (AlternativeRow& alternative : alternativeRows(mdp, solved, s, demo.actions[k], settings.demoTieRows)) {
      if (equal && q[static_cast<std::size_t>(alternative.against)] >= best - teacher.parameter) {
        provenance = TeacherAnswer::Equal;  // "as good": the pair ±v, or nothing
        if (settings.equalAnswers == EqualAnswers::None) continue;
        atom.rows.push_back(-alternative.row);
      }
      atom.rows.push_back(std::move(alternative.row));
    }
  }
  if (atom.rows.empty()) return;
  detail::stampTeacher(atom, teacher, provenance);
  atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
  atom.payload = std::move(demo);
  atoms.push_back(std::move(atom));
}

}  // namespace

bool demonstrationTied(const SolvedEnvironment& solved, StateId s, ActionId demonstrated, ActionId b) {
  if (isOptimal(solved, s, demonstrated)) return isOptimal(solved, s, b);
  return std::abs(solved.optimal.q(s, demonstrated) - solved.optimal.q(s, b)) <=
         tolerance::kOptimalActionTie * solved.optimal.valueScale;
}

std::vector<Vector> demonstrationRows(const Mdp& mdp, const SolvedEnvironment& solved, StateId s, ActionId demonstrated,
                                      bool tieRows) {
  std::vector<Vector> rows;
  for (AlternativeRow& alternative : alternativeRows(mdp, solved, s, demonstrated, tieRows))
    rows.push_back(std::move(alternative.row));
  return rows;
}

std::vector<Atom> generateDemonstrationAtoms(const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward,
                                             int environment, const FeedbackSettings& settings, Rng& rng) {
  requireSolvedFor(mdp, solved);
  requireRewardWeights(mdp, trueReward, "demonstrations (true reward)");
  const TeacherModel& teacher = settings.teacher[Modality::Demonstration];
  std::vector<StateId> nonTerminal;
  for (StateId s = 0; s < mdp.numStates(); ++s)
    if (!mdp.isTerminal(s)) nonTerminal.push_back(s);
  std::vector<Atom> atoms;
  if (nonTerminal.empty()) return atoms;

  // A myopic teacher acts optimally in the same MDP solved with its own discount γ'.
  std::vector<std::vector<ActionId>> myopicOptimal;
  if (teacher.kind == TeacherModelKind::Myopic)
    myopicOptimal = solveValueIteration(withDiscount(mdp, teacher.parameter), trueReward).optimalActions;

  const auto answerAt = [&](StateId s, Rng& r) {
    const auto& optimal = solved.optimal.optimalActions[static_cast<std::size_t>(s)];
    StateAnswer answer;
    switch (teacher.kind) {
      case TeacherModelKind::Boltzmann:
        answer.action = sampleDemonstratorAction(teacher.parameter, qRow(solved, s), optimal, r);
        break;
      case TeacherModelKind::Myopic:
        answer.action = sampleDemonstratorAction(kRationalBeta, qRow(solved, s),
                                                 myopicOptimal[static_cast<std::size_t>(s)], r);
        break;
      case TeacherModelKind::Skip:
        answer.skipped = optimalityGap(solved, s) < teacher.parameter;
        answer.action = sampleDemonstratorAction(kRationalBeta, qRow(solved, s), optimal, r);
        break;
      default:
        answer.action = sampleDemonstratorAction(kRationalBeta, qRow(solved, s), optimal, r);
        if (mdp.numActions() > 1 && mistakeStrikes(teacher, r)) {  // another action, uniformly
          auto other = static_cast<ActionId>(r.below(static_cast<std::uint64_t>(mdp.numActions() - 1)));
          if (other >= answer.action) ++other;
          answer.action = other;
        }
        break;
    }
    if (!isOptimal(solved, s, answer.action)) answer.provenance = TeacherAnswer::Changed;
    return answer;
  };
  auto chooseAction = [&](StateId s, Rng& r) { return answerAt(s, r).action; };
  auto demonstrateState = [&](StateId s) {
    const StateAnswer answer = answerAt(s, rng);
    if (answer.skipped) return;
    emitAtom(atoms, mdp, solved, trueReward, environment, settings, DemonstrationAtom{{s}, {answer.action}},
             answer.provenance);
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
        const Trajectory shown = policyRollout(mdp, start, settings.segmentCap(settings.demoLength), rng, chooseAction);
        DemonstrationAtom demo;
        TeacherAnswer provenance = TeacherAnswer::AsRational;
        for (int t = 0; t < shown.length(); ++t) {
          const StateId s = shown.states()[static_cast<std::size_t>(t)];
          const ActionId a = shown.actions()[static_cast<std::size_t>(t)];
          // skip:δ leaves out the steps it would not answer; the walk goes on with the action shown.
          if (teacher.kind == TeacherModelKind::Skip && optimalityGap(solved, s) < teacher.parameter) continue;
          if (!isOptimal(solved, s, a)) provenance = TeacherAnswer::Changed;
          bool seen = false;
          for (std::size_t j = 0; j < demo.states.size() && !seen; ++j)
            seen = demo.states[j] == s && demo.actions[j] == a;
          if (seen) continue;
          demo.states.push_back(s);
          demo.actions.push_back(a);
        }
        if (demo.states.empty()) continue;
        emitAtom(atoms, mdp, solved, trueReward, environment, settings, std::move(demo), provenance);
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

/// One environment's demonstrations, from above (N non-terminal states, A actions, d features):
///   atoms    every-state N; sampled-states min(count, N); trajectories count, each of at most
///            p = min(length, N·A) distinct (s, a) pairs (1 pair for the other two)
///   rows     p·(A − 1) per atom, twice that for an equal:δ teacher (the ± pairs)
///   payload  the pairs: two vectors of 4-byte entries
///   steps    p·A·d per atom (the rows ψ(s, a*) − ψ(s, b)); a trajectory also walks `length` steps and checks each
///            pair against the ones before it: length·(1 + p)
///   scratch  the walk's trajectory, 8·length bytes
ModalityCost demonstrationCost(const ModalityCostInput& in) {
  const FeedbackSettings& s = in.settings;
  const bool walks = s.demoCandidates == DemonstrationCandidates::Trajectories;
  const double length = walks ? static_cast<double>(s.segmentCap(s.demoLength)) : 1.0;
  const double pairs = std::min(length, in.states * in.actions);
  ModalityCost cost;
  cost.atoms = s.demoCandidates == DemonstrationCandidates::EveryState ? in.states
               : walks ? static_cast<double>(s.demoCount)
                       : std::min(static_cast<double>(s.demoCount), in.states);
  const bool equal = s.teacher[Modality::Demonstration].kind == TeacherModelKind::Equal;
  cost.rowsPerAtom = pairs * std::max(in.actions - 1.0, 1.0) * (equal ? 2.0 : 1.0);
  cost.payloadBytes = 2.0 * (16.0 + 4.0 * pairs);
  cost.steps = cost.atoms * (pairs * in.actions * in.features + (walks ? length * (1.0 + pairs) : 0.0));
  cost.scratchBytes = walks ? 8.0 * length : 0.0;
  if (s.demoCandidates != DemonstrationCandidates::EveryState)
    cost.factors.push_back({"feedback.demonstration.count", static_cast<double>(s.demoCount), 1800.0});
  if (walks) cost.factors.push_back({"feedback.demonstration.length", length, 1.0});
  return cost;
}

}  // namespace

template <>
const ModalityDescriptor& modalityDescriptorOf<DemonstrationAtom>() {
  static const ModalityDescriptor descriptor{.modality = Modality::Demonstration,
                                             .usesPool = false,
                                             .budgeted = false,
                                             .options = {},
                                             .generate = &demonstrationAtomsFromTable,
                                             .payloadToJson = &demonstrationToJson,
                                             .payloadFromJson = &demonstrationFromJson,
                                             .cost = &demonstrationCost};
  return descriptor;
}

}  // namespace hscot
