// Python bindings of the learners' and teachers' option tables (core/OptionTable.hpp): the specs, their Markdown table,
// and the conversion of Python keyword values.
#include "Bindings.hpp"

#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

namespace hscot::python {
namespace {

py::object pythonValue(const OptionValue& value) {
  switch (value.index()) {
    case 1: return py::bool_(std::get<bool>(value));
    case 2: return py::int_(std::get<std::int64_t>(value));
    case 3: return py::float_(std::get<double>(value));
    default: return py::none();
  }
}

constexpr std::string_view kTypeNames[] = {"bool", "int", "float", "float | None"};

/// [{name, type, default, min, min_open, max, max_open, range, doc, <owners>, keyword, echo}, ...].
py::list optionSpecs(std::span<const OptionState> options, const char* owners) {
  py::list out;
  for (const OptionState& option : options) {
    const OptionInfo& info = option.info;
    py::dict spec;
    spec["name"] = info.name;
    spec["type"] = kTypeNames[static_cast<std::size_t>(info.type)];
    spec["default"] = pythonValue(option.defaultValue);
    spec["min"] = info.min ? py::object(py::float_(info.min->value)) : py::object(py::none());
    spec["min_open"] = info.min && info.min->open;
    spec["max"] = info.max ? py::object(py::float_(info.max->value)) : py::object(py::none());
    spec["max_open"] = info.max && info.max->open;
    spec["range"] = optionRange(info);
    spec["doc"] = info.doc;
    py::list names;
    for (const std::string_view owner : option.owners) names.append(py::str(std::string(owner)));
    spec[owners] = names;
    spec["keyword"] = info.keyword;
    spec["echo"] = info.echo == OptionEcho::Always ? "always" : "when-set";
    out.append(spec);
  }
  return out;
}

std::vector<OptionState> learnerStates() { return optionStates(learnerOptions(), LearnerOptions{}); }
std::vector<OptionState> teacherStates() { return optionStates(teacherOptions(), TeacherOptions{}); }

}  // namespace

std::string pythonTypeName(py::handle value) {
  if (value.is_none()) return "None";
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

std::optional<OptionValue> optionArgument(py::handle value, std::string_view what) {
  if (value.is_none()) return OptionValue(std::monostate{});
  if (py::isinstance<py::bool_>(value)) return OptionValue(value.cast<bool>());
  if (py::isinstance<py::float_>(value)) return OptionValue(value.cast<double>());
  if (PyIndex_Check(value.ptr())) {  // int, numpy integers
    const auto number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (!number) throw py::error_already_set();
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
    if (overflow != 0) throwInvalid("{}: {} is out of range", what, py::repr(number).cast<std::string>());
    return OptionValue(std::int64_t{integer});
  }
  return std::nullopt;
}

std::string keywordLines(std::span<const OptionState> options) {
  std::string out;
  for (const OptionState& option : options) {
    if (!option.info.keyword) continue;
    std::string owners;
    for (const std::string_view owner : option.owners) owners += fmt::format("{}{}", owners.empty() ? "" : ", ", owner);
    const std::string range = optionRange(option.info);
    out += fmt::format("  {}={}{} ({}): {}\n", option.info.name, formatOptionValue(option.defaultValue),
                       range.empty() ? "" : " in " + range, owners, option.info.doc);
  }
  return out;
}

void bindOptions(py::module_& m) {
  m.def(
      "learner_options", [] { return optionSpecs(learnerStates(), "learners"); },
      R"(The learners' options: the [learner] keys of configs besides objective, and the keywords of learn_reward.

One dict per option, in the order result files echo them: name, type ("bool", "int", "float", or "float | None" for
one that may be unset), default, the bounds min and max (None: unbounded; min_open, max_open: the end excluded),
range as errors write it, doc, learners (the learners that read it), keyword (a keyword of learn_reward; False for a
cell's setting) and echo ("always", or "when-set": in a result file's config only when not the default).)");
  m.def(
      "teacher_options", [] { return optionSpecs(teacherStates(), "teachers"); },
      R"(The teachers' options: the [teaching] keys of configs besides methods.

One dict per option, as learner_options() gives them, with teachers (the teachers that read it) for learners.)");
  m.def(
      "options_markdown",
      [](const std::string& section) {
        if (section == "learner") return optionsMarkdown(section, learnerStates());
        if (section == "teaching") return optionsMarkdown(section, teacherStates());
        throwInvalid("options_markdown: section \"{}\" has no option table (expected learner or teaching)", section);
      },
      py::arg("section"),
      R"(The Markdown table of a config section's options ("learner" or "teaching"), as docs/configs.md shows it.

Columns: key, default, range, read by (the learners or teachers that declare it), meaning.)");
}

}  // namespace hscot::python
