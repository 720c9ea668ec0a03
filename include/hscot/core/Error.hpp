#pragma once
// Error conventions: bad input throws std::invalid_argument whose message names the place and shows both sides of
// the mismatch ("Mdp: features has 35 rows, expected S = 36"). Solver outcomes are statuses (core/Status.hpp).

#include "hscot/core/PrintableText.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace hscot {

/// Throws std::invalid_argument with a formatted message. Control characters that reached the message from the input
/// (a NUL in a key, a \r in a name) are escaped, so the message stays one whole printable line.
template <typename... Args>
[[noreturn]] void throwInvalid(fmt::format_string<Args...> format, Args&&... args) {
  throw std::invalid_argument(printableText(fmt::format(format, std::forward<Args>(args)...)));
}

/// Throws std::invalid_argument("<what>: got <actual>, expected <expected>") unless actual == expected.
template <typename T, typename U>
void requireEqual(const T& actual, const U& expected, std::string_view what) {
  if (!(actual == expected)) throwInvalid("{}: got {}, expected {}", what, actual, expected);
}

}  // namespace hscot
