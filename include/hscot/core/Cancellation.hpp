#pragma once
// Whether a row formed as a difference of two feature sums is a direction or rounding noise (core/Tolerances.hpp
// kCancellation): v = a − b is noise when ‖v‖₂ ≤ kCancellation·max(‖a‖₂, ‖b‖₂), or when ‖v‖₂ < kZeroRow (no
// direction can be computed). The cut scales with the operands, so scaling the features by c > 0 keeps and drops
// the same rows.

#include "hscot/core/Tolerances.hpp"

#include <algorithm>

namespace hscot {

/// ‖a − b‖₂ = differenceNorm is rounding noise beside operands of norm at most operandNorm = max(‖a‖₂, ‖b‖₂).
[[nodiscard]] inline bool isCancellation(double differenceNorm, double operandNorm) {
  return !(differenceNorm >= tolerance::kZeroRow) || differenceNorm <= tolerance::kCancellation * operandNorm;
}

/// The same for vectors: whether a − b is rounding noise (a and b: any Eigen vectors of one size).
template <typename A, typename B>
[[nodiscard]] bool isCancellationOf(const A& a, const B& b) {
  return isCancellation((a - b).norm(), std::max(a.norm(), b.norm()));
}

}  // namespace hscot
