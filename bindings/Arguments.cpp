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

}  // namespace hscot::python
