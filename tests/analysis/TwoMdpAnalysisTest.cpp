// The two-MDP example: the authors' irredundant gBEC rows, margins and grid areas (docs/reference-behaviour.md §13.2), and
// gBEC_1 ⊊ gBEC_2 (the paper's Fig. 4).
#include "hscot/analysis/TwoMdpAnalysis.hpp"



#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(TwoMdpAnalysis, MatchesTheAuthorsRowsMarginsAndAreas) {
  const TwoMdpResult r = analyzeTwoMdp();
  ASSERT_EQ(r.members.size(), 2u);
  const Matrix expected[2] = {Matrix{{0.0, -1.0}, {-0.321, 0.947079}}, Matrix{{0.0, -1.0}, {-0.999559, 0.029688}}};
  const double margins[2][2] = {{0.242536, 0.081716}, {0.242536, 0.962515}};
  const double areas[2] = {0.0424, 0.2463};
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(k);
    const TwoMdpMember& m = r.members[k];
    ASSERT_EQ(m.gbec.keptRows.rows(), 2);
    EXPECT_TRUE(m.gbec.trueRewardFeasible);
    for (Eigen::Index i = 0; i < 2; ++i) {
      // Match by direction (the order of the kept rows is the order of their states).
      Eigen::Index j = (m.gbec.keptRows.row(i) - expected[k].row(0)).norm() < 1e-3 ? 0 : 1;
      EXPECT_NEAR((m.gbec.keptRows.row(i) - expected[k].row(j) / expected[k].row(j).norm()).norm(), 0.0, 2e-6);
      EXPECT_NEAR(m.gbec.margins[static_cast<std::size_t>(i)], margins[k][j], 2e-6);
    }
    EXPECT_NEAR(m.gridArea, areas[k], 5e-5);
    EXPECT_NEAR(m.exactSquareArea, areas[k], 1e-3);
    EXPECT_EQ(m.volume.status, VolumeStatus::Converged);
    EXPECT_LT(r.rowDeviation[k], 1e-5);
  }
  EXPECT_NEAR(r.members[0].exactSquareArea, 0.042367, 1e-6);
  EXPECT_NEAR(r.members[1].exactSquareArea, 0.246287, 1e-6);
  EXPECT_TRUE(r.firstInsideSecond);
  EXPECT_FALSE(r.secondInsideFirst);
  EXPECT_LT(r.members[0].volume.value, r.members[1].volume.value);
}

}  // namespace
}  // namespace hscot
