// Asking the next questions: every strategy picks distinct unanswered queries, the same seed picks the same ones, the
// cone's sample points lie in the cone, and asking until the pool is empty stops cleanly.

#include "hscot/queries/ActiveQueries.hpp"

#include "QueryTestCells.hpp"
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"
#include "TestSeed.hpp"

#include <gtest/gtest.h>

#include <set>

namespace hscot {
namespace {

using hscot::testing::queriesTestPool;

TEST(ActiveQueries, EveryStrategyPicksDistinctUnansweredQueriesReproducibly) {
  const QueryExport& exported = queriesTestPool();
  const Vector& w = *exported.design.trueReward;
  // Every fourth question of the pool: every modality, a quarter of the work.
  QuerySet sample = exported.queries;
  sample.queries.clear();
  for (std::size_t i = 0; i < exported.queries.queries.size(); i += 4)
    sample.queries.push_back(exported.queries.queries[i]);
  std::set<Modality> modalities;
  for (const Query& q : sample.queries) modalities.insert(q.modality);
  ASSERT_EQ(modalities.size(), kModalityCount);
  for (const QueryStrategyEntry& strategy : queryStrategyRegistry()) {
    SCOPED_TRACE(std::string(strategy.name));
    QuestionPool pool{sample, {}, std::nullopt, {}};
    std::set<std::string> asked;
    for (int round = 0; round < 2; ++round) {
      const NextQueries next = nextQueries(pool, strategy.name, 4, 11);
      ASSERT_EQ(next.picked.size(), 4u);
      if (round == 1) {
        EXPECT_EQ(nextQueries(pool, strategy.name, 4, 11).picked, next.picked);
      }
      const AnswerSheet answers = simulateAnswers(next.batch, w, TeacherModel::rational(), 2, next.picked);
      for (const QueryAnswer& a : answers.answers) {
        EXPECT_TRUE(asked.insert(a.id).second) << a.id << " asked twice";
        pool.answered.push_back(a);
      }
      EXPECT_EQ(next.batch.queries.size(), 4u);
      EXPECT_EQ(next.answered, static_cast<std::size_t>(4 * round));
    }
  }
  EXPECT_THROW((void)queryStrategyNamed("best"), std::invalid_argument);
}

TEST(ActiveQueries, AnExhaustedPoolAsksNothingMore) {
  const QueryExport& exported = queriesTestPool();
  QuerySet small = exported.queries;
  small.queries.resize(5);
  QuestionPool pool{small, {}, std::nullopt, {}};
  pool.answered = simulateAnswers(small, *exported.design.trueReward, TeacherModel::rational(), 1).answers;
  for (const QueryStrategyEntry& strategy : queryStrategyRegistry())
    EXPECT_TRUE(nextQueries(pool, strategy.name, 3, 1).picked.empty()) << strategy.name;
}

TEST(ActiveQueries, ConeSamplesLieInTheConeAndTheBall) {
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  for (const std::uint64_t seed : hscot::testing::testSeeds(3)) {
    SCOPED_TRACE(hscot::testing::seedTrace(seed));
    Rng rng(seed);
    Matrix V(6, 4);
    for (Eigen::Index i = 0; i < V.rows(); ++i)
      for (Eigen::Index j = 0; j < V.cols(); ++j) V(i, j) = rng.normal();
    V.row(0) = Vector::Ones(4).transpose();  // keep some interior: rows near one direction
    for (Eigen::Index i = 1; i < V.rows(); ++i) V.row(i) = V.row(i) * 0.3 + V.row(0);
    Rng walk = Rng(seed).child("walk");
    const std::vector<Vector> points = coneSamples(V, 4, *solver, walk, 200);
    ASSERT_EQ(points.size(), 200u);
    for (const Vector& x : points) {
      EXPECT_LE(x.norm(), 1.0 + 1e-12);
      EXPECT_GE((V * x).minCoeff(), -1e-12);
    }
    // The empty row set: points of the whole ball, in every orthant eventually.
    Rng free = Rng(seed).child("free");
    const std::vector<Vector> ball = coneSamples(Matrix(0, 4), 4, *solver, free, 400);
    std::set<int> signs;
    for (const Vector& x : ball) signs.insert(x(0) > 0 ? 1 : 0);
    EXPECT_EQ(signs.size(), 2u);
  }
  // A contradictory cone has no sample.
  Matrix closed(3, 2);
  closed << 1, 0, 0, 1, -1, -1;
  Rng rng(1);
  EXPECT_TRUE(coneSamples(closed, 2, *solver, rng, 10).empty());
}

}  // namespace
}  // namespace hscot
