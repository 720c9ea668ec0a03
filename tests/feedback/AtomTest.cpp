// Atom: the consistency test with its scale-free slack.
#include "hscot/feedback/Atom.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(FeedbackAtom, ConsistencyUsesAScaleFreeSlack) {
  Vector w(2);
  w << 1.0, 0.0;
  Vector satisfied(2), equal(2), nearlyEqual(2), violated(2);
  satisfied << 0.5, 3.0;
  equal << 0.0, 1e6;           // w·v = 0
  nearlyEqual << -1e-13, 1e3;  // w·v = −1e-13, ‖v‖ = 1e3: a cosine of −1e-16, rounding noise
  violated << -1e-6, 1.0;      // a cosine of −1e-6: a real violation
  EXPECT_TRUE(rowsConsistentWith({satisfied, equal, nearlyEqual}, w));
  EXPECT_FALSE(rowsConsistentWith({satisfied, violated}, w));
  EXPECT_FALSE(rowsConsistentWith({1e9 * violated}, w));  // scaling a row does not change the verdict
  EXPECT_TRUE(rowsConsistentWith({}, w));
  EXPECT_THROW((void)rowsConsistentWith({Vector::Zero(3)}, w), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
