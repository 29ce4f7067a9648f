// The watcher's job journal (journal.hpp) on SQLite's C API.
#include "journal.hpp"

#include "solepath/io/error.hpp"

#include <sqlite3.h>

namespace solepath::pipeline {

namespace {

constexpr const char* kColumns =
    "id, input, sha256, size, seen_at, started_at, finished_at, version, config_hash, robot, "
    "tool, status, exit_code, message, output, programs, staged";

/// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw io::FileError(std::string("journal: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int index, const std::string& text) {
    sqlite3_bind_text(stmt_, index, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void bind(int index, std::int64_t value) { sqlite3_bind_int64(stmt_, index, value); }
  /// true while there is a row; throws on an error.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw io::FileError(std::string("journal: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
             : std::string();
  }
  std::int64_t integer(int column) { return sqlite3_column_int64(stmt_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Binds the row's columns after id to parameters 1..16.
void bind_row(Statement& s, const JobRow& r) {
  s.bind(1, r.input);
  s.bind(2, r.sha256);
  s.bind(3, r.size);
  s.bind(4, r.seen_at);
  s.bind(5, r.started_at);
  s.bind(6, r.finished_at);
  s.bind(7, r.version);
  s.bind(8, r.config_hash);
  s.bind(9, r.robot);
  s.bind(10, r.tool);
  s.bind(11, r.status);
  s.bind(12, static_cast<std::int64_t>(r.exit_code));
  s.bind(13, r.message);
  s.bind(14, r.output);
  s.bind(15, r.programs);
  s.bind(16, r.staged);
}

JobRow read_row(Statement& s) {
  JobRow r;
  r.id = s.integer(0);
  r.input = s.text(1);
  r.sha256 = s.text(2);
  r.size = s.integer(3);
  r.seen_at = s.text(4);
  r.started_at = s.text(5);
  r.finished_at = s.text(6);
  r.version = s.text(7);
  r.config_hash = s.text(8);
  r.robot = s.text(9);
  r.tool = s.text(10);
  r.status = s.text(11);
  r.exit_code = static_cast<int>(s.integer(12));
  r.message = s.text(13);
  r.output = s.text(14);
  r.programs = s.text(15);
  r.staged = s.text(16);
  return r;
}

}  // namespace

Journal::Journal(const std::filesystem::path& file, bool create) {
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX | (create ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw io::FileError(file.string() + ": cannot open the journal: " + message);
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");  // WAL: durable through a crash of the process (docs/watch.md)
    exec("CREATE TABLE IF NOT EXISTS jobs ("
         "id INTEGER PRIMARY KEY AUTOINCREMENT, input TEXT NOT NULL, sha256 TEXT, size INTEGER, "
         "seen_at TEXT, started_at TEXT, finished_at TEXT, version TEXT, config_hash TEXT, "
         "robot TEXT, tool TEXT, status TEXT NOT NULL, exit_code INTEGER, message TEXT, "
         "output TEXT, programs TEXT, staged TEXT)");
    exec("CREATE INDEX IF NOT EXISTS jobs_hash ON jobs (sha256, config_hash, status)");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Journal::~Journal() { sqlite3_close(db_); }

void Journal::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw io::FileError("journal: " + message);
  }
}

std::int64_t Journal::insert(const JobRow& row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "INSERT INTO jobs (input, sha256, size, seen_at, started_at, finished_at, version, "
              "config_hash, robot, tool, status, exit_code, message, output, programs, staged) "
              "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16)");
  bind_row(s, row);
  s.step();
  return sqlite3_last_insert_rowid(db_);
}

void Journal::update(const JobRow& row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_,
              "UPDATE jobs SET input=?1, sha256=?2, size=?3, seen_at=?4, started_at=?5, "
              "finished_at=?6, version=?7, config_hash=?8, robot=?9, tool=?10, status=?11, "
              "exit_code=?12, message=?13, output=?14, programs=?15, staged=?16 WHERE id=?17");
  bind_row(s, row);
  s.bind(17, row.id);
  s.step();
}

void Journal::remove(std::int64_t id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "DELETE FROM jobs WHERE id=?1");
  s.bind(1, id);
  s.step();
}

std::optional<JobRow> Journal::get(std::int64_t id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM jobs WHERE id=?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_row(s);
}

std::vector<JobRow> Journal::list(const std::string& status, const std::string& since) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, std::string("SELECT ") + kColumns +
                       " FROM jobs WHERE (?1 = '' OR status = ?1) AND (?2 = '' OR seen_at >= ?2)"
                       " ORDER BY id");
  s.bind(1, status);
  s.bind(2, since);
  std::vector<JobRow> rows;
  while (s.step()) rows.push_back(read_row(s));
  return rows;
}

bool Journal::done_before(const std::string& sha256, const std::string& config_hash) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT 1 FROM jobs WHERE sha256=?1 AND config_hash=?2 AND status='done' LIMIT 1");
  s.bind(1, sha256);
  s.bind(2, config_hash);
  return s.step();
}

std::string Journal::integrity_check() {
  const std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "PRAGMA integrity_check");
  return s.step() ? s.text(0) : std::string("no answer");
}

}  // namespace solepath::pipeline
