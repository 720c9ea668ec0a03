// The 2 × 3 layout sweep: the layout counts 6·C(6, k), MDP 1 of the two-MDP example rebuilt from its layout, and a
// small sweep whose gBECs all contain w*.
#include "hscot/analysis/LayoutSweep.hpp"

#include "hscot/env/TwoMdpExample.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(LayoutSweep, EnumeratesEveryLayout) {
  const int expected[6] = {6, 36, 90, 120, 90, 36};
  for (int k = 0; k <= 5; ++k) {
    const auto all = enumerateTwoColourLayouts(k);
    EXPECT_EQ(static_cast<int>(all.size()), expected[k]);
    for (const auto& l : all) EXPECT_EQ(l.redCount(), k);
  }
  EXPECT_THROW((void)enumerateTwoColourLayouts(7), std::invalid_argument);
}

TEST(LayoutSweep, RebuildsTheTwoMdpExample) {
  TwoColourLayout layout;
  layout.red[1] = true;
  layout.terminal = 2;
  const Mdp mdp = buildTwoColourMdp(layout);
  const EnvironmentFamily family = makeTwoMdpExample();
  const Mdp& example = family.mdps[0];
  EXPECT_EQ(mdp.features(), example.features());
  for (StateId s = 0; s < mdp.numStates(); ++s)
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      EXPECT_TRUE(std::ranges::equal(mdp.transitions(s, a), example.transitions(s, a)));
}

TEST(LayoutSweep, SmallSweepIsFeasibleAndDeterministic) {
  LayoutSweepOptions options;
  options.perK = 2;
  options.population = false;
  options.threads = 1;
  const LayoutSweepResult one = runLayoutSweep(options);
  EXPECT_EQ(one.layouts.size(), 10u);
  EXPECT_EQ(one.feasible, 10);
  for (const LayoutRecord& r : one.layouts) {
    EXPECT_GE(r.volume, 0.0);
    EXPECT_NEAR(r.gridArea, r.exactSquareArea, 0.02);
  }
  options.threads = 2;
  const LayoutSweepResult two = runLayoutSweep(options);
  EXPECT_EQ(toJson(one).dump(), toJson(two).dump());
}

}  // namespace
}  // namespace hscot
