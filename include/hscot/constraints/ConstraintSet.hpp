#pragma once
// ConstraintSet: linear preference constraints w·v ≥ 0 with their provenance.
//
// Rows are stored normalised to unit Euclidean length (constraints are homogeneous, so only directions matter);
// a row whose norm is below tolerance::kZeroRow is dropped on insertion and counted, never stored.
// Shapes: rows() is n × d (row i = v_i); provenance()[i] says where row i came from.

#include "hscot/core/Types.hpp"
#include "hscot/feedback/Modality.hpp"

#include <cstdint>
#include <vector>

namespace hscot {

/// Where a constraint row came from: which training environment, which modality, which candidate atom of that
/// environment's list, and which row of that atom.
struct RowProvenance {
  int environment = -1;
  Modality modality = Modality::Demonstration;
  int atom = -1;      ///< index into the environment's candidate atoms
  int atomRow = 0;    ///< index among the rows of that atom
  bool operator==(const RowProvenance&) const = default;
};

class ConstraintSet {
 public:
  explicit ConstraintSet(int dimension);

  /// Adds v / ‖v‖₂ with its provenance; returns false (and counts it) when ‖v‖₂ < tolerance::kZeroRow.
  /// Throws std::invalid_argument for a wrong dimension or a non-finite entry.
  bool add(const Vector& v, const RowProvenance& provenance);

  [[nodiscard]] int dimension() const { return dimension_; }
  [[nodiscard]] std::size_t size() const { return provenance_.size(); }
  [[nodiscard]] bool empty() const { return provenance_.empty(); }
  /// n × d, unit rows.
  [[nodiscard]] Matrix rows() const;
  [[nodiscard]] Eigen::Map<const Vector> row(std::size_t i) const {
    return {data_.data() + i * static_cast<std::size_t>(dimension_), dimension_};
  }
  [[nodiscard]] const std::vector<RowProvenance>& provenance() const { return provenance_; }
  /// Rows dropped because they were (numerically) zero.
  [[nodiscard]] std::size_t droppedZeroRows() const { return droppedZero_; }

  /// The rows whose indices are given, in that order (provenance kept).
  [[nodiscard]] ConstraintSet subset(const std::vector<std::size_t>& indices) const;

 private:
  int dimension_;
  std::vector<double> data_;  ///< row-major n × d
  std::vector<RowProvenance> provenance_;
  std::size_t droppedZero_ = 0;
};

}  // namespace hscot
