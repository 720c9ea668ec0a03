// queries.json, answers.json and design.json: written, read back equal, and every bad file a one-line error.

#include "hscot/queries/QueryJson.hpp"

#include "QueryTestCells.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace hscot {
namespace {

using hscot::testing::errorOf;
using hscot::testing::parsed;
using hscot::testing::queriesTestCell;
using hscot::testing::queriesTestPool;

TEST(QueryJson, AnExportReadsBackAsTheSameQueriesAnswersAndDesign) {
  const QueryExport& exported = hscot::testing::queriesTestPool();  // every candidate of the test cell
  const QuerySet& set = exported.queries;
  ASSERT_FALSE(set.queries.empty());
  std::set<Modality> modalities;
  for (const Query& q : set.queries) modalities.insert(q.modality);
  EXPECT_EQ(modalities.size(), kModalityCount) << "the test cell's candidates hold every modality";
  EXPECT_EQ(set.exportId, queriesExportId(set));
  EXPECT_EQ(set.exportId.size(), 16u);

  const QuerySet back = querySetFromJson(parsed(queriesJson(set)), "queries.json");
  EXPECT_EQ(back.exportId, set.exportId);
  ASSERT_EQ(back.queries.size(), set.queries.size());
  for (std::size_t i = 0; i < set.queries.size(); ++i) EXPECT_EQ(back.queries[i], set.queries[i]) << set.queries[i].id;
  EXPECT_TRUE(nlohmann::json(queriesJson(back)) == nlohmann::json(queriesJson(set)));

  const QueryDesign design = designFromJson(parsed(designJson(exported.design)), "design.json", back);
  EXPECT_EQ(design.answers, exported.design.answers);
  EXPECT_EQ(*design.trueReward, queriesTestCell().family.trueReward);
  EXPECT_EQ(design.heldOut.size(), queriesTestCell().split.heldOut.size());
  EXPECT_EQ(design.teachingSetAtoms, 0u) << "a candidate pool is no teaching set";
  const QueryExport taught = exportQueries(queriesTestCell(), "hscot", 0, {{"kind", "test"}});
  EXPECT_EQ(taught.design.teachingSetAtoms, queriesTestCell().methods.front().runs.front().teaching.size());

  const AnswerSheet sheet{set.exportId, "tester", exported.design.answers};
  const AnswerSheet read = answerSheetFromJson(parsed(answerSheetJson(sheet)), "answers.json", back);
  EXPECT_EQ(read.answers, sheet.answers);
  EXPECT_EQ(read.respondent, "tester");
}

TEST(QueryJson, BadAnswersFilesNameTheProblemAndTheQuery) {
  const QueryExport& exported = hscot::testing::queriesTestPool();
  const QuerySet& set = exported.queries;
  const nlohmann::ordered_json good = answerSheetJson({set.exportId, "", exported.design.answers});
  const auto read = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = parsed(good);
    edit(doc);
    return errorOf([&] { (void)answerSheetFromJson(doc, "answers.json", set); });
  };
  const auto find = [&](Modality m) {
    for (std::size_t i = 0; i < set.queries.size(); ++i)
      if (set.queries[i].modality == m) return i;
    return std::size_t{0};
  };
  EXPECT_NE(read([](nlohmann::json& d) { d["version"] = 2; }).find("unsupported hscot-answers version 2"),
            std::string::npos);
  EXPECT_NE(read([](nlohmann::json& d) { d["format"] = "hscot-queries"; }).find("not an hscot-answers file"),
            std::string::npos);
  EXPECT_NE(read([](nlohmann::json& d) { d["export_id"] = "0000000000000000"; }).find("are for export"),
            std::string::npos);
  EXPECT_NE(read([](nlohmann::json& d) { d["answers"].push_back(d["answers"][0]); }).find("answered twice"),
            std::string::npos);
  EXPECT_NE(read([](nlohmann::json& d) { d["extra"] = 1; }).find("unknown key \"extra\""), std::string::npos);
  const std::size_t demo = find(Modality::Demonstration), stop = find(Modality::EStop);
  const std::size_t correction = find(Modality::Correction), comparison = find(Modality::Comparison);
  EXPECT_NE(read([&](nlohmann::json& d) { d["answers"][demo]["action"] = 4; }).find("out of range"),
            std::string::npos);
  const std::string stopError = read([&](nlohmann::json& d) { d["answers"][stop]["stop"] = 500; });
  EXPECT_NE(stopError.find("stop step 500 is out of range"), std::string::npos) << stopError;
  EXPECT_NE(stopError.find(set.queries[stop].id), std::string::npos) << "the error names the query: " << stopError;
  EXPECT_NE(read([&](nlohmann::json& d) { d["answers"][comparison]["choice"] = "C"; }).find("expected \"A\""),
            std::string::npos);
  // A corrected path that jumps two cells breaks the grid's dynamics.
  const std::string jump = read([&](nlohmann::json& d) {
    auto& states = d["answers"][correction]["path"]["states"];
    states[1] = states[0].get<int>() + 2 < 30 ? states[0].get<int>() + 2 : states[0].get<int>() - 2;
  });
  EXPECT_NE(jump.find("breaks the dynamics"), std::string::npos) << jump;
  const std::string start = read([&](nlohmann::json& d) {
    d["answers"][correction]["path"] = {{"states", {0, 1}}, {"actions", {3}}};
  });
  EXPECT_TRUE(start.find("starts at state") != std::string::npos ||
              start.find("breaks the dynamics") != std::string::npos)
      << start;
  EXPECT_NE(read([&](nlohmann::json& d) { d["answers"][stop] = {{"id", set.queries[stop].id}, {"keep", true}}; })
                .find("takes \"stop\""),
            std::string::npos);
  // An edited queries file no longer matches its export id.
  nlohmann::json edited = parsed(queriesJson(set));
  edited["queries"][0]["prompt"] = "Something else?";
  EXPECT_NE(errorOf([&] { (void)querySetFromJson(edited, "queries.json"); }).find("does not match the contents"),
            std::string::npos);
}

}  // namespace
}  // namespace hscot
