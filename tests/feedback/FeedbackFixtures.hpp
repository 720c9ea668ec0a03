#pragma once
// Shared fixtures of the feedback tests: solved registry families (solved once per test run) and small families
// built for one property.

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"

#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace hscot::testing {

struct SolvedFixture {
  EnvironmentFamily family;
  std::vector<SolvedEnvironment> solved;
  std::vector<int> allEnvironments;  ///< 0..K−1
};

inline SolvedFixture makeSolvedFixture(EnvironmentFamily family) {
  SolvedFixture fixture;
  fixture.solved = solveFamily(family, 2);
  fixture.allEnvironments.resize(family.size());
  std::iota(fixture.allEnvironments.begin(), fixture.allEnvironments.end(), 0);
  fixture.family = std::move(family);
  return fixture;
}

/// The registry family `name` at seed 1337, solved once per test run.
inline const SolvedFixture& registryFixture(const std::string& name) {
  static std::map<std::string, SolvedFixture> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, makeSolvedFixture(makeEnvironmentFamily(name, 1337))).first;
  return it->second;
}

/// A width × height open grid with the goal (terminal) at (goalX, goalY) and one-hot state features φ(s) = e_cell
/// (d = width·height), so that a row's support names the states it involves.
inline Mdp oneHotGridMdp(int width, int height, int goalX, int goalY, double slip = 0.0) {
  GridLayout layout = GridLayout::filled(width, height);
  layout.set(goalX, goalY, Cell::Goal);
  FourMoveGridOptions options;
  options.slip = slip;
  options.name = "one-hot-grid";
  const int cells = width * height;
  return buildFourMoveGridMdp(layout, Matrix::Identity(cells, cells), options);
}

/// Settings small enough for debug-build tests: trajsPerState 20, maxHorizon 60, every modality.
inline FeedbackSettings smallSettings(int totalBudget) {
  FeedbackSettings settings;
  settings.modalities = std::vector<Modality>(kAllModalities.begin(), kAllModalities.end());
  settings.trajsPerState = 20;
  settings.maxHorizon = 60;
  settings.totalBudget = totalBudget;
  return settings;
}

/// Binomial (Poisson-binomial) check: a count of independent events with success probabilities p_i lies within
/// `sigmas` standard deviations (plus 1 for discreteness) of Σ p_i. At 4σ a correct model fails with probability
/// below 1e-4 (Chebyshev would give 1/16; the sums here are near-normal).
struct CountBound {
  double expected = 0.0;
  double variance = 0.0;
  void add(double p) {
    expected += p;
    variance += p * (1.0 - p);
  }
  [[nodiscard]] double halfWidth(double sigmas = 4.0) const { return sigmas * std::sqrt(variance) + 1.0; }
};

}  // namespace hscot::testing
