// Several respondents: Krippendorff's α against the manual's worked example and its edge cases, majority answers
// with ties, duplicate respondents refused, and the pooled import of simulated respondents.

#include "hscot/queries/RespondentAgreement.hpp"

#include "QueryTestCells.hpp"
#include "TestSeed.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace hscot {
namespace {

using Units = std::vector<std::vector<std::string>>;

// Krippendorff (2011), "Computing Krippendorff's Alpha-Reliability", the nominal example: 4 observers, 12 units,
// values 1..5, "." missing.
//   unit      1 2 3 4 5 6 7 8 9 10 11 12
//   A         1 2 3 3 2 1 4 1 2 .  .  .
//   B         1 2 3 3 2 2 4 1 2 5  .  3
//   C         . 3 3 3 2 3 4 2 2 5  1  .
//   D         1 2 3 3 2 4 4 1 2 5  1  .
// By hand: unit 12 has one value (not pairable); n = 40 pairable values, n_1 = 9, n_2 = 13, n_3 = 10, n_4 = 5,
// n_5 = 3. Disagreeing pairs Σ_{c≠k} o_ck: unit 2 (2,2,3,2): 2·1·3/3 = 2; unit 6 (1,2,3,4): 4·3/3 = 4; unit 8
// (1,1,2,1): 2; units 1, 3–5, 7, 9–11: 0; total 8. Σ_{c≠k} n_c n_k = 40² − (81 + 169 + 100 + 25 + 9) = 1216.
// α = 1 − (n − 1)·8/1216 = 1 − 312/1216 = 113/152 = 0.743421…, the manual's 0.743.
TEST(KrippendorffAlpha, TheManualsNominalExample) {
  const Units units{{"1", "1", "1"},      {"2", "2", "3", "2"}, {"3", "3", "3", "3"}, {"3", "3", "3", "3"},
                    {"2", "2", "2", "2"}, {"1", "2", "3", "4"}, {"4", "4", "4", "4"}, {"1", "1", "2", "1"},
                    {"2", "2", "2", "2"}, {"5", "5", "5"},      {"1", "1"},           {"3"}};
  const NominalAlpha a = krippendorffAlphaNominal(units);
  ASSERT_TRUE(a.alpha.has_value()) << a.undefined;
  EXPECT_NEAR(*a.alpha, 113.0 / 152.0, 1e-12);
  EXPECT_EQ(a.units, 11U);
  EXPECT_EQ(a.pairableValues, 40U);
  EXPECT_NEAR(a.observedDisagreement, 8.0 / 40.0, 1e-12);
  EXPECT_NEAR(a.expectedDisagreement, 1216.0 / (40.0 * 39.0), 1e-12);
}

TEST(KrippendorffAlpha, PerfectAgreementIsOne) {
  const NominalAlpha a = krippendorffAlphaNominal({{"A", "A", "A"}, {"B", "B"}, {"A", "A"}, {"C"}});
  ASSERT_TRUE(a.alpha.has_value()) << a.undefined;
  EXPECT_DOUBLE_EQ(*a.alpha, 1.0);
  EXPECT_EQ(a.units, 3U);
  EXPECT_EQ(a.pairableValues, 7U);
}

TEST(KrippendorffAlpha, UndefinedWithoutPairsOrVariation) {
  const NominalAlpha none = krippendorffAlphaNominal({{"A"}, {"B"}, {}});
  EXPECT_FALSE(none.alpha.has_value());
  EXPECT_EQ(none.units, 0U);
  EXPECT_NE(none.undefined.find("no question"), std::string::npos) << none.undefined;
  const NominalAlpha one = krippendorffAlphaNominal({{"A", "B"}, {"B"}});
  EXPECT_FALSE(one.alpha.has_value());
  EXPECT_EQ(one.units, 1U);
  EXPECT_NE(one.undefined.find("only one question"), std::string::npos) << one.undefined;
  const NominalAlpha same = krippendorffAlphaNominal({{"A", "A"}, {"A", "A", "A"}});
  EXPECT_FALSE(same.alpha.has_value());
  EXPECT_NE(same.undefined.find("no variation"), std::string::npos) << same.undefined;
}

QueryAnswer choice(const std::string& id, ComparisonChoice c) {
  QueryAnswer a;
  a.id = id;
  a.kind = QueryAnswer::Kind::Choice;
  a.choice = c;
  return a;
}

TEST(MajorityAnswers, MostCommonAnswerAndTiesToTheFirstRespondent) {
  using C = ComparisonChoice;
  QueryAnswer timed = choice("q1", C::B);
  timed.seconds = 3.5;
  // q1: A, B, B → B (no tie); q2: B, A → tie, the first respondent's B; q3: only the third respondent (A);
  // q4: A, B, equal, B from four... (three respondents here): B, A, equal → three-way tie, the first's B.
  const std::vector<std::vector<QueryAnswer>> sheets{
      {choice("q1", C::A), choice("q2", C::B), choice("q4", C::B)},
      {timed, choice("q2", C::A), choice("q4", C::A)},
      {choice("q1", C::B), choice("q3", C::A), choice("q4", C::Equal)}};
  const MajorityAnswers m = majorityAnswers(sheets, {"q1", "q2", "q3", "q4", "q5"});
  ASSERT_EQ(m.answers.size(), 4U);
  EXPECT_EQ(m.answers[0].id, "q1");
  EXPECT_EQ(m.answers[0].choice, C::B);
  EXPECT_FALSE(m.answers[0].seconds.has_value());
  EXPECT_EQ(m.votes[0], 2U);
  EXPECT_EQ(m.given[0], 3U);
  EXPECT_EQ(m.answers[1].choice, C::B);
  EXPECT_EQ(m.answers[2].id, "q3");
  EXPECT_EQ(m.answers[2].choice, C::A);
  EXPECT_EQ(m.answers[3].choice, C::B);
  ASSERT_EQ(m.ties.size(), 2U);
  EXPECT_EQ(m.ties[0].id, "q2");
  EXPECT_EQ(m.ties[0].chosenRespondent, 0U);
  EXPECT_EQ(m.ties[0].tied, (std::vector<std::string>{answerCategory(choice("q2", C::B)),
                                                      answerCategory(choice("q2", C::A))}));
  EXPECT_EQ(m.ties[1].id, "q4");
  EXPECT_EQ(m.ties[1].tied.size(), 3U);
  // A tie whose first respondent did not answer: the second respondent's answer.
  const MajorityAnswers later = majorityAnswers({{}, {choice("q1", C::A)}, {choice("q1", C::B)}}, {"q1"});
  ASSERT_EQ(later.ties.size(), 1U);
  EXPECT_EQ(later.ties[0].chosenRespondent, 1U);
  EXPECT_EQ(later.answers[0].choice, C::A);
}

TEST(AnswerCategory, IgnoresTheIdAndTheTime) {
  QueryAnswer a = choice("q1", ComparisonChoice::A);
  QueryAnswer b = choice("q9", ComparisonChoice::A);
  b.seconds = 2.0;
  EXPECT_EQ(answerCategory(a), answerCategory(b));
  EXPECT_NE(answerCategory(a), answerCategory(choice("q1", ComparisonChoice::B)));
}

TEST(Respondents, TheSameRespondentTwiceIsAnError) {
  const QueryExport& pool = hscot::testing::queriesTestPool();
  const AnswerSheet sheet = simulateAnswers(pool.queries, *pool.design.trueReward, TeacherModel::rational(), 1);
  AnswerLearningOptions options;
  options.volume = false;
  try {
    (void)learnFromRespondents(pool.queries, {sheet, sheet}, &pool.design, options);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
  }
}

TEST(Respondents, EveryPoolingLearnsAndReportsEachRespondent) {
  const QueryExport& pool = hscot::testing::queriesTestPool();
  // Comparisons only: every respondent's noise is estimated.
  QuerySet comparisons = pool.queries;
  comparisons.queries.clear();
  for (const Query& q : pool.queries.queries)
    if (q.modality == Modality::Comparison && comparisons.queries.size() < 40) comparisons.queries.push_back(q);
  QueryDesign design = pool.design;
  design.answers = simulateAnswers(comparisons, *design.trueReward, TeacherModel::rational(), 1).answers;
  for (const std::uint64_t seed : hscot::testing::testSeeds(2)) {
    SCOPED_TRACE(hscot::testing::seedTrace(seed));
    const std::vector<AnswerSheet> sheets{
        simulateAnswers(comparisons, *design.trueReward, TeacherModel::rational(), seed),
        simulateAnswers(comparisons, *design.trueReward, TeacherModel::boltzmann(2.0), seed),
        simulateAnswers(comparisons, *design.trueReward, TeacherModel::mistake(0.2), seed)};
    for (const AnswerPooling pooling : {AnswerPooling::All, AnswerPooling::Majority, AnswerPooling::NoiseWeighted}) {
      SCOPED_TRACE(std::string(toString(pooling)));
      AnswerLearningOptions options;
      options.volume = false;
      options.pool = pooling;
      options.learnerOptions.bayesSamples = 200;
      options.learnerOptions.bayesBurnIn = 200;
      const RespondentsLearning learned = learnFromRespondents(comparisons, sheets, &design, options);
      ASSERT_EQ(learned.respondents.size(), 3U);
      EXPECT_EQ(designAgreement(learned.respondents[0].learning).agreeing,
                designAgreement(learned.respondents[0].learning).answers);
      EXPECT_EQ(learned.respondents[0].answers, comparisons.queries.size());
      ASSERT_TRUE(learned.agreement.alpha.has_value()) << learned.agreement.undefined;
      EXPECT_LT(*learned.agreement.alpha, 1.0);
      EXPECT_EQ(learned.agreement.units, comparisons.queries.size());
      ASSERT_TRUE(learned.pooled.heldOutRegret.has_value());
      EXPECT_EQ(learned.pooled.answers.size(),
                pooling == AnswerPooling::Majority ? comparisons.queries.size() : 3 * comparisons.queries.size());
      if (pooling == AnswerPooling::NoiseWeighted) {
        EXPECT_EQ(learned.pooled.learner, "bayesian");
        // The rational respondent's β (a lower bound) is above the mistaken one's.
        EXPECT_GT(learned.respondents[0].betaScale, learned.respondents[2].betaScale);
      }
      const nlohmann::ordered_json json = toJson(learned);
      EXPECT_EQ(json["respondents"].size(), 3U);
      EXPECT_EQ(json["pool"], std::string(toString(pooling)));
      EXPECT_TRUE(json["agreement"]["alpha"].is_number());
    }
  }
}

// The library entry a study's database uses: sheets, not files. Unnamed respondents are named by position; a pool
// takes a batch's answers after the next batch was asked, and a second respondent for the same questions.
TEST(Respondents, ImportAnswerSheetsIntoAFolderAndAPool) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("hscot-respondents-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const CellResult& cell = hscot::testing::queriesTestCell();
  const QueryExport exported = exportQueries(cell, "hscot", 0, {{"kind", "test"}});
  (void)writeQueryFolder(exported, root / "q", {false});
  const Vector& w = *exported.design.trueReward;
  AnswerSheet first = simulateAnswers(exported.queries, w, TeacherModel::rational(), 1);
  AnswerSheet second = simulateAnswers(exported.queries, w, TeacherModel::mistake(0.3), 2);
  first.respondent.clear();
  second.respondent.clear();
  AnswerLearningOptions options;
  options.volume = false;
  const RespondentsLearning learned = importAnswerSheets(root / "q", {first, second}, root / "l.json", options);
  ASSERT_EQ(learned.respondents.size(), 2U);
  EXPECT_EQ(learned.respondents[0].name, "respondent 1");
  EXPECT_EQ(learned.respondents[1].name, "respondent 2");
  EXPECT_TRUE(fs::is_regular_file(root / "l.json"));
  // A sheet for another export is refused, naming the sheet; nothing is written.
  AnswerSheet foreign = first;
  foreign.exportId = "0123456789abcdef";
  try {
    (void)importAnswerSheets(root / "q", {foreign}, root / "bad.json", options);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("answer sheet 1 (respondent 1)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "bad.json"));

  // A question pool: batch 1 asked, then batch 2; batch 1's answers still count.
  const QueryExport& pool = hscot::testing::queriesTestPool();
  (void)writeQueryFolder(pool, root / "pool", {false});
  const NextQueries one = askNextQueries(root / "pool", "random", 3, 1, false);
  const NextQueries two = askNextQueries(root / "pool", "random", 3, 2, false);
  const AnswerSheet late = simulateAnswers(one.batch, w, TeacherModel::rational(), 1);
  const RespondentsLearning after = importAnswerSheets(root / "pool", {late}, root / "p.json", options);
  EXPECT_EQ(after.pooled.answers.size(), 3U);
  EXPECT_THROW((void)importAnswerSheets(root / "pool", {late}, root / "bad.json", options), std::invalid_argument);
  AnswerSheet other = simulateAnswers(one.batch, w, TeacherModel::mistake(0.5), 3);
  other.respondent = "another";
  const RespondentsLearning both = importAnswerSheets(root / "pool", {other}, root / "p.json", options);
  ASSERT_EQ(both.respondents.size(), 2U);
  EXPECT_EQ(both.agreement.units, 3U);
  EXPECT_EQ(readQuestionPool(root / "pool").sheets.size(), 2U);
  (void)two;
  fs::remove_all(root);
}

}  // namespace
}  // namespace hscot
