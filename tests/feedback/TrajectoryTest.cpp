// Trajectory: structural and MDP validation errors, and Φ(τ) by hand on the two-MDP example (entering convention).
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/Trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace hscot {
namespace {

// Expects `call` to throw std::invalid_argument whose message contains every fragment.
template <typename F>
void expectInvalid(F&& call, std::initializer_list<std::string> fragments) {
  try {
    call();
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << "message: " << message << "\nmissing: " << fragment;
  }
}

const Mdp& mdp1() {
  static const EnvironmentFamily family = makeTwoMdpExample();
  return family.mdps[0];  // "blue red blue*" / "blue blue blue", terminal s2
}

TEST(Trajectory, ConstructionRejectsBadShapes) {
  expectInvalid([] { (void)Trajectory({}, {}, false); }, {"states is empty"});
  expectInvalid([] { (void)Trajectory({0, 1}, {}, false); }, {"states has 2 entries", "expected actions + 1 = 1"});
  expectInvalid([] { (void)Trajectory({0}, {1}, false); }, {"states has 1 entries", "= 2"});
  expectInvalid([] { (void)Trajectory({0, -1}, {3}, false); }, {"s_1 = -1"});
  expectInvalid([] { (void)Trajectory({0, 1}, {-2}, false); }, {"a_0 = -2"});
  const Trajectory single({4}, {}, false);
  EXPECT_EQ(single.length(), 0);
  EXPECT_EQ(single.start(), 4);
  EXPECT_EQ(single.last(), 4);
}

TEST(Trajectory, ValidateNamesTheStepAndBothSides) {
  const Mdp& mdp = mdp1();
  // s3 --up--> s0 --right--> s1 --right--> s2 (terminal): valid.
  EXPECT_NO_THROW(Trajectory({3, 0, 1, 2}, {kUp, kRight, kRight}, true).validate(mdp));
  // A bump re-enters the same cell: valid.
  EXPECT_NO_THROW(Trajectory({0, 0}, {kUp}, false).validate(mdp));
  expectInvalid([&] { Trajectory({3, 9}, {kUp}, false).validate(mdp); }, {"s_1 = 9", "S = 6"});
  expectInvalid([&] { Trajectory({3, 0}, {7}, false).validate(mdp); }, {"a_0 = 7", "A = 4"});
  expectInvalid(
      [&] {
        Trajectory({3, 0, 4}, {kUp, kRight}, false).validate(mdp);
      },
      {"step 1", "0 --3--> 4", "probability 0"});
  expectInvalid(
      [&] {
        Trajectory({1, 2, 2}, {kRight, kRight}, true).validate(mdp);
      },
      {"step 1 leaves terminal state 2"});
  expectInvalid([&] { Trajectory({1, 2}, {kRight}, false).validate(mdp); }, {"endedInTerminal is false", "terminal"});
  expectInvalid([&] { Trajectory({1, 0}, {kLeft}, true).validate(mdp); }, {"endedInTerminal is true", "not terminal"});
}

TEST(Trajectory, DiscountedFeatureCountByHandOnTheTwoMdpExample) {
  const Mdp& mdp = mdp1();
  const double g = 0.99;
  // Φ = φ(s0) + γ φ(s1) + γ² φ(s2) = [0,1] + γ[1,0] + γ²[0,1]; the start s3 never counts.
  const Trajectory tau({3, 0, 1, 2}, {kUp, kRight, kRight}, true);
  const Vector phi = discountedFeatureCount(mdp, tau);
  ASSERT_EQ(phi.size(), 2);
  EXPECT_DOUBLE_EQ(phi(0), g);
  EXPECT_DOUBLE_EQ(phi(1), 1.0 + g * g);
  const Vector w = makeTwoMdpExample().trueReward;
  EXPECT_NEAR(trajectoryReturn(mdp, tau, w), w(0) * g + w(1) * (1.0 + g * g), 1e-15);

  // Bumping into the top edge twice re-enters blue s0 twice: [0, 1 + γ].
  const Vector bump = discountedFeatureCount(mdp, Trajectory({0, 0, 0}, {kUp, kUp}, false));
  EXPECT_DOUBLE_EQ(bump(0), 0.0);
  EXPECT_DOUBLE_EQ(bump(1), 1.0 + g);

  // Length 0: Φ = 0.
  EXPECT_TRUE(discountedFeatureCount(mdp, Trajectory({5}, {}, false)).isZero(0.0));
  EXPECT_THROW((void)discountedFeatureCount(mdp, std::vector<StateId>{0, 6}), std::invalid_argument);
  EXPECT_THROW((void)trajectoryReturn(mdp, tau, Vector::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
