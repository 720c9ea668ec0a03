// Implication HSCOT's fast paths (certificates against the pool, the double-description witnesses, the gain bound)
// change only how fast it runs:
// on random synthetic candidates in d = 3..16 (one-row atoms, ± equality pairs, three-row atoms, rows shared by
// several environments), the teacher with every fast path gives the same teaching set, the same picks before pruning
// and the same implied elements as with none of them (every (atom, element) pair decided by the LP); the rays and the
// bound only ever remove LPs (the certificates against the pool cost a few LPs per element of U).
#include "hscot/constraints/Universe.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"

#include "TestSeed.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

Vector implicationTestUnit(Rng& rng, Eigen::Index d) {
  Vector v(d);
  for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
  return v.normalized();
}

/// `environments` training environments of `atoms` comparison atoms each, rows consistent with a random w*: mostly
/// one row, some ± pairs (an "equal" answer: an equality), some three-row atoms; a shared list of rows makes several
/// environments produce the same elements.
CandidateAtoms randomImplicationCandidates(std::uint64_t seed, Eigen::Index d, int environments, int atoms) {
  Rng rng = Rng(seed).child("implication-hscot-test", {static_cast<std::uint64_t>(d)});
  const Vector truth = implicationTestUnit(rng, d);
  const auto consistent = [&]() {
    Vector v = implicationTestUnit(rng, d);
    return Vector(v.dot(truth) < 0.0 ? Vector(-v) : v);
  };
  std::vector<Vector> shared;
  for (int k = 0; k < 3 * static_cast<int>(d); ++k) shared.push_back(consistent());
  CandidateAtoms candidates;
  candidates.seed = seed;
  for (int k = 0; k < environments; ++k) {
    EnvironmentCandidates environment;
    environment.environment = k;
    environment.familyIndex = k;
    for (int a = 0; a < atoms; ++a) {
      Atom atom;
      atom.environment = k;
      atom.payload = ComparisonAtom{a, a + 1};
      const std::uint64_t shape = rng.below(10);
      Vector v = rng.below(3) == 0 ? shared[static_cast<std::size_t>(rng.below(shared.size()))] : consistent();
      atom.rows.push_back(v);
      if (shape == 0) atom.rows.push_back(-v);
      if (shape == 1) {
        atom.rows.push_back(consistent());
        atom.rows.push_back(consistent());
      }
      environment.atoms.push_back(std::move(atom));
    }
    candidates.environments.push_back(std::move(environment));
  }
  return candidates;
}

TEST(ImplicationHscot, FastPathsGiveTheSameTeachingSetAsLpsAlone) {
  const auto solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : testing::testSeeds(2)) {
    for (const Eigen::Index d : {3, 5, 8, 12, 16}) {
      SCOPED_TRACE(testing::seedTrace(seed) + ", d = " + std::to_string(d));
      const CandidateAtoms candidates = randomImplicationCandidates(seed, d, 5, d >= 12 ? 12 : 30);
      const ConstraintUniverse universe = buildConstraintUniverse(candidates, static_cast<int>(d), *solver);
      ASSERT_GT(universe.size(), 0U);

      ImplicationHscotOptions plain;
      plain.useRays = false;
      plain.boundCandidates = false;
      plain.poolCertificates = false;
      const ImplicationHscotResult reference = teachHscotByImplication(candidates, universe, *solver, plain);
      ImplicationHscotOptions raysOnly = plain;
      raysOnly.useRays = true;
      ImplicationHscotOptions boundOnly = plain;
      boundOnly.boundCandidates = true;
      ImplicationHscotOptions certificatesOnly = plain;
      certificatesOnly.poolCertificates = true;
      ImplicationHscotOptions tinyCap;  // the description dropped early: LPs take over mid-run
      tinyCap.poolCertificates = false;
      tinyCap.maxRays = 2 * static_cast<std::size_t>(d);
      for (const auto& [name, options] :
           {std::pair{"all", ImplicationHscotOptions{}}, std::pair{"rays", raysOnly}, std::pair{"bound", boundOnly},
            std::pair{"certificates", certificatesOnly}, std::pair{"tiny cap", tinyCap}}) {
        SCOPED_TRACE(name);
        const ImplicationHscotResult fast = teachHscotByImplication(candidates, universe, *solver, options);
        EXPECT_EQ(fast.teaching.atoms, reference.teaching.atoms);
        EXPECT_EQ(fast.beforePruning, reference.beforePruning);
        EXPECT_EQ(fast.implied, reference.implied);
        EXPECT_EQ(fast.teaching.uncoveredElements, reference.teaching.uncoveredElements);
        EXPECT_EQ(fast.teaching.selectedEnvironments, reference.teaching.selectedEnvironments);
        if (!options.poolCertificates) {
          EXPECT_LE(fast.lpsSolved, reference.lpsSolved);  // they only remove LPs
        }
      }
    }
  }
}

}  // namespace
}  // namespace hscot
