#include "hscot/analysis/GridArea.hpp"

#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <cmath>
#include <numbers>

namespace hscot {
namespace {

Matrix nonZeroRows(const Matrix& V, std::string_view what) {
  if (V.cols() != 2) throwInvalid("{}: rows have {} columns, expected 2", what, V.cols());
  if (!V.allFinite()) throwInvalid("{}: the rows have a non-finite entry", what);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!isZeroRow(V.row(i).transpose())) keep.push_back(i);
  Matrix U(static_cast<Eigen::Index>(keep.size()), 2);
  for (std::size_t k = 0; k < keep.size(); ++k) U.row(static_cast<Eigen::Index>(k)) = V.row(keep[k]);
  return U;
}

double gridFraction(const Matrix& V, int n, bool diskOnly, std::string_view what) {
  if (n < 2) throwInvalid("{}: grid resolution {} must be at least 2", what, n);
  const Matrix U = nonZeroRows(V, what);
  std::int64_t inside = 0;
  std::int64_t total = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -1.0 + 2.0 * i / (n - 1);
    for (int j = 0; j < n; ++j) {
      const double y = -1.0 + 2.0 * j / (n - 1);
      if (diskOnly && x * x + y * y > 1.0) continue;
      ++total;
      bool ok = true;
      for (Eigen::Index r = 0; r < U.rows() && ok; ++r) ok = U(r, 0) * x + U(r, 1) * y >= 0.0;
      if (ok) ++inside;
    }
  }
  return static_cast<double>(inside) / static_cast<double>(total);
}

/// Area of {r(cos θ, sin θ) : a ≤ θ ≤ b, inside the square} for an interval within one face (no corner inside).
double faceArea(double a, double b) {
  // Rotate so that the face is x = 1: the face of the midpoint's direction.
  const double quarter = std::numbers::pi / 2;
  const double mid = 0.5 * (a + b);
  const double k = std::round(mid / quarter);
  const double ra = a - k * quarter;
  const double rb = b - k * quarter;
  return 0.5 * (std::tan(rb) - std::tan(ra));
}

}  // namespace

double squareGridFraction(const Matrix& V, int n) { return gridFraction(V, n, false, "squareGridFraction"); }

double diskGridFraction(const Matrix& V, int n) { return gridFraction(V, n, true, "diskGridFraction"); }

double exactSquareFraction(const Matrix& V) {
  const Matrix U = nonZeroRows(V, "exactSquareFraction");
  if (U.rows() == 0) return 1.0;
  const double corner = std::numbers::pi / 4;
  double area = 0.0;
  for (const auto& [start, end] : feasibleArcs2d(U)) {
    // Split [start, end] at the corners (2j + 1)π/4.
    double a = start;
    while (a < end) {
      const double nextCorner = (std::floor((a - corner) / (2 * corner)) + 1.0) * 2 * corner + corner;
      const double b = std::min(end, nextCorner);
      if (!(b > a)) break;
      area += faceArea(a, b);
      a = b;
    }
  }
  return std::min(1.0, area / 4.0);
}

}  // namespace hscot
