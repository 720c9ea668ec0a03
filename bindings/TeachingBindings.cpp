// Python bindings of the teachers (HSCOT, HSCOT with implication coverage, uniform, single-environment SCOT) and of
// coverage. An atom is named by (environment, atom): its training environment and its index in that environment's
// candidate list.
#include "Bindings.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/teaching/Coverage.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"
#include "hscot/teaching/Scot.hpp"
#include "hscot/teaching/TeachingSet.hpp"
#include "hscot/teaching/UniformTeacher.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace hscot::python {
void bindTeaching(py::module_& m) {
  py::class_<TeachingSet>(m, "TeachingSet", "What a teacher chose: candidate atoms in the order chosen.")
      .def_property_readonly("atoms",
                             [](const TeachingSet& set) {
                               std::vector<std::pair<int, int>> atoms;
                               for (const ChosenAtom& a : set.atoms) atoms.emplace_back(a.environment, a.atom);
                               return atoms;
                             },
                             "[(environment, atom), ...] in pick order.")
      .def_readonly("selected_environments", &TeachingSet::selectedEnvironments,
                    "HSCOT's stage-1 environments in selection order (otherwise the environments used).")
      .def_readonly("uncovered_elements", &TeachingSet::uncoveredElements)
      .def_readonly("complete", &TeachingSet::complete, "The teacher covered its whole target.")
      .def_property_readonly("environments_used", &environmentsUsed, "Distinct environments of the chosen atoms.")
      .def("__len__", &TeachingSet::size)
      .def("__repr__", [](const TeachingSet& set) {
        return fmt::format("<hscot.TeachingSet |D|={} environments={}>", set.size(), environmentsUsed(set).size());
      });

  m.def(
      "teachers",
      [] {
        py::list out;
        for (const TeacherEntry& teacher : teacherRegistry()) {
          py::dict entry;
          entry["name"] = teacher.name;
          entry["label"] = teacher.label;
          entry["description"] = teacher.description;
          entry["repeated"] = teacher.repeated;
          entry["sized_by"] = teacher.sizedBy.empty() ? py::object(py::none()) : py::object(py::str(teacher.sizedBy));
          py::list keys;
          for (const TeacherOption& option : teacher.options) keys.append(std::string(option.name));
          entry["keys"] = keys;
          out.append(entry);
        }
        return out;
      },
      "The teachers of the registry (teaching.methods in configs), in the order of reports.");
  m.def(
      "teach",
      [](const std::string& name, const CandidateAtoms& candidates, const ConstraintUniverse& universe,
         std::uint64_t seed, std::size_t trial, std::size_t atomCount, const py::object& coverMultiplicity) {
        const TeacherEntry& teacher = teacherNamed(name);
        if (!teacher.sizedBy.empty() && atomCount == 0)
          throwInvalid("teach: \"{}\" draws as many atoms as \"{}\" chose: pass atom_count", name, teacher.sizedBy);
        TeacherOptions options;  // checked as teaching.cover_multiplicity of a config is
        applyKeyword(teacherOptions(), "cover_multiplicity", coverMultiplicity, options, "teach");
        const auto solver = makeDefaultLpSolver();
        TeacherOutput out = teacher.teach(TeacherInput{.candidates = candidates,
                                                       .universe = universe,
                                                       .solver = *solver,
                                                       .seed = seed,
                                                       .trial = trial,
                                                       .atomCount = atomCount,
                                                       .options = options});
        return py::make_tuple(out.teaching, toPython(out.facts));
      },
      py::arg("name"), py::arg("candidates"), py::arg("universe"), py::arg("seed") = 1337, py::arg("trial") = 0,
      py::arg("atom_count") = 0, py::arg("cover_multiplicity") = TeacherOptions{}.coverMultiplicity,
      "Runs the registry's teacher `name` as a cell does (seed: the cell's; trial: of a repeated teacher; atom_count: "
      "for a teacher sized by another; cover_multiplicity: k of hscot-kfold): (TeachingSet, its facts as a dict).");
  m.def(
      "teach_hscot",
      [](const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
        return teachHscot(candidates, universe).teaching;
      },
      py::arg("candidates"), py::arg("universe"), ReleaseGil(),
      "HSCOT: greedy environment cover of U by the U_k, then greedy atom cover within the chosen environments.");
  m.def(
      "teach_hscot_implication",
      [](const CandidateAtoms& candidates, const ConstraintUniverse& universe, bool prune) {
        const auto solver = makeDefaultLpSolver();
        ImplicationHscotOptions options;
        options.prune = prune;
        return teachHscotByImplication(candidates, universe, *solver, options).teaching;
      },
      py::arg("candidates"), py::arg("universe"), py::arg("prune") = true, ReleaseGil(),
      "HSCOT with implication coverage (an element counts as covered when the chosen rows imply it), then reverse "
      "deletion.");
  m.def(
      "teach_uniform",
      [](const CandidateAtoms& candidates, std::size_t count, std::uint64_t seed, std::uint64_t trial) {
        Rng rng = Rng(seed).child("uniform", {trial});
        return teachUniform(candidates, count, rng);
      },
      py::arg("candidates"), py::arg("count"), py::arg("seed"), py::arg("trial") = 0,
      "The uniform baseline: count atoms drawn without replacement, from the stream a cell's trial uses.");
  m.def(
      "teach_scot",
      [](const CandidateAtoms& candidates, int environment) {
        const auto solver = makeDefaultLpSolver();
        return teachScotInEnvironment(candidates, environment, *solver).teaching;
      },
      py::arg("candidates"), py::arg("environment"), ReleaseGil(),
      "Single-environment SCOT: greedy cover of the environment's own BEC by its own atoms.");
  m.def("largest_universe_environment", &largestUniverseEnvironment, py::arg("universe"),
        "The training environment with the largest U_k (ties to the lowest index).");

  m.def(
      "teaching_rows",
      [](const TeachingSet& set, const CandidateAtoms& candidates) {
        return teachingRows(set, candidates, candidateRowDimension(candidates));
      },
      py::arg("teaching"), py::arg("candidates"), "(n, d) array: the unit rows of the chosen atoms, in order.");

  py::class_<CoverageResult>(m, "CoverageResult", "How much of U a teaching set covers.")
      .def_readonly("exact", &CoverageResult::exact, "Elements with a row of their own direction in D.")
      .def_readonly("implied", &CoverageResult::implied, "Elements implied by the cone of D's rows (LPs).")
      .def_readonly("implied_unknown", &CoverageResult::impliedUnknown)
      .def_readonly("exact_fraction", &CoverageResult::exactFraction)
      .def_readonly("implied_fraction", &CoverageResult::impliedFraction);
  m.def(
      "measure_coverage",
      [](const TeachingSet& set, const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
        const auto solver = makeDefaultLpSolver();
        return measureCoverage(set, teachingRows(set, candidates, candidateRowDimension(candidates)), universe, *solver);
      },
      py::arg("teaching"), py::arg("candidates"), py::arg("universe"), ReleaseGil(),
      "Exact and implied coverage of U by the teaching set.");
}

}  // namespace hscot::python
