#pragma once
// What the fuzz targets share: the input as text; bad input, which a target expects (std::invalid_argument); and how
// a target reports a finding that is not a crash of its own (a document that does not read back the same after
// writing): a message on stderr, then abort(), which libFuzzer and ReplayMain.cpp report with the input that caused it.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace hscot::fuzz {

[[nodiscard]] inline std::string_view inputText(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string_view() : std::string_view(reinterpret_cast<const char*>(data), size);
}

/// Bad input: nothing, or with HSCOT_FUZZ_VERBOSE set in the environment its message on stderr (to see why a corpus
/// file is rejected).
inline void rejected(const std::invalid_argument& error) {
  static const bool verbose = std::getenv("HSCOT_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", error.what());
}

[[noreturn]] inline void finding(std::string_view target, std::string_view what) {
  std::fprintf(stderr, "%.*s: finding: %.*s\n", static_cast<int>(target.size()), target.data(),
               static_cast<int>(what.size()), what.data());
  std::abort();
}

}  // namespace hscot::fuzz
