// The unique max-margin optimum recomputed from its active rows; the maths is in UniqueVertex.hpp.

#include "UniqueVertex.hpp"

#include "hscot/core/Tolerances.hpp"

#include <Eigen/QR>

#include <cmath>
#include <limits>

namespace hscot::detail {

using Index = Eigen::Index;  // as src/learning/WeightLp.hpp declares it (a unity batch may hold both)

Vector polishedUniqueVertex(const Matrix& unit, const std::vector<char>& inequality, const Vector& w, double t) {
  constexpr double kActive = tolerance::kUniqueOptimumActive;
  const Index d = unit.cols();
  std::vector<Index> support;  // S
  for (Index j = 0; j < d; ++j)
    if (std::abs(w(j)) > kActive) support.push_back(j);
  const auto s = static_cast<Index>(support.size());
  if (s == 0) return w;
  const Vector margins = unit * w;
  std::vector<Index> equations;  // the active margin rows and E
  for (Index i = 0; i < unit.rows(); ++i)
    if (inequality[static_cast<std::size_t>(i)] == 0 || margins(i) - t <= kActive) equations.push_back(i);
  const auto m = static_cast<Index>(equations.size());
  Matrix a = Matrix::Zero(m + 1, s + 1);
  Vector b = Vector::Zero(m + 1);
  for (Index k = 0; k < m; ++k) {
    const Index i = equations[static_cast<std::size_t>(k)];
    for (Index c = 0; c < s; ++c) a(k, c) = unit(i, support[static_cast<std::size_t>(c)]);
    if (inequality[static_cast<std::size_t>(i)] != 0) a(k, s) = -1.0;  // v̂_i·w − t = 0
  }
  for (Index c = 0; c < s; ++c) a(m, c) = w(support[static_cast<std::size_t>(c)]) > 0.0 ? 1.0 : -1.0;
  b(m) = 1.0;  // Σ σ_j w_j = 1
  const Eigen::ColPivHouseholderQR<Matrix> qr(a);
  if (qr.rank() < s + 1) return w;
  const Vector z = qr.solve(b);
  if (!z.allFinite() || (a * z - b).lpNorm<Eigen::Infinity>() > 1e3 * std::numeric_limits<double>::epsilon())
    return w;
  Vector polished = Vector::Zero(d);
  for (Index c = 0; c < s; ++c) {
    const Index j = support[static_cast<std::size_t>(c)];
    if ((z(c) > 0.0) != (w(j) > 0.0)) return w;  // a sign of the vertex changed: not the same vertex
    polished(j) = z(c);
  }
  const double newT = z(s);
  const Vector newMargins = unit * polished;
  for (Index i = 0; i < unit.rows(); ++i) {
    const bool margin = inequality[static_cast<std::size_t>(i)] != 0;
    if (margin ? newMargins(i) < newT - kActive : std::abs(newMargins(i)) > kActive) return w;
  }
  return polished;
}

}  // namespace hscot::detail
