// Python bindings of the constraint stage: constraint sets (rows as an (n, d) array plus provenance), the
// constraint universe U with U_k, redundancy removal, the ambiguity measure G(D) and the gBEC of one MDP.
#include "Bindings.hpp"

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/analysis/Gbec.hpp"
#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/constraints/ConstraintSet.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/constraints/Universe.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/results/BlindSpotJson.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/results/ResultJson.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

namespace hscot::python {
namespace {

VolumeEstimate coneVolumeBy(const DenseArray& rowsArray, const std::string& method, std::uint64_t seed) {
  const Matrix rows = matrixArgument(rowsArray, "cone_volume: rows");
  const auto solver = makeDefaultLpSolver();
  Rng rng(seed);
  if (method == "auto") return coneVolume(rows, *solver, rng);
  if (method == "exact") {
    if (rows.cols() == 2) return coneVolume2d(rows);
    if (rows.cols() == 3) return coneVolume3d(rows);
    throwInvalid("cone_volume: method 'exact' needs d = 2 or 3, got d = {}", rows.cols());
  }
  if (method == "sampling") return samplingConeVolume(rows, *solver, rng);
  if (method == "hit-and-run") return hitAndRunConeVolume(rows, *solver, rng);
  throwInvalid("cone_volume: unknown method '{}' (expected auto, exact, sampling or hit-and-run)", method);
}

}  // namespace

void bindConstraints(py::module_& m) {
  py::class_<RowProvenance>(m, "RowProvenance", "Where a constraint row came from.")
      .def(py::init([](int environment, const std::string& modality, int atom, int atomRow) {
             return RowProvenance{environment, modalityNamed(modality), atom, atomRow};
           }),
           py::arg("environment") = -1, py::arg("modality") = "demonstration", py::arg("atom") = -1,
           py::arg("atom_row") = 0)
      .def_readonly("environment", &RowProvenance::environment, "Training environment (-1: none).")
      .def_property_readonly("modality", [](const RowProvenance& p) { return std::string(toString(p.modality)); })
      .def_readonly("atom", &RowProvenance::atom, "Index into the environment's candidate atoms (-1: none).")
      .def_readonly("atom_row", &RowProvenance::atomRow, "Index among that atom's rows.")
      .def(py::self == py::self)
      .def("__repr__", [](const RowProvenance& p) {
        return fmt::format("RowProvenance(environment={}, modality='{}', atom={}, atom_row={})", p.environment,
                           toString(p.modality), p.atom, p.atomRow);
      });

  py::class_<ConstraintSet>(m, "ConstraintSet", R"(Linear preference constraints w . v >= 0 with their provenance.

Rows are stored at unit length; a (numerically) zero row is dropped on insertion and counted.)")
      .def(py::init<int>(), py::arg("dimension"))
      .def_static(
          "from_rows",
          [](const DenseArray& rowsArray) {
            const Matrix rows = matrixArgument(rowsArray, "ConstraintSet.from_rows: rows");
            ConstraintSet set(static_cast<int>(rows.cols()));
            for (Eigen::Index i = 0; i < rows.rows(); ++i) set.add(rows.row(i).transpose(), RowProvenance{});
            return set;
          },
          py::arg("rows"), "A set from an (n, d) array (provenance left empty).")
      .def("add", &ConstraintSet::add, py::arg("v"), py::arg("provenance") = RowProvenance{},
           "Adds v / |v|; returns False (and counts it) for a zero row.")
      .def_property_readonly("dimension", &ConstraintSet::dimension)
      .def_property_readonly("rows", &ConstraintSet::rows, "(n, d) array of unit rows.")
      .def_property_readonly("provenance", &ConstraintSet::provenance, "One RowProvenance per row.")
      .def_property_readonly("dropped_zero_rows", &ConstraintSet::droppedZeroRows)
      .def("subset", &ConstraintSet::subset, py::arg("indices"))
      .def("__len__", &ConstraintSet::size)
      .def("__repr__", [](const ConstraintSet& s) {
        return fmt::format("<hscot.ConstraintSet n={} d={}>", s.size(), s.dimension());
      });

  py::class_<ConstraintUniverse>(m, "ConstraintUniverse", R"(The constraint universe U of the training environments.

U = the non-redundant rows of every candidate atom's rows; U_k = the elements environment k's atoms produce.)")
      .def_readonly("rows", &ConstraintUniverse::rows, "Every non-zero row of every atom (ConstraintSet).")
      .def_readonly("elements", &ConstraintUniverse::elements, "Per element, the index of its representative row.")
      .def_property_readonly("element_rows", &ConstraintUniverse::elementRows, "(|U|, d) array of unit rows.")
      .def_readonly("element_of_row", &ConstraintUniverse::elementOfRow, "Per row, its element or -1.")
      .def_readonly("environment_elements", &ConstraintUniverse::environmentElements, "U_k per training environment.")
      .def_readonly("atom_elements", &ConstraintUniverse::atomElements, "[k][atom]: the elements the atom produces.")
      .def_property_readonly("counts",
                             [](const ConstraintUniverse& u) {
                               py::dict dict;
                               for (const Modality modality : kAllModalities)
                                 dict[py::str(std::string(toString(modality)))] =
                                     toPython(countsJson(u.perModality[modality]));
                               dict["total"] = toPython(countsJson(u.total));
                               return dict;
                             },
                             "raw -> zero -> distinct -> non-redundant -> element counts, per modality and total.")
      .def_readonly("kept_because_lp_failed", &ConstraintUniverse::keptBecauseLpFailed)
      .def("__len__", &ConstraintUniverse::size)
      .def("__repr__", [](const ConstraintUniverse& u) {
        return fmt::format("<hscot.ConstraintUniverse |U|={} rows={}>", u.size(), u.rows.size());
      });

  m.def(
      "build_universe",
      [](const CandidateAtoms& candidates) {
        const auto solver = makeDefaultLpSolver();
        const int dimension = candidateRowDimension(candidates);
        if (dimension == 0)
          throwInvalid("build_universe: the candidates hold no atom, so there is nothing to build U from");
        return buildConstraintUniverse(candidates, dimension, *solver);
      },
      py::arg("candidates"), ReleaseGil(), "The constraint universe of the candidates (CLP for the LPs).");

  py::class_<RedundancyResult>(m, "RedundancyResult", "An irredundant description of the cone {w : V w >= 0}.")
      .def_readonly("kept", &RedundancyResult::kept, "Ascending row indices: the irredundant rows.")
      .def_readonly("kept_because_lp_failed", &RedundancyResult::keptBecauseLpFailed)
      .def_readonly("equalities", &RedundancyResult::equalities, "Rows that hold with equality on the whole cone.")
      .def_readonly("zero_rows", &RedundancyResult::zeroRows)
      .def_readonly("duplicate_rows", &RedundancyResult::duplicateRows)
      .def_readonly("lps_solved", &RedundancyResult::lpsSolved)
      .def_readonly("cone_dimension", &RedundancyResult::coneDimension)
      .def_readonly("lineality_dimension", &RedundancyResult::linealityDimension)
      .def_property_readonly("complete", &RedundancyResult::complete, "No row was kept only because an LP failed.");
  m.def(
      "remove_redundant_rows",
      [](const DenseArray& rowsArray) {
        const Matrix rows = matrixArgument(rowsArray, "remove_redundant_rows: rows");
        const auto solver = makeDefaultLpSolver();
        return removeRedundantRows(rows, *solver);
      },
      py::arg("rows"), ReleaseGil(),
      "The rows of an (n, d) array that describe the same cone with none implied by the others. A row whose LP "
      "fails is kept and reported, never dropped.");

  m.def(
      "blind_spots",
      [](const DenseArray& rowsArray, std::optional<Vector> trueReward) {
        const Matrix rows = matrixArgument(rowsArray, "blind_spots: rows");
        nlohmann::ordered_json json;
        {
          const py::gil_scoped_release release;
          const auto solver = makeDefaultLpSolver();
          json = blindSpotsJson(findBlindSpots(rows, *solver, trueReward ? &*trueReward : nullptr));
        }
        return toPython(json);
      },
      py::arg("rows"), py::arg("true_reward") = std::nullopt,
      R"(The directions of w that the rows of an (n, d) array cannot see (docs/analysis.md "Blind spots").

A dict: rows, cone_dimension (dim of {w : V w >= 0}), blind_directions and lineality_basis (the u with v.u = 0 for
every row), constant_shift_invisible, and with true_reward: true_reward_consistent, pinned (the rows fix w* up to
scale) and extremes, the most different consistent rewards [{weights, direction, angle_degrees, capped}], with
largest the index of the one at the largest angle from w*.)");

  py::class_<VolumeEstimate>(m, "VolumeEstimate", "G(D): the fraction of the unit ball where every row holds.")
      .def_readonly("value", &VolumeEstimate::value)
      .def_readonly("lower", &VolumeEstimate::lower, "95% interval (= value when exact).")
      .def_readonly("upper", &VolumeEstimate::upper)
      .def_property_readonly("status", [](const VolumeEstimate& v) { return std::string(toString(v.status)); })
      .def_property_readonly("method", [](const VolumeEstimate& v) { return std::string(toString(v.method)); })
      .def_readonly("samples", &VolumeEstimate::samples)
      .def_readonly("note", &VolumeEstimate::note)
      .def_property_readonly("exact", &VolumeEstimate::exact)
      .def("__repr__", [](const VolumeEstimate& v) {
        return fmt::format("<hscot.VolumeEstimate {:.6g} [{:.6g}, {:.6g}] {} {}>", v.value, v.lower, v.upper,
                           toString(v.method), toString(v.status));
      });
  m.def("cone_volume", &coneVolumeBy, py::arg("rows"), py::arg("method") = "auto", py::arg("seed") = 1337,
        ReleaseGil(),
        R"(G(V) = vol({w : |w| <= 1, V w >= 0}) / vol(unit ball) for an (n, d) array V.

method: "auto" (exact for d = 2, 3; sampling, then hit-and-run for thin cones), "exact", "sampling" or
"hit-and-run". Estimates follow from the seed alone.)");
  m.def("feasible_arcs_2d", &feasibleArcs2d, py::arg("rows"),
        "d = 2: the feasible arcs [(start, end), ...] of the cone on the unit circle, in radians.");

  py::class_<Gbec>(m, "Gbec", "The gBEC of one MDP from all optimal demonstrations.")
      .def_readonly("rows", &Gbec::rows, "Every row psi(s, a*) - psi(s, b), unit length.")
      .def_property_readonly("sources",
                             [](const Gbec& g) {
                               std::vector<std::tuple<StateId, ActionId, ActionId>> sources;
                               for (const GbecRowSource& s : g.sources) sources.emplace_back(s.state, s.optimal, s.other);
                               return sources;
                             },
                             "Per row (state, optimal action, other action).")
      .def_readonly("kept", &Gbec::kept)
      .def_readonly("kept_rows", &Gbec::keptRows)
      .def_readonly("margins", &Gbec::margins, "w* . v of each kept row.")
      .def_readonly("true_reward_feasible", &Gbec::trueRewardFeasible);
  m.def(
      "optimal_demonstration_gbec",
      [](const Mdp& mdp, const SolvedEnvironment& solved, const Vector& trueReward) {
        const auto solver = makeDefaultLpSolver();
        return optimalDemonstrationGbec(mdp, solved, trueReward, *solver);
      },
      py::arg("mdp"), py::arg("solved"), py::arg("true_reward"), ReleaseGil(),
      "The irredundant rows of the gBEC of mdp solved under true_reward.");
}

}  // namespace hscot::python
