#include "hscot/constraints/CanonicalKey.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace hscot {

std::size_t CanonicalKeyHash::operator()(const CanonicalKey& key) const noexcept {
  // SplitMix64 finaliser over the components, chained.
  std::uint64_t h = 0x9E3779B97F4A7C15ULL ^ key.components.size();
  for (const std::int64_t c : key.components) {
    std::uint64_t x = h ^ static_cast<std::uint64_t>(c);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    h = x ^ (x >> 31);
  }
  return static_cast<std::size_t>(h);
}

CanonicalKey canonicalKey(const Eigen::Ref<const Vector>& v, KeySign sign) {
  if (!v.allFinite()) throwInvalid("canonicalKey: the row has a non-finite entry");
  const double norm = v.norm();
  if (norm < tolerance::kZeroRow)
    throwInvalid("canonicalKey: a zero row has no direction (‖v‖₂ = {} < kZeroRow = {})", norm, tolerance::kZeroRow);
  const double scale = std::ldexp(1.0, kCanonicalKeyBits) / norm;
  CanonicalKey key;
  key.components.resize(static_cast<std::size_t>(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k) key.components[static_cast<std::size_t>(k)] = std::llround(v(k) * scale);
  if (sign == KeySign::MergeOpposite) {
    const auto first = std::find_if(key.components.begin(), key.components.end(), [](std::int64_t c) { return c != 0; });
    if (first != key.components.end() && *first < 0)
      for (std::int64_t& c : key.components) c = -c;
  }
  return key;
}

namespace {

template <typename RowAt>
std::vector<std::size_t> firstOfEachKey(std::size_t n, KeySign sign, RowAt rowAt) {
  std::unordered_set<CanonicalKey, CanonicalKeyHash> seen;
  seen.reserve(n);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (seen.insert(canonicalKey(rowAt(i), sign)).second) kept.push_back(i);
  return kept;
}

}  // namespace

std::vector<std::size_t> deduplicate(const ConstraintSet& constraints, KeySign sign) {
  return firstOfEachKey(constraints.size(), sign, [&](std::size_t i) { return Vector(constraints.row(i)); });
}

std::vector<std::size_t> deduplicateRows(const Matrix& rows, KeySign sign) {
  return firstOfEachKey(static_cast<std::size_t>(rows.rows()), sign,
                        [&](std::size_t i) { return Vector(rows.row(static_cast<Eigen::Index>(i)).transpose()); });
}

}  // namespace hscot
