// Least squares over a growing column set (src/constraints/GrowingLeastSquares.hpp): the same z as a fresh
// column-pivoting QR at every size, and a dependent column refused.
#include "constraints/GrowingLeastSquares.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Rng.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(GrowingLeastSquares, AgreesWithAFreshQrAsColumnsJoinAndAfterAClear) {
  for (const std::uint64_t seed : testing::testSeeds()) {
    SCOPED_TRACE(testing::seedTrace(seed));
    Rng rng = Rng(seed).child("growing-least-squares");
    const Eigen::Index d = 24;
    Eigen::MatrixXd a(d, d);
    Eigen::VectorXd h(d);
    for (Eigen::Index i = 0; i < d; ++i) {
      h(i) = rng.normal();
      for (Eigen::Index j = 0; j < d; ++j) a(i, j) = rng.normal();
    }
    detail::GrowingLeastSquares grown(h, d);
    for (Eigen::Index s = 1; s <= d; ++s) {
      ASSERT_TRUE(grown.add(a.col(s - 1)));
      ASSERT_EQ(grown.size(), s);
      const Eigen::VectorXd fresh = a.leftCols(s).colPivHouseholderQr().solve(h);
      EXPECT_LE((grown.solve() - fresh).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + fresh.lpNorm<Eigen::Infinity>()))
          << s << " columns";
    }
    EXPECT_FALSE(grown.add(a.col(0)));  // no room left
    grown.clear();
    ASSERT_TRUE(grown.add(a.col(3)));
    ASSERT_TRUE(grown.add(a.col(5)));
    Eigen::MatrixXd two(d, 2);
    two << a.col(3), a.col(5);
    EXPECT_LE((grown.solve() - two.colPivHouseholderQr().solve(h)).lpNorm<Eigen::Infinity>(), 1e-10);
    // A combination of the columns already there is refused, and leaves the factorisation as it was.
    EXPECT_FALSE(grown.add(2.0 * a.col(3) - 0.5 * a.col(5)));
    EXPECT_EQ(grown.size(), 2);
    EXPECT_FALSE(grown.add(Eigen::VectorXd::Zero(d)));
  }
}

}  // namespace
}  // namespace hscot
