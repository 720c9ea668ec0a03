// Python bindings of the learner (max-margin LP and the authors' objectives) and of regret evaluation.
#include "Bindings.hpp"

#include "hscot/learning/LearnerRegistry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/evaluation/Regret.hpp"
#include "hscot/evaluation/RewardDistance.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace hscot::python {
namespace {

RegretOptions regretOptions(const std::string& start, bool worstCaseTies) {
  RegretOptions options;
  const auto chosen = valueNamed(kRegretStartNames, start);
  if (!chosen) throwInvalid("unknown regret start '{}' (expected one of {})", start, namesOf(kRegretStartNames));
  options.start = *chosen;
  options.worstCaseTies = worstCaseTies;
  return options;
}

}  // namespace

void bindLearning(py::module_& m) {
  py::class_<LearnerResult>(m, "LearnerResult", "The learned reward and how it was found.")
      .def_property_readonly("status", [](const LearnerResult& r) { return std::string(toString(r.status)); },
                             "separated, zero-margin-only, not-identified, soft-margin, reference-zero, failed, empty-input or "
                             "posterior.")
      .def_readonly("weights", &LearnerResult::weights, "w-hat, |w-hat|_1 = 1 (0 when nothing was learned).")
      .def_readonly("margin", &LearnerResult::margin, "min_i v_i . w-hat over the unit rows.")
      .def_readonly("primary_objective", &LearnerResult::primaryObjective)
      .def_readonly("primary_fell_back", &LearnerResult::primaryFellBack)
      .def_readonly("used_rows", &LearnerResult::usedRows)
      .def_readonly("zero_rows", &LearnerResult::zeroRows)
      .def_readonly("violated_rows", &LearnerResult::violatedRows)
      .def_readonly("equality_rows", &LearnerResult::equalityRows)
      .def_readonly("degenerate", &LearnerResult::degenerate,
                    "w-hat lies in the lineality space of the rows' cone: no row sees it (never a consistent fit).")
      .def_readonly("lps_solved", &LearnerResult::lpsSolved)
      .def_readonly("centred", &LearnerResult::centred, "w-hat is the centre of the max-margin optimal face.")
      .def_readonly("face_dimension", &LearnerResult::faceDimension,
                    "Dimension of the max-margin optimal face when it was found (0: a unique optimum), -1 otherwise.")
      .def_property_readonly(
          "posterior",
          [](const LearnerResult& r) -> py::object {
            if (!r.posterior) return py::none();
            py::dict p;
            p["mean"] = r.posterior->mean;
            p["map"] = r.posterior->map;
            p["mean_resultant_length"] = r.posterior->meanResultantLength;
            p["credible_angle_degrees"] = r.posterior->credibleAngleDegrees;
            p["acceptance_rate"] = r.posterior->acceptanceRate;
            p["samples"] = r.posterior->samples;
            p["seed"] = r.posterior->seed;
            return p;
          },
          "The Bayesian learner's posterior summary (a dict), None for the LP learners.")
      .def_property_readonly("consistent", &LearnerResult::consistent,
                             "w-hat satisfies every row and is not degenerate.")
      .def("__repr__", [](const LearnerResult& r) {
        return fmt::format("<hscot.LearnerResult {} margin={:.6g}>", toString(r.status), r.margin);
      });
  // The learners' options are keywords (learnerOptions(): the [learner] keys of configs, with the same bounds).
  static const std::string learnDoc =
      R"(Learns w-hat from an (n, d) array of rows (w . v >= 0 each).

objective "max-margin" (the paper's): maximise t s.t. v_i . w >= t, |w|_1 <= 1, w-hat the centre of the optimal face
(unique=True); rows that only admit w on the boundary or contradict each other fall back to the relative interior,
then a soft margin (see status). "soft-margin": at most a fraction 1/penalty of the rows inside the margin.
"bayesian": the posterior mean direction with every row a Bradley-Terry answer at rationality beta, by seeded
Metropolis chains (samples, burn_in, chains, seed; the same samples at any thread count); see .posterior.
docs/learning.md has the definitions.

The options are keywords, the [learner] keys of configs with the same defaults and bounds (hscot.learner_options();
an unknown keyword or a value out of range is an HscotError); each is read by the learners named:
)" + keywordLines(optionStates(learnerOptions(), LearnerOptions{}));
  m.def(
      "learn_reward",
      [](const DenseArray& rowsArray, const std::string& objective, std::uint64_t seed, ThreadCount threads,
         const py::kwargs& keywords) {
        const Matrix rows = matrixArgument(rowsArray, "learn_reward: rows");
        const LearnerEntry* learner = findLearner(objective);
        if (learner == nullptr)
          throwInvalid("learn_reward: objective \"{}\" is not a learner (known: {})", objective, learnerNames());
        LearnerOptions options;
        applyKeywords(learnerOptions(), keywords, options, "learn_reward");
        const py::gil_scoped_release release;  // the keywords are read: the learner runs without the GIL
        const auto solver = makeDefaultLpSolver();
        return learner->learn(LearnerInput{rows, {}, seed, std::max(1U, threads.value)}, *solver, options);
      },
      py::arg("rows"), py::arg("objective") = "max-margin", py::kw_only(), py::arg("seed") = 0, py::arg("threads") = 1,
      learnDoc.c_str());

  py::class_<RegretResult>(m, "RegretResult", "Regret of a learned reward in one environment.")
      .def_readonly("regret", &RegretResult::regret, "First-index tie-breaking among w-hat's tied actions.")
      .def_readonly("worst_tie_regret", &RegretResult::worstTieRegret, "The worst w-hat-greedy policy.")
      .def_readonly("learned_has_ties", &RegretResult::learnedHasTies)
      .def_readonly("tied_states", &RegretResult::tiedStates)
      .def_readonly("state_regret", &RegretResult::stateRegret)
      .def_readonly("worst_state_regret", &RegretResult::worstStateRegret)
      .def_readonly("policy", &RegretResult::policy)
      .def_readonly("worst_policy", &RegretResult::worstPolicy);
  m.def(
      "evaluate_regret",
      [](const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward, const Vector& learned,
         const std::string& start, bool worstCaseTies) {
        return evaluateRegret(mdp, solved, trueReward, learned, regretOptions(start, worstCaseTies));
      },
      py::arg("mdp"), py::arg("solved"), py::arg("true_reward"), py::arg("learned"), py::arg("start") = "non-terminal",
      py::arg("worst_case_ties") = true, ReleaseGil(),
      "sum_s mu(s) (V*(s) - V^pi(s)) for pi greedy in the learned weights; start: non-terminal, all-states or "
      "mdp-start.");

  py::class_<RegretSummary>(m, "RegretSummary", "Regrets over a list of environments; the mean is the paper's Loss.")
      .def_readonly("environments", &RegretSummary::environments)
      .def_readonly("results", &RegretSummary::results)
      .def_readonly("regrets", &RegretSummary::regrets)
      .def_readonly("worst_tie_regrets", &RegretSummary::worstTieRegrets)
      .def_readonly("mean_regret", &RegretSummary::meanRegret)
      .def_readonly("mean_worst_tie_regret", &RegretSummary::meanWorstTieRegret)
      .def_readonly("environments_with_ties", &RegretSummary::environmentsWithTies);
  m.def(
      "learners",
      [] {
        py::list out;
        for (const LearnerEntry& learner : learnerRegistry()) {
          py::dict entry;
          entry["name"] = learner.name;
          entry["description"] = learner.description;
          entry["irredundant_rows"] = learner.irredundantRows;
          py::list keys;
          for (const LearnerOption& option : learner.options) keys.append(std::string(option.name));
          entry["keys"] = keys;
          out.append(entry);
        }
        return out;
      },
      "The learners of the registry (learner.objective in configs, objective= of learn_reward), the default first.");
  m.def(
      "evaluate_regrets",
      [](const EnvironmentFamily& family, const std::vector<SolvedEnvironment>& solved,
         const std::vector<int>& environments, const Vector& learned, const std::string& start, bool worstCaseTies,
         ThreadCount threads) {
        return evaluateRegrets(family, solved, environments, learned, regretOptions(start, worstCaseTies), threads.value);
      },
      py::arg("family"), py::arg("solved"), py::arg("environments"), py::arg("learned"),
      py::arg("start") = "non-terminal", py::arg("worst_case_ties") = true, py::arg("threads") = 0, ReleaseGil(),
      "evaluate_regret for each listed family index, with the family's true reward.");
  m.def("cosine_similarity", &cosineSimilarity, py::arg("a"), py::arg("b"),
        "a.b / (|a| |b|); NaN when either is zero.");
  m.def("epic_distance", &epicDistance, py::arg("mdp"), py::arg("a"), py::arg("b"), ReleaseGil(),
        R"(The EPIC distance between the rewards Phi a and Phi b on mdp, computed exactly (docs/evaluation.md).

sqrt((1 - rho) / 2) with rho the Pearson correlation of the canonicalised rewards under the coverage distribution
(a uniform non-terminal state, a uniform action, its successor): 0 for rewards equal up to potential shaping and
positive scale, 1 for opposite ones; NaN when either reward is constant there.)");
}

}  // namespace hscot::python
