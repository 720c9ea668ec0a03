// Python bindings of the environments: families (named configurations with their parameters, from files, from
// in-memory MDPs), layout texts, Gymnasium-style tabular models, and solving a family under its true reward.
#include "Bindings.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/FolderName.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/MemoryFamily.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilyPack.hpp"
#include "hscot/env/LayoutMdp.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/env/TabularModel.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

namespace hscot::python {
namespace {

/// A Python value as a family parameter value (bool before int: Python's True is an int).
ParameterValue parameterFromPython(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throwInvalid("{}: {} is out of range", key, py::str(value).cast<std::string>());
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::vector<std::string> texts;
    for (const py::handle item : value) {
      if (!py::isinstance<py::str>(item)) throwInvalid("{}: expected a list of strings", key);
      texts.push_back(item.cast<std::string>());
    }
    return texts;
  }
  throwInvalid("{}: unsupported value of type {}", key, py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

/// `features` ("family" or "state", env/StateFeatures.hpp) as a feature kind.
FeatureKind featuresFromPython(const py::handle& value) {
  if (!py::isinstance<py::str>(value)) throwInvalid("features: expected a string (\"family\" or \"state\")");
  return featureKindFromName(value.cast<std::string>());
}

/// The family of `spec` with the kind's parameters given as keywords, and `features` as config's environment.features.
EnvironmentFamily familyFromSpec(FamilySpec spec, std::uint64_t seed, const py::kwargs& parameters) {
  for (const auto& [key, value] : parameters) {
    const std::string k = key.cast<std::string>();
    if (k == "features") spec.features = featuresFromPython(value);
    else spec.parameters.set(k, parameterFromPython(k, value));
  }
  {
    const py::gil_scoped_release release;
    resolveFamilySpec(spec, {});
    return makeFamily(spec, seed);
  }
}


/// P[s][a] = [(probability, next_state, reward, done), ...] from a dict or list of dicts or lists.
TabularModel tabularModelFromPython(const py::object& P) {
  TabularModel model;
  const auto S = static_cast<std::int64_t>(py::len(P));
  const auto item = [](const py::object& container, std::int64_t index, const std::string& where) -> py::object {
    try {
      return container[py::int_(index)];
    } catch (const py::error_already_set&) {
      throwInvalid("{}: missing (expected keys or indices 0..len - 1)", where);
    }
  };
  for (std::int64_t s = 0; s < S; ++s) {
    const py::object actions = item(P, s, fmt::format("P[{}]", s));
    const auto A = static_cast<std::int64_t>(py::len(actions));
    auto& perAction = model.emplace_back();
    for (std::int64_t a = 0; a < A; ++a) {
      const std::string where = fmt::format("P[{}][{}]", s, a);
      const py::object outcomes = item(actions, a, where);
      auto& list = perAction.emplace_back();
      std::size_t k = 0;
      for (const py::handle outcome : outcomes) {
        const std::string at = fmt::format("{}[{}]", where, k++);
        if (py::len(outcome) != 4) throwInvalid("{}: expected (probability, next_state, reward, done)", at);
        const py::tuple t = py::reinterpret_borrow<py::object>(outcome).cast<py::tuple>();
        try {
          list.push_back({t[0].cast<double>(), t[1].cast<std::int64_t>(), t[2].cast<double>(), t[3].cast<bool>()});
        } catch (const py::cast_error&) {
          throwInvalid("{}: expected (probability: float, next_state: int, reward: float, done: bool)", at);
        }
      }
    }
  }
  return model;
}

}  // namespace

void bindEnvironments(py::module_& m) {
  py::class_<EnvironmentFamily, std::shared_ptr<EnvironmentFamily>>(
      m, "EnvironmentFamily", "K MDPs that share one linear reward w* but differ in layout and dynamics.")
      .def_readonly("name", &EnvironmentFamily::name)
      .def_readonly("seed", &EnvironmentFamily::seed)
      .def_readonly("true_reward", &EnvironmentFamily::trueReward, "w*, shared by every member.")
      .def_property_readonly("kind", [](const EnvironmentFamily& f) { return f.spec.kind; },
                             "The family kind it was made by (\"mdps\" for from_mdps).")
      .def_property_readonly("parameters", [](const EnvironmentFamily& f) { return toPython(f.spec.parameters.toJson()); },
                             "The kind's parameters as a dict.")
      .def_property_readonly(
          "features", [](const EnvironmentFamily& f) { return std::string(featureKindName(f.spec.features)); },
          "\"family\" (the kind's own features) or \"state\" (one indicator per state; docs/environments/your-own.md).")
      .def(
          "record", [](const EnvironmentFamily& f) { return toPython(familyRecordJson(f.spec, f.seed, &f)); },
          "The family's record, as a result file's config.environment holds it.")
      .def_property_readonly(
          "mdps",
          [](py::object self) { return referenceList(self, &EnvironmentFamily::mdps); },
          "The members (views that keep the family alive).")
      .def_property_readonly(
          "layouts",
          [](const EnvironmentFamily& family) {
            std::vector<std::string> layouts;
            for (const GridLayout& layout : family.layouts)
              layouts.push_back(hasAsciiForm(layout) ? toAsciiLayout(layout) : std::string());
            return layouts;
          },
          "The layout of each member as ASCII text (docs/layout-format.md); empty for members without one.")
      .def_static(
          "from_mdps",
          [](const std::vector<Mdp>& mdps, const Vector& trueReward, const std::string& name,
             const py::object& features) {
            return familyFromMdps(mdps, trueReward, name, featuresFromPython(features));
          },
          py::arg("mdps"), py::arg("true_reward"), py::arg("name") = "mdps", py::arg("features") = "family",
          R"(A family of your own MDPs sharing the true reward w* (all with the same d and gamma). features="state"
gives them one indicator per state (by their labels' positions, else by index) and w* the reward true_reward
gives each state, scaled to its length (docs/environments/your-own.md, "Tabular features").

hscot.run records the members in the result file, so the result can be checked without this script.)")
      .def_static(
          "from_files",
          [](const py::object& paths, std::optional<Vector> trueReward, const std::string& name,
             const std::string& layoutFormat, const std::string& layoutRules, int colors, double gamma, double slip,
             const py::object& features) {
            requireFamilyName(name, "from_files");
            FamilySpec spec = namedFamilySpec("files");
            spec.name = name;
            std::vector<std::string> list;
            const py::object fspath = py::module_::import("os").attr("fspath");
            if (py::isinstance<py::str>(paths) || py::hasattr(paths, "__fspath__"))
              list.push_back(fspath(paths).cast<std::string>());
            else
              for (const py::handle path : paths) list.push_back(fspath(path).cast<std::string>());
            spec.parameters.set("paths", list);
            spec.parameters.set("layout_format", layoutFormat);
            spec.parameters.set("layout_rules", layoutRules);
            spec.parameters.set("colors", std::int64_t{colors});
            spec.parameters.set("gamma", gamma);
            spec.parameters.set("slip", slip);
            spec.trueReward = std::move(trueReward);
            spec.features = featuresFromPython(features);
            const py::gil_scoped_release release;
            resolveFamilySpec(spec, {});
            return makeFamily(spec, 0);
          },
          py::arg("paths"), py::arg("true_reward") = std::nullopt, py::arg("name") = "files",
          py::arg("layout_format") = "auto", py::arg("layout_rules") = "auto", py::arg("colors") = 4,
          py::arg("gamma") = 0.99, py::arg("slip") = 0.0, py::arg("features") = "family",
          R"(A family read from MDP JSON files, family files and layout texts (paths: files, folders, glob patterns,
relative to the working directory), as environment.family = "files" (docs/environments/your-own.md); features as
environment.features: "family" (the files' own) or "state" (one indicator per state).)")
      .def(
          "save", [](const EnvironmentFamily& f, const std::filesystem::path& path) { writeFamilyPack(packFamily(f), path); },
          py::arg("path"), "Writes the family as one family file (as hscot env pack).")
      .def(
          "member_json",
          [](const EnvironmentFamily& family, long k) {
            const long size = static_cast<long>(family.size());
            if (k < 0) k += size;
            if (k < 0 || k >= size) throw py::index_error(fmt::format("family index {} out of range 0..{}", k, size - 1));
            return toJson(memberDocument(family, static_cast<std::size_t>(k))).dump(1) + "\n";
          },
          py::arg("index"),
          "Member k as MDP JSON with the family's true_reward, seed, index and layout, as hscot env export writes it.")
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
        return fmt::format("<hscot.EnvironmentFamily '{}' ({}) K={} seed={}>", f.name, f.spec.kind, f.size(), f.seed);
      });

  m.def(
      "environment_names",
      [] {
        std::vector<std::pair<std::string, std::string>> names;
        for (const RegistryEntry& entry : environmentRegistry()) names.emplace_back(entry.name, entry.description);
        return names;
      },
      "[(name, description), ...]: the named families (as `hscot env list`).");
  m.def(
      "family_kinds",
      [] {
        py::list kinds;
        for (const FamilyKind& kind : familyKinds()) {
          py::list parameters;
          for (const ParameterSpec& p : kind.parameters) {
            py::dict parameter;
            parameter["key"] = p.key;
            parameter["type"] = std::string(parameterTypeName(p.defaultValue));
            parameter["default"] = toPython(nlohmann::ordered_json::parse(formatParameterValue(p.defaultValue)));
            parameter["meaning"] = p.meaning;
            parameters.append(parameter);
          }
          py::dict entry;
          entry["name"] = kind.name;
          entry["description"] = kind.description;
          entry["parameters"] = parameters;
          kinds.append(entry);
        }
        return kinds;
      },
      "The family kinds and their parameters: [{name, description, parameters: [{key, type, default, meaning}]}].");
  m.def(
      "make_family",
      [](const std::string& name, std::uint64_t seed, const py::kwargs& parameters) {
        return familyFromSpec(namedFamilySpec(name), seed, parameters);
      },
      py::arg("name"), py::arg("seed") = kDefaultSeed,
      R"(The family called name (a named configuration or a family kind), generated from seed, with any parameter of
its kind as a keyword: make_family("gridworld", size=10, colors=8, layouts=100); features="state" (as
environment.features) gives one indicator per state (docs/environments/your-own.md, "Tabular features"). Raises HscotError for an unknown
name or parameter, or a value out of range.)");

  m.def(
      "gridworld_family",
      [](std::uint64_t seed, int size, int numColors, double shareMin, double shareMax, double slip, double gamma,
         int numLayouts, const py::object& features) {
        py::kwargs parameters;
        parameters["features"] = features;
        parameters["size"] = size;
        parameters["colors"] = numColors;
        parameters["share_min"] = shareMin;
        parameters["share_max"] = shareMax;
        parameters["slip"] = slip;
        parameters["gamma"] = gamma;
        parameters["layouts"] = numLayouts;
        return familyFromSpec(namedFamilySpec("gridworld"), seed, parameters);
      },
      py::arg("seed") = kDefaultSeed, py::arg("size") = 6, py::arg("num_colors") = 4, py::arg("share_min") = 0.3,
      py::arg("share_max") = 0.8, py::arg("slip") = 0.0, py::arg("gamma") = 0.99, py::arg("num_layouts") = 50,
      py::arg("features") = "family",
      R"(The paper's GridWorld family: num_layouts N x N grids of num_colors one-hot colour features and one
absorbing terminal; w* ~ N(0, I) normalised (docs/environments/gridworld.md). features="state": one indicator per
cell instead (d = N*N), w* the first layout's colour rewards per cell.)");

  m.def(
      "lavaworld_family",
      [](std::uint64_t seed, int size, bool walls, double gamma, double slip, int numLayouts, double lavaWallShare,
         const py::object& features) {
        py::kwargs parameters;
        parameters["features"] = features;
        parameters["size"] = size;
        parameters["walls"] = walls;
        parameters["gamma"] = gamma;
        parameters["slip"] = slip;
        parameters["layouts"] = numLayouts;
        parameters["lava_wall_share"] = lavaWallShare;
        return familyFromSpec(namedFamilySpec(walls ? "lavaworld" : "lavaworld-open"), seed, parameters);
      },
      py::arg("seed") = kDefaultSeed, py::arg("size") = 8, py::arg("walls") = true, py::arg("gamma") = 0.99,
      py::arg("slip") = 0.0, py::arg("num_layouts") = 50, py::arg("lava_wall_share") = 0.5,
      py::arg("features") = "family",
      R"(The paper's LavaWorld family: N x N boards with passable, costly lava, one goal and four lava features;
the first lava_wall_share of the layouts have a lava wall (docs/environments/lavaworld.md). features="state": one
indicator per cell inside the walls instead, w* the first layout's reward per cell.)");

  m.def(
      "parse_layout",
      [](const std::string& text, const std::string& format, const std::string& rules, int colors, double gamma,
         double slip, const std::string& name, std::vector<std::string> featureNames) {
        LayoutMdpOptions options;
        options.featureNames = std::move(featureNames);
        const auto f = layoutFormatFromString(format);
        if (!f) throwInvalid("parse_layout: format \"{}\" is not one of auto, ascii, minigrid", format);
        const auto r = layoutRulesFromString(rules);
        if (!r) throwInvalid("parse_layout: rules \"{}\" is not one of auto, gridworld, lavaworld, minigrid-lava", rules);
        // colors, γ and slip under the rule of the files kind's parameters, as a config's layout texts.
        FamilyParameters rule(familyKind("files").parameters);
        try {
          rule.set("colors", std::int64_t{colors});
          rule.set("gamma", gamma);
          rule.set("slip", slip);
        } catch (const std::invalid_argument& error) {
          throwInvalid("parse_layout: {}", error.what());
        }
        options.format = *f;
        options.rules = *r;
        options.colors = colors;
        options.gamma = gamma;
        options.slip = slip;
        options.name = name;
        return mdpFromLayoutText(text, options).mdp;
      },
      py::arg("text"), py::arg("format") = "auto", py::arg("rules") = "auto", py::arg("colors") = 4,
      py::arg("gamma") = 0.99, py::arg("slip") = 0.0, py::arg("name") = "",
      py::arg("feature_names") = std::vector<std::string>{},
      R"(The Mdp of a layout text, ASCII or Minigrid pprint_grid (docs/layout-format.md), under the cell rules of
"gridworld" (colours 0-9, colors = d), "lavaworld" or "minigrid-lava"; "auto" detects both.)");

  m.def(
      "mdp_from_transition_dict",
      [](const py::object& P, const DenseArray& featureArray, double gamma, std::optional<Vector> trueReward,
         std::optional<Vector> start, const std::string& name, std::vector<std::string> actionNames,
         std::vector<std::string> featureNames, const std::optional<std::vector<std::vector<std::int64_t>>>& labels,
         const std::optional<std::vector<std::string>>& kinds) {
        TabularMdpOptions options;
        options.labels = labelsArgument(labels, "mdp_from_transition_dict");
        options.kinds = kindsArgument(kinds, "mdp_from_transition_dict");
        options.gamma = gamma;
        options.rewardWeights = std::move(trueReward);
        options.startDistribution = std::move(start);
        options.name = name;
        options.actionNames = std::move(actionNames);
        options.featureNames = std::move(featureNames);
        return mdpFromTabularModel(tabularModelFromPython(P),
                                   matrixArgument(featureArray, "mdp_from_transition_dict: features"), options);
      },
      py::arg("P"), py::arg("features"), py::arg("gamma") = 0.99, py::kw_only(), py::arg("true_reward") = std::nullopt,
      py::arg("start") = std::nullopt, py::arg("name") = "", py::arg("action_names") = std::vector<std::string>{},
      py::arg("feature_names") = std::vector<std::string>{}, py::arg("labels") = std::nullopt,
      py::arg("kinds") = std::nullopt,
      R"(An Mdp from a Gymnasium toy-text tabular model P[s][a] = [(probability, next_state, reward, done), ...]
and a feature matrix (S, d). States entered with done are terminal; repeated next states are merged. Given
true_reward, every listed reward must equal true_reward . features[next_state] (hscot rewards the state entered);
otherwise rewards are ignored. start: the initial state distribution (default uniform over non-terminal states). labels: (x, y) per state, e.g.
(s % ncol, s // ncol) for FrozenLake, so that its questions can be drawn; kinds: what each cell is ("floor",
"goal", "failure" for a hole, "hazard", "unspecified").)");

  py::class_<SolvedEnvironment>(m, "SolvedEnvironment", "One member solved under w*.")
      .def_readonly("optimal", &SolvedEnvironment::optimal, "ValueIterationResult under w*.")
      .def_readonly("successor_features", &SolvedEnvironment::successorFeatures,
                    "psi of the tie-averaged optimal policy: Q*(s, a) = w* . psi(s, a).");
  m.def(
      "solve_family",
      [](const EnvironmentFamily& family, ThreadCount threads) { return solveFamily(family, threads.value); },
      py::arg("family"), py::arg("threads") = 0, ReleaseGil(),
      "Value iteration and successor features of every member under w* (threads = 0: every core).");
}

}  // namespace hscot::python
