// Mdp: construction validation (every documented problem throws std::invalid_argument naming it), the defaults
// filled in by the constructor, stateRewards = Φw, and equality.

#include "hscot/mdp/Mdp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

// A valid 3-state, 2-action MDP; state 2 is terminal.
//   s0: a0 → s1;  a1 → s0 (0.5) / s2 (0.5)
//   s1: a0 → s2;  a1 → s0
MdpSpec validSpec() {
  MdpSpec spec;
  spec.numStates = 3;
  spec.numActions = 2;
  spec.transitions = {
      {{1, 1.0}}, {{0, 0.5}, {2, 0.5}},  // s0
      {{2, 1.0}}, {{0, 1.0}},            // s1
      {{2, 1.0}}, {{2, 1.0}},            // s2 (terminal)
  };
  spec.features = Matrix(3, 2);
  spec.features << 1.0, 0.0,  //
      0.0, 1.0,               //
      2.0, -1.0;
  spec.gamma = 0.9;
  spec.terminals = {2};
  return spec;
}

// Builds an Mdp from validSpec() after `edit` and expects std::invalid_argument whose message contains `expected`.
void expectInvalid(const std::function<void(MdpSpec&)>& edit, const std::string& expected) {
  MdpSpec spec = validSpec();
  edit(spec);
  try {
    const Mdp mdp(std::move(spec));
    ADD_FAILURE() << "no exception; expected one mentioning \"" << expected << "\"";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
        << "message \"" << error.what() << "\" does not mention \"" << expected << "\"";
  }
}

TEST(Mdp, ValidSpecIsAccepted) {
  const Mdp mdp(validSpec());
  EXPECT_EQ(mdp.numStates(), 3);
  EXPECT_EQ(mdp.numActions(), 2);
  EXPECT_EQ(mdp.featureDim(), 2);
  EXPECT_DOUBLE_EQ(mdp.gamma(), 0.9);
  EXPECT_EQ(mdp.numNonTerminal(), 2);
  EXPECT_FALSE(mdp.isTerminal(0));
  EXPECT_FALSE(mdp.isTerminal(1));
  EXPECT_TRUE(mdp.isTerminal(2));
  EXPECT_EQ(mdp.terminals(), std::vector<StateId>{2});
  ASSERT_EQ(mdp.transitions(0, 1).size(), 2U);
  EXPECT_EQ(mdp.transitions(0, 1)[1], (Transition{2, 0.5}));
  EXPECT_EQ(mdp.transitions(1, 1)[0], (Transition{0, 1.0}));
  EXPECT_FALSE(mdp.hasLabels());
}

// --- Transitions ---------------------------------------------------------------------------------------------------

TEST(Mdp, RejectsProbabilitiesNotSummingToOne) {
  expectInvalid([](MdpSpec& s) { s.transitions[1] = {{0, 0.5}, {2, 0.4}}; }, "sum to 0.9");
  expectInvalid([](MdpSpec& s) { s.transitions[1] = {{0, 0.6}, {2, 0.5}}; }, "sum to 1.1");
  // A rounding-level deviation (well inside kProbabilitySum) is accepted.
  MdpSpec spec = validSpec();
  spec.transitions[1] = {{0, 0.5 + 1e-12}, {2, 0.5}};
  EXPECT_NO_THROW(Mdp{spec});
}

TEST(Mdp, RejectsNegativeOrTooLargeProbability) {
  // The sum is 1, so only the sign check can catch it.
  expectInvalid([](MdpSpec& s) { s.transitions[1] = {{0, -0.1}, {2, 1.1}}; }, "probability -0.1");
  expectInvalid([](MdpSpec& s) { s.transitions[1] = {{0, std::nan("")}, {2, 1.0}}; }, "probability nan");
}

TEST(Mdp, RejectsSuccessorOutOfRange) {
  expectInvalid([](MdpSpec& s) { s.transitions[2] = {{3, 1.0}}; }, "successor 3 out of range");
  expectInvalid([](MdpSpec& s) { s.transitions[2] = {{-1, 1.0}}; }, "successor -1 out of range");
}

TEST(Mdp, RejectsLabelsOffTheGridOrFacingNowhere) {
  const auto labelled = [](std::vector<StateLabel> labels) {
    return [labels](MdpSpec& s) { s.labels = labels; };
  };
  expectInvalid(labelled({{0, 0, -1}, {-1, 0, -1}, {2, 0, -1}}), "the label of state 1 is at (-1, 0)");
  expectInvalid(labelled({{0, 0, -1}, {1, 0, -1}, {kMaxLabelCoordinate + 1, 0, -1}}), "the label of state 2 is at");
  expectInvalid(labelled({{0, 0, 4}, {1, 0, 0}, {2, 0, 0}}), "the label of state 0 faces direction 4");
  expectInvalid(labelled({{0, 0, -2}, {1, 0, 0}, {2, 0, 0}}), "faces direction -2");
  MdpSpec fine = validSpec();
  fine.labels = {{0, 0, 3}, {kMaxLabelCoordinate, 0, 0}, {2, kMaxLabelCoordinate, -1}};
  EXPECT_NO_THROW(Mdp{std::move(fine)});
}

TEST(Mdp, StateKindsMustMatchTheTerminals) {
  // Goals and failures end the episode; floors and hazards do not.
  expectInvalid([](MdpSpec& s) { s.kinds = {StateKind::Goal, StateKind::Floor, StateKind::Goal}; },
                "state 0 is a goal but not terminal");
  expectInvalid([](MdpSpec& s) { s.kinds = {StateKind::Floor, StateKind::Failure, StateKind::Goal}; },
                "state 1 is a failure but not terminal");
  expectInvalid([](MdpSpec& s) { s.kinds = {StateKind::Floor, StateKind::Floor, StateKind::Hazard}; },
                "state 2 is terminal but its kind is hazard");
  expectInvalid([](MdpSpec& s) { s.kinds = {StateKind::Floor}; }, "1 state kinds, expected none or S = 3");
  MdpSpec fine = validSpec();
  fine.kinds = {StateKind::Hazard, StateKind::Unspecified, StateKind::Failure};
  const Mdp mdp{std::move(fine)};
  EXPECT_EQ(mdp.kind(0), StateKind::Hazard);
  EXPECT_EQ(mdp.kind(2), StateKind::Failure);
  EXPECT_EQ(Mdp(validSpec()).kind(2), StateKind::Unspecified) << "no kinds: unspecified";
  EXPECT_FALSE(mdp == Mdp(validSpec())) << "kinds are part of an MDP";
  for (const StateKind kind : {StateKind::Unspecified, StateKind::Floor, StateKind::Goal, StateKind::Failure,
                               StateKind::Hazard})
    EXPECT_EQ(stateKindFromString(toString(kind)), kind);
  EXPECT_FALSE(stateKindFromString("lava").has_value());
}

TEST(Mdp, RejectsRepeatedSuccessor) {
  expectInvalid([](MdpSpec& s) { s.transitions[1] = {{0, 0.5}, {0, 0.5}}; }, "successor 0 twice");
}

TEST(Mdp, RejectsEmptySuccessorList) {
  expectInvalid([](MdpSpec& s) { s.transitions[3].clear(); }, "no successors");
}

TEST(Mdp, RejectsWrongNumberOfTransitionLists) {
  expectInvalid([](MdpSpec& s) { s.transitions.pop_back(); }, "transitions has 5 lists");
  expectInvalid([](MdpSpec& s) { s.transitions.push_back({{0, 1.0}}); }, "transitions has 7 lists");
}

TEST(Mdp, RejectsBadSizes) {
  expectInvalid([](MdpSpec& s) { s.numStates = 0; }, "numStates");
  expectInvalid([](MdpSpec& s) { s.numActions = 0; }, "numActions");
}

// --- Features and discount -----------------------------------------------------------------------------------------

TEST(Mdp, RejectsFeaturesWithWrongRows) {
  expectInvalid([](MdpSpec& s) { s.features = Matrix::Zero(2, 2); }, "features has 2 rows, expected S = 3");
  expectInvalid([](MdpSpec& s) { s.features = Matrix::Zero(3, 0); }, "at least one column");
}

TEST(Mdp, RejectsNonFiniteFeature) {
  expectInvalid([](MdpSpec& s) { s.features(1, 1) = std::numeric_limits<double>::quiet_NaN(); },
                "feature 1 of state 1");
  expectInvalid([](MdpSpec& s) { s.features(0, 0) = std::numeric_limits<double>::infinity(); },
                "expected a finite number");
}

TEST(Mdp, RejectsGammaOutsideHalfOpenUnitInterval) {
  expectInvalid([](MdpSpec& s) { s.gamma = 1.0; }, "gamma must be in [0, 1), got 1");
  expectInvalid([](MdpSpec& s) { s.gamma = -0.1; }, "gamma must be in [0, 1), got -0.1");
  expectInvalid([](MdpSpec& s) { s.gamma = std::nan(""); }, "gamma");
  MdpSpec zero = validSpec();
  zero.gamma = 0.0;
  EXPECT_NO_THROW(Mdp{zero});
}

// --- Terminals -----------------------------------------------------------------------------------------------------

TEST(Mdp, RejectsTerminalOutOfRange) {
  expectInvalid([](MdpSpec& s) { s.terminals = {3}; }, "terminal state 3 is out of range");
  expectInvalid([](MdpSpec& s) { s.terminals = {-1}; }, "terminal state -1 is out of range");
}

TEST(Mdp, RejectsTerminalListedTwice) {
  expectInvalid([](MdpSpec& s) { s.terminals = {2, 2}; }, "listed twice");
}

TEST(Mdp, RejectsTerminalThatIsNotASelfLoop) {
  // State 1's actions lead elsewhere, so it cannot be terminal.
  expectInvalid([](MdpSpec& s) { s.terminals = {1, 2}; }, "state 1 is terminal");
  expectInvalid([](MdpSpec& s) { s.transitions[5] = {{0, 1.0}}; }, "must be a self-loop");
  expectInvalid([](MdpSpec& s) { s.transitions[5] = {{2, 0.5}, {0, 0.5}}; }, "must be a self-loop");
}

TEST(Mdp, RejectsAllStatesTerminal) {
  expectInvalid(
      [](MdpSpec& s) {
        s.transitions = {{{0, 1.0}}, {{0, 1.0}}, {{1, 1.0}}, {{1, 1.0}}, {{2, 1.0}}, {{2, 1.0}}};
        s.terminals = {0, 1, 2};
      },
      "every one of the 3 states is terminal");
}

// --- Start distribution, names, labels -----------------------------------------------------------------------------

TEST(Mdp, RejectsBadStartDistribution) {
  expectInvalid([](MdpSpec& s) { s.startDistribution = Vector::Constant(2, 0.5); }, "start distribution has 2 entries");
  expectInvalid([](MdpSpec& s) { s.startDistribution = Vector::Constant(3, 0.3); }, "start distribution sums to 0.9");
  expectInvalid([](MdpSpec& s) { s.startDistribution = Vector{{1.5, -0.5, 0.0}}; }, "start probability of state 0");
}

TEST(Mdp, RejectsWrongNumberOfNamesOrLabels) {
  expectInvalid([](MdpSpec& s) { s.labels = {StateLabel{}, StateLabel{}}; }, "2 state labels");
  expectInvalid([](MdpSpec& s) { s.actionNames = {"left"}; }, "1 action names, expected A = 2");
  expectInvalid([](MdpSpec& s) { s.featureNames = {"x", "y", "z"}; }, "3 feature names, expected d = 2");
}

// A named MDP says which one is wrong.
TEST(Mdp, MessageNamesTheMdp) {
  expectInvalid(
      [](MdpSpec& s) {
        s.name = "toy";
        s.gamma = 1.0;
      },
      "Mdp 'toy': gamma");
}

// --- Defaults ------------------------------------------------------------------------------------------------------

// Without a start distribution, start is uniform over the non-terminal states and 0 at terminals.
TEST(Mdp, DefaultStartIsUniformOverNonTerminals) {
  const Mdp mdp(validSpec());
  ASSERT_EQ(mdp.startDistribution().size(), 3);
  EXPECT_DOUBLE_EQ(mdp.startDistribution()(0), 0.5);
  EXPECT_DOUBLE_EQ(mdp.startDistribution()(1), 0.5);
  EXPECT_EQ(mdp.startDistribution()(2), 0.0);
}

TEST(Mdp, GivenStartDistributionIsKept) {
  MdpSpec spec = validSpec();
  spec.startDistribution = Vector{{0.25, 0.75, 0.0}};
  const Mdp mdp(spec);
  EXPECT_EQ(mdp.startDistribution(), spec.startDistribution);
}

TEST(Mdp, DefaultNamesAreNumbered) {
  const Mdp mdp(validSpec());
  EXPECT_EQ(mdp.actionNames(), (std::vector<std::string>{"a0", "a1"}));
  EXPECT_EQ(mdp.featureNames(), (std::vector<std::string>{"f0", "f1"}));
  EXPECT_EQ(mdp.spec().actionNames, mdp.actionNames());
}

TEST(Mdp, GivenNamesAndLabelsAreKept) {
  MdpSpec spec = validSpec();
  spec.actionNames = {"left", "right"};
  spec.featureNames = {"gold", "lava"};
  spec.labels = {{0, 0, -1}, {1, 0, 2}, {2, 1, 3}};
  const Mdp mdp(spec);
  EXPECT_EQ(mdp.actionNames(), spec.actionNames);
  EXPECT_EQ(mdp.featureNames(), spec.featureNames);
  ASSERT_TRUE(mdp.hasLabels());
  EXPECT_EQ(mdp.label(1), (StateLabel{1, 0, 2}));
}

// --- Rewards and equality ------------------------------------------------------------------------------------------

// stateRewards(w) is Φw: the reward of entering each state.
TEST(Mdp, StateRewardsAreFeaturesTimesWeights) {
  const Mdp mdp(validSpec());
  const Vector r = mdp.stateRewards(Vector{{3.0, -2.0}});
  ASSERT_EQ(r.size(), 3);
  EXPECT_DOUBLE_EQ(r(0), 3.0);
  EXPECT_DOUBLE_EQ(r(1), -2.0);
  EXPECT_DOUBLE_EQ(r(2), 8.0);
}

TEST(Mdp, StateRewardsRejectBadWeights) {
  const Mdp mdp(validSpec());
  EXPECT_THROW((void)mdp.stateRewards(Vector::Zero(3)), std::invalid_argument);
  EXPECT_THROW((void)mdp.stateRewards(Vector::Zero(1)), std::invalid_argument);
  EXPECT_THROW((void)mdp.stateRewards(Vector{{1.0, std::nan("")}}), std::invalid_argument);
  EXPECT_THROW((void)mdp.stateRewards(Vector{{std::numeric_limits<double>::infinity(), 0.0}}), std::invalid_argument);
  try {
    (void)mdp.stateRewards(Vector::Zero(3));
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("expected d = 2"), std::string::npos) << error.what();
  }
}

// Equal specs give equal MDPs; any change in data makes them differ.
TEST(Mdp, EqualityComparesAllData) {
  const Mdp base(validSpec());
  EXPECT_TRUE(base == Mdp(validSpec()));
  const Mdp copy = base;
  EXPECT_TRUE(copy == base);

  const std::vector<std::function<void(MdpSpec&)>> edits = {
      [](MdpSpec& s) { s.name = "other"; },
      [](MdpSpec& s) { s.gamma = 0.8; },
      [](MdpSpec& s) { s.transitions[1] = {{0, 0.25}, {2, 0.75}}; },
      [](MdpSpec& s) { s.features(0, 1) = 0.5; },
      [](MdpSpec& s) { s.actionNames = {"x", "y"}; },
      [](MdpSpec& s) { s.featureNames = {"x", "y"}; },
      [](MdpSpec& s) { s.startDistribution = Vector{{1.0, 0.0, 0.0}}; },
      [](MdpSpec& s) { s.labels = {{0, 0, -1}, {1, 0, -1}, {2, 0, -1}}; },
      // Another feature width: compared by shape first (Eigen's == of unequal sizes asserts).
      [](MdpSpec& s) { s.features = Matrix::Zero(s.features.rows(), s.features.cols() + 1); },
  };
  for (std::size_t i = 0; i < edits.size(); ++i) {
    MdpSpec spec = validSpec();
    edits[i](spec);
    EXPECT_FALSE(base == Mdp(spec)) << "edit " << i;
  }
}

}  // namespace
}  // namespace hscot
