// The safety checks before export as the pipeline runs them (issue 10, Deliver 4): the job's
// keys reach io::require_safe_program, an unsafe program is not written (exit 4, one line naming
// the problem), export.force writes it with the problems in every header, and report.json says
// what was checked. The checks' own geometry is tested in tests/io/test_program_safety.cpp.
#include "run_cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPaper = "run samples/paper_sole.stl -c samples/paper.yaml ";

struct PaperRun {
  CliResult cli;
  fs::path out;
  Json report;
};

PaperRun run_paper(const std::string& name, const std::string& sets) {
  PaperRun run;
  run.out = scratch_dir("export_safety_" + name);
  run.cli = run_cli(kPaper + "-o '" + run.out.string() + "' " + sets, "export_safety_" + name);
  if (fs::exists(run.out / "report.json")) {
    run.report = Json::parse(read_file(run.out / "report.json"));
  }
  return run;
}

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto at = t.rfind('\n');
  return at == std::string::npos ? t : t.substr(at + 1);
}

int program_count(const fs::path& out) {
  if (!fs::exists(out / "programs")) return 0;
  int n = 0;
  for (const auto& entry : fs::directory_iterator(out / "programs")) n += entry.is_regular_file();
  return n;
}

TEST(ExportSafetyRun, ThePaperCaseIsCheckedWithTheDefaultGunBodyAndPasses) {
  const PaperRun run = run_paper("default", "");
  ASSERT_EQ(run.cli.code, 0) << run.cli.err;
  const Json& s = run.report.at("safety");
  EXPECT_TRUE(s.at("safe").get<bool>());
  EXPECT_TRUE(s.at("problems").empty());
  // Every row and the poses along the moves between them: more than the rows alone.
  const int rows = int(run.report.at("path").at("points").get<int>());
  EXPECT_GT(s.at("poses_checked").get<int>(), rows);
  EXPECT_GT(s.at("body_rays").get<int>(), 0);  // the 15 mm x 150 mm default body was cast
  EXPECT_GE(s.at("min_wrist_deg").get<double>(), 1.0);
  EXPECT_EQ(program_count(run.out), 5);  // the paper robot has no vendor: all four formats
}

TEST(ExportSafetyRun, AJointMarginLargerThanThePathHasRefusesTheProgram) {
  const PaperRun reference = run_paper("margin_reference", "");
  ASSERT_EQ(reference.cli.code, 0) << reference.cli.err;
  const double margin = reference.report.at("safety").at("min_joint_margin_deg").get<double>();
  ASSERT_GT(margin, 2.0);

  const PaperRun inside = run_paper("margin_inside",
                               "--set export.joint_margin_deg=" + std::to_string(margin - 1));
  EXPECT_EQ(inside.cli.code, 0) << inside.cli.err;

  const PaperRun beyond = run_paper("margin_beyond",
                               "--set export.joint_margin_deg=" + std::to_string(margin + 1));
  EXPECT_EQ(beyond.cli.code, 4);
  const std::string line = last_line(beyond.cli.err);
  EXPECT_EQ(line.rfind("export: ", 0), 0u) << line;
  EXPECT_NE(line.find("joint_margin_deg"), std::string::npos) << line;
  EXPECT_NE(line.find("no program written"), std::string::npos) << line;
  EXPECT_EQ(program_count(beyond.out), 0);
  EXPECT_TRUE(beyond.report.contains("error"));
}

TEST(ExportSafetyRun, AWideGunBodyOnTheCrownedSoleIsRefusedAndForceWritesItWithWarnings) {
  // A 40 mm radius body with no nozzle rests its end face on the rim; 40 mm inward the crowned,
  // heel-lifted top rises above that face, so the body cuts the sole. The axis stays on the
  // normal (frames.tolerance_deg 0): with a cone, ik would lean away or refuse before export.
  const std::string wide =
      "--set tool.body_radius_mm=40 --set tool.nozzle_length_mm=0 --set frames.tolerance_deg=0 ";
  const PaperRun refused = run_paper("wide_body", wide);
  EXPECT_EQ(refused.cli.code, 4);
  const std::string line = last_line(refused.cli.err);
  EXPECT_NE(line.find("tool body (cylinder 1, radius 40 mm) meets the sole mesh"), std::string::npos) << line;
  EXPECT_EQ(program_count(refused.out), 0);

  const PaperRun forced = run_paper("wide_body_forced", wide + "--set export.force=true");
  ASSERT_EQ(forced.cli.code, 0) << forced.cli.err;
  EXPECT_FALSE(forced.report.at("safety").at("safe").get<bool>());
  ASSERT_FALSE(forced.report.at("safety").at("problems").empty());
  ASSERT_EQ(program_count(forced.out), 5);
  for (const auto& entry : fs::directory_iterator(forced.out / "programs")) {
    const std::string text = read_file(entry.path());
    EXPECT_NE(text.find("WARNING (export.force): row"), std::string::npos) << entry.path();
    EXPECT_NE(text.find("tool body"), std::string::npos) << entry.path();
  }
}

TEST(ExportSafetyRun, AWorkspaceBoxThatExcludesThePathRefusesTheProgram) {
  const PaperRun run = run_paper("workspace", "--set 'cell.workspace_mm=[0, 0, 0, 1, 1, 1]'");
  EXPECT_EQ(run.cli.code, 4);
  EXPECT_NE(last_line(run.cli.err).find("outside the workspace box"), std::string::npos)
      << run.cli.err;
  EXPECT_EQ(program_count(run.out), 0);

  // A box round the whole path (base frame, generous) lets it through.
  const PaperRun roomy = run_paper("workspace_roomy",
                              "--set 'cell.workspace_mm=[-2000, -2000, -2000, 2000, 2000, 2000]'");
  EXPECT_EQ(roomy.cli.code, 0) << roomy.cli.err;
}

TEST(ExportSafetyRun, InvalidSafetyKeysAreConfigErrorsNamingTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"--set tool.body_radius_mm=-1", "tool.body_radius_mm"},
      {"--set tool.nozzle_length_mm=-3", "tool.nozzle_length_mm"},
      {"--set export.wrist_margin_deg=95", "export.wrist_margin_deg"},
      {"--set export.joint_margin_deg=-1", "export.joint_margin_deg"},
      {"--set 'cell.workspace_mm=[1, 2, 3]'", "cell.workspace_mm"},
      {"--set 'cell.workspace_mm=[0, 0, 0, -1, 1, 1]'", "cell.workspace_mm"},
      {"--set tool.body_length_mm=long", "tool.body_length_mm"},
  };
  int k = 0;
  for (const auto& [sets, key] : cases) {
    const PaperRun run = run_paper("bad_key_" + std::to_string(k++), sets);
    EXPECT_EQ(run.cli.code, 2) << sets << "\n" << run.cli.err;
    const std::string line = last_line(run.cli.err);
    EXPECT_EQ(line.rfind("config: ", 0), 0u) << line;
    EXPECT_NE(line.find(key), std::string::npos) << sets << ": " << line;
    EXPECT_EQ(program_count(run.out), 0);
  }
}

// A slowdown without export.flow_output is a warning naming where, how slow and which joint; with
// it the programs lower the flow instead and no warning is given. 300 mm/s on the paper sole
// makes joint 4's acceleration bind (the run-up steepened so the loop can hold the speed).
TEST(ExportSafetyRun, ASlowdownIsAWarningUnlessTheFlowOutputFollowsTheSpeed) {
  const std::string fast = "--set trajectory.sample_time_s=0 --set trajectory.speed_mm_s=300 --set trajectory.ramp_accel_mm_s2=500 ";
  const PaperRun plain = run_paper("slowdown_warning", fast);
  ASSERT_EQ(plain.cli.code, 0) << plain.cli.err;
  const Json& slowdowns = plain.report.at("trajectory").at("slowdowns");
  ASSERT_FALSE(slowdowns.empty()) << "the case needs a slowdown";
  const Json& warnings = plain.report.at("safety").at("warnings");
  ASSERT_EQ(warnings.size(), slowdowns.size());
  const std::string first = warnings.at(0).get<std::string>();
  EXPECT_NE(first.find("joint " + std::to_string(slowdowns.at(0).at("joint").get<int>())), std::string::npos) << first;
  EXPECT_NE(first.find("export.flow_output"), std::string::npos) << first;

  const PaperRun flow = run_paper("slowdown_flow", fast + "--set 'export.flow_output={index: 1, at_target: 0.8, min: 0.1}'");
  ASSERT_EQ(flow.cli.code, 0) << flow.cli.err;
  EXPECT_TRUE(flow.report.at("safety").at("warnings").empty());
  const std::string src = read_file(flow.out / "programs" / "paper_sole.src");
  EXPECT_NE(src.find("DO $ANOUT[1]="), std::string::npos);
}

}  // namespace
}  // namespace solepath::test
