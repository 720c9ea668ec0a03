#include "hscot/sweep/SweepSlurmScript.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <vector>

namespace hscot {
namespace {

/// `text` with every character outside [A-Za-z0-9_.-] replaced by '_'.
std::string safeName(std::string_view text) {
  std::string name;
  for (const char c : text)
    name += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ? c : '_';
  return name;
}

void requireAbsolute(const std::filesystem::path& path, std::string_view what) {
  if (!path.is_absolute()) throwInvalid("slurm: {} '{}' must be an absolute path", what, path.string());
}

}  // namespace

std::string shellQuote(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::uint64_t parseSlurmTime(std::string_view text) {
  const auto fail = [&] {
    throwInvalid("--time: expected a positive limit as minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S, got '{}'", text);
  };
  // Fields of at most 9 digits, so that the total cannot overflow.
  const auto number = [&](std::string_view part) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || part.size() > 9 || error != std::errc() || end != part.data() + part.size()) fail();
    return value;
  };
  std::uint64_t days = 0;
  std::string_view clock = text;
  const std::size_t dash = text.find('-');
  const bool hasDays = dash != std::string_view::npos;
  if (hasDays) {
    days = number(text.substr(0, dash));
    clock = text.substr(dash + 1);
  }
  std::vector<std::uint64_t> fields;
  for (std::size_t start = 0;;) {
    const std::size_t colon = clock.find(':', start);
    fields.push_back(number(clock.substr(start, colon == std::string_view::npos ? colon : colon - start)));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (fields.size() > 3) fail();
  // Fields after the first: minutes and seconds below 60, hours (after days) below 24.
  for (std::size_t i = 1; i < fields.size(); ++i)
    if (fields[i] >= 60) fail();
  std::uint64_t seconds = 0;
  if (hasDays) {
    if (fields[0] >= 24) fail();
    seconds = days * 86'400 + fields[0] * 3'600 + (fields.size() > 1 ? fields[1] * 60 : 0) +
              (fields.size() > 2 ? fields[2] : 0);
  } else if (fields.size() == 1) {
    seconds = fields[0] * 60;                                      // M
  } else if (fields.size() == 2) {
    seconds = fields[0] * 60 + fields[1];                          // M:S
  } else {
    seconds = fields[0] * 3'600 + fields[1] * 60 + fields[2];      // H:M:S
  }
  if (seconds == 0) fail();
  return seconds;
}

std::filesystem::path slurmScriptPath(const std::filesystem::path& out) { return out / "slurm" / "sweep.sbatch"; }

std::string slurmArrayScript(const SlurmScriptOptions& options) {
  if (options.shards < 1) throwInvalid("--array {} must be at least 1", options.shards);
  if (options.cpus < 1) throwInvalid("--cpus {} must be at least 1", options.cpus);
  (void)parseSlurmTime(options.time);
  for (const char c : options.partition)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ','))
      throwInvalid("--partition: '{}' is not a partition name (letters, digits, '_', '-', '.', ',')",
                   options.partition);
  requireAbsolute(options.hscot, "the hscot binary");
  requireAbsolute(options.config, "the config");
  requireAbsolute(options.out, "the results folder");

  // #SBATCH lines are not shell words: the log path must not need quoting, and '%' is sbatch's escape character.
  std::string logs;
  for (const char c : (options.out / "slurm").string()) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == '\'' || c == '\\')
      throwInvalid("--out: '{}' holds whitespace, a quote or a backslash, which an #SBATCH line cannot hold",
                   options.out.string());
    logs += c == '%' ? std::string("%%") : std::string(1, c);
  }

  std::string script = "#!/bin/bash\n";
  script += "# An hscot sweep as a Slurm job array, written by `hscot slurm`: array task I runs shard I,\n";
  script += fmt::format("# `hscot run --shard I/{}`. Every shard writes into the same results folder and skips the\n",
                        options.shards);
  script += "# cells already finished there, so submitting again runs only what is missing.\n";
  script += "# Submit: sbatch THIS_FILE    (some shards only: sbatch --array=3,7 THIS_FILE)\n";
  script += fmt::format("#SBATCH --job-name={}\n", safeName(options.jobName.empty() ? "hscot-sweep" : options.jobName));
  script += fmt::format("#SBATCH --array=0-{}\n", options.shards - 1);
  script += "#SBATCH --ntasks=1\n";
  script += fmt::format("#SBATCH --cpus-per-task={}\n", options.cpus);
  script += fmt::format("#SBATCH --time={}\n", options.time);
  if (!options.partition.empty()) script += fmt::format("#SBATCH --partition={}\n", options.partition);
  script += fmt::format("#SBATCH --output={}/shard-%a-%A.out\n", logs);
  script += "set -eu\n";
  script += fmt::format("exec {} run {} \\\n", shellQuote(options.hscot.string()), shellQuote(options.config.string()));
  script += fmt::format("  --out {} \\\n", shellQuote(options.out.string()));
  script += fmt::format("  --shard \"${{SLURM_ARRAY_TASK_ID:?submit this script with sbatch}}/{}\" \\\n",
                        options.shards);
  script += fmt::format("  --threads {} --quiet", options.cpus);
  if (!options.only.empty()) script += fmt::format(" --only {}", shellQuote(options.only));
  if (!options.seeds.empty()) script += fmt::format(" --seeds {}", shellQuote(options.seeds));
  if (options.maxMemoryGib > 0.0) script += fmt::format(" --max-memory {}", options.maxMemoryGib);
  if (options.maxWork > 0.0) script += fmt::format(" --max-work {}", options.maxWork);
  script += "\n";
  return script;
}

}  // namespace hscot
