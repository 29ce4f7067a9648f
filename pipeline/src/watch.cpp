// `solepath watch IN_DIR -c JOB -o OUT_DIR` and `solepath jobs OUT_DIR` (docs/watch.md).
//
// The main thread watches IN_DIR (inotify, and a rescan every second so nothing is missed after
// an overflow), decides when a file is complete (renamed in, or size and mtime unchanged for
// --settle-s), moves it into IN_DIR/.work/ID/ under a safe name (rename never follows a link;
// from there on nobody else can swap it) and hands it to the workers through a bounded queue.
// A worker hashes it, checks the journal (exactly once), runs the chain into OUT_DIR/.tmp-job-ID
// and renames that into place; a failure leaves no output folder and moves the input to failed/.
// SIGINT and SIGTERM are blocked in every thread and read from a signalfd by the main loop.
#include "exit_code.hpp"
#include "journal.hpp"
#include "run_stage.hpp"
#include "stages/names.hpp"

#include "solepath/io/dump_readers.hpp"
#include "solepath/io/error.hpp"
#include "solepath/io/robot_file.hpp"
#include "solepath/io/sha256.hpp"
#include "solepath/io/writers.hpp"
#include "solepath/pipeline/commands.hpp"

#include <nlohmann/json.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/file.h>
#include <sys/inotify.h>
#include <sys/signalfd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

extern char** environ;

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::array<std::string_view, 3> kIgnoredSuffixes{".part", ".tmp", ".crdownload"};
constexpr const char* kLockName = ".solepath-watch.lock";
constexpr const char* kWorkName = ".work";
constexpr std::uintmax_t kLogRotateBytes = 10u << 20;

std::string now_iso() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

bool has_control(std::string_view name) {
  return std::any_of(name.begin(), name.end(),
                     [](unsigned char c) { return c < 0x20 || c == 0x7f; });
}

/// The name as it can be printed: control characters, backslashes and bytes above 0x7e as \xNN.
std::string escaped(std::string_view name) {
  std::string out;
  for (unsigned char c : name) {
    if (c < 0x20 || c >= 0x7f || c == '\\') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

/// A name safe in any path: letters, digits, '.', '-', '_'; everything else '_'; never hidden.
std::string safe_name(std::string_view name) {
  std::string out;
  for (unsigned char c : name) out += std::isalnum(c) || c == '.' || c == '-' || c == '_' ? static_cast<char>(c) : '_';
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  if (out.size() > 120) out = out.substr(0, 60) + out.substr(out.size() - 60);
  return out;
}


bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

bool ignored_name(const std::string& name) {
  if (name.empty() || name[0] == '.') return true;
  const std::string low = lower_case(name);
  return std::any_of(kIgnoredSuffixes.begin(), kIgnoredSuffixes.end(),
                     [&](std::string_view s) { return ends_with(low, s); });
}

bool mesh_name(const std::string& name) { return is_input_file_name(name); }

/// `dir/name`, or `dir/STEM-2EXT`, `-3`, ... : the first that does not exist.
fs::path unique_path(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  fs::path candidate = dir / name;
  const fs::path p(name);
  const std::string stem = p.has_extension() ? p.stem().string() : name;
  const std::string ext = p.has_extension() ? p.extension().string() : "";
  for (int k = 2; fs::symlink_status(candidate, ec).type() != fs::file_type::not_found; ++k) {
    candidate = dir / (stem + "-" + std::to_string(k) + ext);
  }
  return candidate;
}

/// Log lines with a time stamp to stderr and OUT_DIR/watch.log (rotated to watch.log.1 by size).
class Log {
 public:
  explicit Log(fs::path file) : file_(std::move(file)) {}
  void line(const std::string& text) {
    const std::string full = now_iso() + " " + text + "\n";
    const std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << full << std::flush;
    std::error_code ec;
    if (fs::file_size(file_, ec) > kLogRotateBytes && !ec) {
      fs::rename(file_, fs::path(file_.string() + ".1"), ec);
    }
    std::ofstream(file_, std::ios::app) << full;
  }

 private:
  fs::path file_;
  std::mutex mutex_;
};

struct Job {
  JobRow row;
  std::string raw_name;  ///< the name it had in IN_DIR (only to put it back on a stop)
  fs::path staged;       ///< IN_DIR/.work/ID/SAFE
};

/// A bounded queue of jobs; pop() waits and returns false once closed.
class JobQueue {
 public:
  explicit JobQueue(std::size_t capacity)
      : capacity_(capacity), room_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;
  bool full() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return jobs_.size() >= capacity_;
  }
  void push(Job job) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    ready_.notify_one();
  }
  /// Takes the next job; a space has opened, so the main loop is woken (`room_fd`) to refill.
  bool pop(Job& job) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return closed_ || !jobs_.empty(); });
    if (closed_) return false;
    job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    const std::uint64_t one = 1;
    if (room_fd_ >= 0) [[maybe_unused]] const ssize_t n = ::write(room_fd_, &one, sizeof one);
    return true;
  }
  int room_fd() const { return room_fd_; }
  ~JobQueue() {
    if (room_fd_ >= 0) ::close(room_fd_);
  }
  /// Closes the queue and returns the jobs no worker has started.
  std::deque<Job> close() {
    std::deque<Job> left;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
      left.swap(jobs_);
    }
    ready_.notify_all();
    return left;
  }

 private:
  std::size_t capacity_;
  int room_fd_;
  std::deque<Job> jobs_;
  bool closed_ = false;
  std::mutex mutex_;
  std::condition_variable ready_;
};

/// The sha256 of every file in FOLDER/programs as {"programs/NAME": hash}.
Json program_hashes(const fs::path& folder) {
  Json hashes = Json::object();
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder / "programs", ec)) {
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    hashes["programs/" + f.filename().string()] = io::sha256_hex(io::read_file_bytes(f));
  }
  return hashes;
}

/// The file's bytes through a descriptor that refuses links and anything but a regular file.
std::string read_regular(const fs::path& file, long long max_bytes) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw io::FileError("cannot open the input (" + std::string(std::strerror(errno)) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw io::FileError("not a regular file");
  }
  if (st.st_size > max_bytes) {
    ::close(fd);
    throw io::FileError(std::to_string(st.st_size) + " bytes, over --max-bytes " + std::to_string(max_bytes));
  }
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

class Watcher {
 public:
  Watcher(const WatchRequest& request, Journal& journal, Log& log, std::string config_hash,
          std::string robot, std::string tool)
      : request_(request), in_(request.in_dir), out_(request.out), work_(in_ / kWorkName),
        done_(in_ / "done"), failed_(in_ / "failed"), journal_(journal), log_(log),
        config_hash_(std::move(config_hash)), robot_(std::move(robot)), tool_(std::move(tool)),
        queue_(static_cast<std::size_t>(std::max(1, request.workers)) * 4) {}

  /// Rows a crash left queued or running: half-made output removed, then run again.
  void recover() {
    for (JobRow row : journal_.list()) {
      std::error_code ec;
      if (row.status != "queued" && row.status != "running") {
        // Ended, but a crash came before its input left .work/: finish the move.
        const fs::path left = staged_file(row.id);
        if (!left.empty()) {
          const fs::path moved = move_input(left, row.status == "failed" ? failed_ : done_, row);
          if (row.status == "failed" && !fs::exists(moved.string() + ".error.txt")) {
            io::write_file_atomic(fs::path(moved.string() + ".error.txt"),
                                  escaped(row.message) + "\nexit code " + std::to_string(row.exit_code) + "\n");
          }
          journal_.update(row);
        }
        continue;
      }
      fs::remove_all(temp_folder(row.id), ec);
      const fs::path staged = staged_file(row.id);
      if (row.status == "running" && !row.output.empty() && fs::is_directory(out_ / row.output, ec)) {
        // Renamed into place, but the journal was not told: the output is complete.
        row.programs = program_hashes(out_ / row.output).dump();
        row.status = "done";
        row.exit_code = 0;
        row.finished_at = now_iso();
        row.message = "recovered after a restart";
        if (!staged.empty()) move_input(staged, done_, row);
        journal_.update(row);
        log_.line("watch: job " + std::to_string(row.id) + " " + row.input + ": recovered as done");
        continue;
      }
      row.output.clear();
      if (staged.empty()) {
        if (row.status == "queued") {
          journal_.remove(row.id);  // never started, and its input was never moved
        } else {
          row.status = "failed";
          row.exit_code = kExitInputFile;
          row.finished_at = now_iso();
          row.message = "interrupted, and its input is gone";
          journal_.update(row);
        }
        fs::remove_all(work_ / std::to_string(row.id), ec);
        continue;
      }
      log_.line("watch: job " + std::to_string(row.id) + " " + row.input + ": " + row.status +
                " when the last watcher stopped; run again from the start");
      row.status = "queued";
      row.started_at.clear();
      journal_.update(row);
      recovered_.push_back(Job{row, "", staged});
    }
  }

  int run(int signal_fd) {
    const int inotify_fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (inotify_fd < 0 ||
        ::inotify_add_watch(inotify_fd, in_.c_str(),
                            IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_MODIFY | IN_ATTRIB) < 0) {
      log_.line("watch: inotify unavailable (" + std::string(std::strerror(errno)) +
                "); rescanning every second");
    }
    std::vector<std::thread> workers;
    for (int i = 0; i < std::max(1, request_.workers); ++i) workers.emplace_back([this] { work(); });
    log_.line("watch: watching " + escaped(in_.string()) + " -> " + escaped(out_.string()) + " (" +
              std::to_string(std::max(1, request_.workers)) + " workers, config " +
              config_hash_.substr(0, 8) + ")");
    scan();
    auto last_scan = Clock::now();
    bool stop = false;
    while (!stop) {
      while (!recovered_.empty() && !queue_.full()) {
        queue_.push(std::move(recovered_.front()));
        recovered_.pop_front();
      }
      std::array<pollfd, 3> fds{pollfd{signal_fd, POLLIN, 0}, pollfd{queue_.room_fd(), POLLIN, 0},
                                pollfd{inotify_fd, POLLIN, 0}};
      ::poll(fds.data(), inotify_fd >= 0 ? 3 : 2, 200);
      if (fds[1].revents & POLLIN) {
        std::uint64_t count = 0;
        [[maybe_unused]] const ssize_t n = ::read(queue_.room_fd(), &count, sizeof count);
      }
      if (fds[0].revents & POLLIN) {
        signalfd_siginfo info{};
        if (::read(signal_fd, &info, sizeof info) == sizeof info) {
          log_.line(std::string("watch: ") + (info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM") +
                    ": no new files; finishing the running jobs");
        }
        stop = true;
        break;
      }
      if (inotify_fd >= 0 && (fds[2].revents & POLLIN)) read_events(inotify_fd);
      if (Clock::now() - last_scan > std::chrono::seconds(1)) {
        scan();
        last_scan = Clock::now();
      }
      take_settled();
    }
    // Jobs not started go back into IN_DIR (and out of the journal); the running ones finish.
    for (Job& job : queue_.close()) put_back(job);
    for (Job& job : recovered_) put_back(job);
    for (auto& t : workers) t.join();
    if (inotify_fd >= 0) ::close(inotify_fd);
    log_.line("watch: stopped");
    return kExitDone;
  }

 private:
  struct Candidate {
    off_t size = -1;
    timespec mtime{};
    Clock::time_point stable_since;
    bool moved_in = false;
  };

  fs::path temp_folder(std::int64_t id) const { return out_ / (".tmp-job-" + std::to_string(id)); }

  /// The one file in IN_DIR/.work/ID/, or empty.
  fs::path staged_file(std::int64_t id) const {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(work_ / std::to_string(id), ec)) return entry.path();
    return {};
  }

  void read_events(int fd) {
    alignas(inotify_event) char buffer[16384];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n <= 0) return;
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        if (event->mask & IN_Q_OVERFLOW) {
          scan();
          continue;
        }
        if (event->len == 0) continue;
        consider(event->name, (event->mask & IN_MOVED_TO) != 0);
      }
    }
  }

  void scan() {
    DIR* dir = ::opendir(in_.c_str());
    if (!dir) return;
    std::set<std::string> present;
    while (const dirent* entry = ::readdir(dir)) {
      present.insert(entry->d_name);
    }
    ::closedir(dir);
    for (const auto& name : present) consider(name, false);
    for (auto it = refused_.begin(); it != refused_.end();) {
      it = present.count(it->first) ? std::next(it) : refused_.erase(it);
    }
  }

  /// Logs a refusal once per name and kind.
  void refuse(const std::string& name, const std::string& why) {
    candidates_.erase(name);
    auto& said = refused_[name];
    if (said == why) return;
    said = why;
    log_.line("watch: refused '" + escaped(name) + "': " + why);
  }

  void consider(const std::string& name, bool moved_in) {
    if (ignored_name(name) || name == "done" || name == "failed") return;
    struct stat st {};
    if (::lstat((in_ / name).c_str(), &st) != 0) {
      candidates_.erase(name);
      return;
    }
    if (S_ISLNK(st.st_mode)) return refuse(name, "a symbolic link (left where it is, not read)");
    if (S_ISFIFO(st.st_mode)) return refuse(name, "a FIFO (left where it is, not read)");
    if (S_ISDIR(st.st_mode)) return refuse(name, "a folder (left where it is)");
    if (!S_ISREG(st.st_mode)) return refuse(name, "not a regular file (left where it is)");
    if (has_control(name)) return refuse(name, "control characters in the name (left where it is)");
    if (!mesh_name(name)) return refuse(name, "not a mesh or scan file name (left where it is)");
    if (st.st_size > request_.max_bytes) {
      return refuse(name, std::to_string(st.st_size) + " bytes, over --max-bytes " +
                              std::to_string(request_.max_bytes) + " (left where it is)");
    }
    refused_.erase(name);
    auto [it, fresh] = candidates_.try_emplace(name);
    Candidate& c = it->second;
    if (fresh || c.size != st.st_size || c.mtime.tv_sec != st.st_mtim.tv_sec ||
        c.mtime.tv_nsec != st.st_mtim.tv_nsec) {
      c.size = st.st_size;
      c.mtime = st.st_mtim;
      c.stable_since = Clock::now();
    }
    c.moved_in = c.moved_in || moved_in;
  }

  void take_settled() {
    const auto settle = std::chrono::duration<double>(request_.settle_s);
    for (auto it = candidates_.begin(); it != candidates_.end();) {
      const std::string name = it->first;
      consider(name, false);  // refreshes size and time, or drops it
      auto now = candidates_.find(name);
      if (now == candidates_.end()) {
        it = candidates_.upper_bound(name);
        continue;
      }
      const bool settled = now->second.moved_in || Clock::now() - now->second.stable_since >= settle;
      if (!settled || queue_.full()) {
        it = std::next(now);
        continue;
      }
      take(name, now->second);
      it = candidates_.erase(now);
    }
  }

  /// Moves the complete file into IN_DIR/.work/ID/ and queues it.
  void take(const std::string& name, const Candidate& c) {
    JobRow row;
    row.input = escaped(name);
    row.size = c.size;
    row.seen_at = now_iso();
    row.version = version();
    row.config_hash = config_hash_;
    row.robot = robot_;
    row.tool = tool_;
    row.status = "queued";
    row.id = journal_.insert(row);
    const fs::path dir = work_ / std::to_string(row.id);
    std::error_code ec;
    fs::create_directories(dir, ec);
    const fs::path staged = dir / safe_name(name);
    if (::rename((in_ / name).c_str(), staged.c_str()) != 0) {
      log_.line("watch: '" + escaped(name) + "' went away before it was taken");
      journal_.remove(row.id);
      fs::remove_all(dir, ec);
      return;
    }
    row.staged = fs::relative(staged, in_, ec).string();
    journal_.update(row);
    log_.line("watch: job " + std::to_string(row.id) + " " + row.input + ": queued (" +
              std::to_string(c.size) + " bytes)");
    queue_.push(Job{row, name, staged});
  }

  void put_back(Job& job) {
    std::error_code ec;
    const fs::path back = job.raw_name.empty() ? unique_path(in_, job.staged.filename().string())
                                               : in_ / job.raw_name;
    if (fs::symlink_status(back, ec).type() == fs::file_type::not_found &&
        ::rename(job.staged.c_str(), back.c_str()) == 0) {
      journal_.remove(job.row.id);
      fs::remove_all(work_ / std::to_string(job.row.id), ec);
    }
    // Otherwise the row stays queued and the next watcher runs it from .work/.
  }

  /// Moves the staged input into done/ or failed/ under its safe name; returns the new path.
  fs::path move_input(const fs::path& staged, const fs::path& dir, JobRow& row) {
    const std::lock_guard<std::mutex> lock(names_mutex_);
    std::error_code ec;
    const fs::path target = unique_path(dir, staged.filename().string());
    fs::rename(staged, target, ec);
    fs::remove_all(staged.parent_path(), ec);
    row.staged = ec ? row.staged : fs::relative(target, in_, ec).string();
    return target;
  }

  void work() {
    Job job;
    while (queue_.pop(job)) {
      try {
        process(job);
      } catch (const std::exception& e) {
        // The journal or the file system failed under the job: say so; the others go on.
        log_.line("watch: job " + std::to_string(job.row.id) + ": " + e.what());
      }
    }
  }

  void process(Job& job) {
    JobRow& row = job.row;
    const std::string label = "watch: job " + std::to_string(row.id) + " " + row.input;
    const auto start = Clock::now();
    std::string bytes_error;
    try {
      const std::string bytes = read_regular(job.staged, request_.max_bytes);
      row.sha256 = io::sha256_hex(bytes);
      row.size = static_cast<std::int64_t>(bytes.size());
    } catch (const std::exception& e) {
      bytes_error = e.what();
    }
    if (!bytes_error.empty()) {
      fail(job, kExitInputFile, bytes_error, {});
      log_.line(label + ": failed (exit 3): " + bytes_error);
      return;
    }
    // One job per file hash at a time: a copy waits for the first and is then skipped.
    const std::string key = row.sha256 + row.config_hash;
    std::unique_lock<std::mutex> flight(flight_mutex_);
    flight_cv_.wait(flight, [&] { return in_flight_.count(key) == 0; });
    if (!request_.reprocess && journal_.done_before(row.sha256, row.config_hash)) {
      flight.unlock();
      row.status = "skipped";
      row.exit_code = 0;
      row.finished_at = now_iso();
      row.message = "already done with this config (same sha256)";
      journal_.update(row);  // first: a crash before the move is finished at the restart
      move_input(job.staged, done_, row);
      journal_.update(row);
      log_.line(label + ": skipped, already done with this config");
      return;
    }
    in_flight_.insert(key);
    flight.unlock();
    struct Landed {
      Watcher& w;
      const std::string& key;
      ~Landed() {
        {
          const std::lock_guard<std::mutex> lock(w.flight_mutex_);
          w.in_flight_.erase(key);
        }
        w.flight_cv_.notify_all();
      }
    } landed{*this, key};
    row.status = "running";
    row.started_at = now_iso();
    journal_.update(row);
    const fs::path temp = temp_folder(row.id);
    std::error_code ec;
    fs::remove_all(temp, ec);
    std::ostringstream chain_log;
    ChainRequest chain;
    chain.mesh = job.staged.string();
    chain.out = temp;
    chain.log = &chain_log;
    chain.load_config = [this] {
      auto overrides = request_.overrides;
      if (request_.robot) overrides.push_back("robot=" + *request_.robot);
      return load_job(request_.job, overrides);
    };
    const int code = run_chain(chain);
    Json report = Json::object();
    try {
      report = Json::parse(io::read_file_bytes(temp / "report.json"));
    } catch (const std::exception&) {
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f s",
                  std::chrono::duration<double>(Clock::now() - start).count());
    if (code != 0) {
      std::string message = report.contains(names::kErrorKey) && report[names::kErrorKey].is_string()
                                ? report[names::kErrorKey].get<std::string>()
                                : "failed";
      fail(job, code, message, report);
      fs::remove_all(temp, ec);
      log_.line(label + ": failed (exit " + std::to_string(code) + ", " + seconds + "): " + escaped(message));
      return;
    }
    try {
      // Test hook (docs/watch.md): a job whose input name contains $SOLEPATH_WATCH_FAIL_OUTPUT
      // fails to write its output as on a full disk.
      const char* fail_output = std::getenv("SOLEPATH_WATCH_FAIL_OUTPUT");
      if (fail_output && *fail_output && job.staged.filename().string().find(fail_output) != std::string::npos) {
        throw io::FileError((temp / "log.txt").string() + ": No space left on device (test hook)");
      }
      io::write_file_atomic(temp / "log.txt", chain_log.str());
      row.programs = program_hashes(temp).dump();
      {
        const std::lock_guard<std::mutex> lock(names_mutex_);
        const fs::path stem = fs::path(job.staged.filename()).stem();
        const fs::path target = unique_path(
            out_, stem.string() + "-" + row.sha256.substr(0, 8) + "-" + row.config_hash.substr(0, 8));
        row.output = target.filename().string();
        journal_.update(row);  // still running; a restart finds the folder if the rename lands
        fs::rename(temp, target);
      }
    } catch (const std::exception& e) {
      fs::remove_all(temp, ec);
      if (!row.output.empty()) fs::remove_all(out_ / row.output, ec);
      row.output.clear();
      row.programs.clear();
      fail(job, kExitInputFile, std::string("writing the output: ") + e.what(), report);
      log_.line(label + ": failed (exit 3): writing the output: " + e.what());
      return;
    }
    row.status = "done";
    row.exit_code = 0;
    row.finished_at = now_iso();
    row.message.clear();
    move_input(job.staged, done_, row);
    journal_.update(row);
    log_.line(label + ": done -> " + row.output + " (" + seconds + ")");
    if (request_.on_done) run_on_done(label, out_ / row.output);
  }

  /// failed/SAFE, failed/SAFE.error.txt (the error and the exit code), failed/SAFE.report.json.
  void fail(Job& job, int code, const std::string& message, const Json& report) {
    JobRow& row = job.row;
    row.status = "failed";
    row.exit_code = code;
    row.message = message.substr(0, message.find('\n'));
    // The error names the staged copy (IN_DIR/.work/ID/SAFE): say the name it arrived with.
    const std::string staged = job.staged.string();
    for (auto at = row.message.find(staged); at != std::string::npos; at = row.message.find(staged, at)) {
      row.message.replace(at, staged.size(), row.input);
      at += row.input.size();
    }
    row.finished_at = now_iso();
    row.output.clear();
    journal_.update(row);  // first: a crash before the move is finished at the restart
    std::error_code ec;
    fs::create_directories(failed_, ec);
    const fs::path moved = move_input(job.staged, failed_, row);
    try {
      io::write_file_atomic(fs::path(moved.string() + ".error.txt"),
                            escaped(row.message) + "\nexit code " + std::to_string(code) + "\n");
      if (!report.empty()) io::write_file_atomic(fs::path(moved.string() + ".report.json"), report.dump(2) + "\n");
    } catch (const std::exception& e) {
      log_.line("watch: job " + std::to_string(row.id) + ": " + e.what());
    }
    journal_.update(row);
  }

  void run_on_done(const std::string& label, const fs::path& folder) {
    const std::string script = *request_.on_done + " \"$1\"";
    std::vector<std::string> args{"/bin/sh", "-c", script, "sh", folder.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, "/bin/sh", nullptr, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (spawned != 0) {
      log_.line(label + ": --on-done could not start");
      return;
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    log_.line(label + ": --on-done exit " + std::to_string(code));
  }

  const WatchRequest& request_;
  fs::path in_, out_, work_, done_, failed_;
  Journal& journal_;
  Log& log_;
  std::string config_hash_, robot_, tool_;
  JobQueue queue_;
  std::deque<Job> recovered_;
  std::map<std::string, Candidate> candidates_;
  std::map<std::string, std::string> refused_;
  std::mutex names_mutex_;
  std::mutex flight_mutex_;
  std::condition_variable flight_cv_;
  std::set<std::string> in_flight_;  ///< sha256 + config hash of the jobs running
};

std::string row_json_text(const JobRow& r, int indent) {
  Json j = Json::object();
  j["id"] = r.id;
  j["input"] = r.input;
  j["sha256"] = r.sha256;
  j["size"] = r.size;
  j["seen_at"] = r.seen_at;
  j["started_at"] = r.started_at;
  j["finished_at"] = r.finished_at;
  j["version"] = r.version;
  j["config_hash"] = r.config_hash;
  j["robot"] = r.robot;
  j["tool"] = r.tool;
  j["status"] = r.status;
  j["exit_code"] = r.exit_code;
  j["message"] = r.message;
  j["output"] = r.output;
  Json programs = Json::object();
  if (!r.programs.empty()) programs = Json::parse(r.programs, nullptr, false);
  j["programs"] = programs.is_discarded() ? Json::object() : programs;
  j["staged"] = r.staged;
  return j.dump(indent);
}

}  // namespace

int run_watch(const WatchRequest& request) {
  std::string config_hash, robot, tool;
  try {
    std::vector<std::string> overrides = request.overrides;
    if (request.robot) overrides.push_back("robot=" + *request.robot);
    const JobConfig config = load_job(request.job, overrides);
    io::load_robot(config.robot);
    const Json effective = Json::parse(effective_config_json(config));
    config_hash = io::sha256_hex(effective.dump());  // as export writes it into the programs
    robot = config.robot;
    tool = effective.contains("tool") ? effective["tool"].dump() : "";
  } catch (const std::exception& e) {
    std::cerr << "config: " << e.what() << "\n";
    return exit_code_for(e);
  }
  if (request.workers < 1 || request.settle_s < 0 || request.max_bytes < 1) {
    std::cerr << "watch: --workers and --max-bytes must be at least 1, --settle-s not negative\n";
    return kExitUsage;
  }
  const fs::path in = request.in_dir, out = request.out;
  std::error_code ec;
  struct stat st {};
  if (::lstat(in.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    std::cerr << "watch: " << in.string() << ": not a folder\n";
    return kExitInputFile;
  }
  fs::create_directories(out, ec);
  fs::create_directories(in / "done", ec);
  fs::create_directories(in / "failed", ec);
  fs::create_directories(in / kWorkName, ec);
  if (ec || !fs::is_directory(out)) {
    std::cerr << "watch: cannot create the folders (" << ec.message() << ")\n";
    return kExitInputFile;
  }
  // One watcher per IN_DIR: flock, which the kernel releases when its holder dies.
  const int lock_fd = ::open((in / kLockName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (lock_fd < 0 || ::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    std::cerr << "watch: " << in.string() << " is already watched by another process ("
              << kLockName << " is locked)\n";
    if (lock_fd >= 0) ::close(lock_fd);
    return kExitInputFile;
  }
  // SIGINT and SIGTERM: blocked in every thread (the workers inherit the mask), read by the loop.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  const int signal_fd = ::signalfd(-1, &signals, SFD_CLOEXEC);
  Log log(out / "watch.log");
  try {
    Journal journal(out / "journal.sqlite", true);
    Watcher watcher(request, journal, log, config_hash, robot, tool);
    watcher.recover();
    const int code = watcher.run(signal_fd);
    ::close(signal_fd);
    ::close(lock_fd);
    return code;
  } catch (const std::exception& e) {
    log.line(std::string("watch: ") + e.what());
    ::close(lock_fd);
    return kExitInputFile;
  }
}

int jobs_command(const JobsRequest& request) {
  const fs::path out = request.out;
  const fs::path file = out / "journal.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    std::cerr << "jobs: " << file.string() << ": no journal\n";
    return kExitInputFile;
  }
  try {
    Journal journal(file, false);
    const auto& action = request.action;
    if (action.empty()) {
      const auto rows = journal.list(request.status, request.since);
      if (request.json) {
        std::cout << "[";
        for (std::size_t i = 0; i < rows.size(); ++i) std::cout << (i ? ",\n " : "\n ") << row_json_text(rows[i], -1);
        std::cout << (rows.empty() ? "]\n" : "\n]\n");
      } else {
        std::cout << "id\tstatus\texit\tseen_at\tinput\toutput\tmessage\n";
        for (const auto& r : rows) {
          std::cout << r.id << "\t" << r.status << "\t" << r.exit_code << "\t" << r.seen_at << "\t"
                    << r.input << "\t" << escaped(r.output) << "\t" << escaped(r.message) << "\n";
        }
      }
      return kExitDone;
    }
    if (action[0] == "show" && action.size() == 2) {
      std::int64_t id = 0;
      try {
        id = std::stoll(action[1]);
      } catch (const std::exception&) {
        std::cerr << "jobs show: '" << escaped(action[1]) << "' is not a job id\n";
        return kExitUsage;
      }
      const auto row = journal.get(id);
      if (!row) {
        std::cerr << "jobs show: no job " << id << "\n";
        return kExitInputFile;
      }
      std::cout << row_json_text(*row, 2) << "\n";
      return kExitDone;
    }
    if (action[0] == "verify" && action.size() == 1) {
      int bad = 0, checked = 0;
      const std::string integrity = journal.integrity_check();
      if (integrity != "ok") {
        std::cout << "journal: integrity_check: " << integrity << "\n";
        ++bad;
      }
      for (const auto& r : journal.list("done")) {
        const Json programs = r.programs.empty() ? Json::object() : Json::parse(r.programs, nullptr, false);
        if (programs.is_discarded() || r.output.empty() || !fs::is_directory(out / r.output, ec)) {
          std::cout << "job " << r.id << ": output folder '" << escaped(r.output) << "' missing\n";
          ++bad;
          continue;
        }
        for (auto it = programs.begin(); it != programs.end(); ++it) {
          ++checked;
          std::string hash;
          try {
            hash = io::sha256_hex(io::read_file_bytes(out / r.output / it.key()));
          } catch (const std::exception&) {
            hash = "missing";
          }
          if (hash != it.value().get<std::string>()) {
            std::cout << "job " << r.id << ": " << escaped(r.output) << "/" << it.key() << ": "
                      << (hash == "missing" ? "missing" : "sha256 differs from the journal") << "\n";
            ++bad;
          }
        }
      }
      std::cout << "verify: " << checked << " programs checked, " << bad << " problems\n";
      return bad ? 1 : kExitDone;
    }
    std::cerr << "jobs: unknown action (use: jobs OUT_DIR, jobs OUT_DIR show ID, jobs OUT_DIR verify)\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "jobs: " << e.what() << "\n";
    return exit_code_for(e);
  }
}

}  // namespace solepath::pipeline
