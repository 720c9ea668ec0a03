// E-stop atoms: the halted trajectory by hand (both halt semantics), the best halt against brute force, the
// authors' saturating rule, the paper's trajectory-locality lemma, and a Boltzmann teacher's mistake rate.
#include "FeedbackFixtures.hpp"

#include "TestSeed.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

TEST(EStop, HaltedTrajectoryByHand) {
  const EnvironmentFamily family = makeTwoMdpExample();
  const Mdp& mdp = family.mdps[0];  // s0 blue, s1 red, s2 blue terminal, s3–s5 blue
  const double g = 0.99;
  // ξ_R = s3, s0, s1, s2 (L = 3): Φ(ξ_R) = φ(s0) + γφ(s1) + γ²φ(s2) = [γ, 1 + γ²].
  const std::vector<StateId> states{3, 0, 1, 2};
  // Halt at t = 1 (at s0). Stay: φ(s0) then re-enter s0 for k = 1, 2: [0, 1 + γ + γ²]. Truncate: [0, 1].
  const Vector stay = haltedFeatureCount(mdp, states, 1, EStopHalt::Stay);
  EXPECT_NEAR(stay(0), 0.0, 1e-15);
  EXPECT_NEAR(stay(1), 1.0 + g + g * g, 1e-15);
  const Vector cut = haltedFeatureCount(mdp, states, 1, EStopHalt::Truncate);
  EXPECT_NEAR(cut(0), 0.0, 1e-15);
  EXPECT_NEAR(cut(1), 1.0, 1e-15);
  // Halt at t = 0 with Stay: three re-entries of the start s3 (blue): [0, 1 + γ + γ²].
  EXPECT_NEAR(haltedFeatureCount(mdp, states, 0, EStopHalt::Stay)(1), 1.0 + g + g * g, 1e-15);
  // Rows are Φ(halted) − Φ(ξ_R), formed without cancellation.
  const Vector full = discountedFeatureCount(mdp, std::span<const StateId>(states));
  for (const EStopHalt halt : {EStopHalt::Stay, EStopHalt::Truncate})
    for (int t = 0; t <= 3; ++t)
      EXPECT_TRUE(estopRow(mdp, states, t, halt).isApprox(haltedFeatureCount(mdp, states, t, halt) - full, 1e-13) ||
                  (haltedFeatureCount(mdp, states, t, halt) - full).norm() < 1e-13)
          << "t = " << t;
  EXPECT_TRUE(estopRow(mdp, states, 3, EStopHalt::Stay).isZero(0.0));  // t = L is ξ_R itself
  EXPECT_THROW((void)estopRow(mdp, states, 4, EStopHalt::Stay), std::invalid_argument);
  EXPECT_THROW((void)estopRow(mdp, states, -1, EStopHalt::Stay), std::invalid_argument);
}

TEST(EStop, BestHaltMatchesBruteForce) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Vector& w = fixture.family.trueReward;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    const std::size_t k = seed % fixture.family.size();
    const Mdp& mdp = fixture.family.mdps[k];
    const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {2, 60}, Rng(seed).child("pool", {k}));
    for (int i = 0; i < pool.size(); ++i) {
      const Trajectory rollout = pool.trajectory(i);
      const std::vector<StateId>& states = rollout.states();
      for (const EStopHalt halt : {EStopHalt::Stay, EStopHalt::Truncate}) {
        double best = -std::numeric_limits<double>::infinity();
        for (int t = 0; t < pool.length(i); ++t) best = std::max(best, w.dot(estopRow(mdp, states, t, halt)));
        const HaltChoice choice = bestHalt(mdp, states, w, halt);
        ASSERT_GE(choice.haltTime, 0);
        ASSERT_LT(choice.haltTime, pool.length(i));
        EXPECT_NEAR(choice.gain, best, 1e-10);
        EXPECT_NEAR(choice.gain, w.dot(estopRow(mdp, states, choice.haltTime, halt)), 1e-12);
        // The halted return minus the rollout's return, from the two feature counts.
        EXPECT_NEAR(choice.gain, w.dot(haltedFeatureCount(mdp, states, choice.haltTime, halt)) - pool.returnOf(i),
                    1e-10);
      }
    }
  }
}

TEST(EStop, ReferenceRuleSaturatesLikeTheAuthors) {
  // Rewards r(s_1..s_4) = [1, −0.5, 5, −10]: prefix returns c = [1, 0.5, 5.5, −4.5], F = −4.5.
  const std::vector<double> rewards{1.0, -0.5, 5.0, -10.0};
  // β = 10: ℓ_0 = −log(1 + e^{−55}) is exactly 0 in double precision, so u* = 0 (halt after s_1, t = 1) although
  // the best prefix is u = 2.
  EXPECT_EQ(referenceHaltTime(rewards, 10.0), 1);
  // β = 0.1: no saturation; u* = argmax c = 2, t = 3.
  EXPECT_EQ(referenceHaltTime(rewards, 0.1), 3);
  // Rewards that only grow: the full rollout is best, t = L (no atom).
  EXPECT_EQ(referenceHaltTime(std::vector<double>{0.1, 0.2, 0.3}, 10.0), 3);
  // All negative (the authors' MiniGrid): t = 1 always.
  EXPECT_EQ(referenceHaltTime(std::vector<double>{-1.0, -8.0, -1.0}, 2.0), 1);
  EXPECT_THROW((void)referenceHaltTime(std::vector<double>{}, 10.0), std::invalid_argument);
  EXPECT_THROW((void)referenceHaltTime(rewards, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// Every E-stop row lies in span{φ(s_k): s_k on ξ_R} (the paper's Lemma "E-stop constraints are
// trajectory-local"). With one-hot state features (φ(s) = e_s) the span is exactly the coordinates of the visited
// states, so the check is sharp: a row with weight on an unvisited state fails it.
TEST(EStop, RowsLieInTheSpanOfTheirTrajectorysFeatures) {
  EnvironmentFamily family;
  family.name = "one-hot-grid";
  family.mdps.push_back(testing::oneHotGridMdp(5, 5, 4, 4));
  family.mdps.push_back(testing::oneHotGridMdp(5, 5, 0, 2));
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rewardRng = Rng(seed).child("w");
    family.trueReward = Vector(25);
    for (int j = 0; j < 25; ++j) family.trueReward(j) = rewardRng.normal();
    const testing::SolvedFixture fixture = testing::makeSolvedFixture(family);
    for (const EStopHalt halt : {EStopHalt::Stay, EStopHalt::Truncate})
      for (const EStopRule rule : {EStopRule::BestHaltedReturn, EStopRule::Reference}) {
        FeedbackSettings settings = testing::smallSettings(400);
        settings.modalities = {Modality::EStop, Modality::Comparison};
        settings.trajsPerState = 5;
        settings.maxHorizon = 12;  // short rollouts visit few of the 25 states
        settings.estopHalt = halt;
        settings.estopRule = rule;
        const CandidateAtoms candidates =
            generateCandidateAtoms(fixture.family, fixture.solved, fixture.allEnvironments, settings, seed, 1);
        std::size_t estops = 0;
        std::size_t comparisonsOutside = 0;
        for (const EnvironmentCandidates& env : candidates.environments) {
          for (const Atom& atom : env.atomsOf(Modality::EStop)) {
            const auto& e = std::get<EStopAtom>(atom.payload);
            std::set<int> visited;
            for (const StateId s : env.pool.states(e.rollout)) visited.insert(s);
            for (int j = 0; j < 25; ++j) {
              if (atom.rows[0](j) != 0.0) {
                EXPECT_TRUE(visited.count(j)) << "row has weight on unvisited state " << j;
              }
            }
            ++estops;
          }
          // The lemma's contrast: a comparison row usually reaches outside its preferred trajectory's span.
          for (const Atom& atom : env.atomsOf(Modality::Comparison)) {
            const auto& c = std::get<ComparisonAtom>(atom.payload);
            std::set<int> visited;
            for (const StateId s : env.pool.states(c.preferred)) visited.insert(s);
            for (int j = 0; j < 25; ++j)
              if (atom.rows[0](j) != 0.0 && visited.count(j) == 0) {
                ++comparisonsOutside;
                break;
              }
          }
        }
        EXPECT_GT(estops, 50U);
        EXPECT_GT(comparisonsOutside, 50U);
      }
  }
}

TEST(EStop, RationalRowsAreConsistentAndReferenceRowsAreFlaggedHonestly) {
  const auto& fixture = testing::registryFixture("gridworld");
  const Vector& w = fixture.family.trueReward;
  FeedbackSettings settings;
  std::size_t rational = 0;
  std::size_t referenceAtoms = 0;
  for (std::size_t k = 0; k < 10; ++k) {
    const Mdp& mdp = fixture.family.mdps[k];
    const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {10, 100}, Rng(4).child("pool", {k}));
    for (const EStopHalt halt : {EStopHalt::Stay, EStopHalt::Truncate}) {
      settings.estopHalt = halt;
      settings.estopRule = EStopRule::BestHaltedReturn;
      Rng rng = Rng(4).child("estop", {k});
      for (const Atom& atom : generateEStopAtoms(mdp, pool, w, 0, 200, settings, rng)) {
        const auto& e = std::get<EStopAtom>(atom.payload);
        EXPECT_EQ(e.halt, halt);
        EXPECT_GE(e.haltTime, 0);
        EXPECT_LT(e.haltTime, pool.length(e.rollout));
        EXPECT_GT(w.dot(atom.rows[0]), 0.0);  // halting is strictly better
        EXPECT_TRUE(atom.consistentWithTruth);
        ++rational;
      }
      settings.estopRule = EStopRule::Reference;
      Rng rng2 = Rng(4).child("estop", {k});
      for (const Atom& atom : generateEStopAtoms(mdp, pool, w, 0, 200, settings, rng2)) {
        const auto& e = std::get<EStopAtom>(atom.payload);
        EXPECT_GE(e.haltTime, 1);
        EXPECT_LT(e.haltTime, pool.length(e.rollout));
        EXPECT_EQ(atom.beta(), settings.estopReferenceBeta);
        EXPECT_EQ(atom.consistentWithTruth, rowsConsistentWith(atom.rows, w));
        ++referenceAtoms;
      }
    }
  }
  EXPECT_GT(rational, 500U);
  EXPECT_GT(referenceAtoms, 500U);
  const TrajectoryPool pool = TrajectoryPool::build(fixture.family.mdps[0], w, {2, 10}, Rng(4).child("pool"));
  Rng rng(4);
  EXPECT_THROW((void)generateEStopAtoms(fixture.family.mdps[1], pool, w, 0, 5, settings, rng), std::invalid_argument);
}

TEST(EStop, BoltzmannHaltsAtTheHaltVersusContinueRate) {
  // Every pool rollout is queried once (budget ≥ pool size). A rollout whose best halt has gain g < 0 (continuing is
  // better) is halted — a row violated by w* — with probability σ(βg); the count of such atoms must lie within
  // 4 standard deviations of Σ σ(βg_i).
  const auto& fixture = testing::registryFixture("gridworld");
  const Vector& w = fixture.family.trueReward;
  const double beta = 1.0;
  FeedbackSettings settings;
  settings.teacher[Modality::EStop] = TeacherModel::boltzmann(beta);
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    testing::CountBound wrongBound;
    testing::CountBound haltBound;
    int wrong = 0;
    int halts = 0;
    for (std::size_t k = 0; k < 20; ++k) {
      const Mdp& mdp = fixture.family.mdps[k];
      const TrajectoryPool pool = TrajectoryPool::build(mdp, w, {4, 60}, Rng(seed).child("pool", {k}));
      for (int i = 0; i < pool.size(); ++i) {
        const double g = bestHalt(mdp, pool.trajectory(i).states(), w, settings.estopHalt).gain;
        if (g == 0.0) continue;
        haltBound.add(preferenceProbability(beta, g));
        if (g < 0.0) wrongBound.add(preferenceProbability(beta, g));
      }
      Rng rng = Rng(seed).child("estop", {k});
      for (const Atom& atom : generateEStopAtoms(mdp, pool, w, 0, pool.size(), settings, rng)) {
        ++halts;
        wrong += atom.consistentWithTruth ? 0 : 1;
      }
    }
    EXPECT_GT(wrongBound.expected, 10.0);  // power: halting is usually right in GridWorld, but not always
    EXPECT_NEAR(wrong, wrongBound.expected, wrongBound.halfWidth());
    EXPECT_NEAR(halts, haltBound.expected, haltBound.halfWidth());
  }
}

}  // namespace
}  // namespace hscot
