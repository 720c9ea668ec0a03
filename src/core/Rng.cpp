#include "hscot/core/Rng.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace hscot {
namespace {

// SplitMix64 finaliser: a bijective 64-bit mixer (Steele, Lea & Flood 2014).
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a over the name's bytes, so that names, not their addresses, define streams.
std::uint64_t hashName(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

Rng::Rng(std::uint64_t rootSeed) : Rng(rootSeed, mix64(rootSeed), std::string()) {}

std::string Rng::path() const { return path_.empty() ? std::to_string(rootSeed_) : path_; }

Rng::Rng(std::uint64_t rootSeed, std::uint64_t key, std::string path)
    : rootSeed_(rootSeed), key_(key), path_(std::move(path)) {
  std::uint64_t x = key_;
  for (auto& word : state_) {
    x += 0x9e3779b97f4a7c15ULL;
    word = mix64(x);
  }
}

Rng Rng::child(std::string_view name, std::initializer_list<std::uint64_t> indices) const {
  // key' = mix(key ⊕ mix(hash(name))), then folded with every index in order, and with the count of indices so
  // that ("a", {}) and ("a", {0}) differ.
  std::uint64_t key = mix64(key_ ^ mix64(hashName(name)));
  std::string path = this->path() + "/" + std::string(name);
  if (indices.size() > 0) {
    path += "[";
    bool first = true;
    for (const auto index : indices) {
      key = mix64(key ^ mix64(index + 0x632be59bd9b4e019ULL));
      if (!first) path += ',';
      path += std::to_string(index);
      first = false;
    }
    path += "]";
  }
  key = mix64(key + indices.size());
  return Rng(rootSeed_, key, std::move(path));
}

double Rng::uniform(double lo, double hi) {
  if (!(lo <= hi) || !std::isfinite(hi - lo)) throwInvalid("Rng::uniform: need finite lo ≤ hi, got [{}, {})", lo, hi);
  if (lo == hi) return lo;
  const double x = lo + (hi - lo) * uniform();
  return x < hi ? x : std::nextafter(hi, lo);  // lo + (hi − lo)·u can round up to hi
}

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throwInvalid("Rng::below: n must be positive, got 0");
  // Rejection of the lowest (2^64 mod n) values makes r mod n exactly uniform.
  const std::uint64_t threshold = (0 - n) % n;
  std::uint64_t r = nextU64();
  while (r < threshold) r = nextU64();
  return r % n;
}

std::int64_t Rng::integer(std::int64_t lo, std::int64_t hiExclusive) {
  if (lo >= hiExclusive) throwInvalid("Rng::integer: empty range [{}, {})", lo, hiExclusive);
  const auto width = static_cast<std::uint64_t>(hiExclusive) - static_cast<std::uint64_t>(lo);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + below(width));
}

double Rng::normal() {
  if (hasSpareNormal_) {
    hasSpareNormal_ = false;
    return spareNormal_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(s) / s);
  spareNormal_ = v * scale;
  hasSpareNormal_ = true;
  return u * scale;
}

std::size_t Rng::categorical(std::span<const double> weights) {
  double largest = 0.0;
  for (const double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) throwInvalid("Rng::categorical: weight {} is not a finite non-negative number", w);
    largest = std::max(largest, w);
  }
  if (!(largest > 0.0)) throwInvalid("Rng::categorical: all {} weights are zero, expected a positive sum", weights.size());
  // Weights are scaled by the largest one, so that their sum cannot overflow.
  double total = 0.0;
  for (const double w : weights) total += w / largest;
  const double target = uniform() * total;
  double cumulative = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    cumulative += weights[i] / largest;
    last = i;
    if (target < cumulative) return i;
  }
  return last;  // target fell into rounding slack at the top
}

std::vector<std::size_t> Rng::sampleWithoutReplacement(std::size_t n, std::size_t k) {
  if (k > n) throwInvalid("Rng::sampleWithoutReplacement: k = {} exceeds n = {}", k, n);
  std::vector<std::size_t> pool(n);
  for (std::size_t i = 0; i < n; ++i) pool[i] = i;
  for (std::size_t i = 0; i < k; ++i) {
    const auto j = i + static_cast<std::size_t>(below(n - i));
    std::swap(pool[i], pool[j]);
  }
  pool.resize(k);
  return pool;
}

}  // namespace hscot
