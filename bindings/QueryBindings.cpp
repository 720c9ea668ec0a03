// Python bindings of the queries stage (docs/queries.md): a teaching set exported as questions for people, answers
// learnt from, simulated respondents, and the next questions of a question pool. The same library calls as `hscot
// queries export|next` and `hscot answers import|simulate`, writing the same files.
//
// Arguments are taken as Python objects and checked here, so a wrong type or a number out of the CLI's range is a
// one-line HscotError naming the argument (pybind11's conversion raises a many-line TypeError instead).
#include "Bindings.hpp"

#include "hscot/config/CellConfig.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/feedback/TeacherModel.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <pybind11/stl.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot::python {
namespace {

// The CLI's limits (apps/hscot/OptionChecks.hpp and the options of QueriesCommand.cpp).
constexpr std::uint64_t kQueryMaxSeed = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kQueryMaxRun = 1'000'000;
constexpr std::uint64_t kQueryMaxBatch = 10'000;

std::string queryTypeName(py::handle value) {
  return py::str(py::type::of(value).attr("__name__")).cast<std::string>();
}

std::uint64_t querySeed(py::handle value, std::string_view what) { return integerArgument(value, what, 0, kQueryMaxSeed); }

/// None, or a number (an int or a float, not a bool): max_memory and max_work.
std::optional<double> queryLimit(py::handle value, std::string_view what) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
    throwInvalid("{}: expected a number or None, got {}", what, queryTypeName(value));
  return value.cast<double>();
}

CostLimits queryLimits(py::handle maxMemory, py::handle maxWork) {
  return costLimits(queryLimit(maxMemory, "export_queries: max_memory"), queryLimit(maxWork, "export_queries: max_work"),
                    "export_queries");
}


bool queryFlag(py::handle value, std::string_view what) {
  if (!py::isinstance<py::bool_>(value)) throwInvalid("{}: expected True or False, got {}", what, queryTypeName(value));
  return value.cast<bool>();
}

std::string queryText(py::handle value, std::string_view what) {
  if (!py::isinstance<py::str>(value)) throwInvalid("{}: expected a string, got {}", what, queryTypeName(value));
  return value.cast<std::string>();
}

/// A str or os.PathLike naming a non-empty path.
std::filesystem::path queryPath(py::handle value, std::string_view what) {
  if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__"))
    throwInvalid("{}: expected a path (str or os.PathLike), got {}", what, queryTypeName(value));
  const py::object text = py::module_::import("os").attr("fspath")(value);
  if (!py::isinstance<py::str>(text)) throwInvalid("{}: expected a path of text, got {}", what, queryTypeName(text));
  std::string path = text.cast<std::string>();
  if (path.empty()) throwInvalid("{}: the path is empty", what);
  return std::filesystem::path(std::move(path));
}

py::list queryLines(const std::vector<std::string>& lines) {
  py::list list;
  for (const std::string& line : lines) list.append(line);
  return list;
}

}  // namespace

void bindQueries(py::module_& m) {
  // The arguments are objects (checked above), so each docstring states the typed signature itself.
  py::options signatures;
  signatures.disable_function_signatures();
  m.def(
      "export_queries_file",
      [](const py::object& path, const py::object& out, const py::object& method, const py::object& run,
         const py::object& cell, const py::object& seed, const py::object& threads, const py::object& pictures,
         const py::object& maxMemory, const py::object& maxWork) {
        QueryExportRequest request;
        request.limits = queryLimits(maxMemory, maxWork);
        request.input = queryPath(path, "export_queries: source").string();
        request.out = queryPath(out, "export_queries: out");
        request.method = queryText(method, "export_queries: method");
        request.run = integerArgument(run, "export_queries: run", 0, kQueryMaxRun);
        if (!cell.is_none()) request.cell = queryText(cell, "export_queries: cell");
        if (!seed.is_none()) request.seed = querySeed(seed, "export_queries: seed");
        request.threads = threadsArgument(threads, "export_queries: threads");
        request.pictures = queryFlag(pictures, "export_queries: pictures");
        std::vector<std::string> lines;
        {
          const py::gil_scoped_release release;
          lines = exportQueryFolder(request);
        }
        return queryLines(lines);
      },
      py::arg("path"), py::arg("out"), py::kw_only(), py::arg("method") = "hscot", py::arg("run") = 0,
      py::arg("cell") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
      py::arg("pictures") = true, py::arg("max_memory") = py::none(), py::arg("max_work") = py::none(),
      "export_queries_file(path: str | os.PathLike, out: str | os.PathLike, *, method: str = 'hscot', run: int = 0, "
      "cell: str | None = None, seed: int | None = None, threads: int = 0, pictures: bool = True, "
      "max_memory: float | None = None, max_work: float | None = None) -> list[str]\n\n"
      R"(export_queries for a result file (.json: its cell run again and checked) or a config file (.toml).

cell and seed choose the cell of a config with several; max_memory (GiB) and max_work (steps) raise the limits of the
cell's run (docs/configs.md "Cost limits"); returns the lines `hscot queries export` prints.)");
  m.def(
      "export_queries_toml",
      [](const py::object& text, const py::object& source, const py::object& out, const py::object& family,
         const py::object& method, const py::object& run, const py::object& seed, const py::object& threads,
         const py::object& pictures, const py::object& maxMemory, const py::object& maxWork) {
        CellConfig config = parseCellConfig(queryText(text, "export_queries: text"),
                                            queryText(source, "export_queries: source"));
        config.base.limits = queryLimits(maxMemory, maxWork);
        if (!family.is_none()) {
          if (!py::isinstance<EnvironmentFamily>(family))
            throwInvalid("export_queries: family: expected an EnvironmentFamily, got {}", queryTypeName(family));
          config.base.given = family.cast<std::shared_ptr<EnvironmentFamily>>();
        }
        const std::filesystem::path folder = queryPath(out, "export_queries: out");
        const std::string name = queryText(method, "export_queries: method");
        const std::size_t trial = integerArgument(run, "export_queries: run", 0, kQueryMaxRun);
        if (!seed.is_none()) config.base.seed = querySeed(seed, "export_queries: seed");
        config.base.threads = threadsArgument(threads, "export_queries: threads");
        const bool draw = queryFlag(pictures, "export_queries: pictures");
        std::vector<std::string> lines;
        {
          const py::gil_scoped_release release;
          lines = exportQueryFolder(config, name, trial, folder, draw);
        }
        return queryLines(lines);
      },
      py::arg("text"), py::arg("source"), py::arg("out"), py::kw_only(), py::arg("family") = py::none(),
      py::arg("method") = "hscot", py::arg("run") = 0, py::arg("seed") = py::none(), py::arg("threads") = 0,
      py::arg("pictures") = true, py::arg("max_memory") = py::none(), py::arg("max_work") = py::none(),
      "export_queries_toml(text: str, source: str, out: str | os.PathLike, *, family: EnvironmentFamily | None = None, "
      "method: str = 'hscot', run: int = 0, seed: int | None = None, threads: int = 0, pictures: bool = True, "
      "max_memory: float | None = None, max_work: float | None = None) -> list[str]\n\n"
      R"(export_queries for a cell config given as TOML text (and a family object in place of its environments).

The cell is run, then its teaching set exported (queries.json records the source as a config without a file).)");

  m.def(
      "import_answers",
      [](const py::object& folder, const py::object& answers, const py::object& out, const py::object& learner,
         const py::object& seed, const py::object& threads, const py::object& volume, const py::object& pool) {
        const std::filesystem::path dir = queryPath(folder, "import_answers: folder");
        std::vector<std::filesystem::path> sheets;
        if (py::isinstance<py::list>(answers) || py::isinstance<py::tuple>(answers)) {
          for (const py::handle item : answers)
            sheets.push_back(queryPath(item, "import_answers: answers[" + std::to_string(sheets.size()) + "]"));
          if (sheets.empty()) throwInvalid("import_answers: answers: the list is empty");
        } else {
          sheets.push_back(queryPath(answers, "import_answers: answers"));
        }
        const std::filesystem::path file = queryPath(out, "import_answers: out");
        AnswerLearningOptions options;
        options.learner = queryText(learner, "import_answers: learner");
        (void)learnerNamed(options.learner);  // an unknown learner is an error before anything is read
        options.pool = parseAnswerPooling(queryText(pool, "import_answers: pool"));
        options.seed = querySeed(seed, "import_answers: seed");
        options.threads = threadsArgument(threads, "import_answers: threads");
        options.volume = queryFlag(volume, "import_answers: volume");
        nlohmann::ordered_json json;
        {
          const py::gil_scoped_release release;
          json = toJson(importAnswerFiles(dir, sheets, file, options));
        }
        return toPython(json);
      },
      py::arg("folder"), py::arg("answers"), py::arg("out"), py::kw_only(), py::arg("learner") = "max-margin",
      py::arg("seed") = 1, py::arg("threads") = 0, py::arg("volume") = true, py::arg("pool") = "all",
      "import_answers(folder: str | os.PathLike, answers: str | os.PathLike | list[str | os.PathLike], "
      "out: str | os.PathLike, *, learner: str = 'max-margin', seed: int = 1, threads: int = 0, volume: bool = True, "
      "pool: str = 'all') -> dict\n\n"
      R"(Learns a reward from answers to a folder's queries and writes out (LEARNED.json), as `hscot answers import`.

answers is one answers file or a list of them, one per respondent; pool ("all", "majority" or "noise-weighted") says
how several respondents' answers become one reward. Returns the file's contents as a dict: the answers with their
rows, the learner's weights and status, G(D) (unless volume=False), the blind spots, with a known reward agreement
and regret, and per respondent ("respondents") and between them ("agreement": Krippendorff's alpha). In a question
pool the answers are added to folder/answered.json. A bad answers file raises HscotError and writes nothing.)");
  m.def(
      "simulate_answers",
      [](const py::object& folder, const py::object& out, const py::object& teacher, const py::object& seed) {
        const std::filesystem::path dir = queryPath(folder, "simulate_answers: folder");
        const std::filesystem::path file = queryPath(out, "simulate_answers: out");
        const TeacherModel model = parseTeacherModel(queryText(teacher, "simulate_answers: teacher"));
        const std::uint64_t stream = querySeed(seed, "simulate_answers: seed");
        nlohmann::ordered_json json;
        {
          const py::gil_scoped_release release;
          json = answerSheetJson(simulateAnswerFile(dir, model, stream, file));
        }
        return toPython(json);
      },
      py::arg("folder"), py::arg("out"), py::kw_only(), py::arg("teacher") = "rational", py::arg("seed") = 1,
      "simulate_answers(folder: str | os.PathLike, out: str | os.PathLike, *, teacher: str = 'rational', "
      "seed: int = 1) -> dict\n\n"
      R"(Answers a folder's queries as a simulated respondent, as `hscot answers simulate`.

The respondent has the true reward of folder/design.json and the teacher model teacher: "rational",
"boltzmann:BETA" or "mistake:P". Writes the answers file out and returns it as a dict; the same seed gives the same
answers.)");
  m.def(
      "next_queries",
      [](const py::object& folder, const py::object& strategy, const py::object& batch, const py::object& seed,
         const py::object& pictures, const py::object& learner) {
        const std::filesystem::path dir = queryPath(folder, "next_queries: folder");
        const std::string name = queryText(strategy, "next_queries: strategy");
        const std::string estimator = queryText(learner, "next_queries: learner");
        if (findLearner(estimator) == nullptr)
          throwInvalid("next_queries: learner: unknown learner \"{}\" (known: {})", estimator, learnerNames());
        const std::size_t count = integerArgument(batch, "next_queries: batch", 1, kQueryMaxBatch);
        const std::uint64_t stream = querySeed(seed, "next_queries: seed");
        const bool draw = queryFlag(pictures, "next_queries: pictures");
        std::vector<std::string> ids;
        {
          const py::gil_scoped_release release;
          const NextQueries next = askNextQueries(dir, name, count, stream, draw, nullptr, estimator);
          for (const Query& query : next.batch.queries) ids.push_back(query.id);
        }
        return ids;
      },
      py::arg("folder"), py::kw_only(), py::arg("strategy") = "volume-removal", py::arg("batch") = 5,
      py::arg("seed") = 1, py::arg("pictures") = true, py::arg("learner") = "max-margin",
      "next_queries(folder: str | os.PathLike, *, strategy: str = 'volume-removal', batch: int = 5, seed: int = 1, "
      "pictures: bool = True, learner: str = 'max-margin') -> list[str]\n\n"
      R"(Picks the next questions of a question pool (export_queries(method="candidates")), as `hscot queries next`.

Writes them as folder/queries.json (with index.html and pictures) and returns their ids in asking order.
strategy: one of query_strategies(). learner: the learner of the estimate the strategy reads (as `hscot queries
next --learner`, e.g. "robust-em").)");
  m.def(
      "query_strategies",
      [] {
        std::vector<std::string> names;
        for (const QueryStrategyEntry& entry : queryStrategyRegistry()) names.emplace_back(entry.name);
        return names;
      },
      "query_strategies() -> list[str]\n\n"
      R"(The names of the strategies next_queries can use, in the registry's order.

random, volume-removal, max-min and hscot-estimate (include/hscot/queries/ActiveQueries.hpp describes each).)");
}

}  // namespace hscot::python
