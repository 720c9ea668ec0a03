// Python bindings of feedback generation: settings (read from the same TOML keys as a config's [feedback] table),
// candidate atoms per training environment and modality, and the split of a family into training and held-out
// environments.
#include "Bindings.hpp"

#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/results/FeedbackResultJson.hpp"
#include "hscot/results/ResultJson.hpp"
#include "hscot/run/FeedbackRun.hpp"
#include "hscot/run/TrainTestSplit.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace hscot::python {
namespace {

/// {"demonstration": n, ...} for per-modality numbers.
template <typename Counts>
py::dict modalityDict(const Counts& counts) {
  py::dict dict;
  for (const Modality m : kAllModalities) dict[py::str(std::string(toString(m)))] = counts[m];
  return dict;
}

Matrix atomRows(const Atom& atom) {
  const auto d = atom.rows.empty() ? 0 : atom.rows.front().size();
  Matrix rows(static_cast<Eigen::Index>(atom.rows.size()), d);
  for (std::size_t i = 0; i < atom.rows.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = atom.rows[i].transpose();
  return rows;
}

}  // namespace

void bindFeedback(py::module_& m) {
  py::class_<FeedbackSettings>(m, "FeedbackSettings",
                               R"(Settings of candidate-feedback generation; the defaults are the paper's.

Build them with feedback_settings({...}) from the keys of a config's [feedback] table (docs/configs.md).)")
      .def(py::init<>())
      .def_property_readonly("modalities",
                             [](const FeedbackSettings& s) {
                               std::vector<std::string> names;
                               for (const Modality modality : s.modalities) names.emplace_back(toString(modality));
                               return names;
                             })
      .def_readonly("trajs_per_state", &FeedbackSettings::trajsPerState)
      .def_readonly("max_horizon", &FeedbackSettings::maxHorizon)
      .def_readonly("segment_length", &FeedbackSettings::segmentLength,
                    "Segments of at most this many steps (0: off, the paper's whole rollouts; docs/feedback.md).")
      .def_readonly("total_budget", &FeedbackSettings::totalBudget)
      .def("to_dict",
           [](const FeedbackSettings& s) { return toPython(feedbackTableJson(s)); },
           "Every setting, as result files record them (beta None: the rational teacher).");

  m.def("modalities", [] { return toPython(modalityListingJson()); },
        "The feedback modalities of the table, in its order: [{'name', 'label', 'column', 'likelihood', "
        "'always_listed'}, ...] (the names configs and result files use; figures read the same listing).");

  m.def(
      "feedback_settings_from_toml",
      [](const std::string& text, const std::string& source) { return parseFeedbackConfig(text, source).feedback; },
      py::arg("text"), py::arg("source") = "<string>",
      "The [feedback] settings of a TOML config text (the other tables are checked and ignored).");

  py::class_<Atom>(m, "Atom", R"(One unit of teacher feedback with the constraints it implies.

Every row v means w . v >= 0 (what the teacher preferred minus the alternative).)")
      .def_readonly("environment", &Atom::environment, "Index among the training environments.")
      .def_property_readonly("modality", [](const Atom& a) { return std::string(toString(a.modality())); })
      .def_property_readonly("rows", &atomRows, "(n, d) array of the atom's rows (not normalised).")
      .def_property_readonly("beta", [](const Atom& a) { return a.beta(); }, "Rationality of the teacher (inf: rational).")
      .def_property_readonly(
          "teacher", [](const Atom& a) { return toString(a.teacher); },
          "The teacher model that answered, e.g. 'rational', 'mistake:0.1' (docs/feedback.md).")
      .def_property_readonly(
          "answer", [](const Atom& a) { return std::string(toString(a.answer)); },
          "'rational' (the rational teacher's answer), 'changed' (another one) or 'equal' (can't tell).")
      .def_readonly("consistent_with_truth", &Atom::consistentWithTruth)
      .def_property_readonly(
          "payload",
          [](const Atom& a) {
            std::set<int> referenced;
            return toPython(payloadJson(a.payload, referenced));
          },
          "What was shown, as in the result files (states and actions, pool indices, halt time, ...).")
      .def("__repr__", [](const Atom& a) {
        return fmt::format("<hscot.Atom {} env={} rows={}>", toString(a.modality()), a.environment, a.rows.size());
      });

  py::class_<EnvironmentCandidates>(m, "EnvironmentCandidates", "The candidate atoms of one training environment.")
      .def_readonly("environment", &EnvironmentCandidates::environment, "Position among the training environments.")
      .def_readonly("family_index", &EnvironmentCandidates::familyIndex)
      .def_property_readonly(
          "atoms", [](py::object self) { return referenceList(self, &EnvironmentCandidates::atoms); },
          "Demonstrations, then comparisons, E-stops, corrections.")
      .def_property_readonly("pool_size", [](const EnvironmentCandidates& c) { return c.pool.size(); },
                             "Trajectories in the environment's random-rollout pool (0 when none was needed).")
      .def_property_readonly("queries", [](const EnvironmentCandidates& c) { return modalityDict(c.queries); },
                             "The budget share of each modality.")
      .def(
          "atoms_of",
          [](const EnvironmentCandidates& c, const std::string& modality) {
            const auto span = c.atomsOf(modalityNamed(modality));
            return std::vector<Atom>(span.begin(), span.end());
          },
          py::arg("modality"), "The atoms of one modality.");

  py::class_<CandidateAtoms>(m, "CandidateAtoms", "The candidate atoms of every training environment.")
      .def_readonly("seed", &CandidateAtoms::seed)
      .def_readonly("settings", &CandidateAtoms::settings)
      .def_property_readonly("environments",
                             [](py::object self) { return referenceList(self, &CandidateAtoms::environments); })
      .def_property_readonly("atom_counts", [](const CandidateAtoms& c) { return modalityDict(c.atoms); })
      .def_property_readonly("row_counts", [](const CandidateAtoms& c) { return modalityDict(c.rows); })
      .def_property_readonly("inconsistent_atoms",
                             [](const CandidateAtoms& c) { return modalityDict(c.inconsistentAtoms); })
      .def("total_atoms", &CandidateAtoms::totalAtoms)
      .def("__repr__", [](const CandidateAtoms& c) {
        return fmt::format("<hscot.CandidateAtoms environments={} atoms={}>", c.environments.size(), c.totalAtoms());
      });

  m.def("generate_candidates",
        [](const EnvironmentFamily& family, const std::vector<SolvedEnvironment>& solved, const std::vector<int>& training,
           const FeedbackSettings& settings, std::uint64_t seed, ThreadCount threads) {
          return generateCandidateAtoms(family, solved, training, settings, seed, threads.value);
        },
        py::arg("family"), py::arg("solved"),
        py::arg("training"), py::arg("settings"), py::arg("seed"), py::arg("threads") = 0, ReleaseGil(),
        R"(The candidate atoms of the training environments (family indices), for every requested modality.

solved = solve_family(family). Every atom depends only on (seed, environment, modality, settings): not on the
thread count. Raises HscotError for invalid settings or indices.)");

  py::class_<TrainTestSplit>(m, "TrainTestSplit", "Training and held-out family indices, both ascending.")
      .def_readonly("training", &TrainTestSplit::training)
      .def_readonly("held_out", &TrainTestSplit::heldOut);
  m.def("split_environments", &splitEnvironments, py::arg("num_environments"), py::arg("heldout_fraction") = 0.2,
        py::arg("seed") = 1337, "The paper's split: floor(K (1 - fraction)) training environments, drawn from seed.");
}

}  // namespace hscot::python
