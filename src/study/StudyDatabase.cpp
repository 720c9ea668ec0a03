// The answers store (include/hscot/study/StudyDatabase.hpp): SQLite, one transaction per answer.

#include "hscot/study/StudyDatabase.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <sqlite3.h>

#include <chrono>
#include <system_error>

namespace hscot {
namespace study_database_detail {

/// A prepared statement, finalized on scope exit; errors name the database file and SQLite's message.
class Statement {
 public:
  Statement(sqlite3* db, const std::filesystem::path& file, const char* sql) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) fail("cannot read it as a study database");
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void text(int index, const std::string& value) {
    if (sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT) !=
        SQLITE_OK)
      fail("cannot bind a value");
  }
  void real(int index, const std::optional<double>& value) {
    const int rc = value ? sqlite3_bind_double(statement_, index, *value) : sqlite3_bind_null(statement_, index);
    if (rc != SQLITE_OK) fail("cannot bind a value");
  }
  /// Steps once: true while there is a row.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("cannot read or write");
  }
  [[nodiscard]] std::string columnText(int column) const {
    const unsigned char* value = sqlite3_column_text(statement_, column);
    return value ? std::string(reinterpret_cast<const char*>(value),
                               static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
                 : std::string();
  }
  [[nodiscard]] std::int64_t columnInteger(int column) const { return sqlite3_column_int64(statement_, column); }
  [[nodiscard]] std::optional<double> columnReal(int column) const {
    if (sqlite3_column_type(statement_, column) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_double(statement_, column);
  }

  [[noreturn]] void fail(std::string_view what) const {
    throwInvalid("{}: {}: {}", file_.string(), what, sqlite3_errmsg(db_));
  }

 private:
  sqlite3* db_;
  const std::filesystem::path& file_;
  sqlite3_stmt* statement_ = nullptr;
};

void execute(sqlite3* db, const std::filesystem::path& file, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throwInvalid("{}: {}", file.string(), text);
  }
}

/// The transaction of one store: rolled back unless committed (an exception on the way out).
class Transaction {
 public:
  Transaction(sqlite3* db, const std::filesystem::path& file) : db_(db), file_(file) {
    execute(db, file, "BEGIN IMMEDIATE");
  }
  ~Transaction() {
    if (!committed_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    execute(db_, file_, "COMMIT");
    committed_ = true;
  }

 private:
  sqlite3* db_;
  const std::filesystem::path& file_;
  bool committed_ = false;
};

constexpr const char* kSchema = R"sql(
CREATE TABLE study (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE answers (
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  submission TEXT NOT NULL UNIQUE,
  respondent TEXT NOT NULL,
  export_id TEXT NOT NULL,
  query_id TEXT NOT NULL,
  answer TEXT NOT NULL,
  seconds REAL,
  received_at TEXT NOT NULL
);
CREATE INDEX answers_by_respondent ON answers (respondent, query_id, seq);
)sql";

}  // namespace study_database_detail

std::string studyTimestamp() {
  const auto now = std::chrono::time_point_cast<std::chrono::milliseconds>(std::chrono::system_clock::now());
  const auto seconds = std::chrono::time_point_cast<std::chrono::seconds>(now);
  const auto millis = (now - seconds).count();
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}.{:03d}Z", fmt::gmtime(std::chrono::system_clock::to_time_t(seconds)),
                     static_cast<int>(millis));
}

StudyDatabase::StudyDatabase(const std::filesystem::path& file, const std::string& exportId, Mode mode)
    : file_(file), exportId_(exportId) {
  using study_database_detail::execute;
  using study_database_detail::Statement;
  std::error_code error;
  const bool exists = std::filesystem::exists(file, error);
  if (!exists && mode == Mode::OpenExisting)
    throwInvalid("{}: no study database (answers are stored there by `hscot queries serve`)", file.string());
  if (exists && !std::filesystem::is_regular_file(file, error))
    throwInvalid("{}: not a regular file (a study database was expected)", file.string());
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX | (mode == Mode::OpenOrCreate ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(file.string().c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throwInvalid("{}: cannot open the study database: {}", file.string(), message);
  }
  try {
    sqlite3_busy_timeout(db_, 10'000);
    sqlite3_extended_result_codes(db_, 0);
    // Nothing is written before the file has been read as this export's study database (a checkpoint when the
    // connection closes would write too: off until then), so a refused file stays as it was.
    sqlite3_db_config(db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    std::int64_t tables = 0;
    {
      Statement count(db_, file_, "SELECT count(*) FROM sqlite_master");  // fails on a file that is not SQLite's
      if (count.step()) tables = count.columnInteger(0);
    }
    if (tables == 0) {
      if (mode == Mode::OpenExisting)
        throwInvalid("{}: an empty database, not a study database", file.string());
      execute(db_, file_, "PRAGMA journal_mode = WAL");
      execute(db_, file_, "PRAGMA synchronous = FULL");
      execute(db_, file_, "BEGIN IMMEDIATE");
      execute(db_, file_, study_database_detail::kSchema);
      Statement insert(db_, file_, "INSERT INTO study (key, value) VALUES ('format', ?1), ('version', '1'), "
                                   "('export_id', ?2)");
      insert.text(1, std::string(kStudyFormat));
      insert.text(2, exportId);
      insert.step();
      execute(db_, file_, "COMMIT");
    } else {
      Statement check(db_, file_, "PRAGMA quick_check");
      while (check.step()) {
        const std::string line = check.columnText(0);
        if (line != "ok") throwInvalid("{}: the study database is damaged: {}", file.string(), line);
      }
    }
    std::string format;
    std::string version;
    std::string stored;
    {
      Statement header(db_, file_, "SELECT key, value FROM study");
      while (header.step()) {
        const std::string key = header.columnText(0);
        if (key == "format") format = header.columnText(1);
        else if (key == "version") version = header.columnText(1);
        else if (key == "export_id") stored = header.columnText(1);
      }
    }
    if (format != kStudyFormat || version != "1")
      throwInvalid("{}: not a study database of this version (format \"{}\", version \"{}\"; expected {}, 1)",
                   file.string(), format, version, kStudyFormat);
    if (stored != exportId)
      throwInvalid("{}: the stored answers are for export {}, not for this folder's export {} (queries.json changed; "
                   "serve the new queries from another folder)",
                   file.string(), stored, exportId);
    if (tables > 0) {
      execute(db_, file_, "PRAGMA journal_mode = WAL");
      execute(db_, file_, "PRAGMA synchronous = FULL");
    }
    sqlite3_db_config(db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 0, nullptr);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

StudyDatabase::~StudyDatabase() { sqlite3_close(db_); }

StoreResult StudyDatabase::store(const StudySubmission& s) {
  using study_database_detail::Statement;
  const std::lock_guard<std::mutex> lock(mutex_);
  study_database_detail::Transaction transaction(db_, file_);
  StoreResult result;
  {
    Statement earlier(db_, file_, "SELECT respondent, query_id, answer FROM answers WHERE submission = ?1");
    earlier.text(1, s.submission);
    if (earlier.step()) {
      if (earlier.columnText(0) != s.respondent || earlier.columnText(1) != s.queryId ||
          earlier.columnText(2) != s.answer)
        throwInvalid("submission {} was stored before with another answer (respondent {}, query {})", s.submission,
                     earlier.columnText(0), earlier.columnText(1));
      result.outcome = StoreOutcome::Repeated;
    }
  }
  if (result.outcome == StoreOutcome::Stored) {
    {
      Statement before(db_, file_, "SELECT 1 FROM answers WHERE respondent = ?1 AND query_id = ?2 LIMIT 1");
      before.text(1, s.respondent);
      before.text(2, s.queryId);
      result.firstAnswerToQuery = !before.step();
    }
    Statement insert(db_, file_,
                     "INSERT INTO answers (submission, respondent, export_id, query_id, answer, seconds, received_at) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    insert.text(1, s.submission);
    insert.text(2, s.respondent);
    insert.text(3, exportId_);
    insert.text(4, s.queryId);
    insert.text(5, s.answer);
    insert.real(6, s.seconds);
    insert.text(7, studyTimestamp());
    insert.step();
  }
  {
    Statement count(db_, file_, "SELECT count(DISTINCT query_id) FROM answers WHERE respondent = ?1");
    count.text(1, s.respondent);
    if (count.step()) result.answered = static_cast<std::size_t>(count.columnInteger(0));
  }
  transaction.commit();
  return result;
}

std::vector<StudyAnswerRow> StudyDatabase::currentAnswers() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  study_database_detail::Statement select(
      db_, file_,
      "SELECT a.seq, a.submission, a.respondent, a.query_id, a.answer, a.seconds, a.received_at FROM answers a "
      "JOIN (SELECT respondent, query_id, max(seq) AS seq FROM answers GROUP BY respondent, query_id) latest "
      "ON a.seq = latest.seq ORDER BY a.respondent, a.query_id");
  std::vector<StudyAnswerRow> rows;
  while (select.step())
    rows.push_back({select.columnInteger(0), select.columnText(1), select.columnText(2), select.columnText(3),
                    select.columnText(4), select.columnReal(5), select.columnText(6)});
  return rows;
}

std::vector<RespondentProgress> StudyDatabase::progress() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  study_database_detail::Statement select(
      db_, file_,
      "SELECT respondent, count(DISTINCT query_id), count(*), max(received_at) FROM answers GROUP BY respondent "
      "ORDER BY respondent");
  std::vector<RespondentProgress> out;
  while (select.step())
    out.push_back({select.columnText(0), static_cast<std::size_t>(select.columnInteger(1)),
                   static_cast<std::size_t>(select.columnInteger(2)), select.columnText(3)});
  return out;
}

std::vector<std::string> StudyDatabase::answeredQueries(const std::string& respondent) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  study_database_detail::Statement select(
      db_, file_, "SELECT DISTINCT query_id FROM answers WHERE respondent = ?1 ORDER BY query_id");
  select.text(1, respondent);
  std::vector<std::string> ids;
  while (select.step()) ids.push_back(select.columnText(0));
  return ids;
}

std::size_t StudyDatabase::rowCount() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  study_database_detail::Statement count(db_, file_, "SELECT count(*) FROM answers");
  return count.step() ? static_cast<std::size_t>(count.columnInteger(0)) : 0;
}

}  // namespace hscot
