// run-batch: many soles on a pool of threads, one folder per sole, a summary CSV, the worst exit
// code, a failing file that stops nothing, and per-file logs that never interleave.
#include "pipeline/run_cli.hpp"

#include "solepath/io/dump_readers.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <set>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// Five good samples and one file that is not a mesh, in a folder of the test's own (`folder`):
/// ctest runs tests in parallel.
fs::path make_samples(const std::string& folder) {
  const fs::path dir = own_dir(folder);
  const std::pair<const char*, const char*> samples[] = {
      {"paper", "--shape paper"},
      {"classic", "--shape classic"},
      {"flat", "--shape flat"},
      {"classic_250", "--shape classic --length-mm 250"},
      {"paper_coarse", "--shape paper --triangles 8000"},
  };
  for (const auto& [name, args] : samples) {
    const CliResult r = cli(std::string("sample ") + args + " -o '" + (dir / name).string() + ".stl'",
                                dir.filename().string() + "_" + name);
    EXPECT_EQ(r.code, 0) << name << ": " << r.err;
  }
  std::ofstream(dir / "broken.stl") << "this is not a mesh\n";
  return dir;
}

TEST(Batch, SixSamplesOneUnreadable) {
  const fs::path samples = make_samples("batch_samples_six");
  const fs::path out = own_dir("batch_out");
  const CliResult r = cli("run-batch '" + samples.string() + "' -c samples/paper.yaml --threads 3 -o '" +
                                  out.string() + "'",
                              "batch");
  EXPECT_EQ(r.code, 3) << r.err;  // the worst of 0 x 5 and 3
  const io::CsvTable summary = io::read_csv(out / "summary.csv");
  ASSERT_EQ(summary.rows(), 6u);
  int ok = 0;
  for (std::size_t row = 0; row < summary.rows(); ++row) {
    const std::string file = fs::path(summary.text(row, summary.column("file"))).filename().string();
    const long long code = summary.integer(row, summary.column("exit_code"));
    const fs::path folder = out / summary.text(row, summary.column("out"));
    const Json report = Json::parse(read_file(folder / "report.json"));
    if (file == "broken.stl") {
      EXPECT_EQ(code, 3);
      EXPECT_EQ(summary.text(row, summary.column("status")), "failed");
      EXPECT_EQ(summary.text(row, summary.column("error")).rfind("import: ", 0), 0u)
          << summary.text(row, summary.column("error"));
      EXPECT_TRUE(report.contains("error"));
      EXPECT_FALSE(fs::exists(folder / "programs"));
    } else {
      ++ok;
      EXPECT_EQ(code, 0) << file << ": " << summary.text(row, summary.column("error"));
      EXPECT_FALSE(report.contains("error")) << file;
      EXPECT_EQ(summary.number(row, summary.column("points")), 146) << file;
      EXPECT_FALSE(fs::is_empty(folder / "programs")) << file;
    }
  }
  EXPECT_EQ(ok, 5);

  // Progress: every line names its file (or is the batch's own), and each file's lines come as
  // one block, so files running at the same time never interleave.
  std::vector<std::string> owners;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    const std::string owner = line.substr(0, colon);
    const bool known = owner == "run-batch" || fs::exists(samples / owner);
    EXPECT_TRUE(known) << line;
    owners.push_back(owner);
  }
  std::set<std::string> closed;
  for (std::size_t i = 0; i < owners.size(); ++i) {
    if (i > 0 && owners[i] != owners[i - 1]) closed.insert(owners[i - 1]);
    EXPECT_FALSE(closed.count(owners[i])) << owners[i] << "'s lines are not one block:\n" << r.err;
  }
  EXPECT_EQ(r.err.substr(r.err.rfind("run-batch: ")).rfind("run-batch: 5 of 6 files done, 1 failed", 0), 0u) << r.err;

  // A file's result in the batch is the result of running it alone.
  const fs::path alone = own_dir("batch_alone");
  ASSERT_EQ(cli("run '" + (samples / "classic.stl").string() + "' -c samples/paper.yaml -o '" + alone.string() + "'",
                    "batch_alone").code,
            0);
  for (const char* file : {"path.csv", "trajectory.csv"}) {
    EXPECT_TRUE(read_file(alone / file) == read_file(out / "classic" / file)) << file;
  }
}

TEST(Batch, GlobsReportsAndUsageErrors) {
  const fs::path samples = make_samples("batch_samples_glob");
  const fs::path out = own_dir("batch_glob");
  const CliResult r = cli("run-batch '" + (samples / "paper*.stl").string() + "' -c samples/paper.yaml --report -o '" +
                                  out.string() + "'",
                              "batch_glob");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::read_csv(out / "summary.csv").rows(), 2u);
  EXPECT_TRUE(fs::exists(out / "paper" / "report.html"));
  EXPECT_TRUE(fs::exists(out / "paper_coarse" / "report.html"));
  EXPECT_FALSE(fs::exists(out / "paper" / "debug"));

  const CliResult none = cli("run-batch '" + (samples / "*.obj").string() + "' -o '" + out.string() + "'",
                                 "batch_none");
  EXPECT_EQ(none.code, 3);
  EXPECT_EQ(count_lines(none.err), 1) << none.err;
  const CliResult help = cli("run-batch --help", "batch_help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--threads"), std::string::npos) << help.out;
  // A bad job is one error, before any file runs.
  const CliResult bad = cli("run-batch '" + samples.string() + "' -c samples/paper.yaml --set extract_rim.inset_mmm=5 -o '" +
                                    out.string() + "'",
                                "batch_bad_job");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(count_lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("extract_rim.inset_mmm"), std::string::npos);
}

}  // namespace
}  // namespace solepath::test
