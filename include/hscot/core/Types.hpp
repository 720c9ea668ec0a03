#pragma once
// Basic numeric types shared by every stage.

#include <Eigen/Dense>
#include <cstdint>

namespace hscot {

using Vector = Eigen::VectorXd;  ///< A dense column vector (rewards w, values V, features φ(s)).
/// A dense matrix, row-major so that row i (a state, a constraint) is contiguous.
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using StateId = std::int32_t;   ///< Index of a state, 0..S-1.
using ActionId = std::int32_t;  ///< Index of an action, 0..A-1.

}  // namespace hscot
