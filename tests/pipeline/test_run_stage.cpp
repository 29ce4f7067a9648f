// run-stage and the reloadable dumps: re-running any stage from a dump reproduces the full run's
// outputs byte for byte; a changed option gives what a full run with that option gives; options
// of loaded stages, wrong folders and missing dumps are refused with the documented exit codes.
#include "pipeline/run_cli.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const char* kStages[] = {"import", "orient", "extract_rim", "resample", "frames",
                         "ik",     "trajectory", "simulate", "export"};

std::string folder(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%02d_%s", index + 1, kStages[index]);
  return name;
}

std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> files;
  if (!fs::is_directory(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every file of `expected` exists in `actual` with the same bytes, and no other file does.
void expect_same_tree(const fs::path& expected, const fs::path& actual, const std::string& what) {
  const auto e = files_under(expected), a = files_under(actual);
  ASSERT_FALSE(e.empty()) << expected;
  EXPECT_EQ(e, a) << what << ": the set of files differs";
  for (const auto& file : e) {
    if (!fs::exists(actual / file)) continue;
    EXPECT_TRUE(read_file(expected / file) == read_file(actual / file))
        << what << ": " << file.string() << " differs";
  }
}

/// The results beside report.json, and report.json itself less what depends on the clock or on
/// how the run was started.
void expect_same_results(const fs::path& expected, const fs::path& actual, const std::string& what) {
  for (const char* file : {"path.csv", "trajectory.csv", "config.effective.json"}) {
    EXPECT_TRUE(read_file(expected / file) == read_file(actual / file)) << what << ": " << file << " differs";
  }
  expect_same_tree(expected / "programs", actual / "programs", what + " programs");
  Json e = Json::parse(read_file(expected / "report.json"));
  Json a = Json::parse(read_file(actual / "report.json"));
  for (Json* j : {&e, &a}) {
    j->erase("timings_ms");
    j->erase("run_stage");
  }
  EXPECT_EQ(e.dump(), a.dump()) << what << ": report.json differs";
}

std::string paper_run(const fs::path& out, const std::string& extra = "") {
  return "run samples/paper_sole.stl -c samples/paper.yaml --dump -o '" + out.string() + "' " + extra;
}

std::string run_stage(const std::string& stage, const fs::path& input, const fs::path& out,
                      const std::string& extra = "") {
  return "run-stage " + stage + " --input '" + input.string() + "' -o '" + out.string() + "' " + extra;
}

TEST(RunStage, EveryStageFromTheDumpReproducesTheFullRun) {
  const fs::path full = own_dir("run_stage_full");
  const CliResult r = cli(paper_run(full), "run_stage_full");
  ASSERT_EQ(r.code, 0) << r.err;
  for (int s = 1; s < 9; ++s) {
    const fs::path out = own_dir(std::string("run_stage_from_") + kStages[s]);
    const CliResult again =
        cli(run_stage(kStages[s], full / "debug" / folder(s - 1), out), std::string("run_stage_") + kStages[s]);
    ASSERT_EQ(again.code, 0) << kStages[s] << ": " << again.err;
    // The stages before s are loaded (and say so), s and those after it run.
    EXPECT_NE(again.err.find(std::string(kStages[s - 1]) + ": loaded from"), std::string::npos) << again.err;
    EXPECT_EQ(again.err.find(std::string(kStages[s]) + ": loaded from"), std::string::npos) << again.err;
    expect_same_tree(full / "debug", out / "debug", std::string("run-stage ") + kStages[s]);
    expect_same_results(full, out, std::string("run-stage ") + kStages[s]);
    EXPECT_TRUE(fs::exists(out / "report.html")) << kStages[s];
    const Json report = Json::parse(read_file(out / "report.json"));
    EXPECT_EQ(report["run_stage"]["stage"].get<std::string>(), kStages[s]);
    EXPECT_EQ(report["run_stage"]["loaded"].size(), static_cast<std::size_t>(s));
  }
}

TEST(RunStage, ChangedOptionGivesWhatAFullRunWithItGives) {
  const fs::path base = own_dir("run_stage_base"), four = own_dir("run_stage_four"),
                 again = own_dir("run_stage_four_again");
  ASSERT_EQ(cli(paper_run(base), "run_stage_base").code, 0);
  const CliResult full = cli(paper_run(four, "--set extract_rim.inset_mm=4"), "run_stage_four");
  ASSERT_EQ(full.code, 0) << full.err;
  const CliResult r = cli(run_stage("extract_rim", base / "debug" / folder(1), again,
                                        "--set extract_rim.inset_mm=4"),
                              "run_stage_four_again");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_tree(four / "debug", again / "debug", "inset 4");
  expect_same_results(four, again, "inset 4");
  // ... and it is not what the dump held: the rim moved.
  EXPECT_FALSE(read_file(base / "path.csv") == read_file(again / "path.csv"));
  const Json effective = Json::parse(read_file(again / "config.effective.json"));
  EXPECT_EQ(effective["extract_rim"]["inset_mm"].get<double>(), 4);

  // Of a pair where only one may be set, setting the other switches the dump's choice off.
  const fs::path spaced = own_dir("run_stage_spacing");
  const CliResult s = cli(run_stage("resample", base / "debug" / folder(2), spaced,
                                        "--set resample.spacing_mm=5"),
                              "run_stage_spacing");
  ASSERT_EQ(s.code, 0) << s.err;
  const Json spaced_effective = Json::parse(read_file(spaced / "config.effective.json"));
  EXPECT_EQ(spaced_effective["resample"]["spacing_mm"].get<double>(), 5);
  EXPECT_EQ(spaced_effective["resample"]["points"].get<int>(), 0);
}

TEST(RunStage, StartsFromItsOwnOutput) {
  const fs::path full = own_dir("run_stage_chain_full"), first = own_dir("run_stage_chain_1"),
                 second = own_dir("run_stage_chain_2");
  ASSERT_EQ(cli(paper_run(full), "run_stage_chain_full").code, 0);
  ASSERT_EQ(cli(run_stage("frames", full / "debug" / folder(3), first), "run_stage_chain_1").code, 0);
  // run-stage's OUT is a complete run folder; the run folder itself is accepted as --input too.
  const CliResult r = cli(run_stage("trajectory", first, second), "run_stage_chain_2");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_tree(full / "debug", second / "debug", "run-stage twice");
  expect_same_results(full, second, "run-stage twice");
}

TEST(RunStage, RefusesWhatItCannotServe) {
  const fs::path full = own_dir("run_stage_refuse_full"), out = own_dir("run_stage_refuse_out");
  ASSERT_EQ(cli(paper_run(full), "run_stage_refuse_full").code, 0);
  struct Case {
    std::string args;
    int code;
    const char* says;
  };
  const Case cases[] = {
      // An option of a stage that is loaded, not run: it would be ignored silently.
      {run_stage("frames", full / "debug" / folder(3), out, "--set extract_rim.inset_mm=4"), 2, "extract_rim.inset_mm"},
      {run_stage("ik", full / "debug" / folder(4), out, "--set tool.standoff_mm=2"), 2, "tool.standoff_mm"},
      // The dump of another stage than the one before STAGE.
      {run_stage("frames", full / "debug" / folder(2), out), 2, "04_resample"},
      {run_stage("teleport", full / "debug" / folder(2), out), 2, "teleport"},
      {run_stage("import", full / "debug", out), 2, "import"},
      {run_stage("frames", full / "no_such_folder", out), 3, "no_such_folder"},
      // Writing into the run being read.
      {run_stage("frames", full / "debug" / folder(3), full), 2, "-o"},
      // An invalid value is still a config error naming its key.
      {run_stage("frames", full / "debug" / folder(3), out, "--set frames.spin=sideways"), 2, "frames.spin"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const CliResult r = cli(c.args, "run_stage_refuse_" + std::to_string(i++));
    EXPECT_EQ(r.code, c.code) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  // A dump with a stage folder missing.
  const fs::path broken = own_dir("run_stage_refuse_broken");
  fs::copy(full, broken, fs::copy_options::recursive);
  fs::remove_all(broken / "debug" / folder(1));
  const CliResult r = cli(run_stage("frames", broken / "debug" / folder(3), out), "run_stage_refuse_missing");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find(folder(1)), std::string::npos) << r.err;
  // The run read is untouched by all of this.
  EXPECT_TRUE(fs::exists(full / "debug" / folder(8) / "stage.json"));
}

TEST(RunStage, HelpAndUsage) {
  const CliResult help = cli("run-stage --help", "run_stage_help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("Usage"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--input"), std::string::npos) << help.out;
  const CliResult missing = cli("run-stage frames -o /tmp/solepath_tests/run_stage_usage", "run_stage_usage");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(count_lines(missing.err), 1) << missing.err;
}

/// Two runs give identical dumps: no timestamps, no absolute paths.
TEST(Dumps, AreDeterministicAndHoldNoAbsolutePaths) {
  const fs::path a = own_dir("dumps_a"), b = own_dir("dumps_b");
  ASSERT_EQ(cli(paper_run(a), "dumps_a").code, 0);
  ASSERT_EQ(cli(paper_run(b), "dumps_b").code, 0);
  expect_same_tree(a / "debug", b / "debug", "two runs");
  const std::string root = source_dir().string();
  for (const auto& file : files_under(a / "debug")) {
    const std::string text = read_file(a / "debug" / file);
    EXPECT_EQ(text.find(root), std::string::npos) << file << " holds the source folder's path";
    EXPECT_EQ(text.find(a.string()), std::string::npos) << file << " holds the output folder's path";
  }
  // Every stage that later stages read from has its exact state in stage.json.
  for (int s = 0; s < 8; ++s) {
    const Json stage = Json::parse(read_file(a / "debug" / folder(s) / "stage.json"));
    EXPECT_TRUE(stage.contains("state")) << folder(s);
  }
}

}  // namespace
}  // namespace solepath::test
