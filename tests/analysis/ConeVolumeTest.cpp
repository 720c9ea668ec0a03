// G(D): exact 2-D and 3-D volumes against closed forms and against the seeded estimators (within their intervals),
// statuses for thin and empty cones, the authors' grid measures against their exact values.
#include "hscot/analysis/ConeVolume.hpp"

#include "TestSeed.hpp"
#include "hscot/analysis/GridArea.hpp"
#include "hscot/analysis/VolumeValidation.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

/// m random unit rows on the side of a random direction c (so the cone has an interior).
Matrix randomCone(int d, int m, Rng& rng) {
  Vector c(d);
  for (int j = 0; j < d; ++j) c(j) = rng.normal();
  Matrix V(m, d);
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < d; ++j) V(r, j) = rng.normal();
    V.row(r) /= V.row(r).norm();
    if (V.row(r).dot(c) < 0.0) V.row(r) *= -1.0;
  }
  return V;
}

// Tests compare against 99.9% intervals (z = 3.29), so that a dozen comparisons rarely miss by chance.
constexpr double kZ999 = 3.2905;
SamplingVolumeOptions fastSampling() { return {20'000, 200'000, 0.05, kZ999}; }
HitAndRunVolumeOptions fastWalk() {
  HitAndRunVolumeOptions o;
  o.chains = 12;
  o.burnIn = 25;
  o.initialSteps = 400;
  o.maxSteps = 3'200;
  o.relativeTarget = 0.12;
  o.zScore = kZ999;
  return o;
}

TEST(ConeVolume, ClosedFormsInTwoAndThreeDimensions) {
  EXPECT_DOUBLE_EQ(coneVolume2d(Matrix(0, 2)).value, 1.0);
  EXPECT_NEAR(coneVolume2d(Matrix{{1.0, 0.0}}).value, 0.5, 1e-15);
  EXPECT_NEAR(coneVolume2d(Matrix::Identity(2, 2)).value, 0.25, 1e-15);
  EXPECT_NEAR(coneVolume3d(Matrix{{0.0, 0.0, 2.0}}).value, 0.5, 1e-15);
  EXPECT_NEAR(coneVolume3d(Matrix::Identity(3, 3)).value, 0.125, 1e-14);
  EXPECT_DOUBLE_EQ(coneVolume3d(Matrix(0, 3)).value, 1.0);
  // A lune: the wedge between the planes with normals e_0 and (cos α, sin α, 0) has dihedral angle π − α.
  const double alpha = 0.7;
  const Matrix lune{{1.0, 0.0, 0.0}, {std::cos(alpha), std::sin(alpha), 0.0}};
  EXPECT_NEAR(coneVolume3d(lune).value, (std::numbers::pi - alpha) / (2 * std::numbers::pi), 1e-14);
  // Zero rows constrain nothing; repeated rows change nothing.
  EXPECT_NEAR(coneVolume3d(Matrix{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}).value, 0.5, 1e-15);
  const auto arcs = feasibleArcs2d(Matrix::Identity(2, 2));
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_NEAR(arcs[0].first, 0.0, 1e-15);
  EXPECT_NEAR(arcs[0].second, std::numbers::pi / 2, 1e-15);
}

TEST(ConeVolume, EmptyInteriorsAreReportedAsEmpty) {
  const VolumeEstimate pair2 = coneVolume2d(Matrix{{1.0, 1.0}, {-1.0, -1.0}});
  EXPECT_EQ(pair2.status, VolumeStatus::Empty);
  EXPECT_EQ(pair2.value, 0.0);
  EXPECT_EQ(coneVolume3d(Matrix{{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}).status, VolumeStatus::Empty);
  // x ≥ 0, y ≥ x, −y ≥ x: only the z axis is left.
  EXPECT_EQ(coneVolume3d(Matrix{{1.0, 0.0, 0.0}, {-1.0, 1.0, 0.0}, {-1.0, -1.0, 0.0}}).status, VolumeStatus::Empty);
  const auto solver = makeDefaultLpSolver();
  Rng rng(1);
  const Matrix flat{{1.0, 0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0, 0.0}};
  EXPECT_EQ(samplingConeVolume(flat, *solver, rng).status, VolumeStatus::Empty);
  EXPECT_EQ(hitAndRunConeVolume(flat, *solver, rng).status, VolumeStatus::Empty);
}

TEST(ConeVolume, ExactAgreesWithBothEstimatorsOnRandomCones) {
  const auto solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testSeeds(2)) {
    SCOPED_TRACE(seedTrace(seed));
    Rng rng(seed);
    for (const int d : {2, 3}) {
      const Matrix V = randomCone(d, 2 + static_cast<int>(rng.below(4)), rng);
      const double exact = d == 2 ? coneVolume2d(V).value : coneVolume3d(V).value;
      Rng a = rng.child("sampling");
      const VolumeEstimate sampled = samplingConeVolume(V, *solver, a, fastSampling());
      EXPECT_EQ(sampled.status, VolumeStatus::Converged) << sampled.note;
      EXPECT_TRUE(sampled.contains(exact)) << "d " << d << " exact " << exact << " sampled [" << sampled.lower << ", "
                                           << sampled.upper << "]";
      Rng b = rng.child("walk");
      const VolumeEstimate walked = hitAndRunConeVolume(V, *solver, b, fastWalk());
      EXPECT_EQ(walked.status, VolumeStatus::Converged) << walked.note;
      EXPECT_TRUE(walked.contains(exact)) << "d " << d << " exact " << exact << " walked [" << walked.lower << ", "
                                          << walked.upper << "]";
    }
  }
}

TEST(ConeVolume, OrthantsAndHalfSpacesInHigherDimensions) {
  const auto solver = makeDefaultLpSolver();
  for (const int d : {4}) {
    Rng rng(static_cast<std::uint64_t>(d));
    const VolumeEstimate orthant = hitAndRunConeVolume(Matrix::Identity(d, d), *solver, rng, fastWalk());
    EXPECT_EQ(orthant.status, VolumeStatus::Converged);
    EXPECT_TRUE(orthant.contains(std::ldexp(1.0, -d))) << d << ": [" << orthant.lower << ", " << orthant.upper << "]";
    Matrix half = Matrix::Zero(1, d);
    half(0, d - 1) = 1.0;
    EXPECT_NEAR(hitAndRunConeVolume(half, *solver, rng, fastWalk()).value, 0.5, 1e-12);
    const VolumeEstimate sampled = samplingConeVolume(half, *solver, rng, fastSampling());
    EXPECT_TRUE(sampled.contains(0.5));
  }
}

TEST(ConeVolume, ThinConesStickSamplingButNotHitAndRun) {
  const auto solver = makeDefaultLpSolver();
  const int d = 4;
  const double theta = 0.1;
  const Matrix V = cubeConeRows(d, theta);
  const double exact = cubeConeVolume(d, theta);
  ASSERT_GT(exact, 0.0);
  ASSERT_LT(exact, 1e-3);
  Rng rng(7);
  const SamplingVolumeOptions sampling{20'000, 100'000, 0.05, kZ999};
  const VolumeEstimate sampled = samplingConeVolume(V, *solver, rng, sampling);
  EXPECT_EQ(sampled.status, VolumeStatus::Stuck);
  EXPECT_FALSE(sampled.note.empty());
  HitAndRunVolumeOptions quick = fastWalk();  // one round: a debug build walks slowly
  quick.chains = 8;
  quick.initialSteps = quick.maxSteps = 300;
  quick.relativeTarget = 0.6;
  const VolumeEstimate walked = hitAndRunConeVolume(V, *solver, rng, quick);
  EXPECT_EQ(walked.status, VolumeStatus::Converged) << walked.note;
  EXPECT_GT(walked.phases, 3);
  EXPECT_TRUE(walked.contains(exact)) << exact << " not in [" << walked.lower << ", " << walked.upper << "]";
  // The same seed gives the same estimate.
  Rng again(7);
  (void)samplingConeVolume(V, *solver, again, sampling);
  EXPECT_EQ(hitAndRunConeVolume(V, *solver, again, quick).value, walked.value);
}

TEST(ConeVolume, CubeQuadratureMatchesTheOrthantIdentity) {
  // θ = π/4: the cube cone {|w_j| ≤ w_0} in d = 2 is the quadrant rotated by 45°: G = 1/4.
  EXPECT_NEAR(cubeConeVolume(2, std::numbers::pi / 4), 0.25, 1e-9);
  EXPECT_NEAR(coneVolume2d(cubeConeRows(2, 0.3)).value, cubeConeVolume(2, 0.3), 1e-9);
  EXPECT_NEAR(coneVolume3d(cubeConeRows(3, 0.3)).value, cubeConeVolume(3, 0.3), 1e-9);
}

TEST(GridArea, GridMeasuresApproachTheExactAreas) {
  const Matrix quadrant = Matrix::Identity(2, 2);
  EXPECT_NEAR(exactSquareFraction(quadrant), 0.25, 1e-15);
  EXPECT_NEAR(exactSquareFraction(Matrix{{1.0, 1.0}}), 0.5, 1e-15);
  EXPECT_NEAR(squareGridFraction(quadrant, 400), 0.25, 1e-12);  // an even grid never hits an axis
  EXPECT_DOUBLE_EQ(squareGridFraction(Matrix(0, 2), 10), 1.0);
  const Matrix wedge{{0.0, -1.0}, {-0.321, 0.947079}};
  EXPECT_NEAR(squareGridFraction(wedge, 400), exactSquareFraction(wedge), 2e-3);
  EXPECT_NEAR(diskGridFraction(wedge, 400), coneVolume2d(wedge).value, 2e-3);
  EXPECT_THROW((void)squareGridFraction(Matrix(1, 3), 10), std::invalid_argument);
  EXPECT_THROW((void)squareGridFraction(quadrant, 1), std::invalid_argument);
}

TEST(ConeVolume, BadInputThrows) {
  const auto solver = makeDefaultLpSolver();
  Rng rng(1);
  EXPECT_THROW((void)coneVolume2d(Matrix{{std::nan(""), 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)coneVolume2d(Matrix(1, 3)), std::invalid_argument);
  EXPECT_THROW((void)coneVolume3d(Matrix(1, 2)), std::invalid_argument);
  EXPECT_THROW((void)samplingConeVolume(Matrix(0, 0), *solver, rng), std::invalid_argument);
  HitAndRunVolumeOptions bad;
  bad.chains = 1;
  EXPECT_THROW((void)hitAndRunConeVolume(Matrix::Identity(4, 4), *solver, rng, bad), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
