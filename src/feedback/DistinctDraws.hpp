#pragma once
// Internal to src/feedback: distinct indices of [0, n) drawn one at a time by a lazy Fisher–Yates shuffle. The
// k-th draw (k = 0, 1, …) consumes one Rng::below(n − k), the same numbers as the first k steps of
// Rng::sampleWithoutReplacement, so draws can be interleaved with other uses of the stream and a longer run of
// queries extends a shorter one.

#include "hscot/core/Rng.hpp"

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace hscot::detail {

class DistinctDraws {
 public:
  explicit DistinctDraws(std::size_t n) : order_(n) { std::iota(order_.begin(), order_.end(), std::size_t{0}); }

  [[nodiscard]] std::size_t remaining() const { return order_.size() - drawn_; }

  /// The next distinct index; remaining() must be positive.
  std::size_t next(Rng& rng) {
    const std::size_t j = drawn_ + static_cast<std::size_t>(rng.below(order_.size() - drawn_));
    std::swap(order_[drawn_], order_[j]);
    return order_[drawn_++];
  }

 private:
  std::vector<std::size_t> order_;
  std::size_t drawn_ = 0;
};

}  // namespace hscot::detail
