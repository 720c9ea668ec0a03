#pragma once
// Seeds of randomised tests. A test draws its seeds from testSeeds(); each seed is attached to the test's failure
// messages (SCOPED_TRACE), so a failing random case always prints the seed that reproduces it. Setting the
// environment variable HSCOT_TEST_SEED runs that one seed instead of the fixed list.

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace hscot::testing {

inline std::vector<std::uint64_t> testSeeds(std::size_t count = 5) {
  if (const char* fixed = std::getenv("HSCOT_TEST_SEED")) return {std::stoull(fixed)};
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < count; ++i) seeds.push_back(1337 + i);
  return seeds;
}

inline std::string seedTrace(std::uint64_t seed) {
  return "seed " + std::to_string(seed) + " (rerun with HSCOT_TEST_SEED=" + std::to_string(seed) + ")";
}

}  // namespace hscot::testing
