// `solepath watch` and `solepath jobs` (docs/watch.md) as a plant runs them: real watcher
// processes on the real file system, files copied, renamed and written slowly into the folder,
// the watcher stopped with SIGTERM or killed with SIGKILL and restarted. Every wait is bounded;
// a watcher still running at the end of a test is killed.
#include "pipeline/run_cli.hpp"
#include "scan_fixtures.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <functional>
#include <set>
#include <spawn.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;

/// A fast job: a fixed part pose (no placement search) and 60 points. The joint step bound is
/// wider than the default so that a scan's noisy normals (one of the 200 files) pass with a
/// fixed spin.
constexpr const char* kFastJob = R"(robot: paper2014
orient:
  up: "+z"
  toe: "+x"
resample:
  points: 60
frames:
  spin: fixed
ik:
  max_step_deg: 20
cell:
  part_pose: [300, 0, 200, 90, 0, 0]
)";

bool wait_for(const std::function<bool()>& done, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

/// A watcher process; killed (SIGKILL) when it goes out of scope still running.
class WatchProcess {
 public:
  WatchProcess(const fs::path& in, const fs::path& out, const fs::path& job,
               const std::vector<std::string>& extra, const fs::path& err_file,
               const std::vector<std::string>& env_extra = {}) {
    std::vector<std::string> env_strings(env_extra);
    for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> args = {SOLEPATH_BINARY, "watch", in.string(), "-c", job.string(),
                                     "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) pid_ = 0;
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_NE(pid_, 0) << "cannot start the watcher";
  }
  ~WatchProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  WatchProcess(const WatchProcess&) = delete;
  WatchProcess& operator=(const WatchProcess&) = delete;

  /// Sends the signal and waits at most `seconds` for the exit: its code, or -1 (killed, or
  /// ended by a signal).
  int stop(int signal_number, double seconds = 20) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, signal_number);
    int status = 0;
    const bool ended = wait_for([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; }, seconds);
    if (!ended) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      ADD_FAILURE() << "the watcher did not stop within " << seconds << " s";
    }
    pid_ = 0;
    return ended && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// Whether it has exited by itself (its code in `code`).
  bool exited(int& code) {
    int status = 0;
    if (pid_ <= 0 || ::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    pid_ = 0;
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return true;
  }

 private:
  pid_t pid_ = 0;
};

/// The journal as `solepath jobs OUT --json` prints it (empty when it cannot be read).
Json journal_rows(const fs::path& out, const std::string& name) {
  const CliResult r = cli("jobs '" + out.string() + "' --json", name);
  if (r.code != 0) return Json::array();
  const Json rows = Json::parse(r.out, nullptr, false);
  return rows.is_discarded() ? Json::array() : rows;
}

int count_status(const Json& rows, const std::string& status) {
  int n = 0;
  for (const auto& row : rows) n += row["status"] == status;
  return n;
}

/// Rows that have ended (done, failed, skipped).
int count_ended(const Json& rows) {
  return count_status(rows, "done") + count_status(rows, "failed") + count_status(rows, "skipped");
}

std::vector<std::string> names_in(const fs::path& dir, const std::string& contains = "") {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find(contains) != std::string::npos) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// Output folders (NAME-SHA8-CFG8) in OUT.
std::vector<std::string> output_folders(const fs::path& out) {
  std::vector<std::string> folders;
  for (const auto& name : names_in(out)) {
    if (fs::is_directory(out / name) && name[0] != '.') folders.push_back(name);
  }
  return folders;
}

/// A paper sample sole of about `triangles` triangles (counts far enough apart give different
/// files), or with `length_mm` a classic sole of that length and 2000 triangles (each length a
/// different file).
fs::path make_sole(const fs::path& dir, int triangles, int length_mm = 0) {
  const std::string stem = length_mm ? "classic_" + std::to_string(length_mm)
                                     : "paper_" + std::to_string(triangles);
  const fs::path file = dir / (stem + ".stl");
  const std::string shape = length_mm ? "classic --triangles 2000 --length-mm " + std::to_string(length_mm)
                                      : "paper --triangles " + std::to_string(triangles);
  const CliResult r = cli("sample --shape " + shape + " -o '" + file.string() + "'", "watch_sample");
  EXPECT_EQ(r.code, 0) << r.err;
  fs::remove(dir / (stem + ".rim.csv"));
  return file;
}

/// Copies `from` into IN as `name` the way a careful writer does: a hidden .part, then a rename.
void drop(const fs::path& from, const fs::path& in, const std::string& name) {
  const fs::path part = in / ("." + name + ".part");
  fs::copy_file(from, part, fs::copy_options::overwrite_existing);
  fs::rename(part, in / name);
}

struct Folders {
  fs::path root, in, out, job, src, err;
};

Folders make_folders(const std::string& name, const std::string& job = kFastJob) {
  Folders f;
  f.root = own_dir(name);
  f.in = f.root / "in";
  f.out = f.root / "out";
  f.src = f.root / "src";
  f.job = f.root / "job.yaml";
  f.err = f.root / "watch.err";
  fs::create_directories(f.in);
  fs::create_directories(f.src);
  write(f.job, job);
  return f;
}

TEST(Watch, FilesPresentAtStartAndDroppedLaterAreProcessedOnceAndSigtermExitsZero) {
  const Folders f = make_folders("watch_basic");
  fs::copy_file(make_sole(f.src, 2000), f.in / "first.stl");
  fs::copy_file(make_sole(f.src, 2400), f.in / "second.stl");
  const fs::path on_done_list = f.root / "on_done.txt";
  WatchProcess watcher(f.in, f.out, f.job,
                       {"--workers", "2", "--settle-s", "0.3", "--on-done",
                        "echo >> '" + on_done_list.string() + "'"},
                       f.err);
  ASSERT_TRUE(wait_for([&] { return count_status(journal_rows(f.out, "watch_basic"), "done") == 2; }, 60))
      << read_file(f.err);
  drop(make_sole(f.src, 2800), f.in, "third.stl");
  ASSERT_TRUE(wait_for([&] { return count_status(journal_rows(f.out, "watch_basic"), "done") == 3; }, 60))
      << read_file(f.err);
  EXPECT_EQ(watcher.stop(SIGTERM), 0) << read_file(f.err);

  const Json rows = journal_rows(f.out, "watch_basic");
  ASSERT_EQ(rows.size(), 3u) << rows.dump(1);
  EXPECT_EQ(names_in(f.in / "done"), (std::vector<std::string>{"first.stl", "second.stl", "third.stl"}));
  EXPECT_TRUE(names_in(f.in / "failed").empty());
  const auto folders = output_folders(f.out);
  ASSERT_EQ(folders.size(), 3u);
  for (const auto& row : rows) {
    const std::string output = row["output"];
    EXPECT_EQ(output.substr(output.size() - 17, 17),
              row["sha256"].get<std::string>().substr(0, 8) + "-" +
                  row["config_hash"].get<std::string>().substr(0, 8));
    EXPECT_TRUE(fs::exists(f.out / output / "report.json"));
    EXPECT_FALSE(row["programs"].empty());
  }
  EXPECT_TRUE(names_in(f.out, ".tmp-job-").empty());
  const std::string log = read_file(f.out / "watch.log");
  EXPECT_NE(log.find("SIGTERM"), std::string::npos) << log;
  EXPECT_NE(log.find("third.stl: done"), std::string::npos) << log;
  EXPECT_EQ(cli("jobs '" + f.out.string() + "' verify", "watch_basic_verify").code, 0);
  // A program changed on disk: verify says so with exit 1.
  const fs::path program = f.out / folders[0] / "programs" / names_in(f.out / folders[0] / "programs")[0];
  write(program, read_file(program) + "; changed\n");
  const CliResult changed = cli("jobs '" + f.out.string() + "' verify", "watch_basic_verify2");
  EXPECT_EQ(changed.code, 1);
  EXPECT_NE(changed.out.find("differs"), std::string::npos) << changed.out;
  // --on-done ran once per done job with its output folder.
  EXPECT_EQ(count_lines(read_file(on_done_list)), 3);
  EXPECT_NE(read_file(on_done_list).find((f.out / folders[0]).string()), std::string::npos);
  EXPECT_NE(log.find("--on-done exit 0"), std::string::npos) << log;
  // Filters.
  const CliResult since_old = cli("jobs '" + f.out.string() + "' --since 2000-01-01 --status done --json", "watch_basic_since");
  EXPECT_EQ(Json::parse(since_old.out).size(), 3u) << since_old.out;
  const CliResult since_new = cli("jobs '" + f.out.string() + "' --since 2999-01-01 --json", "watch_basic_since2");
  EXPECT_EQ(Json::parse(since_new.out).size(), 0u) << since_new.out;
  EXPECT_EQ(Json::parse(cli("jobs '" + f.out.string() + "' --status failed --json", "watch_basic_failed").out).size(), 0u);
  const CliResult show = cli("jobs '" + f.out.string() + "' show 1", "watch_basic_show");
  EXPECT_EQ(show.code, 0);
  EXPECT_NE(show.out.find("\"status\": \"done\""), std::string::npos) << show.out;
}

TEST(Watch, ABadFileGoesToFailedWithItsReasonAndTheOthersGoOn) {
  const Folders f = make_folders("watch_bad");
  write(f.in / "broken.stl", "solid nothing\nendsolid\n");
  fs::copy_file(make_sole(f.src, 2000), f.in / "good.stl");
  WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "0.3"}, f.err);
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_bad")) == 2; }, 60))
      << read_file(f.err);
  EXPECT_EQ(watcher.stop(SIGTERM), 0);
  const Json rows = journal_rows(f.out, "watch_bad");
  EXPECT_EQ(count_status(rows, "done"), 1);
  EXPECT_EQ(count_status(rows, "failed"), 1);
  EXPECT_EQ(names_in(f.in / "failed"),
            (std::vector<std::string>{"broken.stl", "broken.stl.error.txt", "broken.stl.report.json"}));
  const std::string error = read_file(f.in / "failed" / "broken.stl.error.txt");
  EXPECT_NE(error.find("import:"), std::string::npos) << error;
  EXPECT_NE(error.find("exit code 3"), std::string::npos) << error;
  EXPECT_NE(read_file(f.in / "failed" / "broken.stl.report.json").find("\"error\""), std::string::npos);
  EXPECT_EQ(output_folders(f.out).size(), 1u);  // the failed job has none
  for (const auto& row : rows) {
    if (row["status"] == "failed") {
      EXPECT_EQ(row["exit_code"], 3);
      EXPECT_EQ(row["output"], "");
    }
  }
}

TEST(Watch, TheSameFileTwiceIsProcessedOnceAndWithReprocessTwice) {
  const Folders f = make_folders("watch_twice");
  const fs::path sole = make_sole(f.src, 2000);
  {
    WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "0.3"}, f.err);
    drop(sole, f.in, "a.stl");
    ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_twice")) == 1; }, 60));
    ASSERT_TRUE(wait_for([&] { return fs::exists(f.in / "done" / "a.stl"); }, 5));
    drop(sole, f.in, "a.stl");
    ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_twice")) == 2; }, 60));
    EXPECT_EQ(watcher.stop(SIGTERM), 0);
  }
  Json rows = journal_rows(f.out, "watch_twice");
  EXPECT_EQ(count_status(rows, "done"), 1);
  EXPECT_EQ(count_status(rows, "skipped"), 1);
  EXPECT_EQ(output_folders(f.out).size(), 1u);
  EXPECT_EQ(names_in(f.in / "done"), (std::vector<std::string>{"a-2.stl", "a.stl"}));
  {
    WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "0.3", "--reprocess"}, f.err);
    drop(sole, f.in, "a.stl");
    ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_twice")) == 3; }, 60));
    EXPECT_EQ(watcher.stop(SIGTERM), 0);
  }
  rows = journal_rows(f.out, "watch_twice");
  EXPECT_EQ(count_status(rows, "done"), 2);
  const auto folders = output_folders(f.out);
  ASSERT_EQ(folders.size(), 2u);  // the second one numbered, nothing overwritten
  EXPECT_EQ(folders[1], folders[0] + "-2");
}

TEST(Watch, AFileWrittenSlowlyInPiecesIsTakenOnceWhenComplete) {
  const Folders f = make_folders("watch_slow");
  const std::string bytes = read_file(make_sole(f.src, 2000));
  WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "1.5"}, f.err);
  {
    std::ofstream out(f.in / "slow.stl", std::ios::binary);
    const std::size_t pieces = 8, piece = bytes.size() / pieces + 1;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      out.write(bytes.data() + at, static_cast<std::streamsize>(std::min(piece, bytes.size() - at)));
      out.flush();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // 4 s in all, pauses < settle
    }
  }
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_slow")) == 1; }, 60))
      << read_file(f.err);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(watcher.stop(SIGTERM), 0);
  const Json rows = journal_rows(f.out, "watch_slow");
  ASSERT_EQ(rows.size(), 1u) << rows.dump(1);
  EXPECT_EQ(rows[0]["status"], "done") << rows.dump(1);
  EXPECT_EQ(rows[0]["size"], bytes.size());
  EXPECT_EQ(read_file(f.in / "done" / "slow.stl"), bytes);
}

TEST(Watch, SigkillMidJobThenRestartLeavesEveryFileDoneOnceAndNoPartialFolder) {
  // The seed paper's job (a placement search): each job takes a good part of a second.
  const Folders f = make_folders("watch_kill", read_file(source_dir() / "samples" / "paper.yaml"));
  constexpr int kFiles = 8;
  for (int i = 0; i < kFiles; ++i) {
    fs::copy_file(make_sole(f.src, 4000 + 400 * i), f.in / ("sole" + std::to_string(i) + ".stl"));
  }
  int kills = 0;
  for (int round = 0; round < 5; ++round) {
    WatchProcess watcher(f.in, f.out, f.job, {"--workers", "2", "--settle-s", "0"}, f.err);
    Json rows;
    ASSERT_TRUE(wait_for([&] {
      rows = journal_rows(f.out, "watch_kill");
      return count_status(rows, "running") > 0 || count_ended(rows) >= kFiles;
    }, 60)) << read_file(f.err);
    if (count_ended(rows) >= kFiles) break;  // all done before this round could interrupt one
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + 70 * round));
    watcher.stop(SIGKILL);
    ++kills;
  }
  EXPECT_GE(kills, 2) << "the watcher was not killed in the middle of jobs";
  WatchProcess watcher(f.in, f.out, f.job, {"--workers", "2", "--settle-s", "0"}, f.err);
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_kill")) >= kFiles; }, 120))
      << read_file(f.err);
  EXPECT_EQ(watcher.stop(SIGTERM), 0);

  const Json rows = journal_rows(f.out, "watch_kill");
  EXPECT_EQ(count_status(rows, "done"), kFiles) << rows.dump(1);
  EXPECT_EQ(count_status(rows, "running") + count_status(rows, "queued"), 0);
  EXPECT_EQ(names_in(f.in / "done").size(), static_cast<std::size_t>(kFiles));
  EXPECT_TRUE(names_in(f.in / "failed").empty());
  EXPECT_TRUE(names_in(f.out, ".tmp-job-").empty()) << "a half-made output folder remains";
  EXPECT_TRUE(names_in(f.in / ".work").empty());
  EXPECT_EQ(output_folders(f.out).size(), static_cast<std::size_t>(kFiles));
  std::set<std::string> hashes;
  for (const auto& row : rows) {
    if (row["status"] == "done") {
      EXPECT_TRUE(hashes.insert(row["sha256"]).second) << "done twice";
    }
  }
  const CliResult verify = cli("jobs '" + f.out.string() + "' verify", "watch_kill_verify");
  EXPECT_EQ(verify.code, 0) << verify.out;  // PRAGMA integrity_check among its checks
  EXPECT_EQ(verify.out.find("integrity"), std::string::npos) << verify.out;
}

/// 200 files dropped at once with 2 workers: 39 different sample soles, a scan of another sole
/// (as a scanner above it sees it: surface, floor, strays), 20 copies of the soles under other
/// names, 140 bad files of several kinds. The journal is checked row by row against the
/// folders.
TEST(Watch, TwoHundredFilesAtOnceEachEndOnceAndTheJournalMatchesTheFolders) {
  const Folders f = make_folders("watch_200");
  const fs::path drop_dir = f.root / "drop";  // made beside IN_DIR, then renamed in
  fs::create_directories(drop_dir);
  std::vector<fs::path> good;
  for (int i = 0; i < 39; ++i) good.push_back(make_sole(f.src, 0, 240 + i));
  for (int i = 0; i < 39; ++i) fs::copy_file(good[i], drop_dir / ("good" + std::to_string(i) + ".stl"));
  geometry::SampleOptions scanned;
  scanned.triangles = 20000;
  const Scan scan = simulate_scan(geometry::make_sample_sole(scanned), 3.0, 0.2, 2024);
  write(drop_dir / "good_scan.pcd", pcd(scan.points));
  for (int i = 0; i < 20; ++i) fs::copy_file(good[i], drop_dir / ("copy" + std::to_string(i) + ".stl"));
  const std::string sole_bytes = read_file(good[0]);
  for (int i = 0; i < 140; ++i) {
    const std::string n = std::to_string(i);
    switch (i % 4) {
      case 0: write(drop_dir / ("cut" + n + ".stl"), sole_bytes.substr(0, 84 + 50 * i)); break;
      case 1: write(drop_dir / ("empty" + n + ".obj"), ""); break;
      case 2: write(drop_dir / ("junk" + n + ".ply"), "ply\nformat nonsense " + n + "\n"); break;
      default: write(drop_dir / ("noise" + n + ".xyz"), "1 2 3\nnot a point " + n + "\n"); break;
    }
  }
  WatchProcess watcher(f.in, f.out, f.job, {"--workers", "2", "--settle-s", "0.5"}, f.err);
  for (const auto& name : names_in(drop_dir)) fs::rename(drop_dir / name, f.in / name);
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_200")) >= 200; }, 180))
      << read_file(f.err);
  EXPECT_EQ(watcher.stop(SIGTERM), 0);

  const Json rows = journal_rows(f.out, "watch_200");
  ASSERT_EQ(rows.size(), 200u);
  std::set<std::string> done_hashes, outputs;
  for (const auto& row : rows) {
    const std::string input = row["input"], status = row["status"], staged = row["staged"].is_string() ? row["staged"].get<std::string>() : "";
    SCOPED_TRACE(input + " " + status);
    if (input.rfind("good", 0) == 0 || input.rfind("copy", 0) == 0) {
      EXPECT_TRUE(status == "done" || status == "skipped");  // a copy may come before its original
    } else {
      EXPECT_EQ(status, "failed");
    }
    if (status == "done") {
      EXPECT_TRUE(done_hashes.insert(row["sha256"]).second) << "a file done twice";
      EXPECT_TRUE(outputs.insert(row["output"]).second);
      EXPECT_TRUE(fs::is_directory(f.out / row["output"].get<std::string>() / "programs"));
      EXPECT_TRUE(fs::exists(f.in / "done" / input));
    } else if (status == "skipped") {
      EXPECT_EQ(row["output"], "");
      EXPECT_TRUE(fs::exists(f.in / "done" / input));
    } else {
      EXPECT_EQ(row["output"], "");
      EXPECT_GE(row["exit_code"].get<int>(), 2);
      EXPECT_FALSE(row["message"].get<std::string>().empty());
      EXPECT_TRUE(fs::exists(f.in / "failed" / input));
      const std::string error = read_file(f.in / "failed" / (input + ".error.txt"));
      EXPECT_NE(error.find("exit code " + std::to_string(row["exit_code"].get<int>())), std::string::npos);
    }
  }
  EXPECT_EQ(done_hashes.size(), 40u);
  EXPECT_EQ(count_status(rows, "skipped"), 20);
  EXPECT_EQ(output_folders(f.out).size(), 40u);
  EXPECT_EQ(names_in(f.in / "done").size(), 60u);
  EXPECT_EQ(names_in(f.in / "failed", ".error.txt").size(), 140u);
  EXPECT_TRUE(names_in(f.out, ".tmp-job-").empty());
  EXPECT_EQ(cli("jobs '" + f.out.string() + "' verify", "watch_200_verify").code, 0);
}

TEST(Watch, AnOutputWriteFailureFailsThatJobCleanlyAndTheWatcherGoesOn) {
  const Folders f = make_folders("watch_full");
  const fs::path sole = make_sole(f.src, 2000);
  fs::copy_file(sole, f.in / "full_disk.stl");
  fs::copy_file(make_sole(f.src, 2400), f.in / "other.stl");
  WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "0.3"}, f.err,
                       {"SOLEPATH_WATCH_FAIL_OUTPUT=full_disk"});
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_full")) == 2; }, 60))
      << read_file(f.err);
  // Space is back: the same file under another name is served.
  drop(sole, f.in, "again.stl");
  ASSERT_TRUE(wait_for([&] { return count_ended(journal_rows(f.out, "watch_full")) == 3; }, 60))
      << read_file(f.err);
  EXPECT_EQ(watcher.stop(SIGTERM), 0);
  const Json rows = journal_rows(f.out, "watch_full");
  EXPECT_EQ(count_status(rows, "done"), 2) << rows.dump(1);
  EXPECT_EQ(count_status(rows, "failed"), 1) << rows.dump(1);
  for (const auto& row : rows) {
    if (row["status"] != "failed") continue;
    EXPECT_EQ(row["input"], "full_disk.stl");
    EXPECT_EQ(row["exit_code"], 3);
    EXPECT_NE(row["message"].get<std::string>().find("No space left"), std::string::npos);
  }
  EXPECT_EQ(output_folders(f.out).size(), 2u);
  EXPECT_TRUE(names_in(f.out, ".tmp-job-").empty());
  EXPECT_TRUE(fs::exists(f.in / "failed" / "full_disk.stl.error.txt"));
  EXPECT_EQ(cli("jobs '" + f.out.string() + "' verify", "watch_full_verify").code, 0);
}

TEST(Watch, SymlinkFifoOversizeAndNewlineNamesAreRefusedAndTheWatcherGoesOn) {
  const Folders f = make_folders("watch_refuse");
  const fs::path outside = make_sole(f.src, 2000);
  const std::string outside_bytes = read_file(outside);
  fs::create_symlink(outside, f.in / "link.stl");
  ASSERT_EQ(::mkfifo((f.in / "pipe.stl").c_str(), 0644), 0);
  fs::copy_file(make_sole(f.src, 2400), f.in / "big.stl");  // ~120 kB, over the limit below
  fs::copy_file(outside, f.in / "new\nline.stl");
  WatchProcess watcher(f.in, f.out, f.job, {"--settle-s", "0.3", "--max-bytes", "100000"}, f.err);
  ASSERT_TRUE(wait_for([&] { return read_file(f.out / "watch.log").find("new\\x0aline.stl") != std::string::npos; }, 10))
      << read_file(f.err);
  drop(outside, f.in, "good.stl");
  ASSERT_TRUE(wait_for([&] { return count_status(journal_rows(f.out, "watch_refuse"), "done") == 1; }, 60))
      << read_file(f.err);
  int code = -1;
  EXPECT_FALSE(watcher.exited(code)) << "the watcher stopped";
  EXPECT_EQ(watcher.stop(SIGTERM), 0);
  const std::string log = read_file(f.out / "watch.log");
  EXPECT_NE(log.find("refused 'link.stl': a symbolic link"), std::string::npos) << log;
  EXPECT_NE(log.find("refused 'pipe.stl': a FIFO"), std::string::npos) << log;
  EXPECT_NE(log.find("refused 'big.stl'"), std::string::npos) << log;
  EXPECT_NE(log.find("over --max-bytes"), std::string::npos) << log;
  EXPECT_NE(log.find("refused 'new\\x0aline.stl': control characters"), std::string::npos) << log;
  EXPECT_EQ(log.find("new\nline"), std::string::npos) << "a raw newline in the log";
  EXPECT_EQ(journal_rows(f.out, "watch_refuse").size(), 1u);  // only good.stl became a job
  EXPECT_TRUE(fs::is_symlink(f.in / "link.stl"));
  EXPECT_EQ(read_file(outside), outside_bytes);
  EXPECT_TRUE(fs::exists(f.in / "pipe.stl"));
}

TEST(Watch, ASecondWatcherOnTheSameFolderIsRefused) {
  const Folders f = make_folders("watch_lock");
  WatchProcess first(f.in, f.out, f.job, {}, f.err);
  ASSERT_TRUE(wait_for([&] { return read_file(f.out / "watch.log").find("watching") != std::string::npos; }, 10));
  const CliResult second = cli("watch '" + f.in.string() + "' -c '" + f.job.string() + "' -o '" +
                                   (f.root / "out2").string() + "'",
                               "watch_lock_second");
  EXPECT_NE(second.code, 0);
  EXPECT_NE(second.err.find("already watched"), std::string::npos) << second.err;
  EXPECT_EQ(first.stop(SIGINT), 0);
  // The lock went with its holder: a new watcher starts (and stops) normally.
  WatchProcess third(f.in, f.out, f.job, {}, f.err);
  ASSERT_TRUE(wait_for([&] { return count_lines(read_file(f.out / "watch.log")) >= 4; }, 10));
  EXPECT_EQ(third.stop(SIGTERM), 0);
}

}  // namespace
}  // namespace solepath::test
