#pragma once
// SIGINT, SIGTERM and SIGHUP: hscot stops cleanly. The signal handler only wakes a watcher thread (a self-pipe); the watcher
// waits for the output files being written to be whole (core/Interruption.hpp), stops the child processes (the
// figures' interpreter), prints one line ("interrupted: 12 of 140 cells done; rerun to resume" in a sweep) and
// exits with 128 + the signal's number: 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP. Finished cells stay; a rerun resumes.

#include <cstddef>

namespace hscot::cli {

/// Installs the handlers and starts the watcher; main() calls it once, before any other thread starts.
void handleInterrupts();

/// The progress a sweep reports, for the interrupted line (total 0: not in a sweep).
void setCellProgress(std::size_t done, std::size_t total);

}  // namespace hscot::cli
