#pragma once
// Small printing helpers shared by the subcommands.

#include "hscot/core/Types.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace hscot::cli {

/// "[0.0259, 0.3213, -0.0934]" with `digits` significant digits.
inline std::string formatVector(const Vector& v, int digits = 6) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += fmt::format("{}{:.{}g}", i ? ", " : "", v(i), digits);
  return out + "]";
}

inline std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

}  // namespace hscot::cli
