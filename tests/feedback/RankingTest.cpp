// Ranking atoms: the rational teacher orders by return with K − 1 adjacent rows, exact ties give no atom, a Boltzmann
// teacher's first place follows Plackett–Luce, a mistake swaps one adjacent pair, and [feedback.ranking] size is read,
// bounded and echoed only where rankings are requested.
#include "FeedbackFixtures.hpp"
#include "TestSeed.hpp"
#include "hscot/config/FeedbackConfig.hpp"
#include "hscot/feedback/ModalityTable.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"
#include "hscot/env/SolvedFamily.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace hscot {
namespace {

using testing::seedTrace;
using testing::testSeeds;

struct RankingCase {
  const testing::SolvedFixture& fixture = testing::registryFixture("gridworld");
  const Mdp& mdp = fixture.family.mdps[1];
  const Vector& w = fixture.family.trueReward;
  TrajectoryPool pool = TrajectoryPool::build(mdp, w, {10, 60}, Rng(3).child("pool", {1}));

  std::vector<Atom> atoms(const TeacherModel& teacher, int size, int queries, std::uint64_t seed) const {
    FeedbackSettings settings;
    settings.modalities = {Modality::Ranking};
    settings.teacher[Modality::Ranking] = teacher;
    settings.modalityOptions["ranking.size"] = size;
    const ModalityInput input{mdp, fixture.solved[1], pool, w, 4, queries, settings};
    Rng rng(seed);
    return modalityDescriptor(Modality::Ranking).generate(input, rng);
  }
};

TEST(Ranking, RationalTeacherOrdersByReturnWithAdjacentRows) {
  const RankingCase c{};
  for (const std::uint64_t seed : testSeeds()) {
    SCOPED_TRACE(seedTrace(seed));
    for (const int k : {2, 3, 5}) {
      const std::vector<Atom> atoms = c.atoms(TeacherModel::rational(), k, 200, seed);
      EXPECT_GT(atoms.size(), 150U) << "K = " << k;
      for (const Atom& atom : atoms) {
        const auto& order = std::get<RankingAtom>(atom.payload).order;
        ASSERT_EQ(order.size(), static_cast<std::size_t>(k));
        ASSERT_EQ(atom.rows.size(), static_cast<std::size_t>(k - 1));
        EXPECT_EQ(atom.environment, 4);
        for (std::size_t i = 0; i + 1 < order.size(); ++i) {
          EXPECT_GT(c.pool.returnOf(order[i]), c.pool.returnOf(order[i + 1]));
          EXPECT_EQ(atom.rows[i], (c.pool.feature(order[i]) - c.pool.feature(order[i + 1])).transpose().eval());
        }
        EXPECT_TRUE(atom.consistentWithTruth);
        EXPECT_EQ(atom.answer, TeacherAnswer::AsRational);
      }
    }
  }
  // Every return 0: every draw holds a tie, so no order is given.
  const Vector zero = Vector::Zero(c.mdp.featureDim());
  const TrajectoryPool ties = TrajectoryPool::build(c.mdp, zero, {3, 20}, Rng(1).child("pool", {0}));
  FeedbackSettings settings;
  settings.modalities = {Modality::Ranking};
  const ModalityInput input{c.mdp, c.fixture.solved[1], ties, zero, 0, 50, settings};
  Rng rng(8);
  EXPECT_TRUE(modalityDescriptor(Modality::Ranking).generate(input, rng).empty());
}

TEST(Ranking, BoltzmannFirstPlaceFollowsPlackettLuceAndMistakesSwapOnePair) {
  const RankingCase c{};
  const double beta = 0.5;
  const std::vector<Atom> atoms = c.atoms(TeacherModel::boltzmann(beta), 3, 4000, 11);
  // Σ over atoms of the indicator "first place is the highest return" against Σ of its Plackett–Luce probability.
  double observed = 0.0, expected = 0.0, variance = 0.0;
  for (const Atom& atom : atoms) {
    std::vector<int> order = std::get<RankingAtom>(atom.payload).order;
    const int best = *std::max_element(order.begin(), order.end(),
                                       [&](int a, int b) { return c.pool.returnOf(a) < c.pool.returnOf(b); });
    double sum = 0.0;
    for (const int i : order) sum += std::exp(beta * (c.pool.returnOf(i) - c.pool.returnOf(best)));
    const double p = 1.0 / sum;
    observed += order.front() == best ? 1.0 : 0.0;
    expected += p;
    variance += p * (1.0 - p);
  }
  ASSERT_GT(atoms.size(), 3000U);
  EXPECT_LE(std::abs(observed - expected), 4.0 * std::sqrt(variance)) << observed << " vs " << expected;

  const std::vector<Atom> rational = c.atoms(TeacherModel::rational(), 4, 500, 5);
  const std::vector<Atom> none = c.atoms(TeacherModel::mistake(0.0), 4, 500, 5);
  ASSERT_EQ(none.size(), rational.size());
  for (std::size_t i = 0; i < none.size(); ++i) EXPECT_TRUE(none[i].payload == rational[i].payload);
  std::size_t swapped = 0;
  const std::vector<Atom> noisy = c.atoms(TeacherModel::mistake(0.3), 4, 2000, 5);
  for (const Atom& atom : noisy) {
    if (atom.answer != TeacherAnswer::Changed) continue;
    ++swapped;
    const auto& order = std::get<RankingAtom>(atom.payload).order;
    std::size_t inversions = 0;
    for (std::size_t i = 0; i + 1 < order.size(); ++i)
      inversions += c.pool.returnOf(order[i]) < c.pool.returnOf(order[i + 1]) ? 1 : 0;
    EXPECT_EQ(inversions, 1U) << "one adjacent pair swapped";
    EXPECT_FALSE(atom.consistentWithTruth);
  }
  const double rate = static_cast<double>(swapped) / static_cast<double>(noisy.size());
  EXPECT_NEAR(rate, 0.3, 4.0 * std::sqrt(0.3 * 0.7 / static_cast<double>(noisy.size())));
}

TEST(Ranking, SizeIsReadBoundedAndEchoedOnlyWhereRankingsAreRequested) {
  const FeedbackConfig ranked = parseFeedbackConfig("[feedback]\nmodalities = [\"ranking\"]\n[feedback.ranking]\nsize = 5\n",
                                                    "ranked.toml");
  EXPECT_EQ(ranked.feedback.modalityOption(Modality::Ranking, "size"), 5);
  EXPECT_EQ(feedbackTableJson(ranked.feedback)["ranking"]["size"], 5);
  EXPECT_EQ(feedbackTableJson(ranked.feedback)["teacher"]["ranking"], "rational");
  const FeedbackConfig plain = parseFeedbackConfig("[feedback]\nmodalities = [\"comparison\"]\n", "plain.toml");
  EXPECT_EQ(plain.feedback.modalityOption(Modality::Ranking, "size"), 3);
  const nlohmann::ordered_json echo = feedbackTableJson(plain.feedback);
  EXPECT_FALSE(echo.contains("ranking"));
  EXPECT_FALSE(echo["teacher"].contains("ranking"));
  EXPECT_FALSE(echo["beta"].contains("ranking"));
  try {
    (void)parseFeedbackConfig("[feedback]\nmodalities = [\"ranking\"]\n[feedback.ranking]\nsize = 9\n", "big.toml");
    ADD_FAILURE() << "size 9 accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("big.toml: feedback.ranking.size: 9 is out of range [2, 8]"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW((void)parseFeedbackConfig("[feedback.ranking]\nlength = 2\n", "x.toml"), std::invalid_argument);
  EXPECT_THROW((void)plain.feedback.modalityOption(Modality::Comparison, "size"), std::invalid_argument);
}

}  // namespace
}  // namespace hscot
