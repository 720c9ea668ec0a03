#pragma once
// The answers store of a study (docs/queries.md "The study server"): DIR/answers.sqlite, one SQLite database per
// export folder, one row per answer a respondent submitted.
//
//   study(key TEXT PRIMARY KEY, value TEXT)     format = "hscot-study", version = "1", export_id = queries.json's id
//   answers(seq INTEGER PRIMARY KEY AUTOINCREMENT, submission TEXT UNIQUE, respondent, export_id, query_id,
//           answer TEXT (the answers.json entry), seconds REAL NULL, received_at TEXT (UTC, ISO 8601, ms))
//
// Durability: WAL journal, synchronous = FULL, every answer its own transaction; store() returns only after the
// commit, so an answer acknowledged to a respondent survives a kill -9 or a power cut. Idempotency: the submission id
// is UNIQUE; storing it again stores nothing and reports StoreOutcome::Repeated. The current answer of a respondent to
// a query is the row with the largest seq (the last one stored), not the latest clock reading.
//
// Errors are std::invalid_argument naming the file: a file that is not an SQLite database, is damaged (quick_check),
// is not a study database, or belongs to another export. Nothing is written to such a file.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace hscot {

inline constexpr std::string_view kStudyDatabaseFile = "answers.sqlite";
inline constexpr std::string_view kStudyFormat = "hscot-study";

/// One answer as a respondent submitted it (already validated against the queries).
struct StudySubmission {
  std::string submission;  ///< the client's idempotency key
  std::string respondent;
  std::string queryId;
  std::string answer;  ///< the answers.json entry, as JSON text
  std::optional<double> seconds;
};

enum class StoreOutcome { Stored, Repeated };

struct StoreResult {
  StoreOutcome outcome = StoreOutcome::Stored;
  bool firstAnswerToQuery = false;  ///< the respondent had not answered this query before
  std::size_t answered = 0;         ///< the respondent's answered queries after this one
};

/// A stored row.
struct StudyAnswerRow {
  std::int64_t seq = 0;
  std::string submission;
  std::string respondent;
  std::string queryId;
  std::string answer;
  std::optional<double> seconds;
  std::string receivedAt;
};

struct RespondentProgress {
  std::string respondent;
  std::size_t answered = 0;  ///< distinct queries answered
  std::size_t submissions = 0;
  std::string lastAnswerAt;
};

class StudyDatabase {
 public:
  enum class Mode { OpenOrCreate, OpenExisting };
  /// Opens `file` for export `exportId`; OpenOrCreate creates a missing (or empty) file, OpenExisting refuses it.
  StudyDatabase(const std::filesystem::path& file, const std::string& exportId, Mode mode);
  ~StudyDatabase();
  StudyDatabase(const StudyDatabase&) = delete;
  StudyDatabase& operator=(const StudyDatabase&) = delete;

  /// Stores one answer, committed before it returns (thread-safe). A submission id stored before with the same
  /// respondent, query and answer is Repeated; with anything else it is std::invalid_argument.
  StoreResult store(const StudySubmission& submission);

  /// Every respondent's current answer per query (the last stored), by respondent, then query id.
  [[nodiscard]] std::vector<StudyAnswerRow> currentAnswers() const;
  /// Per respondent (by id): queries answered, submissions, the last answer's time.
  [[nodiscard]] std::vector<RespondentProgress> progress() const;
  [[nodiscard]] std::size_t rowCount() const;
  /// The queries `respondent` has answered (ids, sorted).
  [[nodiscard]] std::vector<std::string> answeredQueries(const std::string& respondent) const;

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] const std::string& exportId() const { return exportId_; }

 private:
  std::filesystem::path file_;
  std::string exportId_;
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

/// The server's clock as the database records it: UTC, ISO 8601 with milliseconds ("2026-12-24T14:05:09.123Z").
[[nodiscard]] std::string studyTimestamp();

}  // namespace hscot
