#include "hscot/report/PlotScript.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Interruption.hpp"
#include "hscot/feedback/ModalityTable.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <shared_mutex>

extern char** environ;

namespace hscot {
namespace {

#ifndef HSCOT_PYTHON_DIR
#define HSCOT_PYTHON_DIR "python"
#endif

/// Runs argv with the given extra environment entries; stdout to /dev/null, stderr to `errorFile` (or /dev/null).
/// Returns the exit status, or −1 when the process could not be started.
int runProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extraEnv,
               const std::string& errorFile) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const std::string& extra : extraEnv)
      if (entry.compare(0, extra.find('=') + 1, extra, 0, extra.find('=') + 1) == 0) replaced = true;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), extraEnv.begin(), extraEnv.end());
  std::vector<char*> argp;
  for (const std::string& a : argv) argp.push_back(const_cast<char*>(a.c_str()));
  argp.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errorFile.empty() ? "/dev/null" : errorFile.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argp[0], &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  registerChildProcess(pid);  // an interrupted hscot stops it (core/Interruption.hpp)
  int status = 0;
  int waited = 0;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  unregisterChildProcess(pid);
  // A child stopped by an interrupt: the interrupted process holds the write lock until it exits, so waiting for the
  // lock keeps this thread from reporting the stopped child as a failure meanwhile.
  { const std::shared_lock<std::shared_mutex> writes(outputWriteLock()); }
  if (waited < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string lastLine(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::string last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::filesystem::path plotPythonDir(const PlotScriptOptions& options) {
  if (!options.pythonDir.empty()) return options.pythonDir;
  if (const char* dir = std::getenv("HSCOT_PYTHON_DIR"); dir && *dir) return dir;
  return HSCOT_PYTHON_DIR;
}

PlotScriptResult runPlotScript(std::string_view module, const std::vector<std::string>& args,
                               const PlotScriptOptions& options) {
  if (module.empty()) throwInvalid("runPlotScript: empty module name");
  for (const char c : module)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throwInvalid("runPlotScript: module name '{}' may only hold letters, digits and '_'", module);
  PlotScriptResult result;
  if (access(options.interpreter.c_str(), X_OK) != 0) {
    result.message = fmt::format("figures skipped: {} not found", options.interpreter);
    return result;
  }
  const std::filesystem::path dir = plotPythonDir(options);
  const std::vector<std::string> env = {"PYTHONPATH=" + dir.string(), "MPLBACKEND=Agg", "PYTHONDONTWRITEBYTECODE=1",
                                        "HSCOT_MODALITIES=" + modalityListingJson().dump()};
  if (runProcess({options.interpreter, "-c", "import matplotlib, numpy"}, env, "") != 0) {
    result.message = fmt::format("figures skipped: matplotlib or numpy is missing for {}", options.interpreter);
    return result;
  }
  std::vector<std::string> argv = {options.interpreter, "-m", "hscot.plots." + std::string(module)};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::filesystem::path errorFile =
      std::filesystem::temp_directory_path() / fmt::format("hscot-plot-{}.err", static_cast<long>(getpid()));
  const int status = runProcess(argv, env, errorFile.string());
  const std::string why = lastLine(errorFile.string());
  std::error_code ignored;
  std::filesystem::remove(errorFile, ignored);
  if (status != 0) {
    result.message = fmt::format("figures skipped: hscot.plots.{} failed ({})", module,
                                 why.empty() ? fmt::format("exit status {}", status) : why);
    return result;
  }
  result.drawn = true;
  result.message = fmt::format("drew figures with hscot.plots.{}", module);
  return result;
}

}  // namespace hscot
