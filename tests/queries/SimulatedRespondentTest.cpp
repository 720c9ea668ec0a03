// Simulated respondents: a rational one never contradicts w*, a seed gives the same answers, an answer does not depend
// on which other queries are asked, mistake:p errs at about rate p, and only respondent models are accepted.

#include "hscot/queries/SimulatedRespondent.hpp"

#include "QueryTestCells.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/queries/AnswerRows.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

using hscot::testing::queriesTestCell;
using hscot::testing::queriesTestPool;

TEST(SimulatedRespondent, RationalAnswersHoldForTheTruthAndSeedsReproduce) {
  const QueryExport& pool = queriesTestPool();
  const Vector& w = *pool.design.trueReward;
  const AnswerSheet sheet = simulateAnswers(pool.queries, w, TeacherModel::rational(), 7);
  ASSERT_EQ(sheet.answers.size(), pool.queries.queries.size());
  EXPECT_EQ(sheet.exportId, pool.queries.exportId);
  const std::vector<SolvedEnvironment> solved = solveFamily(queriesTestCell().family, 1);
  std::size_t informative = 0;
  for (std::size_t i = 0; i < sheet.answers.size(); ++i) {
    const Query& q = pool.queries.queries[i];
    const int family = pool.queries.environmentOf(q).familyIndex;
    const std::vector<Vector> rows =
        answerRows(sheet.answers[i], q, pool.queries, &solved[static_cast<std::size_t>(family)]);
    EXPECT_TRUE(rowsConsistentWith(rows, w)) << q.id;
    informative += rows.empty() ? 0 : 1;
  }
  EXPECT_GT(informative, sheet.answers.size() / 2);
  EXPECT_EQ(simulateAnswers(pool.queries, w, TeacherModel::rational(), 7).answers, sheet.answers);
  // The answer to query i comes from its own stream: asking a subset gives the same answers.
  QuerySet subset = pool.queries;
  subset.queries = {pool.queries.queries[3], pool.queries.queries[10]};
  const AnswerSheet part = simulateAnswers(subset, w, TeacherModel::mistake(0.5), 3, {3, 10});
  const AnswerSheet whole = simulateAnswers(pool.queries, w, TeacherModel::mistake(0.5), 3);
  EXPECT_EQ(part.answers[0], whole.answers[3]);
  EXPECT_EQ(part.answers[1], whole.answers[10]);
}

TEST(SimulatedRespondent, MistakesComeAtTheirRateAndOtherModelsAreRefused) {
  const QueryExport& pool = queriesTestPool();
  const Vector& w = *pool.design.trueReward;
  QuerySet comparisons = pool.queries;
  comparisons.queries.clear();
  for (const Query& q : pool.queries.queries)
    if (q.modality == Modality::Comparison) comparisons.queries.push_back(q);
  const AnswerSheet rational = simulateAnswers(comparisons, w, TeacherModel::rational(), 1);
  EXPECT_EQ(simulateAnswers(comparisons, w, TeacherModel::mistake(0.0), 1).answers, rational.answers);
  std::size_t changed = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const AnswerSheet noisy = simulateAnswers(comparisons, w, TeacherModel::mistake(0.25), seed);
    for (std::size_t i = 0; i < noisy.answers.size(); ++i, ++total)
      changed += noisy.answers[i].choice != rational.answers[i].choice ? 1 : 0;
  }
  const double rate = static_cast<double>(changed) / static_cast<double>(total);
  const double sigma = std::sqrt(0.25 * 0.75 / static_cast<double>(total));
  EXPECT_NEAR(rate, 0.25, 4 * sigma) << changed << " of " << total;
  EXPECT_THROW((void)simulateAnswers(comparisons, w, TeacherModel::skip(0.1), 1), std::invalid_argument);
  EXPECT_THROW((void)simulateAnswers(comparisons, Vector::Zero(2), TeacherModel::rational(), 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace hscot
