// Feature-sparse GridWorld: each layout's palette, determinism, no layout spans R^d while the family does, parameter
// errors, the registry name.
#include "FamilyChecks.hpp"
#include "TestSeed.hpp"

#include "hscot/analysis/Identifiability.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FeatureSparseGridWorld.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

namespace hscot {
namespace {

int sparseGridRank(const Matrix& rows) { return static_cast<int>(Eigen::FullPivLU<Matrix>(rows).rank()); }

Matrix sparseGridStackedFeatures(const EnvironmentFamily& family) {
  Eigen::Index total = 0;
  for (const Mdp& mdp : family.mdps) total += mdp.numStates();
  Matrix stacked(total, family.trueReward.size());
  Eigen::Index row = 0;
  for (const Mdp& mdp : family.mdps) {
    stacked.middleRows(row, mdp.numStates()) = mdp.features();
    row += mdp.numStates();
  }
  return stacked;
}

std::string sparseGridError(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

/// The resolve error of gridworld-sparse with `key` set to `value`.
std::string sparseGridResolveError(const std::string& key, std::int64_t value) {
  FamilySpec spec = namedFamilySpec("gridworld-sparse");
  spec.parameters.set(key, value);
  return sparseGridError([&] { resolveFamilySpec(spec); });
}

TEST(FeatureSparseGridWorld, SameSeedSameFamilyOtherSeedOtherFamily) {
  const EnvironmentFamily a = makeFeatureSparseGridWorldFamily({}, 1337);
  const EnvironmentFamily b = makeFeatureSparseGridWorldFamily({}, 1337);
  const EnvironmentFamily c = makeFeatureSparseGridWorldFamily({}, 1338);
  EXPECT_EQ(a.trueReward, b.trueReward);
  EXPECT_EQ(a.mdps, b.mdps);
  EXPECT_EQ(a.layouts, b.layouts);
  EXPECT_NE(a.trueReward, c.trueReward);
  EXPECT_NE(a.layouts, c.layouts);

  FeatureSparseGridWorldParams few;
  few.numLayouts = 3;
  const EnvironmentFamily small = makeFeatureSparseGridWorldFamily(few, 1337);
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(small.layouts[i], a.layouts[i]) << i;
  EXPECT_EQ(small.trueReward, a.trueReward);
}

TEST(FeatureSparseGridWorld, EveryLayoutUsesBetweenColorsMinAndColorsMaxColours) {
  const FeatureSparseGridWorldParams params;
  for (const std::uint64_t seed : testing::testSeeds(3)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeFeatureSparseGridWorldFamily(params, seed);
    ASSERT_EQ(family.size(), 50U);
    EXPECT_EQ(family.trueReward.size(), 8);
    EXPECT_NEAR(family.trueReward.norm(), 1.0, 1e-12);
    std::set<std::size_t> paletteSizes;
    for (std::size_t i = 0; i < family.size(); ++i) {
      SCOPED_TRACE("layout " + std::to_string(i));
      Rng rng = Rng(seed).child("layout", {i});
      const FeatureSparseLayout drawn = sampleFeatureSparseLayout(params, rng);
      ASSERT_EQ(drawn.layout, family.layouts[i]);
      const std::vector<int>& palette = drawn.palette;
      EXPECT_GE(palette.size(), 2U);
      EXPECT_LE(palette.size(), 4U);
      EXPECT_TRUE(std::is_sorted(palette.begin(), palette.end()));
      EXPECT_EQ(std::set<int>(palette.begin(), palette.end()).size(), palette.size());
      paletteSizes.insert(palette.size());

      const std::set<int> used(drawn.layout.colors.begin(), drawn.layout.colors.end());
      for (const int color : used) EXPECT_TRUE(std::binary_search(palette.begin(), palette.end(), color)) << color;
      EXPECT_GE(used.size(), 1U);
      EXPECT_EQ(drawn.layout.count(Cell::Goal), 1);

      const Mdp& mdp = family.mdps[i];
      EXPECT_EQ(mdp.numStates(), 36);
      EXPECT_EQ(mdp.featureDim(), 8);
      ASSERT_EQ(mdp.terminals().size(), 1U);
      for (StateId s = 0; s < mdp.numStates(); ++s) {
        EXPECT_EQ(mdp.features().row(s).sum(), 1.0);
        EXPECT_EQ(mdp.features()(s, drawn.layout.colorAt(mdp.label(s).x, mdp.label(s).y)), 1.0);
      }
      for (int c = 0; c < 8; ++c) {
        if (used.count(c) == 0) {
          EXPECT_EQ(mdp.features().col(c).cwiseAbs().sum(), 0.0) << "colour " << c;
        }
      }
    }
    EXPECT_EQ(paletteSizes, (std::set<std::size_t>{2, 3, 4}));
  }
}

TEST(FeatureSparseGridWorld, NoLayoutSpansRdButTheFamilyDoes) {
  for (const std::uint64_t seed : testing::testSeeds(5)) {
    SCOPED_TRACE(testing::seedTrace(seed));
    const EnvironmentFamily family = makeEnvironmentFamily("gridworld-sparse", seed);
    const int d = static_cast<int>(family.trueReward.size());
    ASSERT_EQ(d, 8);
    for (std::size_t i = 0; i < family.size(); ++i) {
      EXPECT_LE(sparseGridRank(family.mdps[i].features()), 4) << "layout " << i;
      EXPECT_LT(trajectoryDifferenceSpan(family.mdps[i]).rank, d) << "layout " << i;
    }
    EXPECT_EQ(sparseGridRank(sparseGridStackedFeatures(family)), d);
  }
}

TEST(FeatureSparseGridWorld, SolversAgree) { testing::expectSolversAgree(makeEnvironmentFamily("gridworld-sparse", 1337)); }

TEST(FeatureSparseGridWorld, ParameterErrorsAreOneLineNamingTheParameter) {
  const std::string tooFew = sparseGridResolveError("colors_min", 5);
  EXPECT_EQ(tooFew, "colors_min: 5 is more than colors_max = 4");
  const std::string tooMany = sparseGridResolveError("colors_max", 9);
  EXPECT_EQ(tooMany, "colors_max: 9 is more than colors = 8 (a layout draws at most all d colours)");
  FamilySpec shares = namedFamilySpec("gridworld-sparse");
  shares.parameters.set("share_min", 0.9);
  shares.parameters.set("share_max", 0.5);
  const std::string shareError = sparseGridError([&] { resolveFamilySpec(shares); });
  EXPECT_EQ(shareError.rfind("share_min: ", 0), 0U) << shareError;
  FamilySpec slip = namedFamilySpec("gridworld-sparse");
  EXPECT_EQ(sparseGridError([&] { slip.parameters.set("slip", 0.5); }), "slip: 0.5 is out of range [0, 0.5)");
  FamilySpec huge = namedFamilySpec("gridworld-sparse");
  huge.parameters.set("size", std::int64_t{100});
  huge.parameters.set("layouts", std::int64_t{100'000});
  EXPECT_NE(sparseGridError([&] { resolveFamilySpec(huge); }).find("more than"), std::string::npos);
  for (const std::string& message : {tooFew, tooMany, shareError}) EXPECT_EQ(message.find('\n'), std::string::npos);

  FeatureSparseGridWorldParams params;
  params.colorsMin = 0;
  EXPECT_EQ(sparseGridError([&] { (void)makeFeatureSparseGridWorldFamily(params, 1); }), "colors_min: 0 is less than 1");
  params = {};
  params.size = 1;
  EXPECT_EQ(sparseGridError([&] { (void)makeFeatureSparseGridWorldFamily(params, 1); }),
            "size: 1 is less than 2 (the terminal and at least one other cell)");
}

TEST(FeatureSparseGridWorld, RegistryNameResolvesToTheKindAtItsDefaults) {
  const EnvironmentFamily named = makeEnvironmentFamily("gridworld-sparse", 1337);
  const EnvironmentFamily direct = makeFeatureSparseGridWorldFamily({}, 1337, "gridworld-sparse");
  EXPECT_EQ(named.name, "gridworld-sparse");
  EXPECT_EQ(named.spec.kind, "feature-sparse-gridworld");
  EXPECT_EQ(named.mdps, direct.mdps);
  EXPECT_EQ(named.layouts, direct.layouts);
  EXPECT_EQ(named.trueReward, direct.trueReward);
  EXPECT_EQ(named.mdps[7].name(), "gridworld-sparse[7]");
  const FamilySpec kindDefaults = namedFamilySpec("feature-sparse-gridworld");
  EXPECT_EQ(kindDefaults.parameters, named.spec.parameters);
  EXPECT_EQ(familyKind("feature-sparse-gridworld").name, "feature-sparse-gridworld");
}

}  // namespace
}  // namespace hscot
