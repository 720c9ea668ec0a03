// parallelFor: every index is visited exactly once whatever the thread count, and a failing body's exception reaches
// the caller — the one of the lowest failing index, so that error messages do not depend on the thread count.

#include "hscot/core/Parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot {
namespace {

// Each index's counter must end at exactly 1, for serial, parallel and "more threads than work" runs.
TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
  for (const unsigned threads : {0U, 1U, 2U, 7U}) {
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", n " + std::to_string(n));
      const auto counts = std::make_unique<std::atomic<int>[]>(n);
      std::atomic<std::size_t> calls{0};
      parallelFor(n, threads, [&](std::size_t i) {
        ASSERT_LT(i, n);
        counts[i].fetch_add(1);
        calls.fetch_add(1);
      });
      EXPECT_EQ(calls.load(), n);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(counts[i].load(), 1) << "index " << i;
    }
  }
}

// Writing one slot per index gives the same result for every thread count (the documented usage pattern).
TEST(ParallelFor, PerIndexSlotsGiveTheSameResultForEveryThreadCount) {
  const std::size_t n = 500;
  std::vector<std::uint64_t> reference(n);
  parallelFor(n, 1, [&](std::size_t i) { reference[i] = i * i + 7; });
  for (const unsigned threads : {2U, 3U, 8U}) {
    std::vector<std::uint64_t> slots(n, 0);
    parallelFor(n, threads, [&](std::size_t i) { slots[i] = i * i + 7; });
    EXPECT_EQ(slots, reference) << "threads " << threads;
  }
}

TEST(ParallelFor, DefaultThreadCountIsPositive) { EXPECT_GE(defaultThreadCount(), 1U); }

std::string messageOf(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body) {
  try {
    parallelFor(n, threads, body);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "<no exception>";
}

void failEverywhere(std::size_t i) { throw std::runtime_error("index " + std::to_string(i)); }

// When every body throws with its own index, the exception of index 0 is the one rethrown — serially and on 4
// threads. The parallel case is repeated because a scheduling race (a claimed index skipped after another
// worker's failure) would show up only now and then.
TEST(ParallelFor, RethrowsTheLowestFailingIndex) {
  EXPECT_EQ(messageOf(1000, 1, failEverywhere), "index 0");
  for (int repeat = 0; repeat < 2000; ++repeat) {
    ASSERT_EQ(messageOf(1000, 4, failEverywhere), "index 0") << "repeat " << repeat;
  }
}

// Only some indices fail: the lowest of them is reported, on 1 and on 4 threads.
TEST(ParallelFor, RethrowsTheLowestOfSomeFailingIndices) {
  const auto failSome = [](std::size_t i) {
    if (i == 37 || i == 900) throw std::runtime_error("index " + std::to_string(i));
  };
  for (const unsigned threads : {1U, 4U}) {
    EXPECT_EQ(messageOf(1000, threads, failSome), "index 37") << "threads " << threads;
  }
}

// The exception's type survives the trip across threads.
TEST(ParallelFor, PreservesTheExceptionType) {
  for (const unsigned threads : {1U, 4U}) {
    EXPECT_THROW(parallelFor(100, threads,
                             [](std::size_t i) {
                               if (i == 50) throw std::invalid_argument("bad");
                             }),
                 std::invalid_argument)
        << "threads " << threads;
  }
}

}  // namespace
}  // namespace hscot
