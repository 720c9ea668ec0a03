#include "Interrupt.hpp"

#include "hscot/core/Interruption.hpp"

#include <fmt/format.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace hscot::cli {
namespace {

int wakePipe[2] = {-1, -1};
std::atomic<std::size_t> cellsDone{0};
std::atomic<std::size_t> cellsTotal{0};

extern "C" void onInterruptSignal(int signal) {
  const int saved = errno;
  const unsigned char number = static_cast<unsigned char>(signal);
  [[maybe_unused]] const ssize_t written = ::write(wakePipe[1], &number, 1);  // async-signal-safe
  errno = saved;
}

[[noreturn]] void stopAfter(int signal) {
  // No output write is in flight while this lock is held, and none starts: every file is whole.
  const std::unique_lock<std::shared_mutex> writes(outputWriteLock());
  // Children (the plotting scripts) are stopped and waited for, at most 5 s: they remove their temporary files as
  // they end (python/hscot/plots/output.py), so nothing half-written is left when hscot has exited. The main thread,
  // in waitpid() on the child, reaps it; until then kill(pid, 0) still finds the zombie.
  const std::vector<pid_t> children = registeredChildProcesses();
  for (const pid_t child : children) ::kill(child, SIGTERM);
  for (int waited = 0; waited < 500; ++waited) {
    bool running = false;
    for (const pid_t child : children) running = running || ::kill(child, 0) == 0;
    if (!running) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::size_t total = cellsTotal.load();
  const char* name = signal == SIGINT ? "SIGINT" : signal == SIGHUP ? "SIGHUP" : "SIGTERM";
  if (total > 0)
    fmt::print(stderr, "\nhscot: interrupted ({}): {} of {} cells done; rerun to resume\n", name, cellsDone.load(),
               total);
  else
    fmt::print(stderr, "\nhscot: interrupted ({})\n", name);
  std::fflush(stderr);
  std::fflush(stdout);
  ::_exit(128 + signal);
}

}  // namespace

void handleInterrupts() {
  if (::pipe(wakePipe) != 0) return;  // no pipe, no clean stop: the default action (termination) stays
  struct sigaction action {};
  action.sa_handler = onInterruptSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGHUP, &action, nullptr);  // the terminal or the ssh session closed: a stop like SIGTERM's
  std::thread([] {
    unsigned char number = 0;
    ssize_t got = 0;
    while ((got = ::read(wakePipe[0], &number, 1)) < 0 && errno == EINTR) {
    }
    if (got == 1) stopAfter(number);
  }).detach();
}

void setCellProgress(std::size_t done, std::size_t total) {
  cellsDone = done;
  cellsTotal = total;
}

}  // namespace hscot::cli
