// Interrupted runs (issue 10, Deliver 6; DESIGN.md exit codes): SIGINT and SIGTERM end a run on
// a large sole with 130 and 143, a one-line message, no temporary (NAME.tmp-PID) anywhere in
// OUT, and no partial program - OUT/programs/ empty or absent unless the run had finished. The
// signal is sent at moments chosen by what the run has written: while the mesh is read, while a
// big dump file is in flight (a temporary exists), and once the first program file exists.
#include "pipeline/run_cli.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/writers.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fcntl.h>
#include <optional>
#include <csignal>
#include <functional>
#include <spawn.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kJob = R"(robot: paper2014
orient:
  up: "+z"
  toe: "+x"
resample:
  spacing_mm: 1
frames:
  spin: fixed
cell:
  part_pose: [300, 0, 200, 90, 0, 0]
)";

/// A 1,000,000-triangle sole (50 MB of STL) and the job: a run with --dump takes seconds and
/// writes files of tens of MB, so there is time to interrupt it in each phase. One per test (ctest
/// runs the tests in parallel processes), removed with the test's outputs.
struct LargeSole {
  fs::path mesh, job;
};

LargeSole make_large_sole(const fs::path& dir) {
  geometry::SampleOptions options;
  options.shape = "classic";
  options.triangles = 1'000'000;
  io::write_file_atomic(dir / "large.stl",
                        io::stl_binary(geometry::make_sample_sole(options).mesh, "large"));
  std::ofstream(dir / "job.yaml") << kJob;
  return LargeSole{dir / "large.stl", dir / "job.yaml"};
}

std::vector<fs::path> temporaries_under(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->path().filename().string().find(".tmp-") != std::string::npos) found.push_back(it->path());
  }
  return found;
}

bool has_program_file(const fs::path& out) {
  std::error_code ec;
  return fs::is_directory(out / "programs", ec) && !fs::is_empty(out / "programs", ec);
}

struct Outcome {
  int code = -1;          ///< exit code; -1 when killed by a signal (not handled)
  std::string err;
  bool signalled = false; ///< the signal was sent before the run ended
};

/// Starts `solepath run` on the large sole, waits until `ready(OUT)` (polled every 0.2 ms, at
/// most 60 s), sends `signal_number` and waits for the exit.
Outcome interrupt_run(const LargeSole& sole, const fs::path& out, int signal_number,
                      const std::function<bool(const fs::path&)>& ready) {
  const fs::path err_file = out.parent_path() / (out.filename().string() + ".err");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::vector<std::string> args = {SOLEPATH_BINARY, "run", sole.mesh.string(), "-c",
                                         sole.job.string(), "-o", out.string(), "--dump"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  Outcome outcome;
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << argv[0];
    return outcome;
  }
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  bool ended = false;
  while (Clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ended = true;
      break;
    }
    if (ready(out)) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  if (!ended) {
    outcome.signalled = true;
    kill(pid, signal_number);
    waitpid(pid, &status, 0);
  }
  outcome.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.err = read_file(err_file);
  return outcome;
}

/// What must hold after any interruption.
void expect_clean(const Outcome& outcome, const fs::path& out, int signal_number) {
  ASSERT_TRUE(outcome.signalled) << "the run ended before the moment came: " << outcome.err;
  const auto temporaries = temporaries_under(out);
  EXPECT_TRUE(temporaries.empty()) << temporaries.front();
  if (outcome.code == 0) {
    // The signal came as the run was finishing: then every program is there, whole.
    const auto report = nlohmann::json::parse(read_file(out / "report.json"));
    for (const auto& set : report["programs"]) {
      for (const auto& file : set["files"]) EXPECT_TRUE(fs::exists(out / file.get<std::string>()));
    }
    return;
  }
  EXPECT_EQ(outcome.code, 128 + signal_number) << outcome.err;
  EXPECT_FALSE(has_program_file(out)) << "a program of an interrupted run was left";
  const std::string last = outcome.err.substr(outcome.err.rfind('\n', outcome.err.size() - 2) + 1);
  EXPECT_EQ(last, std::string("run: interrupted (") + (signal_number == SIGINT ? "SIGINT" : "SIGTERM") +
                      "); temporaries and unfinished programs removed\n")
      << outcome.err;
}

class Interrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir(std::string("interrupt_") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  const LargeSole& sole() {
    if (!sole_) sole_ = make_large_sole(dir_);
    return *sole_;
  }
  fs::path dir_;
  std::optional<LargeSole> sole_;
};

TEST_F(Interrupt, SigintWhileTheMeshIsRead) {
  const fs::path out = dir_ / "out";
  const LargeSole& files = sole();
  const auto start = Clock::now();
  // import of 50 MB takes about 2 s here; 0.3 s in, it is reading. The output folder is made
  // after the handlers are installed and before the import, so its existence says the run has
  // started (a sanitizer build takes longer than 0.3 s to reach main).
  const Outcome o = interrupt_run(files, out, SIGINT, [&](const fs::path& where) {
    return fs::exists(where) && Clock::now() - start > std::chrono::milliseconds(300);
  });
  expect_clean(o, out, SIGINT);
  EXPECT_EQ(o.code, 130);
}

TEST_F(Interrupt, SigtermWhileADumpFileIsInFlight) {
  const fs::path out = dir_ / "out";
  // The imported mesh's dump (24 MB of PLY) is written through a temporary: signal the moment it
  // exists, so the handler has one to remove.
  const Outcome o = interrupt_run(sole(), out, SIGTERM, [](const fs::path& o_dir) {
    for (const fs::path& t : temporaries_under(o_dir)) {
      if (t.filename().string().rfind("mesh.ply.tmp-", 0) == 0) return true;
    }
    return false;
  });
  expect_clean(o, out, SIGTERM);
  EXPECT_EQ(o.code, 143);
}

TEST_F(Interrupt, SigintOnceTheFirstProgramIsWritten) {
  const fs::path out = dir_ / "out";
  const Outcome o = interrupt_run(sole(), out, SIGINT, has_program_file);
  expect_clean(o, out, SIGINT);
  RecordProperty("outcome", o.code == 0 ? "finished before the signal" : "interrupted");
}

TEST_F(Interrupt, AFinishedRunKeepsItsPrograms) {
  // The guard is released when the run returns: its programs are not unfinished any more. (Run in
  // process: the registry is the one the executable uses.)
  const fs::path& dir = dir_;
  io::guard_unfinished_outputs(dir / "programs");
  io::write_file_atomic(dir / "programs" / "a.src", "DEF a()\nEND\n");
  io::write_file_atomic(dir / "report.json", "{}\n");
  io::release_unfinished_outputs();
  io::remove_unfinished_outputs();
  EXPECT_TRUE(fs::exists(dir / "programs" / "a.src"));
  // While guarded, a program file written is removed with its folder; other files stay.
  io::guard_unfinished_outputs(dir / "programs2");
  io::write_file_atomic(dir / "programs2" / "b.src", "DEF b()\nEND\n");
  io::write_file_atomic(dir / "path.csv", "i\n");
  io::remove_unfinished_outputs();
  EXPECT_FALSE(fs::exists(dir / "programs2" / "b.src"));
  EXPECT_FALSE(fs::exists(dir / "programs2"));
  EXPECT_TRUE(fs::exists(dir / "path.csv"));
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  io::release_unfinished_outputs();
}

}  // namespace
}  // namespace solepath::test
