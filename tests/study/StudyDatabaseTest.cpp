// The study's answers store and its requests: insert, an idempotent resubmission, the latest answer wins, another
// export's or a damaged database refused (and left as it was), the sheets read back for an import.

#include "hscot/study/StudyDatabase.hpp"

#include "../queries/QueryTestCells.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/study/StudyAnswers.hpp"
#include "hscot/study/StudyRequests.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace hscot {
namespace study_database_test {

/// An empty temporary folder of this test process.
std::filesystem::path studyFolder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("hscot-study-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

StudySubmission answerOf(const std::string& submission, const std::string& respondent, const std::string& query,
                         const std::string& choice) {
  return {submission, respondent, query, R"({"id":")" + query + R"(","choice":")" + choice + R"("})", 1.5};
}

std::string expectInvalid(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return {};
}

TEST(StudyDatabase, StoresOnceAndTheLatestAnswerWins) {
  const std::filesystem::path file = studyFolder("latest") / "answers.sqlite";
  StudyDatabase db(file, "0123456789abcdef", StudyDatabase::Mode::OpenOrCreate);
  const StoreResult first = db.store(answerOf("s1", "r1", "q01", "A"));
  EXPECT_EQ(first.outcome, StoreOutcome::Stored);
  EXPECT_TRUE(first.firstAnswerToQuery);
  EXPECT_EQ(first.answered, 1U);
  // The same submission again (a retry): acknowledged, not stored twice.
  const StoreResult again = db.store(answerOf("s1", "r1", "q01", "A"));
  EXPECT_EQ(again.outcome, StoreOutcome::Repeated);
  EXPECT_EQ(db.rowCount(), 1U);
  // A changed answer is a new submission; the last one stored is current.
  const StoreResult changed = db.store(answerOf("s2", "r1", "q01", "B"));
  EXPECT_EQ(changed.outcome, StoreOutcome::Stored);
  EXPECT_FALSE(changed.firstAnswerToQuery);
  EXPECT_EQ(changed.answered, 1U);
  db.store(answerOf("s3", "r2", "q01", "equal"));
  db.store(answerOf("s4", "r1", "q02", "A"));
  EXPECT_EQ(db.rowCount(), 4U);
  // A submission id reused for another answer is refused.
  EXPECT_NE(expectInvalid([&] { db.store(answerOf("s1", "r1", "q01", "B")); }).find("submission s1"),
            std::string::npos);
  EXPECT_EQ(db.rowCount(), 4U);

  const std::vector<StudyAnswerRow> current = db.currentAnswers();
  ASSERT_EQ(current.size(), 3U);
  EXPECT_EQ(current[0].respondent, "r1");
  EXPECT_EQ(current[0].queryId, "q01");
  EXPECT_EQ(current[0].submission, "s2");
  EXPECT_EQ(current[0].answer, R"({"id":"q01","choice":"B"})");
  ASSERT_TRUE(current[0].seconds);
  EXPECT_EQ(*current[0].seconds, 1.5);
  EXPECT_EQ(current[0].receivedAt.size(), std::string("2026-12-24T14:05:09.123Z").size());
  EXPECT_EQ(current[1].queryId, "q02");
  EXPECT_EQ(current[2].respondent, "r2");

  const std::vector<RespondentProgress> progress = db.progress();
  ASSERT_EQ(progress.size(), 2U);
  EXPECT_EQ(progress[0].respondent, "r1");
  EXPECT_EQ(progress[0].answered, 2U);
  EXPECT_EQ(progress[0].submissions, 3U);
  EXPECT_EQ(progress[1].answered, 1U);
}

TEST(StudyDatabase, ReopensItsAnswersAndRefusesAnotherExport) {
  const std::filesystem::path file = studyFolder("reopen") / "answers.sqlite";
  {
    StudyDatabase db(file, "0123456789abcdef", StudyDatabase::Mode::OpenOrCreate);
    db.store(answerOf("s1", "r1", "q01", "A"));
  }
  {
    const StudyDatabase db(file, "0123456789abcdef", StudyDatabase::Mode::OpenExisting);
    EXPECT_EQ(db.rowCount(), 1U);
  }
  const std::string message = expectInvalid(
      [&] { const StudyDatabase db(file, "fedcba9876543210", StudyDatabase::Mode::OpenOrCreate); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_NE(message.find("0123456789abcdef"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  const StudyDatabase db(file, "0123456789abcdef", StudyDatabase::Mode::OpenExisting);
  EXPECT_EQ(db.rowCount(), 1U);
}

TEST(StudyDatabase, RefusesADamagedOrMissingFileAndLeavesItAsItWas) {
  const std::filesystem::path folder = studyFolder("damaged");
  const std::filesystem::path file = folder / "answers.sqlite";
  const std::string garbage(4096, 'x');
  writeFilesAtomically({{file, garbage}});
  const std::string message =
      expectInvalid([&] { const StudyDatabase db(file, "0123456789abcdef", StudyDatabase::Mode::OpenOrCreate); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_EQ(readTextFile(file), garbage);

  // A database whose pages were overwritten in the middle.
  const std::filesystem::path other = folder / "other.sqlite";
  {
    StudyDatabase db(other, "0123456789abcdef", StudyDatabase::Mode::OpenOrCreate);
    for (int i = 0; i < 200; ++i) db.store(answerOf(fmt::format("s{}", i), fmt::format("r{}", i), "q01", "A"));
  }
  std::filesystem::remove(folder / "other.sqlite-wal");
  std::filesystem::remove(folder / "other.sqlite-shm");
  std::string bytes = readTextFile(other);
  ASSERT_GT(bytes.size(), 8192U);
  for (std::size_t i = 4096 + 100; i < bytes.size(); i += 7) bytes[i] = static_cast<char>(0x5a);
  writeFilesAtomically({{other, bytes}});
  const std::string damaged =
      expectInvalid([&] { const StudyDatabase db(other, "0123456789abcdef", StudyDatabase::Mode::OpenOrCreate); });
  EXPECT_NE(damaged.find(other.string()), std::string::npos) << damaged;
  EXPECT_EQ(readTextFile(other), bytes);

  const std::string missing = expectInvalid(
      [&] { const StudyDatabase db(folder / "none.sqlite", "0123456789abcdef", StudyDatabase::Mode::OpenExisting); });
  EXPECT_NE(missing.find("none.sqlite"), std::string::npos) << missing;
  EXPECT_FALSE(std::filesystem::exists(folder / "none.sqlite"));
}

TEST(StudyRequests, ValidatesAnswersAgainstTheQueriesAndReadsSheetsBack) {
  const QueryExport exported = exportQueries(testing::queriesTestCell(), "hscot", 0, {{"kind", "test"}});
  const std::filesystem::path folder = studyFolder("sheets");
  writeQueryFolder(exported, folder / "study", {false});
  const QuerySet& set = exported.queries;
  ASSERT_GE(set.queries.size(), 2U);
  const auto body = [&](const std::string& respondent, const std::string& submission, const nlohmann::json& answer) {
    return nlohmann::json{{"export_id", set.exportId}, {"respondent", respondent}, {"submission", submission},
                          {"answer", answer}}
        .dump();
  };
  {
    StudyDatabase db(folder / "study" / "answers.sqlite", set.exportId, StudyDatabase::Mode::OpenOrCreate);
    int n = 0;
    for (const std::string respondent : {"alice", "bob"})
      for (const QueryAnswer& designed : exported.design.answers) {
        nlohmann::json entry = answerJson(designed);
        entry["seconds"] = 2.5;
        const StudySubmission s = parseStudySubmission(body(respondent, fmt::format("sub{}", n++), entry), set);
        EXPECT_EQ(s.queryId, designed.id);
        db.store(s);
      }
  }
  const std::vector<AnswerSheet> sheets = readStudyAnswers(folder / "study");
  ASSERT_EQ(sheets.size(), 2U);
  EXPECT_EQ(sheets[0].respondent, "alice");
  EXPECT_EQ(sheets[1].respondent, "bob");
  for (const AnswerSheet& sheet : sheets) {
    EXPECT_EQ(sheet.exportId, set.exportId);
    ASSERT_EQ(sheet.answers.size(), exported.design.answers.size());
    for (std::size_t i = 0; i < sheet.answers.size(); ++i) {
      QueryAnswer expected = exported.design.answers[i];
      expected.seconds = 2.5;
      EXPECT_EQ(sheet.answers[i], expected) << sheet.answers[i].id;
    }
  }

  // Refusals: each a 4xx with its reason.
  const nlohmann::json good = answerJson(exported.design.answers.front());
  const auto status = [&](const std::string& text) {
    try {
      (void)parseStudySubmission(text, set);
    } catch (const StudyRefusal& refusal) {
      return refusal.status();
    }
    return 200;
  };
  EXPECT_EQ(status(body("alice", "x1", good)), 200);
  EXPECT_EQ(status("{not json"), 400);
  EXPECT_EQ(status("[1, 2]"), 400);
  EXPECT_EQ(status(body("al ice", "x1", good)), 400);
  EXPECT_EQ(status(body("alice", std::string(65, 'a'), good)), 400);
  nlohmann::json wrongExport = nlohmann::json::parse(body("alice", "x1", good));
  wrongExport["export_id"] = "0000000000000000";
  EXPECT_EQ(status(wrongExport.dump()), 409);
  nlohmann::json unknown = good;
  unknown["id"] = "q999";
  EXPECT_EQ(status(body("alice", "x1", unknown)), 422);
  nlohmann::json invalid = {{"id", good["id"]}, {"stop", -5}, {"choice", "Z"}};
  EXPECT_EQ(status(body("alice", "x1", invalid)), 422);
  nlohmann::json extra = nlohmann::json::parse(body("alice", "x1", good));
  extra["more"] = 1;
  EXPECT_EQ(status(extra.dump()), 400);

  // Another export's database is refused by the reader too, naming the file.
  const std::filesystem::path file = folder / "study" / "answers.sqlite";
  std::filesystem::remove(folder / "study" / "answers.sqlite-wal");
  std::filesystem::remove(folder / "study" / "answers.sqlite-shm");
  std::filesystem::remove(file);
  { const StudyDatabase db(file, "0000000000000000", StudyDatabase::Mode::OpenOrCreate); }
  const std::string message = expectInvalid([&] { (void)readStudyAnswers(folder / "study"); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

TEST(StudyRequests, RespondentIds) {
  EXPECT_TRUE(isStudyId("abc-DEF_123"));
  EXPECT_FALSE(isStudyId(""));
  EXPECT_FALSE(isStudyId("a/b"));
  EXPECT_FALSE(isStudyId(std::string(65, 'a')));
  const std::string id = newRespondentId();
  EXPECT_EQ(id.size(), 16U);
  EXPECT_TRUE(isStudyId(id));
  EXPECT_NE(id, newRespondentId());
}

}  // namespace study_database_test
}  // namespace hscot
