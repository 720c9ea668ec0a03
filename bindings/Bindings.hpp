#pragma once
// Shared pieces of the Python module (hscot._hscot): one bind function per stage, and the conversions they share.
// Conventions, for every binding:
//   - vectors and matrices are numpy arrays (copies; a matrix is row i = one state, constraint or trajectory);
//   - enums are their config names as strings ("demonstration", "max-margin", ...), never integers;
//   - bad input raises hscot.HscotError (a ValueError) with the library's message;
//   - calls that can take long (solving, feedback generation, LPs, whole cells) release the GIL.

#include "hscot/config/CostLimits.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/OptionTable.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/Modality.hpp"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hscot::python {

namespace py = pybind11;

/// Releases the GIL for the duration of a bound call (arguments are converted before, results after).
using ReleaseGil = py::call_guard<py::gil_scoped_release>;

/// A JSON value as json.loads would give it from the file nlohmann::json writes (dict, list, str, int, float, bool,
/// None; a NaN or infinite number is None, as the file writes null).
[[nodiscard]] py::object toPython(const nlohmann::json& value);
[[nodiscard]] py::object toPython(const nlohmann::ordered_json& value);

/// The elements of a member vector of `self` as a Python list of views that keep `self` alive (no copies).
template <typename Owner, typename Element>
[[nodiscard]] py::list referenceList(py::object self, const std::vector<Element> Owner::*member) {
  const Owner& owner = self.cast<const Owner&>();
  py::list list;
  for (const Element& element : owner.*member)
    list.append(py::cast(&element, py::return_value_policy::reference_internal, self));
  return list;
}

/// What a run may use, from the keywords max_memory (GiB) and max_work (steps); None keeps the default
/// (config/CostLimits.hpp). A refusal names the keywords. Throws std::invalid_argument "<where>: max_memory: ..." for
/// a value that is not a positive finite number.
[[nodiscard]] CostLimits costLimits(std::optional<double> maxMemoryGib, std::optional<double> maxWork,
                                    std::string_view where);

/// d of the candidates' rows (that of the first atom row), or 0 when they hold no atom.
[[nodiscard]] int candidateRowDimension(const CandidateAtoms& candidates);

/// A numpy array as given, converted to doubles (C order) but not reshaped: matrixArgument checks a matrix's dimensions.
using DenseArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The 2-D array as a Matrix. A 1-D array is an error naming `what` ("learn_reward: rows"), never a d = 1 matrix.
[[nodiscard]] Matrix matrixArgument(const DenseArray& array, std::string_view what);

/// The modality called `name`; throws std::invalid_argument listing the names.
[[nodiscard]] Modality modalityNamed(std::string_view name);

/// State labels from Python: a sequence of (x, y) or (x, y, direction) per state (None: no labels); state kinds: one
/// of "floor", "goal", "failure", "hazard", "unspecified" per state (None: none). Errors name `what` and the entry.
[[nodiscard]] std::vector<StateLabel> labelsArgument(const std::optional<std::vector<std::vector<std::int64_t>>>& labels,
                                                     std::string_view what);
[[nodiscard]] std::vector<StateKind> kindsArgument(const std::optional<std::vector<std::string>>& kinds,
                                                   std::string_view what);

/// A Python value given for an option (core/OptionTable.hpp): None (unset), a bool, an int (or anything with
/// __index__; beyond 64 bits an error "<what>: N is out of range"), a float; nullopt for any other type.
[[nodiscard]] std::optional<OptionValue> optionArgument(py::handle value, std::string_view what);

/// The Python type's name of a value, for errors: "str", "list", "None".
[[nodiscard]] std::string pythonTypeName(py::handle value);

/// An integer (an int or anything with __index__, not a bool) in [lowest, highest]; otherwise std::invalid_argument
/// "<what>: expected an integer, got str" or "<what>: N is out of range [lowest, highest]", as the CLI says it.
[[nodiscard]] std::uint64_t integerArgument(py::handle value, std::string_view what, std::uint64_t lowest,
                                            std::uint64_t highest);
/// A thread count as the CLI's --threads takes it: 0 (every core) to kMaxThreads.
[[nodiscard]] unsigned threadsArgument(py::handle value, std::string_view what);

/// The type of every binding's `threads` argument: converted by threadsArgument, so that a count the CLI refuses
/// (negative, above kMaxThreads, not an integer) is a one-line HscotError here too, not a TypeError or a wrap-around.
struct ThreadCount {
  unsigned value = 0;
};

/// Sets the option `name` of `list` in `target` from a Python value, checked as a config's value is. Throws
/// std::invalid_argument "<where>: <name>: <problem>", or "<where>: unknown keyword ..." for a name that is not a
/// keyword option of the list.
template <typename Options>
void applyKeyword(const OptionList<Options>& list, const std::string& name, py::handle value, Options& target,
                  std::string_view where) {
  const DeclaredOption<Options>* option = findOption(list, name);
  if (option == nullptr || !option->spec.keyword)
    throw std::invalid_argument(unknownKeywordMessage(where, name, optionStates(list, target)));
  const std::optional<OptionValue> given = optionArgument(value, fmt::format("{}: {}", where, name));
  const bool unsetNotAllowed = value.is_none() && option->spec.info().type != OptionType::OptionalDouble;
  if (!given || unsetNotAllowed)
    throwInvalid("{}: {}: expected {}, got {}", where, name, optionExpectation(option->spec.info().type),
                 pythonTypeName(value));
  if (const std::string problem = assignOption(option->spec, *given, target); !problem.empty())
    throwInvalid("{}: {}: {}", where, name, problem);
}

/// Every keyword of `keywords` applied by applyKeyword.
template <typename Options>
void applyKeywords(const OptionList<Options>& list, const py::kwargs& keywords, Options& target,
                   std::string_view where) {
  for (const auto& [key, value] : keywords) applyKeyword(list, py::str(key).cast<std::string>(), value, target, where);
}

/// "  name=default in range (owners): doc" for each keyword option, one line each: a docstring's list of keywords.
[[nodiscard]] std::string keywordLines(std::span<const OptionState> options);

void bindMdp(py::module_& module);
void bindEnvironments(py::module_& module);
void bindFeedback(py::module_& module);
void bindConstraints(py::module_& module);
void bindTeaching(py::module_& module);
void bindLearning(py::module_& module);
void bindExperiment(py::module_& module);
void bindQueries(py::module_& module);
void bindOptions(py::module_& module);

}  // namespace hscot::python

namespace pybind11::detail {
template <>
struct type_caster<hscot::python::ThreadCount> {
  PYBIND11_TYPE_CASTER(hscot::python::ThreadCount, const_name("int"));
  bool load(handle source, bool /*convert*/) {
    value.value = hscot::python::threadsArgument(source, "threads");  // throws: HscotError, not "no overload"
    return true;
  }
  static handle cast(const hscot::python::ThreadCount& count, return_value_policy, handle) {
    return PyLong_FromUnsignedLong(count.value);
  }
};
}  // namespace pybind11::detail
