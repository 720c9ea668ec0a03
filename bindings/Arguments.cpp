// Python arguments checked as the CLI checks its options (bindings/Bindings.hpp).
#include "Bindings.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"

namespace hscot::python {

std::uint64_t integerArgument(py::handle value, std::string_view what, std::uint64_t lowest, std::uint64_t highest) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throwInvalid("{}: expected an integer, got {}", what, pythonTypeName(value));
  const auto number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!number) throw py::error_already_set();
  if (number < py::int_(lowest) || number > py::int_(highest))
    throwInvalid("{}: {} is out of range [{}, {}]", what, py::repr(number).cast<std::string>(), lowest, highest);
  return number.cast<std::uint64_t>();
}

unsigned threadsArgument(py::handle value, std::string_view what) {
  return static_cast<unsigned>(integerArgument(value, what, 0, kMaxThreads));
}

std::vector<StateLabel> labelsArgument(const std::optional<std::vector<std::vector<std::int64_t>>>& labels,
                                       std::string_view what) {
  std::vector<StateLabel> out;
  if (!labels) return out;
  out.reserve(labels->size());
  for (std::size_t s = 0; s < labels->size(); ++s) {
    const std::vector<std::int64_t>& l = (*labels)[s];
    if (l.size() != 2 && l.size() != 3)
      throwInvalid("{}: labels[{}] has {} entries, expected (x, y) or (x, y, direction)", what, s, l.size());
    for (std::size_t k = 0; k < 2; ++k)
      if (l[k] < 0 || l[k] > kMaxLabelCoordinate)
        throwInvalid("{}: labels[{}][{}] is {}, expected 0..{}", what, s, k, l[k], kMaxLabelCoordinate);
    const std::int64_t direction = l.size() == 3 ? l[2] : -1;
    if (direction < -1 || direction > 3)
      throwInvalid("{}: labels[{}][2] is {}, expected a direction −1 (none) or 0..3", what, s, direction);
    out.push_back({static_cast<int>(l[0]), static_cast<int>(l[1]), static_cast<int>(direction)});
  }
  return out;
}

std::vector<StateKind> kindsArgument(const std::optional<std::vector<std::string>>& kinds, std::string_view what) {
  std::vector<StateKind> out;
  if (!kinds) return out;
  out.reserve(kinds->size());
  for (std::size_t s = 0; s < kinds->size(); ++s) {
    const std::optional<StateKind> kind = stateKindFromString((*kinds)[s]);
    if (!kind)
      throwInvalid("{}: kinds[{}] is '{}', expected one of {} or unspecified", what, s, (*kinds)[s], stateKindNames());
    out.push_back(*kind);
  }
  return out;
}

}  // namespace hscot::python
