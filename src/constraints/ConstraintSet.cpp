#include "hscot/constraints/ConstraintSet.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <cmath>

namespace hscot {

ConstraintSet::ConstraintSet(int dimension) : dimension_(dimension) {
  if (dimension < 1) throwInvalid("ConstraintSet: dimension must be at least 1, got {}", dimension);
}

bool ConstraintSet::add(const Vector& v, const RowProvenance& provenance) {
  if (v.size() != dimension_) throwInvalid("ConstraintSet::add: row has {} entries, expected d = {}", v.size(), dimension_);
  if (!v.allFinite()) throwInvalid("ConstraintSet::add: row of atom {} (environment {}) has a non-finite entry",
                                   provenance.atom, provenance.environment);
  const double norm = v.norm();
  if (norm < tolerance::kZeroRow) {
    ++droppedZero_;
    return false;
  }
  const Vector unit = unitDirection(v);
  for (Eigen::Index k = 0; k < v.size(); ++k) data_.push_back(unit(k));
  provenance_.push_back(provenance);
  return true;
}

Matrix ConstraintSet::rows() const {
  return Eigen::Map<const Matrix>(data_.data(), static_cast<Eigen::Index>(size()), dimension_);
}

ConstraintSet ConstraintSet::subset(const std::vector<std::size_t>& indices) const {
  ConstraintSet out(dimension_);
  for (const std::size_t i : indices) {
    if (i >= size()) throwInvalid("ConstraintSet::subset: index {} is out of range [0, {})", i, size());
    const auto begin = data_.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(dimension_));
    out.data_.insert(out.data_.end(), begin, begin + dimension_);
    out.provenance_.push_back(provenance_[i]);
  }
  return out;
}

}  // namespace hscot
