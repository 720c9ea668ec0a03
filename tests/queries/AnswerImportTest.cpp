// Learning from answers: the designed answers teach the cell's own ŵ; contradicting answers are named by a minimal
// conflicting set and the soft-margin learner takes over; no answers is no crash.

#include "hscot/queries/AnswerImport.hpp"

#include "QueryTestCells.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hscot {
namespace {

using hscot::testing::queriesTestCell;
using hscot::testing::queriesTestPool;

TEST(AnswerImport, TheDesignedAnswersTeachTheCellsOwnReward) {
  const CellResult& cell = queriesTestCell();
  const QueryExport exported = exportQueries(cell, "hscot", 0, {{"kind", "test"}});
  AnswerLearningOptions options;
  options.volume = false;
  const AnswerLearning learned =
      learnFromAnswers(exported.queries, exported.design.answers, &exported.design, options);
  const MethodRun& hscot = cell.methods.front().runs.front();
  // The answers' rows are recomputed from the trajectories shown (Φ summed again): equal to rounding.
  ASSERT_EQ(learned.learned.weights.size(), hscot.learned.weights.size());
  EXPECT_LE((learned.learned.weights - hscot.learned.weights).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(learned.learned.status, hscot.learned.status);
  ASSERT_TRUE(learned.heldOutRegret);
  EXPECT_NEAR(learned.heldOutRegret->meanRegret, hscot.heldOut.meanRegret, 1e-9);
  EXPECT_FALSE(learned.contradictory);
  for (const LearnedAnswer& a : learned.answers) {
    EXPECT_TRUE(a.agreesWithDesign && *a.agreesWithDesign) << a.answer.id;
    EXPECT_TRUE(a.consistentWithTruth && *a.consistentWithTruth) << a.answer.id;
  }
  const nlohmann::ordered_json json = toJson(learned);
  EXPECT_EQ(json["truth"]["agreement"], 1.0);
  EXPECT_EQ(json["answers"][0]["provenance"], "answered");
}

TEST(AnswerImport, ContradictionsNameAMinimalConflictingSetAndFallBackToTheSoftMargin) {
  const QueryExport& pool = queriesTestPool();
  // Comparisons only, answered with many mistakes: contradictory for some seed.
  QuerySet comparisons = pool.queries;
  comparisons.queries.clear();
  for (const Query& q : pool.queries.queries)
    if (q.modality == Modality::Comparison) comparisons.queries.push_back(q);
  AnswerLearningOptions options;
  options.volume = false;
  bool found = false;
  for (std::uint64_t seed = 1; seed <= 20 && !found; ++seed) {
    SCOPED_TRACE("respondent seed " + std::to_string(seed));
    const AnswerSheet sheet = simulateAnswers(comparisons, *pool.design.trueReward, TeacherModel::mistake(0.4), seed);
    const AnswerLearning learned = learnFromAnswers(comparisons, sheet.answers, nullptr, options);
    if (!learned.contradictory) continue;
    found = true;
    EXPECT_EQ(learned.learner, "soft-margin");
    EXPECT_EQ(learned.learned.status, LearnerStatus::SoftMargin);
    ASSERT_GE(learned.conflict.size(), 2u);
    EXPECT_LT(learned.conflict.size(), sheet.answers.size());
    // The conflicting answers alone contradict each other; without any one of them they do not.
    std::vector<QueryAnswer> conflict;
    for (const QueryAnswer& a : sheet.answers)
      if (std::find(learned.conflict.begin(), learned.conflict.end(), a.id) != learned.conflict.end())
        conflict.push_back(a);
    EXPECT_TRUE(learnFromAnswers(comparisons, conflict, nullptr, options).contradictory);
    for (std::size_t drop = 0; drop < conflict.size(); ++drop) {
      std::vector<QueryAnswer> rest = conflict;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(drop));
      EXPECT_FALSE(learnFromAnswers(comparisons, rest, nullptr, options).contradictory) << "without " << drop;
    }
  }
  EXPECT_TRUE(found) << "no seed gave contradictory answers";
}

TEST(AnswerImport, NoAnswersTeachNothingAndDemonstrationsWithoutTheTruthUseTheEstimate) {
  const QueryExport& pool = queriesTestPool();
  AnswerLearningOptions options;
  options.volume = false;
  const AnswerLearning empty = learnFromAnswers(pool.queries, {}, &pool.design, options);
  EXPECT_EQ(empty.learned.status, LearnerStatus::EmptyInput);
  ASSERT_TRUE(empty.heldOutRegret);
  EXPECT_GE(empty.heldOutRegret->meanRegret, 0.0);
  // Every demonstration answered rationally, the demonstrator's ψ unknown: the estimate's policy is iterated, and the
  // rows it ends with hold for the truth.
  QuerySet demos = pool.queries;
  demos.queries.clear();
  for (const Query& q : pool.queries.queries)
    if (q.modality == Modality::Demonstration) demos.queries.push_back(q);
  const AnswerSheet sheet = simulateAnswers(demos, *pool.design.trueReward, TeacherModel::rational(), 1);
  options.demonstratorKnowsTruth = false;
  const AnswerLearning learned = learnFromAnswers(demos, sheet.answers, nullptr, options);
  EXPECT_GE(learned.demonstrationRounds, 1);
  EXPECT_TRUE(learned.learned.consistent());
  const Vector& w = learned.learned.weights;
  const Vector& truth = *pool.design.trueReward;
  EXPECT_GT(w.dot(truth) / (w.norm() * truth.norm()), 0.9) << "ŵ = " << w.transpose();
}

}  // namespace
}  // namespace hscot
