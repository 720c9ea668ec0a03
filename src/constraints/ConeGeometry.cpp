#include "hscot/constraints/ConeGeometry.hpp"

#include "hscot/core/Tolerances.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace hscot {

using Index = Eigen::Index;

Matrix stackRows(const Matrix& top, const Matrix& bottom) {
  Matrix out(top.rows() + bottom.rows(), std::max(top.cols(), bottom.cols()));
  if (top.rows() > 0) out.topRows(top.rows()) = top;
  if (bottom.rows() > 0) out.bottomRows(bottom.rows()) = bottom;
  return out;
}

bool isZeroRow(const Eigen::Ref<const Vector>& v) { return v.norm() < tolerance::kZeroRow; }

Vector unitDirection(const Eigen::Ref<const Vector>& v) {
  const double norm = v.norm();
  if (std::isfinite(norm)) return v / norm;
  const Vector scaled = v / v.cwiseAbs().maxCoeff();
  return scaled / scaled.norm();
}

UnitRows unitRows(const Matrix& V) {
  UnitRows out;
  for (Index i = 0; i < V.rows(); ++i)
    if (!isZeroRow(V.row(i).transpose())) out.kept.push_back(i);
  out.rows.resize(static_cast<Index>(out.kept.size()), V.cols());
  for (Index k = 0; k < out.rows.rows(); ++k) {
    out.rows.row(k) = unitDirection(V.row(out.kept[static_cast<std::size_t>(k)]).transpose()).transpose();
  }
  return out;
}

SpaceSplit splitSpace(const Matrix& A, Index m) {
  SpaceSplit split;
  if (A.rows() == 0 || m == 0) {
    split.rowSpace.resize(m, 0);
    split.nullSpace = Matrix::Identity(m, m);
    return split;
  }
  const Eigen::MatrixXd dense = A;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense, Eigen::ComputeFullV);
  const Vector& sigma = svd.singularValues();
  while (split.rank < sigma.size() && sigma(split.rank) > tolerance::kRank * sigma(0)) ++split.rank;
  split.rowSpace = svd.matrixV().leftCols(split.rank);
  split.nullSpace = svd.matrixV().rightCols(m - split.rank);
  return split;
}

Vector canonicalNullVector(const Matrix& nullSpace) {
  Vector v = nullSpace.col(nullSpace.cols() - 1);
  v /= v.lpNorm<1>();
  const double largest = v.cwiseAbs().maxCoeff();
  for (Index j = 0; j < v.size(); ++j) {
    if (std::abs(v(j)) > tolerance::kRank * largest) {
      if (v(j) < 0.0) v = -v;
      break;
    }
  }
  return v;
}

GordanCertificate gordanCertificate(const Matrix& U, const std::vector<char>& inequality, LpSolver& solver) {
  const Index n = U.rows();
  const Index d = U.cols();
  LpProblem lp = LpProblem::withVariables(n);
  for (Index i = 0; i < n; ++i)
    if (inequality[static_cast<std::size_t>(i)] != 0) lp.columnLower(i) = 0.0;
  for (Index j = 0; j < d; ++j) lp.addRow(U.col(j), 0.0, 0.0);
  Vector sum = Vector::Zero(n);
  for (Index i = 0; i < n; ++i)
    if (inequality[static_cast<std::size_t>(i)] != 0) sum(i) = 1.0;
  lp.addRow(sum, 1.0, 1.0);
  const LpResult solved = solver.solve(lp);
  GordanCertificate certificate;
  certificate.status = solved.status;
  if (solved.status == LpStatus::Optimal) {
    certificate.multipliers = solved.x;
    for (Index i = 0; i < n; ++i)
      if (inequality[static_cast<std::size_t>(i)] != 0 && solved.x(i) > tolerance::kEqualitySupport)
        certificate.support.push_back(i);
  }
  return certificate;
}

}  // namespace hscot
