// TrajectoryPool: sizes and grouping, agreement with randomRollout on the documented per-rollout streams, and
// stored Φ / returns equal to those computed from each (redrawn) trajectory.
#include "FeedbackFixtures.hpp"
#include "TestSeed.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(TrajectoryPool, SizesAndGroupingByStartState) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const TrajectoryPool pool =
      TrajectoryPool::build(mdp, fixture.family.trueReward, {7, 30}, Rng(1337).child("pool", {0}));
  ASSERT_EQ(pool.size(), mdp.numNonTerminal() * 7);
  EXPECT_EQ(pool.features().rows(), pool.size());
  EXPECT_EQ(pool.features().cols(), mdp.featureDim());
  EXPECT_EQ(pool.returns().size(), pool.size());
  ASSERT_EQ(static_cast<int>(pool.startStates().size()), mdp.numNonTerminal());
  int next = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const PoolRange range = pool.byStart(s);
    if (mdp.isTerminal(s)) {
      EXPECT_TRUE(range.empty());
      continue;
    }
    EXPECT_EQ(range, (PoolRange{next, next + 7}));  // state order, consecutive
    for (int i = range.begin; i < range.end; ++i) EXPECT_EQ(pool.start(i), s);
    next = range.end;
  }
  EXPECT_EQ(next, pool.size());
  EXPECT_TRUE(pool.byStart(-1).empty());
  EXPECT_TRUE(pool.byStart(mdp.numStates()).empty());
  EXPECT_TRUE(TrajectoryPool().empty());
  EXPECT_THROW((void)TrajectoryPool().mdp(), std::invalid_argument);
  EXPECT_EQ(pool.mdp(), mdp);  // its own copy
}

TEST(TrajectoryPool, IsTheSequenceOfRandomRolloutsOfEachStateStream) {
  const auto& fixture = testing::registryFixture("lavaworld");
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    const Mdp& mdp = fixture.family.mdps[seed % fixture.family.size()];
    const Rng poolStream = Rng(seed).child("pool", {seed % fixture.family.size()});
    const TrajectoryPool pool = TrajectoryPool::build(mdp, fixture.family.trueReward, {5, 40}, poolStream);
    for (const StateId s : pool.startStates()) {
      Rng stateStream = poolStream.child("state", {static_cast<std::uint64_t>(s)});
      const PoolRange range = pool.byStart(s);
      for (int i = range.begin; i < range.end; ++i) {
        const std::uint64_t rolloutSeed = stateStream.nextU64();
        EXPECT_EQ(pool.rolloutSeed(i), rolloutSeed);
        Rng rng(rolloutSeed);
        const Trajectory expected = randomRollout(mdp, s, 40, rng);
        const Trajectory stored = pool.trajectory(i);
        ASSERT_EQ(stored, expected) << "pool index " << i;
        EXPECT_EQ(pool.length(i), expected.length());
        EXPECT_EQ(pool.endedInTerminal(i), expected.endedInTerminal());
        // Φ and the return are stored once, as the same numbers the trajectory gives.
        const Vector phi = discountedFeatureCount(mdp, stored);
        for (int j = 0; j < mdp.featureDim(); ++j) EXPECT_EQ(pool.features()(i, j), phi(j));
        EXPECT_EQ(pool.returnOf(i), trajectoryReturn(mdp, stored, fixture.family.trueReward));
        EXPECT_NO_THROW(stored.validate(mdp));
      }
    }
  }
}

TEST(TrajectoryPool, RejectsBadOptions) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[0];
  const Rng rng(1);
  EXPECT_THROW((void)TrajectoryPool::build(mdp, fixture.family.trueReward, {0, 10}, rng), std::invalid_argument);
  EXPECT_THROW((void)TrajectoryPool::build(mdp, fixture.family.trueReward, {3, 0}, rng), std::invalid_argument);
  EXPECT_THROW((void)TrajectoryPool::build(mdp, Vector::Zero(2), {3, 10}, rng), std::invalid_argument);
  EXPECT_THROW((void)TrajectoryPool().trajectory(0), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
