// hscot._hscot: the compiled part of the Python package hscot (python/hscot/__init__.py re-exports it).
#include "Bindings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace hscot::python {

py::object toPython(const nlohmann::ordered_json& value) {
  switch (value.type()) {
    case nlohmann::ordered_json::value_t::null: return py::none();
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float: {
      // As in the files: nlohmann::json writes a NaN or an infinity as null.
      const double number = value.get<double>();
      if (!std::isfinite(number)) return py::none();
      return py::float_(number);
    }
    case nlohmann::ordered_json::value_t::string: return py::str(value.get_ref<const std::string&>());
    case nlohmann::ordered_json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(toPython(item));
      return list;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict dict;  // keeps insertion order, as the file does
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = toPython(item);
      return dict;
    }
    case nlohmann::ordered_json::value_t::binary:
    case nlohmann::ordered_json::value_t::discarded: break;
  }
  throw std::invalid_argument("toPython: a JSON value of an unsupported type");
}

py::object toPython(const nlohmann::json& value) { return toPython(nlohmann::ordered_json(value)); }

int candidateRowDimension(const CandidateAtoms& candidates) {
  for (const EnvironmentCandidates& environment : candidates.environments)
    for (const Atom& atom : environment.atoms)
      if (!atom.rows.empty()) return static_cast<int>(atom.rows.front().size());
  return 0;
}

Modality modalityNamed(std::string_view name) {
  if (const auto modality = modalityFromString(name)) return *modality;
  throw std::invalid_argument(fmt::format(
      "unknown modality '{}' (expected demonstration, comparison, estop or correction)", name));
}

}  // namespace hscot::python

PYBIND11_MODULE(_hscot, module) {
  using namespace hscot::python;
  module.doc() =
      "hscot: machine teaching of reward functions across many environments and feedback modalities.\n\n"
      "The compiled library: environments and MDPs, value iteration and successor features, feedback generation,\n"
      "constraint sets and the constraint universe, redundancy removal and G(D), the teachers (HSCOT and its\n"
      "baselines), the max-margin learner, regret evaluation, and whole experiment cells and sweeps.";
  module.attr("__version__") = HSCOT_VERSION;
  // std::invalid_argument (bad input anywhere in the library) becomes hscot.HscotError, a ValueError.
  py::register_exception<std::invalid_argument>(module, "HscotError", PyExc_ValueError);
  bindMdp(module);
  bindEnvironments(module);
  bindFeedback(module);
  bindConstraints(module);
  bindTeaching(module);
  bindLearning(module);
  bindExperiment(module);
}
