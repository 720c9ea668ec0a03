// ConstraintSet: rows stored at unit length with provenance; zero rows dropped and counted; bad rows rejected.
#include "hscot/constraints/ConstraintSet.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hscot {
namespace {

TEST(ConstraintSet, StoresUnitRowsWithProvenance) {
  ConstraintSet set(3);
  EXPECT_TRUE(set.add(Vector{{3.0, 0.0, 4.0}}, {2, Modality::Comparison, 5, 0}));
  EXPECT_TRUE(set.add(Vector{{0.0, -2.0, 0.0}}, {0, Modality::EStop, 1, 1}));
  ASSERT_EQ(set.size(), 2U);
  EXPECT_NEAR(set.row(0)(0), 0.6, 1e-15);
  EXPECT_NEAR(set.row(0)(2), 0.8, 1e-15);
  EXPECT_EQ(set.row(1)(1), -1.0);
  EXPECT_EQ(set.rows().rows(), 2);
  EXPECT_EQ(set.rows()(0, 2), set.row(0)(2));
  EXPECT_EQ(set.provenance()[0], (RowProvenance{2, Modality::Comparison, 5, 0}));
  EXPECT_EQ(set.provenance()[1].modality, Modality::EStop);
}

TEST(ConstraintSet, DropsAndCountsZeroRows) {
  ConstraintSet set(2);
  EXPECT_FALSE(set.add(Vector::Zero(2), {}));
  EXPECT_FALSE(set.add(Vector{{1e-160, 0.0}}, {}));
  EXPECT_TRUE(set.add(Vector{{1e-6, 0.0}}, {}));
  EXPECT_EQ(set.size(), 1U);
  EXPECT_EQ(set.droppedZeroRows(), 2U);
  EXPECT_EQ(set.row(0)(0), 1.0);
}

TEST(ConstraintSet, RejectsWrongDimensionAndNonFiniteRows) {
  ConstraintSet set(2);
  EXPECT_THROW(set.add(Vector::Ones(3), {}), std::invalid_argument);
  EXPECT_THROW(set.add(Vector{{1.0, std::nan("")}}, {}), std::invalid_argument);
  EXPECT_THROW(ConstraintSet(0), std::invalid_argument);
}

TEST(ConstraintSet, SubsetKeepsOrderAndProvenance) {
  ConstraintSet set(2);
  for (int i = 0; i < 4; ++i) set.add(Vector{{1.0, static_cast<double>(i)}}, {i, Modality::Correction, i, 0});
  const ConstraintSet picked = set.subset({3, 1});
  ASSERT_EQ(picked.size(), 2U);
  EXPECT_EQ(picked.provenance()[0].environment, 3);
  EXPECT_EQ(picked.provenance()[1].environment, 1);
  EXPECT_EQ(picked.row(0), set.row(3));
  EXPECT_THROW((void)set.subset({4}), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
