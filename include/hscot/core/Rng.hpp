#pragma once
// Rng: an explicit, seedable random number generator with named child streams.
//
// Every stream is identified by a 64-bit key derived from (root seed, stream name, indices), e.g.
//   Rng root(1337);  Rng layout = root.child("layout", {i});
// A child's key depends only on its parent's key, its name and its indices, never on how many numbers the parent
// has drawn, so a result computed from stream ("layout", 7) is the same whichever other results were computed and
// whichever thread computed it. The generator is xoshiro256** seeded through SplitMix64; all distributions are
// implemented here (not by <random>), so the numbers are the same with every standard library.

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {

class Rng {
 public:
  /// The root stream of a run; `rootSeed` is what outputs record.
  explicit Rng(std::uint64_t rootSeed);

  /// The child stream (name, indices) of this stream. Const: it does not advance this stream.
  [[nodiscard]] Rng child(std::string_view name, std::initializer_list<std::uint64_t> indices = {}) const;

  [[nodiscard]] std::uint64_t rootSeed() const { return rootSeed_; }
  /// "root/name[i,j]/..." — for messages and debugging.
  [[nodiscard]] std::string path() const;

  /// 64 uniformly random bits: xoshiro256** 1.0 (Blackman & Vigna 2018). Inline: rollouts draw one per step.
  std::uint64_t nextU64() {
    const std::uint64_t result = std::rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }
  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  /// Uniform on [lo, hi); lo == hi returns lo.
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n), unbiased; n > 0.
  std::uint64_t below(std::uint64_t n);
  /// Uniform integer in [lo, hiExclusive); lo < hiExclusive.
  std::int64_t integer(std::int64_t lo, std::int64_t hiExclusive);
  /// Standard normal N(0, 1) (Marsaglia's polar method).
  double normal();
  /// Index i drawn with probability weights[i] / Σ weights; weights non-negative with a positive sum.
  std::size_t categorical(std::span<const double> weights);
  /// k distinct indices of [0, n), in the order drawn (a partial Fisher–Yates shuffle); k ≤ n.
  std::vector<std::size_t> sampleWithoutReplacement(std::size_t n, std::size_t k);

  /// Fisher–Yates shuffle.
  template <typename T>
  void shuffle(std::span<T> values) {
    for (std::size_t i = values.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(below(i));
      std::swap(values[i - 1], values[j]);
    }
  }

 private:
  Rng(std::uint64_t rootSeed, std::uint64_t key, std::string path);

  std::uint64_t rootSeed_;
  std::uint64_t key_;  ///< identity of the stream; children derive from it
  std::string path_;   ///< empty for a root stream, whose path is its seed (formatted on demand: no allocation)
  std::uint64_t state_[4];
  bool hasSpareNormal_ = false;
  double spareNormal_ = 0.0;
};

}  // namespace hscot
