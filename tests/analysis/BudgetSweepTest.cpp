// Finite feedback sets and the budget sweep: rational rows hold at w*, draws do not depend on the thread count,
// the ordering check reads the means.
#include "hscot/analysis/BudgetSweep.hpp"

#include "hscot/analysis/FeasibilityHeatmap.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(FiniteFeedback, RationalRowsHoldAtTheTruthAndDrawsIgnoreThreads) {
  const EnvironmentFamily two = makeTwoMdpExample();
  const std::vector<SolvedEnvironment> solved = solveFamily(two, 1);
  const std::vector<Modality> all(kPaperModalities.begin(), kPaperModalities.end());
  for (const FeedbackProtocol protocol : {FeedbackProtocol::Paper, FeedbackProtocol::Reference}) {
    FiniteFeedbackOptions options;
    options.protocol = protocol;
    const Rng root(1337);
    const FeedbackDraws one = drawFeedbackSets(two.mdps[0], solved[0], two.trueReward, all, {1, 3}, 2, options, root, 1);
    const FeedbackDraws twoThreads = drawFeedbackSets(two.mdps[0], solved[0], two.trueReward, all, {1, 3}, 2, options, root, 2);
    for (std::size_t m = 0; m < all.size(); ++m)
      for (std::size_t b = 0; b < 2; ++b)
        for (std::size_t r = 0; r < 2; ++r) {
          const Matrix& V = one.sets[m][b][r];
          EXPECT_EQ(V, twoThreads.sets[m][b][r]);
          // Rational teachers: w* satisfies every row (the authors' E-stop rule may not; it is undiscounted).
          if (V.rows() > 0 && !(protocol == FeedbackProtocol::Reference && all[m] == Modality::EStop)) {
            EXPECT_GE((V * two.trueReward).minCoeff(), -1e-9) << toString(all[m]);
          }
        }
  }
  Rng rng(1);
  const auto solver = makeDefaultLpSolver();
  EXPECT_THROW((void)drawFeedbackRows(two.mdps[0], solved[0], two.trueReward, Modality::Comparison, 0, {}, rng, *solver),
               std::invalid_argument);
}

TEST(BudgetSweep, SummarizesAndChecksTheOrdering) {
  BudgetSweepOptions options;
  options.budgets = {1, 3};
  options.repetitions = 3;
  options.threads = 1;
  const BudgetSweepResult r = runBudgetSweep(options);
  ASSERT_EQ(r.cells.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    for (const BudgetCell& c : r.cells[b]) {
      EXPECT_EQ(c.values.size(), 3u);
      EXPECT_GE(c.mean, 0.0);
      EXPECT_LE(c.mean, 1.0);
      EXPECT_NEAR(c.gridMean, c.mean, 0.02);
    }
    EXPECT_EQ(r.ordering[b][0], r.cells[b][0].mean <= r.cells[b][1].mean);
  }
  ASSERT_TRUE(r.demoAtThree.has_value());
  EXPECT_THROW((void)runBudgetSweep(BudgetSweepOptions{{0}, 1, {}, 200, 1, 1}), std::invalid_argument);
}

TEST(FeasibilityHeatmap, CountsAgreeWithTheTruthAndTheSweep) {
  HeatmapOptions options;
  options.sweep.budgets = {2};
  options.sweep.repetitions = 3;
  options.sweep.threads = 1;
  options.resolution = 21;
  const FeasibilityHeatmaps maps = computeFeasibilityHeatmaps(options);
  ASSERT_EQ(maps.counts.size(), 1u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(maps.atTruth[0][k], 1.0);  // rational teachers never exclude w*
    EXPECT_EQ(maps.counts[0][k].size(), 21u * 21u);
    for (const auto c : maps.counts[0][k]) EXPECT_LE(c, 3);
  }
}

}  // namespace
}  // namespace hscot
