#pragma once
// How every CSV file of hscot writes a number: 17 significant digits, so that it round-trips the JSON beside it;
// NaN (a value that does not exist, e.g. the standard error of one seed) as "nan", infinities as "inf" / "-inf".

#include <fmt/format.h>

#include <string>

namespace hscot {

[[nodiscard]] inline std::string csvNumber(double x) { return fmt::format("{:.17g}", x); }

}  // namespace hscot
