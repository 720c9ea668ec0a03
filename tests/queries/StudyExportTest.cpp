// A study's export (queries/QueryExport.hpp with a cell config's [study]): the texts and the shuffle flag reach
// queries.json, attention checks are comparisons every reward of the teaching set's cone answers as designed, a skip
// gives no row, and a recorded question order is checked against the export.

#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/QueryJson.hpp"

#include "QueryTestCells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace hscot {
namespace study_export_test {

using hscot::testing::errorOf;
using hscot::testing::parsed;
using hscot::testing::queriesTestPool;

const std::string kStudyCell = R"([environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
seed = 3
[feedback]
modalities = ["comparison", "estop"]
trajs_per_state = 6
max_horizon = 30
segment_length = 10
total_budget = 40
[teaching]
methods = ["hscot"]
[run]
threads = 2
[study]
title = "A study"
instructions = "Read this.\n\n<b>Not markup.</b>"
consent = "I agree."
attention_checks = 3
)";

TEST(StudyExport, AttentionChecksAreComparisonsTheTeachingSetsConeAnswersAsDesigned) {
  const CellResult cell = runCell(parseCellConfig(kStudyCell, "study.toml"));
  const QueryExport exported = exportQueries(cell, "hscot", 0, {{"kind", "test"}});
  const QuerySet& set = exported.queries;
  ASSERT_TRUE(set.study.has_value());
  EXPECT_EQ(set.title, "A study");
  EXPECT_EQ(set.study->instructions, "Read this.\n\n<b>Not markup.</b>");
  EXPECT_TRUE(set.study->shuffle);
  const std::size_t taught = cell.methods.front().runs.front().teaching.size();
  ASSERT_EQ(exported.design.attentionChecks.size(), 3u);
  EXPECT_EQ(set.queries.size(), taught + 3) << "each check is one more question";

  // The cone of the teaching set's designed rows implies every check's designed row.
  Matrix taughtRows(0, static_cast<Eigen::Index>(set.featureNames.size()));
  std::vector<Vector> rows;
  for (std::size_t i = 0; i < set.queries.size(); ++i) {
    const std::string& id = set.queries[i].id;
    if (std::count(exported.design.attentionChecks.begin(), exported.design.attentionChecks.end(), id)) continue;
    for (const Vector& v : answerRows(exported.design.answers[i], set.queries[i], set, nullptr)) rows.push_back(v);
  }
  taughtRows.resize(static_cast<Eigen::Index>(rows.size()), taughtRows.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) taughtRows.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
  const auto solver = makeDefaultLpSolver();
  for (const std::string& id : exported.design.attentionChecks) {
    const Query* q = set.find(id);
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->modality, Modality::Comparison) << id;
    const auto at = static_cast<std::size_t>(q - set.queries.data());
    const QueryAnswer& designed = exported.design.answers[at];
    EXPECT_NE(designed.choice, ComparisonChoice::Equal) << id << ": a check has a strict answer";
    const std::vector<Vector> checkRows = answerRows(designed, *q, set, nullptr);
    ASSERT_EQ(checkRows.size(), 1u) << id;
    EXPECT_GT(checkRows.front().dot(cell.family.trueReward), 0.0) << id;
    EXPECT_TRUE(coneImplies(taughtRows, checkRows.front(), *solver).implied()) << id;
  }

  // design.json keeps the checks; an unknown id there is refused.
  const QuerySet back = querySetFromJson(parsed(queriesJson(set)), "queries.json");
  EXPECT_EQ(back.study, set.study);
  const QueryDesign design = designFromJson(parsed(designJson(exported.design)), "design.json", back);
  EXPECT_EQ(design.attentionChecks, exported.design.attentionChecks);
  nlohmann::json bad = parsed(designJson(exported.design));
  bad["attention_checks"][0] = "nope";
  EXPECT_NE(errorOf([&] { (void)designFromJson(bad, "design.json", back); }).find("attention_checks[0]"),
            std::string::npos);

  // More checks than the cell has comparisons outside the teaching set (an E-stop cell has none): a one-line error.
  std::string stops = kStudyCell;
  stops.replace(stops.find("[\"comparison\", \"estop\"]"), 23, "[\"estop\"]");
  const CellResult small = runCell(parseCellConfig(stops, "study.toml"));
  EXPECT_NE(errorOf([&] { (void)exportQueries(small, "hscot", 0, {{"kind", "test"}}); })
                .find("study.attention_checks: 3 asked, but the cell has 0"),
            std::string::npos);
}

TEST(StudyExport, StudyTablesAreCheckedWhenRead) {
  const auto error = [](const std::string& study) {
    return errorOf([&] { (void)parseCellConfig("[study]\n" + study, "study.toml"); });
  };
  EXPECT_NE(error("colour = 1\n").find("colour"), std::string::npos);
  EXPECT_NE(error("attention_checks = 21\n").find("attention_checks"), std::string::npos);
  EXPECT_NE(error("shuffle = \"yes\"\n").find("shuffle"), std::string::npos);
  EXPECT_NE(error("consent = \"" + std::string(kMaxStudyTextLength + 1, 'x') + "\"\n").find("characters long"),
            std::string::npos);
  EXPECT_FALSE(parseCellConfig("[cell]\nname = \"x\"\n", "plain.toml").study.has_value())
      << "no [study]: none (and the config hashes as before)";
}

TEST(StudyExport, SkipsGiveNoRowsAndAShownOrderMustBeTheExportsQueries) {
  const QueryExport& pool = queriesTestPool();
  const QuerySet& set = pool.queries;
  std::vector<QueryAnswer> answers;
  for (const Query& q : set.queries) {
    QueryAnswer skip;
    skip.id = q.id;
    skip.kind = QueryAnswer::Kind::Skip;
    answers.push_back(skip);
  }
  AnswerSheet sheet{set.exportId, "skipper", answers};
  for (const Query& q : set.queries) sheet.shownOrder.push_back(q.id);
  std::reverse(sheet.shownOrder.begin(), sheet.shownOrder.end());
  sheet.orderSeed = 12345;
  const AnswerSheet read = answerSheetFromJson(parsed(answerSheetJson(sheet)), "answers.json", set);
  EXPECT_EQ(read.answers, sheet.answers);
  EXPECT_EQ(read.shownOrder, sheet.shownOrder);
  EXPECT_EQ(read.orderSeed, sheet.orderSeed);
  for (std::size_t i = 0; i < set.queries.size(); ++i)
    EXPECT_TRUE(answerRows(read.answers[i], set.queries[i], set, nullptr).empty()) << set.queries[i].id;

  const auto readEdited = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = parsed(answerSheetJson(sheet));
    edit(doc);
    return errorOf([&] { (void)answerSheetFromJson(doc, "answers.json", set); });
  };
  EXPECT_NE(readEdited([](nlohmann::json& d) { d["shown_order"].erase(0); }).find("shown_order"), std::string::npos);
  EXPECT_NE(readEdited([](nlohmann::json& d) { d["shown_order"][1] = d["shown_order"][0]; }).find("shown_order[1]"),
            std::string::npos);
  EXPECT_NE(readEdited([](nlohmann::json& d) { d["order_seed"] = -1; }).find("order_seed"), std::string::npos);
  EXPECT_NE(readEdited([](nlohmann::json& d) { d["answers"][0]["skip"] = false; }).find("skip: expected true"),
            std::string::npos);
  EXPECT_NE(readEdited([](nlohmann::json& d) { d["answers"][0]["choice"] = "A"; }).find("exactly one of"),
            std::string::npos);
}

}  // namespace study_export_test
}  // namespace hscot
