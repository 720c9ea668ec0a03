// computeDiscountedSums: the shared linear solve behind policy evaluation and successor features — input checks,
// the method chosen by Auto, and the degenerate cases (B = 0, γ = 0).

#include "hscot/mdp/DiscountedSums.hpp"

#include "hscot/core/Rng.hpp"

#include "RandomMdp.hpp"
#include "TestSeed.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace hscot {
namespace {

using testing::randomMdp;
using testing::randomPolicy;
using testing::seedTrace;
using testing::testSeeds;

TEST(DiscountedSums, RejectsBadEnteringValues) {
  Rng rng(1337);
  const Mdp mdp = randomMdp(rng);
  const Policy policy = Policy::uniformRandom(mdp);
  EXPECT_THROW((void)computeDiscountedSums(mdp, policy, Matrix::Zero(mdp.numStates() + 1, 2)), std::invalid_argument);
  Matrix bad = Matrix::Zero(mdp.numStates(), 2);
  bad(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)computeDiscountedSums(mdp, policy, bad), std::invalid_argument);
}

// Zero entering values give zero sums and a zero residual (not 0/0).
TEST(DiscountedSums, ZeroValuesGiveZeroSums) {
  Rng rng(1337);
  const Mdp mdp = randomMdp(rng);
  const auto sums = computeDiscountedSums(mdp, Policy::uniformRandom(mdp), Matrix::Zero(mdp.numStates(), 3));
  EXPECT_TRUE(sums.perState.isZero(0.0));
  EXPECT_TRUE(sums.perStateAction.isZero(0.0));
  EXPECT_EQ(sums.residual, 0.0);
  EXPECT_EQ(sums.methodUsed, LinearSolveMethod::Exact);
}

// With γ = 0 only the next entered state counts: X(s) = Σ_a π Σ_s' T R(s'), Y(s,a) = Σ_s' T R(s').
TEST(DiscountedSums, GammaZeroIsTheExpectedNextValue) {
  for (const auto seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng = Rng(seed).child("discounted-sums");
    const Mdp mdp = randomMdp(rng, 5, 60, 0.0);
    const Policy policy = randomPolicy(rng, mdp);
    const auto sums = computeDiscountedSums(mdp, policy, mdp.features());
    const int A = mdp.numActions();
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      Eigen::RowVectorXd expectedState = Eigen::RowVectorXd::Zero(mdp.featureDim());
      for (ActionId a = 0; a < A; ++a) {
        Eigen::RowVectorXd expected = Eigen::RowVectorXd::Zero(mdp.featureDim());
        if (!mdp.isTerminal(s))
          for (const Transition& tr : mdp.transitions(s, a)) expected += tr.probability * mdp.features().row(tr.next);
        expectedState += policy(s, a) * expected;
        EXPECT_LE((sums.perStateAction.row(static_cast<Eigen::Index>(s) * A + a) - expected).lpNorm<Eigen::Infinity>(),
                  1e-12);
      }
      EXPECT_LE((sums.perState.row(s) - expectedState).lpNorm<Eigen::Infinity>(), 1e-12) << "s " << s;
    }
  }
}

TEST(DiscountedSums, MethodNames) {
  EXPECT_EQ(toString(LinearSolveMethod::Auto), "auto");
  EXPECT_EQ(toString(LinearSolveMethod::Exact), "exact");
  EXPECT_EQ(toString(LinearSolveMethod::Iterative), "iterative");
}

}  // namespace
}  // namespace hscot
