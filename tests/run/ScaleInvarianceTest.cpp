// Units do not matter (core/Tolerances.hpp): scaling every feature by c_φ and the true reward by c_w gives the same
// candidate rows up to c_φ, the same universe, the same teaching sets and the same learned direction, and regrets
// scaled by c_φ·c_w; permuting the states of every member changes no optimal value, tie or regret.

#include "hscot/config/CellConfig.hpp"
#include "hscot/run/CellRun.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace hscot {
namespace {

constexpr const char* kCell = R"(
[environment]
family = "gridworld"
count = 10
heldout_fraction = 0.2
[feedback]
modalities = ["demonstration", "comparison", "estop", "correction"]
trajs_per_state = 6
max_horizon = 30
total_budget = 200
[teaching]
methods = ["hscot", "uniform"]
uniform_trials = 2
[run]
threads = 2
)";

/// The family with every feature multiplied by featureScale, w* by rewardScale, and state s of every member renamed
/// permutation[s] (identity when empty).
EnvironmentFamily transformed(const EnvironmentFamily& family, double featureScale, double rewardScale,
                              const std::vector<StateId>& permutation) {
  EnvironmentFamily out = family;
  out.trueReward = family.trueReward * rewardScale;
  out.layouts.clear();  // a permuted member no longer matches its layout's cell order
  out.mdps.clear();
  for (const Mdp& mdp : family.mdps) {
    MdpSpec spec = mdp.spec();
    spec.features *= featureScale;
    if (!permutation.empty()) {
      const int S = spec.numStates;
      const int A = spec.numActions;
      MdpSpec moved = spec;
      for (int s = 0; s < S; ++s) {
        const StateId to = permutation[static_cast<std::size_t>(s)];
        moved.features.row(to) = spec.features.row(s);
        for (int a = 0; a < A; ++a) {
          auto successors = spec.transitions[static_cast<std::size_t>(s * A + a)];
          for (Transition& t : successors) t.next = permutation[static_cast<std::size_t>(t.next)];
          moved.transitions[static_cast<std::size_t>(to * A + a)] = successors;
        }
        if (spec.startDistribution.size() == S) moved.startDistribution(to) = spec.startDistribution(s);
        if (!spec.labels.empty()) moved.labels[static_cast<std::size_t>(to)] = spec.labels[static_cast<std::size_t>(s)];
        if (!spec.kinds.empty()) moved.kinds[static_cast<std::size_t>(to)] = spec.kinds[static_cast<std::size_t>(s)];
      }
      for (StateId& t : moved.terminals) t = permutation[static_cast<std::size_t>(t)];
      std::sort(moved.terminals.begin(), moved.terminals.end());
      spec = std::move(moved);
    }
    out.mdps.emplace_back(std::move(spec));
  }
  return out;
}

CellResult runOn(const EnvironmentFamily& family) {
  CellConfig config = parseCellConfig(kCell, "scale.toml");
  config.base.given = std::make_shared<const EnvironmentFamily>(family);
  return runCell(config);
}

TEST(ScaleInvariance, UnitsOfFeaturesAndRewardChangeNoDecision) {
  const CellConfig config = parseCellConfig(kCell, "scale.toml");
  const EnvironmentFamily family = makeConfiguredFamily(config.base);
  const CellResult base = runOn(family);
  ASSERT_GE(base.universe.size(), 4U);
  ASSERT_FALSE(base.methods.front().runs.front().teaching.atoms.empty());
  for (const double featureScale : {1e-6, 1.0, 1e6}) {
    for (const double rewardScale : {1e-6, 1.0, 1e6}) {
      if (featureScale == 1.0 && rewardScale == 1.0) continue;
      SCOPED_TRACE("features ×" + std::to_string(featureScale) + ", reward ×" + std::to_string(rewardScale));
      const CellResult scaled = runOn(transformed(family, featureScale, rewardScale, {}));
      const double unit = featureScale * rewardScale;  // of every value and regret
      ASSERT_EQ(scaled.universe.size(), base.universe.size());
      for (std::size_t k = 0; k < base.candidates.environments.size(); ++k)
        ASSERT_EQ(scaled.candidates.environments[k].atoms.size(), base.candidates.environments[k].atoms.size());
      ASSERT_EQ(scaled.methods.size(), base.methods.size());
      for (std::size_t m = 0; m < base.methods.size(); ++m) {
        for (std::size_t r = 0; r < base.methods[m].runs.size(); ++r) {
          SCOPED_TRACE(base.methods[m].method + " run " + std::to_string(r));
          const MethodRun& a = base.methods[m].runs[r];
          const MethodRun& b = scaled.methods[m].runs[r];
          EXPECT_EQ(b.teaching.atoms, a.teaching.atoms);
          EXPECT_EQ(b.learned.status, a.learned.status);
          // ŵ is a direction on the ball ‖w‖₁ ≤ 1 of unit rows: the same whatever the units.
          EXPECT_LT((b.learned.weights - a.learned.weights).lpNorm<Eigen::Infinity>(), 1e-6);
          EXPECT_NEAR(b.heldOut.meanRegret / unit, a.heldOut.meanRegret, 1e-6 * (1.0 + a.heldOut.meanRegret));
          EXPECT_NEAR(b.train.meanRegret / unit, a.train.meanRegret, 1e-6 * (1.0 + a.train.meanRegret));
        }
      }
    }
  }
}

TEST(ScaleInvariance, PermutingTheStatesChangesNoRegret) {
  const CellConfig config = parseCellConfig(kCell, "scale.toml");
  const EnvironmentFamily family = makeConfiguredFamily(config.base);
  const int S = family.mdps.front().numStates();
  std::vector<StateId> permutation(static_cast<std::size_t>(S));
  std::iota(permutation.begin(), permutation.end(), 0);
  std::reverse(permutation.begin(), permutation.end());
  const EnvironmentFamily moved = transformed(family, 1.0, 1.0, permutation);
  // The sampled pools depend on the order of the states, so compare what the order cannot change: the optimal
  // values, ties and regrets of a learned ŵ, member by member.
  const CellResult base = runOn(family);
  const std::vector<SolvedEnvironment> here = solveFamily(family, 1);
  const std::vector<SolvedEnvironment> there = solveFamily(moved, 1);
  for (std::size_t m = 0; m < base.methods.size(); ++m) {
    const Vector& w = base.methods[m].runs.front().learned.weights;
    for (std::size_t k = 0; k < family.size(); ++k) {
      SCOPED_TRACE(base.methods[m].method + ", member " + std::to_string(k));
      for (StateId s = 0; s < S; ++s) {
        const auto to = static_cast<std::size_t>(permutation[static_cast<std::size_t>(s)]);
        EXPECT_NEAR(there[k].optimal.values(static_cast<Eigen::Index>(to)), here[k].optimal.values(s), 1e-9);
        EXPECT_EQ(there[k].optimal.optimalActions[to], here[k].optimal.optimalActions[static_cast<std::size_t>(s)]);
      }
      const RegretResult a = evaluateRegret(family.mdps[k], here[k], family.trueReward, w);
      const RegretResult b = evaluateRegret(moved.mdps[k], there[k], moved.trueReward, w);
      EXPECT_NEAR(b.regret, a.regret, 1e-9 * (1.0 + a.regret));
      EXPECT_NEAR(b.worstTieRegret, a.worstTieRegret, 1e-9 * (1.0 + a.worstTieRegret));
    }
  }
}

}  // namespace
}  // namespace hscot
