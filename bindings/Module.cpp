// hscot._hscot: the compiled part of the Python package hscot (python/hscot/__init__.py re-exports it).
#include "Bindings.hpp"

#include <fmt/format.h>

#include "hscot/core/Error.hpp"
#include "hscot/core/PrintableText.hpp"

#include <cmath>
#include <new>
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

CostLimits costLimits(std::optional<double> maxMemoryGib, std::optional<double> maxWork, std::string_view where) {
  CostLimits limits;
  limits.memoryOption = "max_memory=GIB";
  limits.workOption = "max_work=STEPS";
  if (maxMemoryGib) {
    if (!(std::isfinite(*maxMemoryGib) && *maxMemoryGib > 0.0))
      throwInvalid("{}: max_memory: {:.6g} is not a positive number of GiB", where, *maxMemoryGib);
    limits.memoryBytes = *maxMemoryGib * 1024.0 * 1024.0 * 1024.0;
  }
  if (maxWork) {
    if (!(std::isfinite(*maxWork) && *maxWork > 0.0))
      throwInvalid("{}: max_work: {:.6g} is not a positive number of steps", where, *maxWork);
    limits.workSteps = *maxWork;
  }
  return limits;
}

int candidateRowDimension(const CandidateAtoms& candidates) {
  for (const EnvironmentCandidates& environment : candidates.environments)
    for (const Atom& atom : environment.atoms)
      if (!atom.rows.empty()) return static_cast<int>(atom.rows.front().size());
  return 0;
}

Matrix matrixArgument(const DenseArray& array, std::string_view what) {
  if (array.ndim() != 2) {
    std::string shape;
    for (py::ssize_t k = 0; k < array.ndim(); ++k) shape += fmt::format("{}{}", k ? ", " : "", array.shape(k));
    throwInvalid("{}: expected a 2-D array, got {} dimension{} (shape ({}{}))", what, array.ndim(),
                 array.ndim() == 1 ? "" : "s", shape, array.ndim() == 1 ? "," : "");
  }
  const auto view = array.unchecked<2>();
  Matrix out(static_cast<Eigen::Index>(array.shape(0)), static_cast<Eigen::Index>(array.shape(1)));
  for (py::ssize_t i = 0; i < array.shape(0); ++i)
    for (py::ssize_t j = 0; j < array.shape(1); ++j) out(i, j) = view(i, j);
  return out;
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
  // Every other exception of the library (an exhausted allocation, a JSON library error, a runtime failure) becomes
  // HscotError too, with its message made printable; pybind11's own exceptions (casts, StopIteration) pass through.
  static py::exception<std::invalid_argument> hscotError(module, "HscotError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::bad_alloc&) {
      hscotError("out of memory (the arguments ask for more than this machine has)");
    } catch (const std::exception& error) {
      hscotError(hscot::printableText(error.what()).c_str());
    }
  });
  bindMdp(module);
  bindEnvironments(module);
  bindFeedback(module);
  bindConstraints(module);
  bindTeaching(module);
  bindLearning(module);
  bindExperiment(module);
  bindQueries(module);
  bindOptions(module);
}
