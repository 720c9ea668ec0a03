// Python bindings of the environments: the registry of named families, the GridWorld and LavaWorld generators, and
// solving a family under its true reward.
#include "Bindings.hpp"

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace hscot::python {

void bindEnvironments(py::module_& m) {
  py::class_<EnvironmentFamily>(m, "EnvironmentFamily",
                                "K MDPs that share one linear reward w* but differ in layout and dynamics.")
      .def_readonly("name", &EnvironmentFamily::name)
      .def_readonly("seed", &EnvironmentFamily::seed)
      .def_readonly("true_reward", &EnvironmentFamily::trueReward, "w*, shared by every member.")
      .def_property_readonly(
          "mdps",
          [](py::object self) { return referenceList(self, &EnvironmentFamily::mdps); },
          "The members (views that keep the family alive).")
      .def_property_readonly(
          "layouts",
          [](const EnvironmentFamily& family) {
            std::vector<std::string> layouts;
            for (const GridLayout& layout : family.layouts) layouts.push_back(toAsciiLayout(layout));
            return layouts;
          },
          "The layout of each member as ASCII text (docs/layout-format.md); empty for non-grid families.")
      .def("__len__", &EnvironmentFamily::size)
      .def(
          "__getitem__",
          [](const EnvironmentFamily& family, long k) -> const Mdp& {
            const long size = static_cast<long>(family.size());
            if (k < 0) k += size;
            if (k < 0 || k >= size) throw py::index_error(fmt::format("family index {} out of range 0..{}", k, size - 1));
            return family.mdps[static_cast<std::size_t>(k)];
          },
          py::return_value_policy::reference_internal)
      .def("__repr__", [](const EnvironmentFamily& f) {
        return fmt::format("<hscot.EnvironmentFamily '{}' K={} seed={}>", f.name, f.size(), f.seed);
      });

  m.def(
      "environment_names",
      [] {
        std::vector<std::pair<std::string, std::string>> names;
        for (const RegistryEntry& entry : environmentRegistry()) names.emplace_back(entry.name, entry.description);
        return names;
      },
      "[(name, description), ...]: the named families (as `hscot env list`).");
  m.def("make_family", &makeEnvironmentFamily, py::arg("name"), py::arg("seed") = kDefaultSeed, ReleaseGil(),
        "The registry family called name, generated from seed. Raises HscotError listing the known names.");

  m.def(
      "gridworld_family",
      [](std::uint64_t seed, int size, int numColors, double shareMin, double shareMax, double slip, double gamma,
         int numLayouts) {
        GridWorldParams params;
        params.size = size;
        params.numColors = numColors;
        params.shareMin = shareMin;
        params.shareMax = shareMax;
        params.slip = slip;
        params.gamma = gamma;
        params.numLayouts = numLayouts;
        return makeGridWorldFamily(params, seed);
      },
      py::arg("seed") = kDefaultSeed, py::arg("size") = 6, py::arg("num_colors") = 4, py::arg("share_min") = 0.3,
      py::arg("share_max") = 0.8, py::arg("slip") = 0.0, py::arg("gamma") = 0.99, py::arg("num_layouts") = 50,
      ReleaseGil(),
      R"(The paper's GridWorld family: num_layouts N x N grids of num_colors one-hot colour features and one
absorbing terminal; w* ~ N(0, I) normalised (docs/environments/gridworld.md).)");

  m.def(
      "lavaworld_family",
      [](std::uint64_t seed, int size, bool walls, double gamma, double slip, int numLayouts, double lavaWallShare) {
        LavaWorldParams params;
        params.size = size;
        params.walls = walls;
        params.gamma = gamma;
        params.slip = slip;
        params.numLayouts = numLayouts;
        params.lavaWallShare = lavaWallShare;
        return makeLavaWorldFamily(params, seed);
      },
      py::arg("seed") = kDefaultSeed, py::arg("size") = 8, py::arg("walls") = true, py::arg("gamma") = 0.99,
      py::arg("slip") = 0.0, py::arg("num_layouts") = 50, py::arg("lava_wall_share") = 0.5, ReleaseGil(),
      R"(The paper's LavaWorld family: N x N boards with passable, costly lava, one goal and four lava features;
the first lava_wall_share of the layouts have a lava wall (docs/environments/lavaworld.md).)");

  py::class_<SolvedEnvironment>(m, "SolvedEnvironment", "One member solved under w*.")
      .def_readonly("optimal", &SolvedEnvironment::optimal, "ValueIterationResult under w*.")
      .def_readonly("successor_features", &SolvedEnvironment::successorFeatures,
                    "psi of the tie-averaged optimal policy: Q*(s, a) = w* . psi(s, a).");
  m.def(
      "solve_family",
      [](const EnvironmentFamily& family, unsigned threads) { return solveFamily(family, threads); },
      py::arg("family"), py::arg("threads") = 0, ReleaseGil(),
      "Value iteration and successor features of every member under w* (threads = 0: every core).");
}

}  // namespace hscot::python
