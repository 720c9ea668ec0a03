// The constraint universe: U describes the cone of all candidate rows, its elements are distinct, non-redundant and
// produced by atoms; U_k and the atoms' elements are consistent; v and −v stay apart.
#include "hscot/constraints/CanonicalKey.hpp"

#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/constraints/Universe.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hscot {
namespace {

CandidateAtoms smallCandidates(const std::string& family, std::uint64_t seed, EnvironmentFamily& out) {
  out = makeEnvironmentFamily(family, seed);
  const std::vector<SolvedEnvironment> solved = solveFamily(out, 2);
  FeedbackSettings settings;
  settings.modalities = {Modality::Demonstration, Modality::Comparison, Modality::EStop, Modality::Correction};
  settings.trajsPerState = 10;
  settings.maxHorizon = 40;
  settings.totalBudget = 300;
  const std::vector<int> training{0, 2, 3, 5, 8, 13, 21, 34};
  return generateCandidateAtoms(out, solved, training, settings, seed, 2);
}

/// A default payload of the modality (its contents do not matter here).
template <typename Payload>
Payload defaultPayload() {
  if constexpr (std::is_same_v<Payload, CorrectionAtom>) return CorrectionAtom{0, Trajectory({0}, {}, false), -1};
  else return Payload{};
}

template <std::size_t... I>
AtomPayload payloadOf(Modality modality, std::index_sequence<I...>) {
  AtomPayload out;
  (void)((modalityIndex(modality) == I ? (out = defaultPayload<std::variant_alternative_t<I, AtomPayload>>(), true)
                                       : false) ||
         ...);
  return out;
}

Atom atomWithRows(int environment, Modality modality, std::vector<Vector> rows) {
  Atom atom;
  atom.environment = environment;
  atom.payload = payloadOf(modality, std::make_index_sequence<std::variant_size_v<AtomPayload>>{});
  atom.rows = std::move(rows);
  return atom;
}

TEST(Universe, DescribesTheConeOfAllRowsWithDistinctProducedElements) {
  for (const char* name : {"gridworld", "lavaworld"}) {
    SCOPED_TRACE(name);
    EnvironmentFamily family;
    const CandidateAtoms candidates = smallCandidates(name, 1337, family);
    const auto solver = makeDefaultLpSolver();
    const ConstraintUniverse universe = buildConstraintUniverse(candidates, 4, *solver);
    ASSERT_GT(universe.size(), 0U);
    EXPECT_TRUE(universe.keptBecauseLpFailed.empty());
    const Matrix u = universe.elementRows();

    // Elements have distinct keys, w* satisfies them, and each is produced by at least one atom.
    std::set<CanonicalKey> keys;
    std::vector<bool> produced(universe.size(), false);
    for (std::size_t e = 0; e < universe.size(); ++e) {
      EXPECT_TRUE(keys.insert(canonicalKey(u.row(static_cast<Eigen::Index>(e)).transpose())).second);
      EXPECT_GE(u.row(static_cast<Eigen::Index>(e)).dot(family.trueReward), -1e-9);
    }
    for (std::size_t k = 0; k < universe.atomElements.size(); ++k) {
      std::set<int> unionOfAtoms;
      for (const auto& elements : universe.atomElements[k])
        for (const int e : elements) {
          unionOfAtoms.insert(e);
          produced[static_cast<std::size_t>(e)] = true;
        }
      EXPECT_EQ(std::vector<int>(unionOfAtoms.begin(), unionOfAtoms.end()), universe.environmentElements[k]);
    }
    for (std::size_t e = 0; e < universe.size(); ++e) EXPECT_TRUE(produced[e]) << "element " << e;

    // Every row is implied by U (so cone(U) = cone(all rows), as U ⊆ rows); no element is implied by the others.
    // These cones are thin (the candidates pin w close to w*), so the box LP's minimum of an implied row is 0 only
    // up to the LP's feasibility tolerance (witnesses of norm ~1e-8 with V·w ≈ −4e-10 are seen): check at 1e-7.
    const ConeImplicationOptions lpPrecision{.tolerance = 1e-7};
    for (std::size_t r = 0; r < universe.rows.size(); ++r)
      EXPECT_TRUE(coneImplies(u, universe.rows.row(r), *solver, lpPrecision).implied()) << "row " << r;
    for (Eigen::Index e = 0; e < u.rows(); ++e) {
      Matrix others(u.rows() - 1, u.cols());
      for (Eigen::Index i = 0, j = 0; i < u.rows(); ++i)
        if (i != e) others.row(j++) = u.row(i);
      if (others.rows() > 0) {
        EXPECT_FALSE(coneImplies(others, u.row(e).transpose(), *solver).implied()) << "element " << e;
      }
    }

    // Counts: raw ≥ distinct ≥ non-redundant, per modality and overall.
    for (const UniverseCounts& c : universe.perModality) {
      EXPECT_GE(c.rawRows - c.zeroRows, c.distinctRows);
      EXPECT_GE(c.distinctRows, c.nonRedundantRows);
    }
    EXPECT_EQ(universe.total.universeElements, universe.size());
  }
}

TEST(Universe, KeepsOppositeRowsApartAndMapsDuplicatesToOneElement) {
  CandidateAtoms candidates;
  candidates.environments.resize(2);
  candidates.environments[0].atoms.push_back(atomWithRows(0, Modality::Comparison, {Vector{{1.0, 0.0}}}));
  candidates.environments[0].atoms.push_back(atomWithRows(0, Modality::Comparison, {Vector{{2.0, 0.0}}}));
  candidates.environments[1].atoms.push_back(atomWithRows(1, Modality::EStop, {Vector{{-1.0, 0.0}}, Vector{{0.0, 1.0}}}));
  candidates.environments[1].atoms.push_back(atomWithRows(1, Modality::EStop, {Vector{{1.0, 1.0}}, Vector::Zero(2)}));
  const auto solver = makeDefaultLpSolver();
  const ConstraintUniverse universe = buildConstraintUniverse(candidates, 2, *solver);
  // Cone: x ≥ 0, x ≤ 0 (so x = 0), y ≥ 0; x + y ≥ 0 is implied. U = {[1,0], [−1,0], [0,1]}.
  EXPECT_EQ(universe.size(), 3U);
  EXPECT_EQ(universe.total.zeroRows, 1U);
  EXPECT_EQ(universe.rows.size(), 5U);
  EXPECT_EQ(universe.elementOfRow[0], universe.elementOfRow[1]);  // [1,0] and [2,0]: one direction
  EXPECT_NE(universe.elementOfRow[0], universe.elementOfRow[2]);  // [1,0] and [−1,0]: kept apart
  EXPECT_EQ(universe.elementOfRow[4], -1);                         // x + y ≥ 0: redundant
  EXPECT_EQ(universe.environmentElements[0].size(), 1U);
  EXPECT_EQ(universe.environmentElements[1].size(), 2U);
  EXPECT_TRUE(universe.atomElements[1][1].empty());
  EXPECT_EQ(universe.perModality[Modality::Comparison].distinctRows, 1U);
  EXPECT_EQ(universe.perModality[Modality::EStop].rawRows, 4U);
}

}  // namespace
}  // namespace hscot
