#pragma once
// Random MDPs for the property tests of tests/mdp: S in [5, 60], A in [2, 5], 1–3 successors per (s, a) with random
// normalised probabilities, a few absorbing terminals, d in [1, 5] features ~ N(0, 1), γ = 0.95. Everything is drawn
// from the given Rng, so a seed reproduces the MDP exactly.

#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/mdp/Mdp.hpp"
#include "hscot/mdp/Policy.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hscot::testing {

/// S is drawn from [minStates, maxStates]; larger MDPs exercise the sparse solvers.
inline Mdp randomMdp(Rng& rng, int minStates = 5, int maxStates = 60, double gamma = 0.95) {
  MdpSpec spec;
  spec.name = "random[" + rng.path() + "]";
  spec.numStates = static_cast<int>(rng.integer(minStates, static_cast<std::int64_t>(maxStates) + 1));
  spec.numActions = static_cast<int>(rng.integer(2, 6));
  spec.gamma = gamma;
  const auto S = static_cast<std::size_t>(spec.numStates);
  const auto A = static_cast<std::size_t>(spec.numActions);
  const auto d = static_cast<Eigen::Index>(rng.integer(1, 6));

  // Up to S/5 terminals (at least one), never all states.
  const auto numTerminals = static_cast<std::size_t>(rng.integer(1, static_cast<std::int64_t>(S / 5) + 1));
  std::vector<bool> terminal(S, false);
  for (const std::size_t t : rng.sampleWithoutReplacement(S, numTerminals)) {
    terminal[t] = true;
    spec.terminals.push_back(static_cast<StateId>(t));
  }

  spec.transitions.resize(S * A);
  for (std::size_t s = 0; s < S; ++s) {
    for (std::size_t a = 0; a < A; ++a) {
      auto& list = spec.transitions[s * A + a];
      if (terminal[s]) {
        list.push_back({static_cast<StateId>(s), 1.0});
        continue;
      }
      const auto k = static_cast<std::size_t>(rng.integer(1, 4));
      const auto successors = rng.sampleWithoutReplacement(S, k);
      std::vector<double> weights(k);
      double total = 0.0;
      for (double& weight : weights) {
        weight = 0.05 + rng.uniform();
        total += weight;
      }
      for (std::size_t i = 0; i < k; ++i)
        list.push_back({static_cast<StateId>(successors[i]), weights[i] / total});
    }
  }

  spec.features = Matrix(static_cast<Eigen::Index>(S), d);
  for (Eigen::Index s = 0; s < spec.features.rows(); ++s)
    for (Eigen::Index j = 0; j < d; ++j) spec.features(s, j) = rng.normal();
  return Mdp(std::move(spec));
}

/// w ~ N(0, 1)^d.
inline Vector randomWeights(Rng& rng, const Mdp& mdp) {
  Vector w(mdp.featureDim());
  for (Eigen::Index j = 0; j < w.size(); ++j) w(j) = rng.normal();
  return w;
}

/// A random stochastic policy: each non-terminal row is a normalised vector of uniform weights (some set to 0, so
/// that policies with unused actions are covered too; at least one action keeps a positive weight).
inline Policy randomPolicy(Rng& rng, const Mdp& mdp) {
  Matrix p = Matrix::Zero(mdp.numStates(), mdp.numActions());
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    double total = 0.0;
    for (ActionId a = 0; a < mdp.numActions(); ++a) {
      p(s, a) = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
      total += p(s, a);
    }
    if (total == 0.0) {
      p(s, 0) = 1.0;
      total = 1.0;
    }
    p.row(s) /= total;
  }
  return {mdp, std::move(p)};
}

}  // namespace hscot::testing
