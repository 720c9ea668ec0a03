// Answers become rows exactly as the teacher's atoms do: the designed answer of every candidate atom (every
// modality, rational and "can't tell" answers) gives back the atom's rows.

#include "hscot/queries/AnswerRows.hpp"

#include "QueryTestCells.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

void expectDesignedAnswersGiveTheAtomsRows(const CellResult& cell) {
  const QueryExport pool = exportQueries(cell, "candidates", 0, {{"kind", "test"}});
  const std::vector<SolvedEnvironment> solved = solveFamily(cell.family, 1);
  std::size_t q = 0, equalAnswers = 0;
  for (const EnvironmentCandidates& env : cell.candidates.environments) {
    for (const Atom& atom : env.atoms) {
      ASSERT_LT(q, pool.queries.queries.size());
      const Query& query = pool.queries.queries[q];
      ASSERT_EQ(query.modality, atom.modality());
      ASSERT_EQ(query.environment, env.environment);
      const QueryAnswer& designed = pool.design.answers[q];
      equalAnswers += designed.kind == QueryAnswer::Kind::Choice && designed.choice == ComparisonChoice::Equal;
      const std::vector<Vector> rows =
          answerRows(designed, query, pool.queries, &solved[static_cast<std::size_t>(env.familyIndex)]);
      ASSERT_EQ(rows.size(), atom.rows.size()) << query.id << " " << toString(query.modality);
      for (std::size_t r = 0; r < rows.size(); ++r)
        EXPECT_LE((rows[r] - atom.rows[r]).cwiseAbs().maxCoeff(), 1e-12) << query.id << " row " << r;
      ++q;
    }
  }
  EXPECT_EQ(q, pool.queries.queries.size());
  if (cell.config.base.feedback.teacher[Modality::Comparison].kind == TeacherModelKind::Equal) {
    EXPECT_GT(equalAnswers, 0u) << "the equal teacher said \"can't tell\" somewhere";
  }
}

TEST(AnswerRows, TheDesignedAnswerOfEveryCandidateGivesBackItsAtomsRows) {
  expectDesignedAnswersGiveTheAtomsRows(hscot::testing::queriesTestCell());
}

TEST(AnswerRows, CantTellGivesTheEqualTeachersPairOfRows) {
  expectDesignedAnswersGiveTheAtomsRows(
      runCell(hscot::testing::queriesTestConfig("[feedback.teacher]\ncomparison = \"equal:2.0\"\n")));
}

TEST(AnswerRows, NeverAndKeepSayNothingAndDemonstrationsNeedTheirPolicy) {
  const QueryExport& pool = hscot::testing::queriesTestPool();
  for (const Query& q : pool.queries.queries) {
    QueryAnswer a;
    a.id = q.id;
    if (q.modality == Modality::EStop) {
      a.kind = QueryAnswer::Kind::Never;
      EXPECT_TRUE(answerRows(a, q, pool.queries, nullptr).empty());
    } else if (q.modality == Modality::Correction) {
      a.kind = QueryAnswer::Kind::Keep;
      EXPECT_TRUE(answerRows(a, q, pool.queries, nullptr).empty());
    } else if (q.modality == Modality::Demonstration) {
      a.kind = QueryAnswer::Kind::Action;
      EXPECT_THROW((void)answerRows(a, q, pool.queries, nullptr), std::invalid_argument);
      // One-step rows: E[φ(s')|s,a] − E[φ(s')|s,b], never zero.
      for (const Vector& v : oneStepDemonstrationRows(pool.queries.environmentOf(q).mdp, q.state, 0))
        EXPECT_GT(v.norm(), 0.0);
    }
  }
}

}  // namespace
}  // namespace hscot
