#pragma once
// Internal to src/feedback: the one loop that accumulates Φ(τ) = Σ_{t<L} γ^t φ(s_{t+1}), shared by
// discountedFeatureCount and the trajectory pool so that both produce bit-identical numbers.

#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstddef>
#include <span>

namespace hscot::detail {

/// out[0..d) = Φ of the state sequence (overwritten). States must be in range.
inline void accumulateFeatureCount(const Mdp& mdp, std::span<const StateId> states, double* out) {
  const auto d = static_cast<std::size_t>(mdp.featureDim());
  const double* features = mdp.features().data();  // row-major S × d
  for (std::size_t j = 0; j < d; ++j) out[j] = 0.0;
  double discount = 1.0;  // γ^t
  for (std::size_t t = 1; t < states.size(); ++t) {
    const double* phi = features + static_cast<std::size_t>(states[t]) * d;
    for (std::size_t j = 0; j < d; ++j) out[j] += discount * phi[j];
    discount *= mdp.gamma();
  }
}

/// Σ_j w_j x_j in index order: every return in src/feedback is formed this way, so equal Φ give equal returns.
inline double orderedDot(const Vector& w, const double* x) {
  double r = 0.0;
  for (Eigen::Index j = 0; j < w.size(); ++j) r += w(j) * x[j];
  return r;
}

}  // namespace hscot::detail
