// hscot slurm CONFIG --out DIR: a sweep as a Slurm job array. Writes DIR/slurm/sweep.sbatch (one array task per
// shard, sweep/SweepSlurmScript.hpp) and, with --submit, submits it with `sbatch --parsable`.
#include "Commands.hpp"
#include "CostOptions.hpp"
#include "OptionChecks.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/sweep/Sweep.hpp"
#include "hscot/sweep/SweepShard.hpp"
#include "hscot/sweep/SweepSlurmScript.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

extern char** environ;

namespace hscot::cli {
namespace {

constexpr std::size_t kDefaultMaxShards = 32;

struct SlurmOptions {
  std::string config;
  std::string out;
  std::optional<long long> array;
  long long cpus = 1;
  std::string time = "1:00:00";
  std::string partition;
  std::string only;
  std::string seeds;
  bool submit = false;
  CostOptions cost;
};

/// The first executable `name` on PATH, or empty.
std::filesystem::path findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "";
  while (!rest.empty()) {
    const std::size_t colon = std::min(rest.find(':'), rest.size());
    const std::filesystem::path candidate = std::filesystem::path(rest.substr(0, colon)) / name;
    if (colon > 0 && access(candidate.c_str(), X_OK) == 0) return candidate;
    rest = colon < rest.size() ? rest.substr(colon + 1) : std::string_view();
  }
  return {};
}

struct ProcessOutput {
  int status = -1;  ///< the exit status, −1 when it could not start or was killed
  std::string out;  ///< its stdout
  std::string lastErrorLine;
};

/// Runs argv (argv[0] a path) with stdin from /dev/null, capturing stdout and the last line of stderr.
ProcessOutput runCapturing(const std::vector<std::string>& argv) {
  ProcessOutput result;
  int pipeFds[2];
  if (pipe(pipeFds) != 0) return result;
  const std::filesystem::path errorFile =
      std::filesystem::temp_directory_path() / fmt::format("hscot-sbatch-{}.err", static_cast<long>(getpid()));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  posix_spawn_file_actions_addclose(&actions, pipeFds[1]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errorFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  if (spawned == 0) {
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(pipeFds[0], buffer, sizeof buffer);
      if (n > 0) result.out.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) break;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) break;
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  close(pipeFds[0]);
  std::ifstream err(errorFile);
  for (std::string line; std::getline(err, line);)
    if (!line.empty()) result.lastErrorLine = line;
  std::error_code ignored;
  std::filesystem::remove(errorFile, ignored);
  return result;
}

/// `sbatch --parsable SCRIPT`: the job id ("<id>" or "<id>;<cluster>"). Throws when sbatch is missing or fails.
std::string submit(const std::filesystem::path& script) {
  const std::filesystem::path sbatch = findOnPath("sbatch");
  if (sbatch.empty())
    throwInvalid("slurm --submit: sbatch not found on PATH; submit {} where Slurm is installed", script.string());
  const ProcessOutput run = runCapturing({sbatch.string(), "--parsable", script.string()});
  std::string id = run.out;
  while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
  id = id.substr(id.find_last_of('\n') == std::string::npos ? 0 : id.find_last_of('\n') + 1);
  if (run.status != 0 || id.empty() || !std::isdigit(static_cast<unsigned char>(id.front())))
    throwInvalid("slurm --submit: sbatch --parsable {} failed ({})", script.string(),
                 !run.lastErrorLine.empty() ? run.lastErrorLine
                 : run.status != 0          ? fmt::format("exit status {}", run.status)
                                            : fmt::format("no job id in its output '{}'", id));
  return id.substr(0, id.find(';'));
}

void runSlurmCommand(const SlurmOptions& options) {
  // --array and --cpus are range-checked on their text (OptionChecks.hpp); here, --array against the selection.
  (void)parseSlurmTime(options.time);

  const SweepConfig sweep = readSweepConfig(options.config);
  SweepOptions selection;
  selection.only = options.only;
  if (!options.seeds.empty()) selection.seeds = parseSeedList(options.seeds);
  const std::vector<CellConfig> cells = selectCells(sweep, selection);
  if (cells.empty())
    throwInvalid("slurm: no cell of the sweep matches the selection (--only '{}', --seeds)", options.only);
  if (options.array && static_cast<std::size_t>(*options.array) > cells.size())
    throwInvalid("--array {}: more array tasks than the {} selected cells (each task runs one shard of them)",
                 *options.array, cells.size());
  const std::size_t shards =
      options.array ? static_cast<std::size_t>(*options.array) : std::min(cells.size(), kDefaultMaxShards);
  for (CellConfig cell : cells) {  // every task's cells within the limits, each on one thread as a shard runs them
    cell.base.limits = options.cost.limits();
    cell.base.threads = 1;
    requireAffordable(cell);
  }

  SlurmScriptOptions script;
  std::error_code error;
  script.hscot = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throwInvalid("slurm: cannot find the path of this hscot binary: {}", error.message());
  script.config = std::filesystem::absolute(options.config).lexically_normal();
  script.out = std::filesystem::absolute(options.out).lexically_normal();
  if (!script.out.has_filename()) script.out = script.out.parent_path();  // no trailing '/'
  script.shards = shards;
  script.cpus = static_cast<std::size_t>(options.cpus);
  script.time = options.time;
  script.partition = options.partition;
  script.jobName = "hscot-" + std::filesystem::path(options.config).stem().string();
  script.only = options.only;
  script.seeds = options.seeds;
  script.maxMemoryGib = options.cost.maxMemoryGib.value_or(0.0);
  script.maxWork = options.cost.maxWork.value_or(0.0);
  std::vector<std::size_t> perShard(shards, 0);
  std::vector<ShardItem> items;
  for (const CellConfig& cell : cells) items.push_back({expectedCellCost(cell), cellName(cell), cell.base.seed});
  for (const std::size_t s : assignShards(items, shards)) ++perShard[s];
  const auto [fewest, most] = std::minmax_element(perShard.begin(), perShard.end());
  const std::string perTask = *fewest == *most ? fmt::format("{}", *most) : fmt::format("{}-{}", *fewest, *most);

  // Written last, once everything it depends on has succeeded.
  const std::string text = slurmArrayScript(script);
  const std::filesystem::path path = slurmScriptPath(script.out);
  writeFileAtomically(path, text);
  fmt::print("hscot slurm: {} of {} cells in {} shard{} ({} cells each), {} CPU{} and time limit {} per task{}\n",
             cells.size(), sweep.cells.size(), shards, shards == 1 ? "" : "s", perTask, script.cpus,
             script.cpus == 1 ? "" : "s", options.time,
             options.partition.empty() ? std::string() : ", partition " + options.partition);
  fmt::print("wrote {}\n", path.string());
  if (!options.submit) {
    fmt::print("submit with: sbatch {}\n", path.string());
  } else {
    const std::string id = submit(path);
    fmt::print("submitted job array {} ({} task{}); logs in {}\n", id, shards, shards == 1 ? "" : "s",
               (script.out / "slurm").string());
  }
  fmt::print("when it is done: hscot report {}\n", script.out.string());
}

}  // namespace

void addSlurmCommand(CLI::App& app) {
  auto options = std::make_shared<SlurmOptions>();
  CLI::App* slurm = app.add_subcommand("slurm", "write (and submit) a sweep as a Slurm job array, one task per shard");
  slurm->add_option("CONFIG", options->config, "sweep config (TOML; docs/configs.md)")->required();
  slurm->add_option("--out", options->out, "shared results folder; the script goes to OUT/slurm/sweep.sbatch")
      ->required()
      ->check(kNonEmptyPath);
  slurm->add_option("--array", options->array, "N: array tasks = shards (default: min(cells, 32); at most the selected cells)")
      ->check(integerIn(1, 1000000));
  slurm->add_option("--cpus", options->cpus, "CPUs per task = hscot run --threads (default 1)")
      ->check(integerIn(1, hscot::kMaxThreads));
  slurm->add_option("--time", options->time,
                    "time limit per task: M, M:S, H:M:S, D-H, D-H:M or D-H:M:S (default 1:00:00)");
  slurm->add_option("--partition", options->partition, "Slurm partition (default: the cluster's)");
  slurm->add_option("--only", options->only, "run only the cells whose name matches this glob ('*', '?')");
  slurm->add_option("--seeds", options->seeds, "run only these seeds, e.g. 1337,1340 or 1337-1339");
  slurm->add_flag("--submit", options->submit, "submit the script with sbatch and print the job id");
  options->cost.add(*slurm);
  slurm->callback([options] { runSlurmCommand(*options); });
}

}  // namespace hscot::cli
