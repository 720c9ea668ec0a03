#include "hscot/core/Parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hscot {

unsigned defaultThreadCount() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware == 0 ? 1U : hardware;
}

void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (threads == 0) threads = defaultThreadCount();
  const auto workers = static_cast<unsigned>(std::min<std::size_t>(threads, n));
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  // The error of the lowest failing index is reported, so the message does not depend on the thread count.
  std::exception_ptr firstError;
  std::size_t firstErrorIndex = n;
  std::mutex errorMutex;
  auto work = [&] {
    // Check for failure *before* claiming an index, and run every index claimed: indices are claimed in increasing
    // order, so every index below a failing one is run and the lowest failing index is always the one reported.
    while (!failed) {
      const std::size_t i = next++;
      if (i >= n) break;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(errorMutex);
        if (i < firstErrorIndex) {
          firstError = std::current_exception();
          firstErrorIndex = i;
        }
        failed = true;
      }
    }
  };
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  pool.clear();  // joins
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace hscot
