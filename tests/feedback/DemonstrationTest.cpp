// Demonstration atoms: rows by hand on the two-MDP example, ties (and the authors' tie rows, satisfied by w* with
// equality), the three candidate modes, and the noisy demonstrator's semantics.
#include "FeedbackFixtures.hpp"

#include "TestSeed.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/Demonstration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

bool isOptimal(const SolvedEnvironment& solved, StateId s, ActionId a) {
  const auto& opt = solved.optimal.optimalActions[static_cast<std::size_t>(s)];
  return std::find(opt.begin(), opt.end(), a) != opt.end();
}

TEST(Demonstration, RowsByHandOnTheTwoMdpExample) {
  const testing::SolvedFixture fixture = testing::makeSolvedFixture(makeTwoMdpExample());
  const Mdp& mdp = fixture.family.mdps[0];
  const SolvedEnvironment& solved = fixture.solved[0];
  // MDP 1, s0: the only optimal action is down; ψ(s0,down) = [0, 3.9404], ψ(s0,up) = [0, 4.901], ψ(s0,right) =
  // [1, 0.99]; left bumps: ψ(s0,left) = ψ(s0,up) (the same walk).
  const std::vector<Vector> rows = demonstrationRows(mdp, solved, 0, kDown, false);
  ASSERT_EQ(rows.size(), 3U);  // b = up, left, right in action order
  EXPECT_NEAR(rows[0](0), 0.0, 1e-9);
  EXPECT_NEAR(rows[0](1), 3.940399 - 4.90099501, 1e-8);
  EXPECT_NEAR(rows[2](0), -1.0, 1e-9);
  EXPECT_NEAR(rows[2](1), 3.940399 - 0.99, 1e-8);
  for (const Vector& v : rows) EXPECT_GT(fixture.family.trueReward.dot(v), 0.0);

  // MDP 2, s4: up and left are tied optimal, so demonstrating up says nothing about left.
  const Mdp& mdp2 = fixture.family.mdps[1];
  const SolvedEnvironment& solved2 = fixture.solved[1];
  ASSERT_TRUE(isOptimal(solved2, 4, kUp) && isOptimal(solved2, 4, kLeft));
  EXPECT_TRUE(demonstrationTied(solved2, 4, kUp, kLeft));
  EXPECT_FALSE(demonstrationTied(solved2, 4, kUp, kDown));
  EXPECT_EQ(demonstrationRows(mdp2, solved2, 4, kUp, false).size(), 2U);
  // The tie row ψ(s4,up) − ψ(s4,left) is exactly zero (both walks enter three blue cells), so even the authors'
  // tie rows add nothing here: a zero row is never emitted.
  EXPECT_TRUE((solved2.successorFeatures.at(4, kUp) - solved2.successorFeatures.at(4, kLeft)).isZero(1e-12));
  EXPECT_EQ(demonstrationRows(mdp2, solved2, 4, kUp, true).size(), 2U);

  EXPECT_THROW((void)demonstrationRows(mdp, solved, 2, kUp, false), std::invalid_argument);  // terminal
  EXPECT_THROW((void)demonstrationRows(mdp, solved, 0, 4, false), std::invalid_argument);
}

TEST(Demonstration, TieRowsAreSatisfiedWithEquality) {
  FeedbackSettings settings;
  settings.demoTieRows = true;
  std::size_t tieRows = 0;
  for (const char* name : {"gridworld", "lavaworld"}) {
    const auto& fixture = testing::registryFixture(name);
    for (std::size_t k = 0; k < fixture.family.size(); ++k) {
      const Mdp& mdp = fixture.family.mdps[k];
      Rng rng = Rng(1337).child("demo", {k});
      for (const Atom& atom : generateDemonstrationAtoms(mdp, fixture.solved[k], fixture.family.trueReward,
                                                         static_cast<int>(k), settings, rng)) {
        const auto& demo = std::get<DemonstrationAtom>(atom.payload);
        ASSERT_EQ(demo.states.size(), 1U);
        const StateId s = demo.states[0];
        const ActionId a = demo.actions[0];
        ASSERT_TRUE(isOptimal(fixture.solved[k], s, a));
        std::size_t r = 0;
        for (ActionId b = 0; b < mdp.numActions(); ++b) {
          if (b == a) continue;
          const auto& psi = fixture.solved[k].successorFeatures;
          if (isCancellationOf(psi.at(s, a), psi.at(s, b))) continue;  // equal ψ up to rounding: no row
          const Vector v = (psi.at(s, a) - psi.at(s, b)).transpose();
          ASSERT_LT(r, atom.rows.size());
          EXPECT_TRUE(atom.rows[r].isApprox(v));
          const double margin = fixture.family.trueReward.dot(atom.rows[r]);
          if (isOptimal(fixture.solved[k], s, b)) {
            EXPECT_NEAR(margin, 0.0, 2e-8) << "tied row, state " << s;
            ++tieRows;
          } else {
            EXPECT_GT(margin, 0.0);
          }
          ++r;
        }
        EXPECT_EQ(r, atom.rows.size());
        EXPECT_TRUE(atom.consistentWithTruth);
      }
    }
  }
  // With exact ψ most tied actions have identical ψ (their walks enter cells of the same features), so their rows
  // are zero and dropped: 1 GridWorld and 12 LavaWorld tie rows remain at seed 1337. (The authors' iterative ψ
  // leaves ~1e-10 differences, so their code keeps many more, docs/reference-behaviour.md §12.7.)
  EXPECT_GE(tieRows, 5U);
}

TEST(Demonstration, CandidateModes) {
  const auto& fixture = testing::registryFixture("lavaworld");
  const Mdp& mdp = fixture.family.mdps[4];
  const SolvedEnvironment& solved = fixture.solved[4];
  const Vector& w = fixture.family.trueReward;
  for (const std::uint64_t seed : testSeeds(3)) {
    SCOPED_TRACE(seedTrace(seed));
    FeedbackSettings settings;
    Rng rng(seed);
    // EveryState: one atom per non-terminal state with a row, in state order.
    const std::vector<Atom> every = generateDemonstrationAtoms(mdp, solved, w, 2, settings, rng);
    StateId previous = -1;
    for (const Atom& atom : every) {
      EXPECT_EQ(atom.environment, 2);
      EXPECT_EQ(atom.modality(), Modality::Demonstration);
      const StateId s = std::get<DemonstrationAtom>(atom.payload).states[0];
      EXPECT_GT(s, previous);
      previous = s;
    }
    EXPECT_GE(every.size(), static_cast<std::size_t>(mdp.numNonTerminal()) - 5);  // all-tied states give no atom

    settings.demoCandidates = DemonstrationCandidates::SampledStates;
    settings.demoCount = 10;
    std::set<StateId> sampled;
    const std::vector<Atom> some = generateDemonstrationAtoms(mdp, solved, w, 0, settings, rng);
    for (const Atom& atom : some) sampled.insert(std::get<DemonstrationAtom>(atom.payload).states[0]);
    EXPECT_EQ(sampled.size(), some.size());  // without replacement
    EXPECT_LE(some.size(), 10U);
    settings.demoCount = 100'000;  // capped at the number of states
    EXPECT_EQ(generateDemonstrationAtoms(mdp, solved, w, 0, settings, rng).size(), every.size());

    settings.demoCandidates = DemonstrationCandidates::Trajectories;
    settings.demoCount = 6;
    settings.demoLength = 8;
    const std::vector<Atom> shown = generateDemonstrationAtoms(mdp, solved, w, 0, settings, rng);
    EXPECT_LE(shown.size(), 6U);
    for (const Atom& atom : shown) {
      const auto& demo = std::get<DemonstrationAtom>(atom.payload);
      ASSERT_EQ(demo.states.size(), demo.actions.size());
      EXPECT_LE(demo.states.size(), 8U);
      std::set<std::pair<StateId, ActionId>> pairs;
      std::size_t expectedRows = 0;
      for (std::size_t t = 0; t < demo.states.size(); ++t) {
        EXPECT_TRUE(pairs.insert({demo.states[t], demo.actions[t]}).second) << "repeated pair";
        EXPECT_TRUE(isOptimal(solved, demo.states[t], demo.actions[t]));
        if (t + 1 < demo.states.size()) {  // consecutive pairs are steps of the MDP (no repeat on the way here)
          bool possible = false;
          for (const Transition& tr : mdp.transitions(demo.states[t], demo.actions[t]))
            possible = possible || tr.next == demo.states[t + 1];
          EXPECT_TRUE(possible);
        }
        expectedRows += demonstrationRows(mdp, solved, demo.states[t], demo.actions[t], false).size();
      }
      EXPECT_EQ(atom.rows.size(), expectedRows);
    }
  }
}

TEST(Demonstration, NoisyDemonstratorClaimsItsActionIsOptimal) {
  const auto& fixture = testing::registryFixture("gridworld");
  FeedbackSettings settings;
  settings.teacher[Modality::Demonstration] = TeacherModel::boltzmann(1.0);
  std::size_t wrong = 0;
  std::size_t total = 0;
  for (std::size_t k = 0; k < 10; ++k) {
    const Mdp& mdp = fixture.family.mdps[k];
    const SolvedEnvironment& solved = fixture.solved[k];
    Rng rng = Rng(99).child("demo", {k});
    for (const Atom& atom : generateDemonstrationAtoms(mdp, solved, fixture.family.trueReward, 0, settings, rng)) {
      EXPECT_EQ(atom.beta(), 1.0);
      const StateId s = std::get<DemonstrationAtom>(atom.payload).states[0];
      const ActionId a = std::get<DemonstrationAtom>(atom.payload).actions[0];
      // Rows: every b ≠ a* not tied with a*.
      std::size_t expected = 0;
      for (ActionId b = 0; b < mdp.numActions(); ++b)
        expected += (b != a && !demonstrationTied(solved, s, a, b)) ? 1 : 0;
      EXPECT_EQ(atom.rows.size(), expected);
      // Wrong exactly when a* is not optimal.
      EXPECT_EQ(atom.consistentWithTruth, isOptimal(solved, s, a)) << "state " << s << " action " << a;
      wrong += atom.consistentWithTruth ? 0 : 1;
      ++total;
    }
  }
  EXPECT_GT(wrong, 0U);     // at β = 1 the demonstrator errs sometimes …
  EXPECT_LT(wrong, total);  // … but not always
}

}  // namespace
}  // namespace hscot
