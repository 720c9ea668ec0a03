#pragma once
// Internal to src/constraints: least squares over a growing set of columns, for the non-negative least squares of
// Redundancy.cpp's prefilter.
//
//     z = argmin ‖A_S z − h‖₂,   A_S = [a_1 … a_s]  (D × s, s ≤ D),
//
// kept as a thin QR factorisation A_S = Q R built by modified Gram–Schmidt with one reorthogonalisation ("twice is
// enough": Giraud, Langou, Rozložník 2005), so a column joins in O(D·s) and a solve costs the back substitution
// R z = Qᵀh, O(s²), with Qᵀh extended as each column joins. A fresh QR of A_S for every step, as Lawson and Hanson
// write the algorithm, costs O(D·s²) each time and O(D⁴) per problem: at D = 64 it was the most part of building
// the universe. A column whose part orthogonal to the others is below kRank of its length is linearly dependent on
// them and is refused (the caller then gives up its proof, and the LP decides).

#include "hscot/core/Tolerances.hpp"

#include <Eigen/Core>

namespace hscot::detail {

class GrowingLeastSquares {
 public:
  GrowingLeastSquares(const Eigen::VectorXd& h, Eigen::Index maxColumns)
      : h_(h), q_(h.size(), maxColumns), r_(maxColumns, maxColumns), qth_(maxColumns) {}

  [[nodiscard]] Eigen::Index size() const { return s_; }

  /// Forgets every column.
  void clear() { s_ = 0; }

  /// Appends `a` to the columns; false (and nothing changes) when it is dependent on them or there is no room.
  bool add(const Eigen::VectorXd& a) {
    if (s_ >= q_.cols()) return false;
    const double length = a.norm();
    if (!(length > 0.0)) return false;
    Eigen::VectorXd v = a;
    Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(s_);
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index j = 0; j < s_; ++j) {
        const double c = q_.col(j).dot(v);
        coefficients(j) += c;
        v -= c * q_.col(j);
      }
    }
    const double rest = v.norm();
    if (!(rest > tolerance::kRank * length)) return false;
    q_.col(s_) = v / rest;
    r_.col(s_).head(s_) = coefficients;
    r_(s_, s_) = rest;
    qth_(s_) = q_.col(s_).dot(h_);
    ++s_;
    return true;
  }

  /// z for the current columns (s entries).
  [[nodiscard]] Eigen::VectorXd solve() const {
    return r_.topLeftCorner(s_, s_).triangularView<Eigen::Upper>().solve(qth_.head(s_));
  }

 private:
  Eigen::VectorXd h_;
  Eigen::MatrixXd q_;     ///< D × capacity; the first s columns orthonormal
  Eigen::MatrixXd r_;     ///< capacity × capacity; the top-left s × s block upper triangular
  Eigen::VectorXd qth_;   ///< Qᵀh, first s entries
  Eigen::Index s_ = 0;
};

}  // namespace hscot::detail
