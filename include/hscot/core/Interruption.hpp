#pragma once
// What a process must know to stop cleanly when it is interrupted (SIGINT, SIGTERM, SIGHUP) in the middle of its
// work: the child processes it waits for, and whether an output file is being written. The CLI's signal handling
// (apps/hscot/Interrupt.hpp) uses both; the library only registers into them, so it never exits by itself.

#include <sys/types.h>

#include <shared_mutex>
#include <vector>

namespace hscot {

/// Held shared by every output write from its temporary file to its rename (core/AtomicFile.hpp). Taken exclusively,
/// it waits for the writes in flight and stops new ones: a process that exits while holding it leaves every output
/// file whole and no temporary file behind.
[[nodiscard]] std::shared_mutex& outputWriteLock();

/// The child processes being waited for (the figures' Python interpreter); an interrupted process stops them and
/// waits for them (a bounded time) while it holds outputWriteLock().
void registerChildProcess(pid_t pid);
void unregisterChildProcess(pid_t pid);
[[nodiscard]] std::vector<pid_t> registeredChildProcesses();

}  // namespace hscot
