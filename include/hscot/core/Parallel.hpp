#pragma once
// parallelFor: run body(i) for i in [0, n) on up to `threads` threads. Work is handed out by index, so as long as
// body(i) writes only its own slot, the result never depends on the thread count or on scheduling.

#include <cstddef>
#include <functional>

namespace hscot {

/// The most threads a user may ask for (run.threads, --threads, --cpus).
inline constexpr unsigned kMaxThreads = 4096;

/// Number of threads to use when the user asks for 0 ("all cores").
[[nodiscard]] unsigned defaultThreadCount();

/// Calls body(i) for every i in [0, n). threads = 0 means defaultThreadCount(). When bodies throw, the exception of the
/// lowest failing index seen is rethrown on the calling thread after all workers have stopped.
void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace hscot
