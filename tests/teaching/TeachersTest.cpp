// The teachers on real candidates: HSCOT covers all of U with atoms of its selected environments only, in the naive
// greedy's order; implication HSCOT implies all of U with a minimal set; uniform draws exactly |D| distinct atoms;
// single-environment SCOT covers its own universe from one environment; coverage is measured the same way for all.
#include "hscot/constraints/ConeImplication.hpp"

#include "feedback/FeedbackFixtures.hpp"
#include "lp/GlpkSolver.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/teaching/Coverage.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/LargestFirstTeacher.hpp"
#include "hscot/teaching/Scot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"
#include "hscot/teaching/UniformTeacher.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

namespace hscot {
namespace {

struct Cell {
  CandidateAtoms candidates;
  ConstraintUniverse universe{4};
};

/// Candidates of 10 training environments of a registry family (small pools), all four modalities, and U.
const Cell& smallCell(const std::string& name) {
  static std::map<std::string, Cell> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const testing::SolvedFixture& fixture = testing::registryFixture(name);
    Cell cell;
    const std::vector<int> training{1, 4, 6, 9, 12, 17, 23, 30, 38, 44};
    cell.candidates = generateCandidateAtoms(fixture.family, fixture.solved, training, testing::smallSettings(400),
                                             1337, 2);
    const auto solver = makeDefaultLpSolver();
    cell.universe = buildConstraintUniverse(cell.candidates, 4, *solver);
    it = cache.emplace(name, std::move(cell)).first;
  }
  return it->second;
}

class Teachers : public ::testing::TestWithParam<std::string> {};

TEST_P(Teachers, HscotCoversAllOfUWithAtomsOfItsSelectedEnvironmentsInGreedyOrder) {
  const Cell& cell = smallCell(GetParam());
  ASSERT_GT(cell.universe.size(), 0U);
  const HscotResult result = teachHscot(cell.candidates, cell.universe);
  EXPECT_TRUE(result.teaching.complete);
  EXPECT_TRUE(result.teaching.uncoveredElements.empty());
  EXPECT_EQ(exactlyCoveredElements(result.teaching, cell.universe).size(), cell.universe.size());
  EXPECT_LE(result.teaching.size(), cell.universe.size());

  // Stage 1 is the greedy environment cover; stage 2 uses only its environments.
  std::vector<int> all(cell.universe.size());
  std::iota(all.begin(), all.end(), 0);
  const int n = static_cast<int>(cell.universe.size());
  EXPECT_EQ(result.teaching.selectedEnvironments,
            naiveGreedySetCover(cell.universe.environmentElements, all, n).chosen);
  const std::set<int> selected(result.teaching.selectedEnvironments.begin(), result.teaching.selectedEnvironments.end());
  for (const ChosenAtom& a : result.teaching.atoms) EXPECT_TRUE(selected.count(a.environment)) << a.environment;
  EXPECT_LE(environmentsUsed(result.teaching).size(), selected.size());

  // Stage 2 equals the naive greedy over the same candidate order.
  const std::vector<ChosenAtom> pool = atomsOfEnvironments(cell.candidates, result.teaching.selectedEnvironments);
  std::vector<std::vector<int>> sets;
  for (const ChosenAtom& a : pool)
    sets.push_back(cell.universe.atomElements[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)]);
  const SetCoverResult naive = naiveGreedySetCover(sets, all, n);
  ASSERT_EQ(naive.chosen.size(), result.teaching.atoms.size());
  for (std::size_t i = 0; i < naive.chosen.size(); ++i)
    EXPECT_EQ(pool[static_cast<std::size_t>(naive.chosen[i])], result.teaching.atoms[i]);

  // Every chosen atom's rows hold for w* (rational teacher) and the rows imply every element.
  const Matrix rows = teachingRows(result.teaching, cell.candidates, 4);
  const auto glpk = testing::makeGlpkSolver();
  const CoverageResult coverage = measureCoverage(result.teaching, rows, cell.universe, *glpk);
  EXPECT_DOUBLE_EQ(coverage.exactFraction, 1.0);
  EXPECT_DOUBLE_EQ(coverage.impliedFraction, 1.0);
}

TEST_P(Teachers, ImplicationHscotImpliesAllOfUWithAMinimalSet) {
  const Cell& cell = smallCell(GetParam());
  const auto clp = makeDefaultLpSolver();
  const ImplicationHscotResult result = teachHscotByImplication(cell.candidates, cell.universe, *clp);
  EXPECT_TRUE(result.teaching.complete);
  EXPECT_EQ(result.implied.size(), cell.universe.size());
  EXPECT_LE(result.teaching.size(), result.beforePruning.size());
  const HscotResult exact = teachHscot(cell.candidates, cell.universe);
  EXPECT_EQ(result.teaching.selectedEnvironments, exact.teaching.selectedEnvironments);
  EXPECT_LE(result.teaching.size(), exact.teaching.size());

  // Checked independently with GLPK: the set implies every element, and no atom can be dropped.
  const auto glpk = testing::makeGlpkSolver();
  const Matrix elements = cell.universe.elementRows();
  const auto impliesAll = [&](const TeachingSet& set) {
    const Matrix rows = teachingRows(set, cell.candidates, 4);
    for (Eigen::Index u = 0; u < elements.rows(); ++u)
      if (!coneImplies(rows, elements.row(u).transpose(), *glpk, {1e-7}).implied()) return false;
    return true;
  };
  EXPECT_TRUE(impliesAll(result.teaching));
  for (std::size_t i = 0; i < result.teaching.size(); ++i) {
    TeachingSet smaller = result.teaching;
    smaller.atoms.erase(smaller.atoms.begin() + static_cast<std::ptrdiff_t>(i));
    EXPECT_FALSE(impliesAll(smaller)) << "atom " << i << " could be dropped";
  }
}

TEST_P(Teachers, UniformDrawsExactlyTheRequestedDistinctAtomsReproducibly) {
  const Cell& cell = smallCell(GetParam());
  const std::size_t total = cell.candidates.totalAtoms();
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, total}) {
    Rng rng = Rng(1337).child("uniform", {0});
    const TeachingSet set = teachUniform(cell.candidates, count, rng);
    EXPECT_EQ(set.size(), count);
    const std::set<ChosenAtom> distinct(set.atoms.begin(), set.atoms.end());
    EXPECT_EQ(distinct.size(), count);
    for (const ChosenAtom& a : set.atoms) EXPECT_NO_THROW((void)atomOf(cell.candidates, a));
    Rng again = Rng(1337).child("uniform", {0});
    EXPECT_EQ(teachUniform(cell.candidates, count, again).atoms, set.atoms);
  }
  Rng trial0 = Rng(1337).child("uniform", {0});
  Rng trial1 = Rng(1337).child("uniform", {1});
  EXPECT_NE(teachUniform(cell.candidates, 7, trial0).atoms, teachUniform(cell.candidates, 7, trial1).atoms);
  Rng rng(1);
  EXPECT_THROW((void)teachUniform(cell.candidates, total + 1, rng), std::invalid_argument);
}

TEST_P(Teachers, ScotCoversItsOwnEnvironmentsUniverseOnly) {
  const Cell& cell = smallCell(GetParam());
  const auto clp = makeDefaultLpSolver();
  const int k = largestUniverseEnvironment(cell.universe);
  for (std::size_t j = 0; j < cell.universe.environmentElements.size(); ++j)
    EXPECT_LE(cell.universe.environmentElements[j].size(),
              cell.universe.environmentElements[static_cast<std::size_t>(k)].size());
  const ScotResult result = teachScotInEnvironment(cell.candidates, k, *clp);
  EXPECT_TRUE(result.teaching.complete);
  EXPECT_GT(result.ownUniverseSize, 0U);
  for (const ChosenAtom& a : result.teaching.atoms) EXPECT_EQ(a.environment, k);
  // The chosen rows imply every row of environment k (they cover k's own non-redundant rows).
  const Matrix rows = teachingRows(result.teaching, cell.candidates, 4);
  const auto glpk = testing::makeGlpkSolver();
  for (const Atom& atom : cell.candidates.environments[static_cast<std::size_t>(k)].atoms)
    for (const Vector& v : atom.rows) EXPECT_TRUE(coneImplies(rows, v.normalized(), *glpk, {1e-7}).implied());
  EXPECT_THROW((void)teachScotInEnvironment(cell.candidates, -1, *clp), std::invalid_argument);
  Rng rng = Rng(1337).child("scot-environment");
  const int drawn = randomTrainingEnvironment(cell.candidates, rng);
  EXPECT_GE(drawn, 0);
  EXPECT_LT(drawn, static_cast<int>(cell.candidates.environments.size()));
}

TEST_P(Teachers, CoverageIsOneDefinitionForEveryMethod) {
  const Cell& cell = smallCell(GetParam());
  const auto clp = makeDefaultLpSolver();
  const auto glpk = testing::makeGlpkSolver();
  const TeachingSet empty;
  const CoverageResult none = measureCoverage(empty, Matrix(0, 4), cell.universe, *clp);
  EXPECT_EQ(none.exactFraction, 0.0);
  EXPECT_EQ(none.impliedFraction, 0.0);
  for (std::uint64_t trial = 0; trial < 5; ++trial) {
    Rng rng = Rng(1337).child("uniform", {trial});
    const TeachingSet set = teachUniform(cell.candidates, 5, rng);
    const CoverageResult coverage = measureCoverage(set, teachingRows(set, cell.candidates, 4), cell.universe, *clp);
    EXPECT_TRUE(std::includes(coverage.implied.begin(), coverage.implied.end(), coverage.exact.begin(),
                              coverage.exact.end()));
    EXPECT_LE(coverage.exactFraction, coverage.impliedFraction);
    EXPECT_TRUE(coverage.impliedUnknown.empty());
    // The witnesses that skip LPs (the lineality space of C, earlier LPs' minimisers) decide as one implication LP
    // per element would, here solved by the other backend.
    const Matrix rows = teachingRows(set, cell.candidates, 4);
    std::vector<int> byLp;
    for (std::size_t e = 0; e < cell.universe.size(); ++e) {
      const Vector u = cell.universe.rows.row(cell.universe.elements[e]).transpose();
      if (std::binary_search(coverage.exact.begin(), coverage.exact.end(), static_cast<int>(e)) ||
          coneImplies(rows, u, *glpk).implied())
        byLp.push_back(static_cast<int>(e));
    }
    EXPECT_EQ(coverage.implied, byLp) << "trial " << trial;
    EXPECT_LE(coverage.lpsSolved, cell.universe.size() - coverage.exact.size());
  }
}

TEST_P(Teachers, LargestFirstTakesEnvironmentsByDecreasingUkUntilUIsCovered) {
  const Cell& cell = smallCell(GetParam());
  const std::vector<int> kept = largestFirstEnvironments(cell.universe);
  ASSERT_FALSE(kept.empty());
  std::set<int> covered;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const auto& own = cell.universe.environmentElements[static_cast<std::size_t>(kept[i])];
    if (i > 0) {  // never a larger U_k later than a smaller one
      EXPECT_LE(own.size(), cell.universe.environmentElements[static_cast<std::size_t>(kept[i - 1])].size());
    }
    const std::size_t before = covered.size();
    covered.insert(own.begin(), own.end());
    EXPECT_GT(covered.size(), before) << "environment " << kept[i] << " adds nothing";
  }
  EXPECT_EQ(covered.size(), cell.universe.size());
  const TeachingSet set = teachLargestFirst(cell.candidates, cell.universe);
  EXPECT_TRUE(set.complete);
  EXPECT_EQ(exactlyCoveredElements(set, cell.universe).size(), cell.universe.size());
  for (const int k : environmentsUsed(set)) EXPECT_TRUE(std::count(kept.begin(), kept.end(), k)) << k;
}

TEST_P(Teachers, TheBestSingleEnvironmentOracleKeepsTheLowestHeldOutRegret) {
  const Cell& cell = smallCell(GetParam());
  const auto solver = makeDefaultLpSolver();
  const TeacherEntry& best = teacherNamed("scot-best");
  EXPECT_TRUE(best.oracle);
  // The stand-in regret is lowest in training environment 1, and ties everywhere else.
  const HeldOutRegretOracle oracle = [](const TeachingSet& set, LpSolver&) {
    return set.selectedEnvironments == std::vector<int>{1} ? 0.25 : 0.5;
  };
  const TeacherOutput out = best.teach(TeacherInput{cell.candidates, cell.universe, *solver, 1337, 0, 0, &oracle});
  ASSERT_GE(cell.candidates.environments.size(), 2U);
  EXPECT_EQ(out.facts.at("scot_environment"), cell.candidates.environments[1].familyIndex);
  const ScotResult direct = teachScotInEnvironment(cell.candidates, 1, *solver);
  EXPECT_EQ(out.teaching.atoms.size(), direct.teaching.atoms.size());
  std::size_t withAtoms = 0;
  for (const EnvironmentCandidates& env : cell.candidates.environments) withAtoms += env.atoms.empty() ? 0 : 1;
  EXPECT_EQ(out.facts.at("oracle_heldout_regret").size(), withAtoms);
  // Without the oracle it cannot run.
  EXPECT_THROW((void)best.teach(TeacherInput{cell.candidates, cell.universe, *solver, 1337, 0, 0}),
               std::invalid_argument);
}

TEST_P(Teachers, KFoldHscotIsHscotAtKOneAndCoversEveryElementKTimesOrSaysWhy) {
  const Cell& cell = smallCell(GetParam());
  const HscotResult hscot = teachHscot(cell.candidates, cell.universe);
  const KFoldHscotResult one = teachKFoldHscot(cell.candidates, cell.universe, 1);
  EXPECT_EQ(one.teaching.atoms, hscot.teaching.atoms);
  EXPECT_EQ(one.teaching.selectedEnvironments, hscot.teaching.selectedEnvironments);
  for (const int k : {2, 3, 5}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const KFoldHscotResult taught = teachKFoldHscot(cell.candidates, cell.universe, k);
    // Distinct atoms, each element produced by min(k, #candidate atoms producing it) of them, the shortfall reported.
    const std::set<ChosenAtom> distinct(taught.teaching.atoms.begin(), taught.teaching.atoms.end());
    EXPECT_EQ(distinct.size(), taught.teaching.size());
    std::vector<int> times(cell.universe.size(), 0);
    for (const ChosenAtom& a : taught.teaching.atoms)
      for (const int e : cell.universe.atomElements[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)])
        ++times[static_cast<std::size_t>(e)];
    std::vector<int> available(cell.universe.size(), 0);
    for (const auto& environment : cell.universe.atomElements)
      for (const auto& elements : environment)
        for (const int e : elements) ++available[static_cast<std::size_t>(e)];
    long long missing = 0;
    std::vector<int> shortOnes;
    for (std::size_t e = 0; e < times.size(); ++e) {
      EXPECT_GE(times[e], std::min(k, available[e])) << "element " << e;
      if (available[e] < k) {
        shortOnes.push_back(static_cast<int>(e));
        missing += k - available[e];
      }
    }
    EXPECT_EQ(taught.teaching.uncoveredElements, shortOnes);
    EXPECT_EQ(taught.missingCovers, missing);
    EXPECT_EQ(taught.teaching.complete, shortOnes.empty());
    EXPECT_GE(taught.teaching.size(), hscot.teaching.size());
  }
  EXPECT_THROW((void)teachKFoldHscot(cell.candidates, cell.universe, 0), std::invalid_argument);
}

TEST(KFoldHscot, TheRuleForKOutvotesNoElementWithTheGivenRisk) {
  EXPECT_EQ(coverMultiplicityFor(0.0, 20), 1);
  EXPECT_EQ(coverMultiplicityFor(0.05, 20), 5);
  EXPECT_EQ(coverMultiplicityFor(0.1, 20), 9);
  EXPECT_EQ(coverMultiplicityFor(0.2, 20), 19);
  EXPECT_EQ(coverMultiplicityFor(0.1, 10), 7);
  // The definition: P(Bin(3, p) ≥ 2) = 3p²(1 − p) + p³.
  EXPECT_NEAR(outvotedProbability(3, 0.1), 3 * 0.01 * 0.9 + 0.001, 1e-15);
  // The smallest odd k that suffices: every smaller one fails the risk, it and every larger one meets it.
  const int chosen = coverMultiplicityFor(0.1, 20);
  for (const int k : {1, 3, 5, 7, 9, 11, 19}) {
    if (k < chosen) {
      EXPECT_GT(20 * outvotedProbability(k, 0.1), 0.05) << "k = " << k;
    } else {
      EXPECT_LE(20 * outvotedProbability(k, 0.1), 0.05) << "k = " << k;
    }
  }
  EXPECT_THROW((void)coverMultiplicityFor(0.5, 20), std::invalid_argument);
  EXPECT_THROW((void)coverMultiplicityFor(0.45, 1'000'000), std::invalid_argument);  // no k ≤ 99 suffices
}

TEST_P(Teachers, EveryRegisteredTeacherTeachesThroughTheRegistry) {
  const Cell& cell = smallCell(GetParam());
  const auto solver = makeDefaultLpSolver();
  const std::size_t hscotSize = teachHscot(cell.candidates, cell.universe).teaching.size();
  std::set<std::string> names;
  for (const TeacherEntry& teacher : teacherRegistry()) {
    SCOPED_TRACE(std::string(teacher.name));
    EXPECT_TRUE(names.insert(std::string(teacher.name)).second) << "listed twice";
    EXPECT_FALSE(teacher.label.empty());
    EXPECT_EQ(findTeacher(teacher.name), &teacher);
    if (!teacher.sizedBy.empty()) {
      EXPECT_NE(findTeacher(teacher.sizedBy), nullptr);
    }
    // An oracle sees a held-out regret; here a stand-in that prefers the last training environment.
    const HeldOutRegretOracle oracle = [](const TeachingSet& set, LpSolver&) {
      return set.selectedEnvironments.empty() ? 1.0 : 1.0 / (1.0 + set.selectedEnvironments.front());
    };
    const TeacherOutput out = teacher.teach(
        TeacherInput{cell.candidates, cell.universe, *solver, 1337, 0, hscotSize, teacher.oracle ? &oracle : nullptr});
    EXPECT_FALSE(out.teaching.atoms.empty());
    for (const ChosenAtom& chosen : out.teaching.atoms) EXPECT_NO_THROW((void)atomOf(cell.candidates, chosen));
    if (!teacher.sizedBy.empty()) {
      EXPECT_EQ(out.teaching.size(), hscotSize);
    }
    EXPECT_TRUE(out.facts.is_object());
  }
  // The registry's HSCOT is the function's; the order of reports starts with it.
  EXPECT_EQ(teacherRegistry().front().name, "hscot");
  EXPECT_EQ(teacherRank("hscot"), 0U);
  EXPECT_EQ(teacherRank("no-such-teacher"), teacherRegistry().size());
  try {
    (void)teacherNamed("hscott");
    ADD_FAILURE() << "an unknown teacher was found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hscott"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("largest-first"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Families, Teachers, ::testing::Values("gridworld", "lavaworld"));

}  // namespace
}  // namespace hscot
