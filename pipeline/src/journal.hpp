// Private to pipeline/: the watcher's job journal, OUT_DIR/journal.sqlite (WAL mode), one row
// per job (docs/watch.md has the columns). SQLite's C API behind one small class; every call
// holds the instance's mutex, so the watcher's threads share one connection.
#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace solepath::pipeline {

struct JobRow {
  std::int64_t id = 0;
  std::string input;        ///< the file's name as it arrived, control characters escaped
  std::string sha256;
  std::int64_t size = 0;
  std::string seen_at, started_at, finished_at;  ///< ISO 8601 UTC
  std::string version;
  std::string config_hash;
  std::string robot, tool;
  std::string status;       ///< queued, running, done, failed, skipped
  int exit_code = -1;       ///< -1 until the job has ended
  std::string message;
  std::string output;       ///< the output folder's name in OUT_DIR
  std::string programs;     ///< JSON object: "programs/FILE" -> sha256
  std::string staged;       ///< where the input waits while queued or running (IN_DIR/.work/...)
};

class Journal {
 public:
  /// Opens (creating if `create`) the journal; throws io::FileError when it cannot.
  Journal(const std::filesystem::path& file, bool create);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Inserts the row (its id is ignored) and returns its id.
  std::int64_t insert(const JobRow& row);
  /// Writes every column of the row with row.id.
  void update(const JobRow& row);
  void remove(std::int64_t id);
  std::optional<JobRow> get(std::int64_t id);
  /// Rows in id order; `status` and `since` (seen_at >= since) filter when not empty.
  std::vector<JobRow> list(const std::string& status = {}, const std::string& since = {});
  /// Whether a `done` row has this file hash and config hash.
  bool done_before(const std::string& sha256, const std::string& config_hash);
  /// PRAGMA integrity_check's first line ("ok" when sound).
  std::string integrity_check();

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace solepath::pipeline
