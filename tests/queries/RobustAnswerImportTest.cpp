// Learning from answers with the robust-EM learner: it keeps its own learner on a contradiction, and LEARNED.json says
// which answers it distrusts (each answer's posterior, the distrusted ids); the default learner's file has none of it.

#include "hscot/queries/AnswerImport.hpp"

#include "QueryTestCells.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hscot {
namespace {

TEST(RobustAnswerImport, LearnedJsonNamesTheDistrustedAnswers) {
  const QueryExport& pool = testing::queriesTestPool();
  QuerySet comparisons = pool.queries;
  comparisons.queries.clear();
  for (const Query& q : pool.queries.queries)
    if (q.modality == Modality::Comparison) comparisons.queries.push_back(q);
  AnswerLearningOptions robust;
  robust.volume = false;
  robust.learner = "robust-em";
  AnswerLearningOptions plain = robust;
  plain.learner = "max-margin";
  bool contradicted = false;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("respondent seed " + std::to_string(seed));
    const AnswerSheet sheet = simulateAnswers(comparisons, *pool.design.trueReward, TeacherModel::mistake(0.2), seed);
    const AnswerLearning learned = learnFromAnswers(comparisons, sheet.answers, &pool.design, robust);
    EXPECT_EQ(learned.learner, "robust-em");
    ASSERT_TRUE(learned.learned.robust.has_value());
    const nlohmann::ordered_json json = toJson(learned);
    ASSERT_TRUE(json.contains("distrusted_answers"));
    std::set<std::string> distrusted;
    for (const auto& id : json["distrusted_answers"]) distrusted.insert(id.get<std::string>());
    EXPECT_EQ(distrusted.size(), learned.learned.robust->distrusted.size());
    std::size_t flagged = 0, flaggedWrong = 0;
    for (const auto& a : json["answers"]) {
      if (a["rows"].empty()) continue;
      ASSERT_TRUE(a.contains("mistake_posterior")) << a["id"];
      const bool out = a["distrusted"].get<bool>();
      EXPECT_EQ(out, distrusted.count(a["id"].get<std::string>()) == 1);
      flagged += out ? 1 : 0;
      flaggedWrong += out && !a["consistent_with_truth"].get<bool>() ? 1 : 0;
    }
    EXPECT_EQ(flagged, distrusted.size());
    if (learned.contradictory) {
      contradicted = true;
      EXPECT_FALSE(distrusted.empty());
      EXPECT_GT(2 * flaggedWrong, flagged) << "most distrusted answers are wrong ones";
    }
    EXPECT_TRUE(json["learner"].contains("robust"));
    // The default learner's file is as before: no posterior, no distrusted answers.
    const nlohmann::ordered_json before = toJson(learnFromAnswers(comparisons, sheet.answers, &pool.design, plain));
    EXPECT_FALSE(before.contains("distrusted_answers"));
    EXPECT_FALSE(before["learner"].contains("robust"));
    EXPECT_FALSE(before["answers"][0].contains("mistake_posterior"));
  }
  EXPECT_TRUE(contradicted) << "no seed gave contradictory answers";
}

}  // namespace
}  // namespace hscot
