#pragma once
// Small matrices written out in tests: rowsOf({{1, 0}, {0.6, 0.8}}) is the 2 × 2 matrix with those rows.

#include "hscot/core/Types.hpp"

#include <initializer_list>

namespace hscot::testing {

inline Matrix rowsOf(std::initializer_list<std::initializer_list<double>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (const double value : row) m(i, j++) = value;
    ++i;
  }
  return m;
}

}  // namespace hscot::testing
