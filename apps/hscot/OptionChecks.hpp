#pragma once
// Checks of command-line values, run by CLI11 on the text before it is converted: CLI11's own conversion lets
// "-1" wrap around to 2^64 − 1 for an unsigned option and prints a double's range with 300 digits. A failed check
// is a one-line error naming the option (exit status 2).

#include "hscot/core/Parallel.hpp"
#include "hscot/env/FamilyParameters.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

namespace hscot::cli {

/// A decimal integer in [lowest, highest]: digits only (a leading '-' only when lowest < 0), no wrap-around.
inline CLI::Validator integerIn(long long lowest, std::uint64_t highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) -> std::string {
        const bool negative = !text.empty() && text.front() == '-';
        const std::string digits = negative ? text.substr(1) : text;
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 20)
          return fmt::format("'{}' is not an integer", text);
        errno = 0;
        const unsigned long long magnitude = std::strtoull(digits.c_str(), nullptr, 10);
        if (errno == ERANGE) return fmt::format("{} is out of range [{}, {}]", text, lowest, highest);
        const bool below = negative ? (lowest >= 0 || magnitude > static_cast<unsigned long long>(-(lowest + 1)) + 1)
                                    : lowest > 0 && magnitude < static_cast<unsigned long long>(lowest);
        if (below || (!negative && magnitude > highest))
          return fmt::format("{} is out of range [{}, {}]", text, lowest, highest);
        return {};
      },
      fmt::format("INT in [{}, {}]", lowest, highest), "integerIn");
}

/// A root seed: 0 ≤ seed < 2^64.
inline CLI::Validator seedValue() { return integerIn(0, std::numeric_limits<std::uint64_t>::max()); }

/// A thread count: 0 (every core) to kMaxThreads.
inline CLI::Validator threadCount() { return integerIn(0, kMaxThreads); }

/// A finite number in [lowest, highest] (shown with 6 significant digits in the error).
inline CLI::Validator numberIn(double lowest, double highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(value) || errno == ERANGE || value < lowest || value > highest)
          return fmt::format("{:.6g} is out of range [{:.6g}, {:.6g}]", value, lowest, highest);
        return {};
      },
      fmt::format("NUMBER in [{:.6g}, {:.6g}]", lowest, highest), "numberIn");
}

/// A number under a family parameter's rule (env/FamilyParameters.hpp numberProblem): the same range, the same words.
inline CLI::Validator parameterNumber(const ParameterSpec& spec) {
  return CLI::Validator(
      [spec](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return fmt::format("'{}' is not a number", text);
        return numberProblem(spec, value);
      },
      "NUMBER in " + parameterRange(spec), "parameterNumber");
}

/// A path that is not empty (`--out ''` would write nothing, or into the current folder).
inline const CLI::Validator kNonEmptyPath = CLI::Validator(
    [](std::string& text) -> std::string { return text.empty() ? std::string("the path is empty") : std::string(); },
    "PATH", "nonEmptyPath");

}  // namespace hscot::cli
