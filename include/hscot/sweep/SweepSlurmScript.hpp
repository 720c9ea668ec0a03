#pragma once
// The sbatch script of a sweep as a Slurm job array (`hscot slurm CONFIG --out DIR`): array task I runs shard I of N,
//   hscot run CONFIG --out DIR --shard ${SLURM_ARRAY_TASK_ID}/N --threads C --quiet [--only GLOB] [--seeds LIST]
//             [--max-memory GIB] [--max-work STEPS]
// with every path absolute, so that the tasks can start in any folder of any node that sees the same files. The
// header asks for N array tasks (0..N-1) of one task with C CPUs each, the time limit, the partition (if any) and
// writes each task's output to DIR/slurm/shard-<I>-<job id>.out. Only the text is made here; writing and
// submitting it are the CLI's.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hscot {

struct SlurmScriptOptions {
  std::filesystem::path hscot;   ///< the hscot binary (absolute)
  std::filesystem::path config;  ///< the sweep config (absolute)
  std::filesystem::path out;     ///< the shared results folder (absolute); logs go to out/slurm/
  std::size_t shards = 1;        ///< N, one array task per shard
  std::size_t cpus = 1;          ///< C: --cpus-per-task and hscot run --threads
  std::string time = "1:00:00";  ///< the time limit of one array task (parseSlurmTime)
  std::string partition;         ///< empty: the cluster's default partition
  std::string jobName = "hscot-sweep";  ///< characters other than letters, digits, '_', '-', '.' become '_'
  std::string only;              ///< hscot run --only (empty: not passed)
  std::string seeds;             ///< hscot run --seeds (empty: not passed)
  double maxMemoryGib = 0.0;     ///< hscot run --max-memory (0: not passed)
  double maxWork = 0.0;          ///< hscot run --max-work (0: not passed)
};

/// The script text. Throws std::invalid_argument with a one-line message naming the option for N or C below 1, a
/// bad time or partition, a path that is not absolute, or a results folder that an #SBATCH line cannot hold
/// (whitespace, quotes, backslashes).
[[nodiscard]] std::string slurmArrayScript(const SlurmScriptOptions& options);

/// Where `hscot slurm` writes the script: out/slurm/sweep.sbatch.
[[nodiscard]] std::filesystem::path slurmScriptPath(const std::filesystem::path& out);

/// Seconds of a Slurm time limit: "M", "M:S", "H:M:S", "D-H", "D-H:M" or "D-H:M:S" (as sbatch --time; minutes and
/// seconds after the first field are below 60, hours after days below 24). Throws std::invalid_argument
/// "--time: expected ..., got '<text>'" for anything else or a zero duration.
[[nodiscard]] std::uint64_t parseSlurmTime(std::string_view text);

/// `text` as one single-quoted POSIX shell word.
[[nodiscard]] std::string shellQuote(std::string_view text);

}  // namespace hscot
