#pragma once
// Wall-clock seconds for the timings files (never part of a result: timings do not repeat).

#include <chrono>

namespace hscot {

using StopwatchClock = std::chrono::steady_clock;

/// Seconds since `start` (a StopwatchClock::now()).
[[nodiscard]] inline double secondsSince(StopwatchClock::time_point start) {
  return std::chrono::duration<double>(StopwatchClock::now() - start).count();
}

}  // namespace hscot
