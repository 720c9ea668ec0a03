#include "hscot/config/SweepConfig.hpp"

#include "CellConfigTable.hpp"
#include "TomlSection.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/learning/LearnerRegistry.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <set>
#include <utility>

namespace hscot {
namespace {

using config::Section;

constexpr int kMaxIncludeDepth = 8;

/// A teacher model as a cell-name part: "mistake-0.1", "boltzmann-2", "rational".
std::string teacherFolderTag(const TeacherModel& model) {
  std::string text = toString(model);
  std::replace(text.begin(), text.end(), ':', '-');
  return text;
}

SweepConfig parseSweep(std::string_view text, const std::string& source, const std::filesystem::path& folder,
                       int depth) {
  if (depth > kMaxIncludeDepth) throwInvalid("{}: sweep.include nests more than {} files deep", source, kMaxIncludeDepth);
  const toml::table root = config::parseToml(text, source);
  SweepConfig sweep;
  const toml::node* sweepNode = root.get("sweep");
  if (sweepNode == nullptr) {  // one cell
    sweep.cells.push_back(parseCellConfigTable(root, source, false, folder));
    return sweep;
  }
  if (!sweepNode->is_table()) throwInvalid("{}: sweep: expected a table", source);
  sweep.hasSweepTable = true;
  const Section table(sweepNode->as_table(), "sweep", source,
                      {"include", "modalities", "seeds", "teachers", "learners"});

  if (const toml::node* include = table.find("include")) {
    if (root.size() != 1 || table.find("modalities") || table.find("seeds") || table.find("teachers") ||
        table.find("learners"))
      table.fail("include", "a file that includes others holds nothing but sweep.include");
    const toml::array* list = include->as_array();
    if (list == nullptr || list->empty()) table.fail("include", "expected a non-empty array of file names");
    for (const toml::node& item : *list) {
      const auto name = item.value_exact<std::string>();
      if (!name) table.fail("include", "expected file names (strings)");
      const std::filesystem::path path = folder / *name;
      SweepConfig part = parseSweep(readTextFile(path), path.string(), path.parent_path(), depth + 1);
      for (CellConfig& cell : part.cells) sweep.cells.push_back(std::move(cell));
    }
  } else {
    const CellConfig base = parseCellConfigTable(root, source, true, folder);
    std::vector<std::vector<Modality>> settings;
    if (const toml::node* node = table.find("modalities")) {
      const toml::array* list = node->as_array();
      if (list == nullptr || list->empty()) table.fail("modalities", "expected a non-empty array of modality lists");
      for (const toml::node& entry : *list) {
        const toml::array* names = entry.as_array();
        if (names == nullptr || names->empty())
          table.fail("modalities", "each entry is a non-empty list of modality names, e.g. [\"demonstration\"]");
        std::vector<Modality> modalities;
        for (const toml::node& item : *names) {
          const auto name = item.value_exact<std::string>();
          const auto modality = name ? modalityFromString(*name) : std::nullopt;
          if (!modality)
            table.fail("modalities", fmt::format("unknown modality {}", name ? "\"" + *name + "\"" : "(not a string)"));
          for (const Modality m : modalities)
            if (m == *modality) table.fail("modalities", fmt::format("\"{}\" is listed twice in one entry", *name));
          modalities.push_back(*modality);
        }
        settings.push_back(std::move(modalities));
      }
    } else {
      settings.push_back(base.base.feedback.modalities);
    }
    if (!base.name.empty() && settings.size() > 1)
      table.fail("modalities", "cell.name names one cell: leave it empty to sweep several modality settings");
    std::vector<std::uint64_t> seeds{base.base.seed};
    if (const toml::node* node = table.find("seeds")) {
      const toml::array* list = node->as_array();
      if (list == nullptr || list->empty()) table.fail("seeds", "expected a non-empty array of seeds");
      seeds.clear();
      for (const toml::node& item : *list) {
        const auto seed = item.value_exact<std::int64_t>();
        if (!seed || *seed < 0) table.fail("seeds", "expected non-negative integers");
        seeds.push_back(static_cast<std::uint64_t>(*seed));
      }
    }
    // Teacher models (each for every modality) and learners: absent, the base cell's; present, one cell per entry,
    // named with the entry so that the cells never share a results folder.
    std::vector<std::optional<TeacherModel>> teachers{std::nullopt};
    if (const toml::node* node = table.find("teachers")) {
      const toml::array* list = node->as_array();
      if (list == nullptr || list->empty()) table.fail("teachers", "expected a non-empty array of teacher models");
      teachers.clear();
      for (const toml::node& item : *list) {
        const auto model = item.value_exact<std::string>();
        if (!model) table.fail("teachers", fmt::format("expected teacher models ({})", teacherModelForms()));
        try {
          teachers.emplace_back(parseTeacherModel(*model));
        } catch (const std::invalid_argument& error) {
          table.fail("teachers", error.what());
        }
      }
    }
    std::vector<std::optional<std::string>> learners{std::nullopt};
    if (const toml::node* node = table.find("learners")) {
      const toml::array* list = node->as_array();
      if (list == nullptr || list->empty()) table.fail("learners", "expected a non-empty array of learner names");
      learners.clear();
      for (const toml::node& item : *list) {
        const auto name = item.value_exact<std::string>();
        if (!name || findLearner(*name) == nullptr)
          table.fail("learners", fmt::format("unknown learner {} (known: {})",
                                             name ? "\"" + *name + "\"" : std::string("(not a string)"),
                                             learnerNames()));
        learners.emplace_back(*name);
      }
    }
    if (!base.name.empty() && (teachers.size() > 1 || learners.size() > 1))
      table.fail(teachers.size() > 1 ? "teachers" : "learners",
                 "cell.name names one cell: leave it empty to sweep several teachers or learners");
    for (const std::vector<Modality>& modalities : settings) {
      for (const std::optional<TeacherModel>& teacher : teachers) {
        for (const std::optional<std::string>& learner : learners) {
          for (const std::uint64_t seed : seeds) {
            CellConfig cell = base;
            cell.base.feedback.modalities = modalities;
            cell.base.seed = seed;
            std::string suffix;
            if (teacher) {
              for (const Modality m : kAllModalities) cell.base.feedback.teacher[m] = *teacher;
              suffix.append("-").append(teacherFolderTag(*teacher));
            }
            if (learner) {
              cell.learnerName = *learner;
              suffix += "-" + *learner;
            }
            try {
              cell.base.feedback.validate();
            } catch (const std::invalid_argument& error) {
              table.fail("teachers", error.what());
            }
            cell.name = cellName(cell) + suffix;
            sweep.cells.push_back(std::move(cell));
          }
        }
      }
    }
  }
  std::set<std::pair<std::string, std::uint64_t>> seen;
  for (const CellConfig& cell : sweep.cells)
    if (!seen.emplace(cellName(cell), cell.base.seed).second)
      throwInvalid("{}: cell '{}' with seed {} appears twice in the sweep", source, cellName(cell), cell.base.seed);
  return sweep;
}

}  // namespace

SweepConfig parseSweepConfig(std::string_view text, std::string_view source, const std::filesystem::path& folder) {
  return parseSweep(text, std::string(source), folder, 0);
}

SweepConfig readSweepConfig(const std::filesystem::path& path) {
  return parseSweep(readTextFile(path), path.string(), path.parent_path(), 0);
}

std::vector<std::uint64_t> parseSeedList(std::string_view text) {
  std::vector<std::uint64_t> seeds;
  // An entry is a seed or a range FIRST-LAST; an error names the whole value and the entry ("-1": a range without its
  // first seed, not a negative seed).
  const auto number = [&](std::string_view digits, std::string_view entry) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
      throwInvalid("--seeds '{}': '{}' is not a seed or a range of seeds (expected integers in [0, 2^64 - 1] and "
                   "ranges FIRST-LAST separated by commas, e.g. 1337,1340 or 1337-1346)",
                   text, entry);
    return value;
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    if (dash == std::string_view::npos) {
      seeds.push_back(number(part, part));
    } else {
      const std::uint64_t first = number(part.substr(0, dash), part);
      const std::uint64_t last = number(part.substr(dash + 1), part);
      if (last < first || last - first > 1'000'000) throwInvalid("--seeds: '{}' is not an increasing range", part);
      for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
    }
    start = comma + 1;
  }
  return seeds;
}

}  // namespace hscot
