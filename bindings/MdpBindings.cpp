// Python bindings of the MDP stage: Mdp (dense numpy arrays in and out), value iteration, policies, policy
// evaluation and successor features. Reward convention (docs/concepts.md): r(s, a, s') = w·φ(s'), terminals
// absorbing with V = 0.
#include "Bindings.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/PolicyEvaluation.hpp"
#include "hscot/mdp/SuccessorFeatures.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <pybind11/eigen.h>
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

namespace hscot::python {
namespace {

/// T as a dense (S, A, S) array: T[s, a, s'] = T(s'|s,a).
DenseArray transitionArray(const Mdp& mdp) {
  const auto S = static_cast<py::ssize_t>(mdp.numStates());
  const auto A = static_cast<py::ssize_t>(mdp.numActions());
  DenseArray array({S, A, S});
  auto view = array.mutable_unchecked<3>();
  for (py::ssize_t s = 0; s < S; ++s)
    for (py::ssize_t a = 0; a < A; ++a) {
      for (py::ssize_t next = 0; next < S; ++next) view(s, a, next) = 0.0;
      for (const Transition& t : mdp.transitions(static_cast<StateId>(s), static_cast<ActionId>(a)))
        view(s, a, t.next) = t.probability;
    }
  return array;
}

/// An Mdp from a dense (S, A, S) transition array (entries equal to 0 are no successor) and an (S, d) feature matrix.
Mdp mdpFromArrays(const DenseArray& transitions, const DenseArray& features, double gamma, std::vector<StateId> terminals,
                  const std::optional<Vector>& start, std::string name, std::vector<std::string> actionNames,
                  std::vector<std::string> featureNames,
                  const std::optional<std::vector<std::vector<std::int64_t>>>& labels,
                  const std::optional<std::vector<std::string>>& kinds) {
  if (transitions.ndim() != 3)
    throwInvalid("Mdp: transitions must be a 3-D array T[s, a, s'], got {} dimensions", transitions.ndim());
  const auto S = transitions.shape(0);
  const auto A = transitions.shape(1);
  if (transitions.shape(2) != S)
    throwInvalid("Mdp: transitions has shape ({}, {}, {}); the last axis must have S = {} entries", S, A,
                 transitions.shape(2), S);
  MdpSpec spec;
  spec.name = std::move(name);
  spec.numStates = static_cast<int>(S);
  spec.numActions = static_cast<int>(A);
  spec.actionNames = std::move(actionNames);
  spec.featureNames = std::move(featureNames);
  spec.features = matrixArgument(features, "Mdp: features");
  spec.gamma = gamma;
  spec.terminals = std::move(terminals);
  if (start) spec.startDistribution = *start;
  spec.labels = labelsArgument(labels, "Mdp");
  spec.kinds = kindsArgument(kinds, "Mdp");
  const auto view = transitions.unchecked<3>();
  spec.transitions.resize(static_cast<std::size_t>(S * A));
  for (py::ssize_t s = 0; s < S; ++s)
    for (py::ssize_t a = 0; a < A; ++a)
      for (py::ssize_t next = 0; next < S; ++next)
        if (view(s, a, next) != 0.0)
          spec.transitions[static_cast<std::size_t>(s * A + a)].push_back(
              Transition{static_cast<StateId>(next), view(s, a, next)});
  return Mdp(std::move(spec));
}

/// ψ(s,a) rows (S·A) × d as an (S, A, d) array.
DenseArray actionFeatureArray(const SuccessorFeatures& features) {
  const auto A = static_cast<py::ssize_t>(features.numActions);
  const auto d = static_cast<py::ssize_t>(features.action.cols());
  const auto S = A == 0 ? 0 : static_cast<py::ssize_t>(features.action.rows()) / A;
  DenseArray array({S, A, d});
  auto view = array.mutable_unchecked<3>();
  for (py::ssize_t s = 0; s < S; ++s)
    for (py::ssize_t a = 0; a < A; ++a)
      for (py::ssize_t j = 0; j < d; ++j) view(s, a, j) = features.action(s * A + a, j);
  return array;
}

ValueIterationOptions viOptions(double epsilon, double tieTolerance, int maxIterations) {
  ValueIterationOptions options;
  options.epsilon = epsilon;
  options.tieTolerance = tieTolerance;
  options.maxIterations = maxIterations;
  return options;
}

}  // namespace

void bindMdp(py::module_& m) {
  py::class_<Mdp>(m, "Mdp", R"(A finite MDP with sparse transitions and linear state features.

The reward of a transition s -a-> s' is w . phi(s') (the state entered); terminal states are absorbing and worth 0
afterwards. Build one from dense arrays, from JSON (Mdp.from_json, read_mdp) or take one from a family.)")
      .def(py::init(&mdpFromArrays), py::arg("transitions"), py::arg("features"), py::arg("gamma") = 0.99,
           py::arg("terminals") = std::vector<StateId>{}, py::arg("start_distribution") = std::nullopt,
           py::arg("name") = "", py::arg("action_names") = std::vector<std::string>{},
           py::arg("feature_names") = std::vector<std::string>{}, py::arg("labels") = std::nullopt,
           py::arg("kinds") = std::nullopt,
           R"(Mdp(transitions, features, gamma=0.99, terminals=[], start_distribution=None, name="", ...)

transitions: (S, A, S) array, T[s, a, s'] = P(s' | s, a), each T[s, a] summing to 1.
features: (S, d) array, row s = phi(s). terminals: absorbing states (every action a self-loop).
start_distribution: S probabilities (default: uniform over the non-terminal states).
labels: where each state is drawn, (x, y) or (x, y, direction) per state (needed to ask people about it).
kinds: what each state's cell is, "floor", "goal", "failure" (lava, a hole), "hazard" or "unspecified" per state.
Raises HscotError naming the first problem.)")
      .def_property_readonly("num_states", &Mdp::numStates)
      .def_property_readonly("num_actions", &Mdp::numActions)
      .def_property_readonly("feature_dim", &Mdp::featureDim)
      .def_property_readonly("gamma", &Mdp::gamma)
      .def_property_readonly("name", &Mdp::name)
      .def_property_readonly("features", [](const Mdp& mdp) { return Matrix(mdp.features()); },
                             "(S, d) array: row s = phi(s).")
      .def_property_readonly("terminals", &Mdp::terminals)
      .def_property_readonly("start_distribution", [](const Mdp& mdp) { return Vector(mdp.startDistribution()); })
      .def_property_readonly("action_names", &Mdp::actionNames)
      .def_property_readonly("feature_names", &Mdp::featureNames)
      .def_property_readonly("labels",
                             [](const Mdp& mdp) {
                               std::vector<std::tuple<int, int, int>> labels;
                               if (mdp.hasLabels())
                                 for (StateId s = 0; s < mdp.numStates(); ++s)
                                   labels.emplace_back(mdp.label(s).x, mdp.label(s).y, mdp.label(s).direction);
                               return labels;
                             },
                             "Per state (x, y, direction) on the grid (direction -1: none); empty when unknown.")
      .def_property_readonly("kinds",
                             [](const Mdp& mdp) {
                               std::vector<std::string> kinds;
                               for (const StateKind kind : mdp.spec().kinds) kinds.emplace_back(toString(kind));
                               return kinds;
                             },
                             "Per state what its cell is (\"floor\", \"goal\", \"failure\", \"hazard\", "
                             "\"unspecified\"); empty when unknown.")
      .def("transition_matrix", &transitionArray, "The dense (S, A, S) array T[s, a, s'].")
      .def("successors",
           [](const Mdp& mdp, StateId s, ActionId a) {
             if (s < 0 || s >= mdp.numStates() || a < 0 || a >= mdp.numActions())
               throwInvalid("Mdp.successors: (s, a) = ({}, {}) is outside S = {}, A = {}", s, a, mdp.numStates(),
                            mdp.numActions());
             std::vector<std::pair<StateId, double>> list;
             for (const Transition& t : mdp.transitions(s, a)) list.emplace_back(t.next, t.probability);
             return list;
           },
           py::arg("state"), py::arg("action"), "[(s', p), ...]: the successors of (s, a).")
      .def(
          "is_terminal",
          [](const Mdp& mdp, StateId s) {
            if (s < 0 || s >= mdp.numStates())
              throwInvalid("Mdp.is_terminal: state {} is outside [0, {})", s, mdp.numStates());
            return mdp.isTerminal(s);
          },
          py::arg("state"), "Whether state s is terminal (absorbing, V = 0).")
      .def("state_rewards", &Mdp::stateRewards, py::arg("w"), "Phi w: the reward of entering each state.")
      .def(
          "to_json",
          [](const Mdp& mdp, const std::optional<Vector>& trueReward) {
            if (trueReward) requireRewardWeights(mdp, *trueReward, "Mdp.to_json: true_reward");
            return toJson(MdpDocument{mdp, trueReward, {}, {}, {}, {}}).dump(2);
          },
          py::arg("true_reward") = std::nullopt,
          "The MDP in hscot's JSON format (docs/mdp-json.md), with true_reward when given. A family's member with its "
          "w*, seed and layout: EnvironmentFamily.member_json(k).")
      .def_static("from_json",
                  [](const std::string& text) {
                    return mdpDocumentFromText(text, "Mdp.from_json").mdp;
                  },
                  py::arg("text"), "Parses and validates an MDP in hscot's JSON format.")
      .def(py::self == py::self)
      .def("__repr__", [](const Mdp& mdp) {
        return fmt::format("<hscot.Mdp '{}' S={} A={} d={} gamma={}>", mdp.name(), mdp.numStates(), mdp.numActions(),
                           mdp.featureDim(), mdp.gamma());
      });

  py::class_<ValueIterationResult>(m, "ValueIterationResult", "V*, Q* and the optimal actions of an MDP.")
      .def_readonly("values", &ValueIterationResult::values, "V*: S entries (0 at terminals).")
      .def_readonly("q", &ValueIterationResult::q, "Q*: (S, A) array.")
      .def_readonly("optimal_actions", &ValueIterationResult::optimalActions,
                    "Per state, the tied optimal actions (ascending; empty at terminals).")
      .def_readonly("residual", &ValueIterationResult::residual)
      .def_readonly("value_scale", &ValueIterationResult::valueScale)
      .def_readonly("iterations", &ValueIterationResult::iterations)
      .def_property_readonly("status", [](const ValueIterationResult& r) { return std::string(toString(r.status)); })
      .def_property_readonly("converged",
                             [](const ValueIterationResult& r) { return r.status == SolveStatus::Converged; });

  m.def(
      "value_iteration",
      [](const Mdp& mdp, const Vector& w, double epsilon, double tieTolerance, int maxIterations) {
        return solveValueIteration(mdp, w, viOptions(epsilon, tieTolerance, maxIterations));
      },
      py::arg("mdp"), py::arg("w"), py::arg("epsilon") = tolerance::kValueIteration,
      py::arg("tie_tolerance") = tolerance::kOptimalActionTie, py::arg("max_iterations") = 1'000'000, ReleaseGil(),
      R"(Solves the MDP for reward weights w: ||V - V*||_inf <= epsilon * rho at the end.

Both tolerances are relative to the value scale rho = max_s |w . phi(s)| / (1 - gamma) (a bound on every |V| and
|Q|; result.value_scale): actions within tie_tolerance * rho of the best are optimal (ties).)");

  m.def(
      "greedy_policy",
      [](const Mdp& mdp, const ValueIterationResult& solution) {
        return Matrix(Policy::greedy(mdp, solution).probabilities());
      },
      py::arg("mdp"), py::arg("solution"), "(S, A) array: the first optimal action of each state with probability 1.");
  m.def(
      "tie_averaged_policy",
      [](const Mdp& mdp, const ValueIterationResult& solution) {
        return Matrix(Policy::tieAveraged(mdp, solution).probabilities());
      },
      py::arg("mdp"), py::arg("solution"), "(S, A) array: uniform over the tied optimal actions of each state.");
  m.def(
      "uniform_policy", [](const Mdp& mdp) { return Matrix(Policy::uniformRandom(mdp).probabilities()); },
      py::arg("mdp"), "(S, A) array: uniform over all actions.");
  m.def(
      "deterministic_policy",
      [](const Mdp& mdp, const std::vector<ActionId>& actions) {
        return Matrix(Policy::deterministic(mdp, actions).probabilities());
      },
      py::arg("mdp"), py::arg("actions"), "(S, A) array: probability 1 on actions[s] at each state s.");

  py::class_<PolicyEvaluationResult>(m, "PolicyEvaluationResult", "V^pi and Q^pi of a policy under weights w.")
      .def_readonly("values", &PolicyEvaluationResult::values)
      .def_readonly("q", &PolicyEvaluationResult::q)
      .def_readonly("residual", &PolicyEvaluationResult::residual)
      .def_readonly("iterations", &PolicyEvaluationResult::iterations)
      .def_property_readonly("method",
                             [](const PolicyEvaluationResult& r) { return std::string(toString(r.methodUsed)); })
      .def_property_readonly("status",
                             [](const PolicyEvaluationResult& r) { return std::string(toString(r.status)); });

  m.def(
      "evaluate_policy",
      [](const Mdp& mdp, const DenseArray& policy, const Vector& w) {
        return evaluatePolicy(mdp, Policy(mdp, matrixArgument(policy, "evaluate_policy: policy")), w);
      },
      py::arg("mdp"), py::arg("policy"), py::arg("w"), ReleaseGil(),
      "V^pi and Q^pi for an (S, A) policy array under weights w (exact LU for the paper's sizes).");

  py::class_<SuccessorFeatures>(m, "SuccessorFeatures",
                                "psi^pi: V^pi(s) = w . state[s] and Q^pi(s, a) = w . action[s, a] for every w.")
      .def_readonly("state", &SuccessorFeatures::state, "(S, d) array: psi(s).")
      .def_property_readonly("action", &actionFeatureArray, "(S, A, d) array: psi(s, a).")
      .def_readonly("residual", &SuccessorFeatures::residual)
      .def_property_readonly("method", [](const SuccessorFeatures& f) { return std::string(toString(f.methodUsed)); })
      .def_property_readonly("status", [](const SuccessorFeatures& f) { return std::string(toString(f.status)); });

  m.def(
      "successor_features",
      [](const Mdp& mdp, const DenseArray& policy) {
        return computeSuccessorFeatures(mdp, Policy(mdp, matrixArgument(policy, "successor_features: policy")));
      },
      py::arg("mdp"), py::arg("policy"), ReleaseGil(), "psi^pi for an (S, A) policy array.");
  m.def("optimal_successor_features",
        [](const Mdp& mdp, const ValueIterationResult& solution) {
          return computeOptimalSuccessorFeatures(mdp, solution);
        },
        py::arg("mdp"), py::arg("solution"), ReleaseGil(),
        "psi of the tie-averaged optimal policy of a value-iteration solution.");

  py::class_<MdpDocument>(m, "MdpDocument", "An MDP file: the MDP and the optional facts recorded beside it.")
      .def_readonly("mdp", &MdpDocument::mdp)
      .def_readonly("true_reward", &MdpDocument::trueReward)
      .def_readonly("seed", &MdpDocument::seed)
      .def_readonly("family", &MdpDocument::family)
      .def_readonly("index", &MdpDocument::index);
  m.def("read_mdp", &readMdpDocument, py::arg("path"),
        "Reads and validates an MDP file (docs/mdp-json.md); errors name the file and the JSON path.");
  m.def(
      "write_mdp",
      [](const std::filesystem::path& path, const Mdp& mdp, const std::optional<Vector>& trueReward) {
        writeMdpDocument(MdpDocument{mdp, trueReward, {}, {}, {}, {}}, path);
      },
      py::arg("path"), py::arg("mdp"), py::arg("true_reward") = std::nullopt,
      "Writes an MDP file atomically (exact round trip of every number).");
}

}  // namespace hscot::python
