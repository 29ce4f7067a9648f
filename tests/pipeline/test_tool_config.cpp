// The job's tool: a preset (or the robot's default) gives every tool.* value, keys the job sets
// override it, the shorthand replaces the first cylinder, and what reaches the derived fields
// (frames, the safety gate, export) is that tool. Errors name tool.preset or tool.tcp (exit 2).
#include "pipeline/run_cli.hpp"
#include "solepath/io/tool_file.hpp"
#include "solepath/pipeline/config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace solepath::test {
namespace {

using pipeline::ConfigError;
using pipeline::load_job;

std::string config_error(const std::vector<std::string>& overrides) {
  try {
    load_job(std::nullopt, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ToolConfig, EachRobotGetsItsDefaultToolAndTheEffectiveConfigNamesIt) {
  const pipeline::JobConfig paper = load_job(std::nullopt, {});
  EXPECT_EQ(paper.tool.preset, "paper_gun");
  EXPECT_EQ(paper.tool.tcp, std::vector<double>(6, 0.0));
  const pipeline::JobConfig kuka = load_job(std::nullopt, {"robot=kuka_kr6_r700"});
  EXPECT_EQ(kuka.tool.preset, "straight_gun_150");
  EXPECT_EQ(kuka.tool.tcp, (std::vector<double>{0, 0, 150, 0, 0, 0}));
  EXPECT_EQ(kuka.tool.body_length_mm, 140) << "from the nozzle's back to the flange";
  EXPECT_EQ(kuka.tool.mass_kg, io::load_tool("straight_gun_150").mass_kg);
  const auto effective = nlohmann::json::parse(pipeline::effective_config_json(kuka));
  EXPECT_EQ(effective["tool"]["preset"], "straight_gun_150");
  EXPECT_EQ(effective["tool"]["tcp"][2], 150.0);
  // Read back, the effective config gives the same tool (run-stage reloads it).
  EXPECT_EQ(load_job(std::nullopt, {"robot=kuka_kr6_r700", "tool.preset=straight_gun_150"}).tool.tcp, kuka.tool.tcp);
}

TEST(ToolConfig, KeysTheJobSetsOverrideThePresetAndTheShorthandReplacesTheFirstCylinder) {
  const io::Tool angled = io::load_tool("angled_gun_45");
  const pipeline::JobConfig c =
      load_job(std::nullopt, {"robot=abb_irb2400", "tool.preset=angled_gun_45", "tool.body_radius_mm=18",
                              "tool.mass_kg=2.5"});
  EXPECT_EQ(c.tool.body_radius_mm, 18);
  EXPECT_EQ(c.tool.mass_kg, 2.5);
  EXPECT_EQ(c.tool.tcp, std::vector<double>(angled.tcp.begin(), angled.tcp.end()));
  const auto body = c.tool.body();
  ASSERT_EQ(body.size(), 2u);
  EXPECT_EQ(body[0].radius_mm, 18);
  EXPECT_EQ(body[0].from_mm, angled.body[0].from_mm);
  EXPECT_EQ(body[0].to_mm, angled.body[0].to_mm);
  EXPECT_EQ(body[1].from_mm, angled.body[1].from_mm);
  EXPECT_EQ(body[1].to_mm, angled.body[1].to_mm);
  EXPECT_EQ(body[1].radius_mm, angled.body[1].radius_mm);
  // The derived fields carry that body: the safety gate checks both cylinders; export sets its
  // mass; frames leans for the first.
  const auto gate = c.safety.body();
  ASSERT_EQ(gate.size(), 2u);
  EXPECT_EQ(gate[1].to_mm, angled.body[1].to_mm);
  EXPECT_EQ(c.frames.body_radius_mm, 18);
  EXPECT_EQ(c.export_options.tool_mass_kg, 2.5);
  EXPECT_EQ(c.export_options.tool_name, "angled_gun_45");
  EXPECT_EQ(c.export_options.tool_com_mm, (std::vector<double>{angled.com_mm.x(), angled.com_mm.y(), angled.com_mm.z()}));
}

TEST(ToolConfig, AZeroTcpOnARealArmMustBeExplicit) {
  // Naming a preset counts as explicit, so does tool.tcp itself.
  EXPECT_EQ(config_error({"robot=ur5e", "tool.preset=paper_gun"}), "");
  EXPECT_EQ(config_error({"robot=ur5e", "tool.tcp=[0, 0, 0, 0, 0, 0]"}), "");
  EXPECT_EQ(load_job(std::nullopt, {"robot=ur5e", "tool.tcp=[0, 0, 0, 0, 0, 0]"}).tool.preset, "straight_gun_150");
  EXPECT_EQ(config_error({"robot=paper2014"}), "");
}

TEST(ToolConfig, UnknownToolsAndBadExtraCylindersAreExitTwoNamingTheKey) {
  EXPECT_NE(config_error({"tool.preset=glue_cannon"}).find("key 'tool.preset': unknown tool preset 'glue_cannon'"),
            std::string::npos)
      << config_error({"tool.preset=glue_cannon"});
  EXPECT_NE(config_error({"tool.extra_cylinders=[0, 0, -10, 0, 0, -20]"}).find("tool.extra_cylinders has 6 numbers"),
            std::string::npos)
      << config_error({"tool.extra_cylinders=[0, 0, -10, 0, 0, -20]"});
  EXPECT_NE(config_error({"tool.extra_cylinders=[0, 0, -10, 0, 0, -20, 0]"}).find("radius must be positive"),
            std::string::npos);
  EXPECT_NE(config_error({"tool.mass_kg=-1"}).find("tool.mass_kg = -1"), std::string::npos);
  const CliResult r = cli("run samples/paper_sole.stl --tool glue_cannon -o " + own_dir("tool_unknown").string(), "tool_unknown");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("tool.preset"), std::string::npos) << r.err;
}

TEST(ToolConfig, ToolsCommandListsEveryPresetWithItsNumbers) {
  const CliResult r = cli("tools", "tools_list");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& name : io::tool_preset_names()) EXPECT_NE(r.out.find(name + "\n"), std::string::npos);
  EXPECT_NE(r.out.find("x=63.640 y=0.000 z=163.640 mm, A=0.000 B=45.000 C=0.000 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("body cylinder 2 (TCP frame): [0.000, 0.000, -90.000] to [70.711, 0.000, -160.711] mm, radius 20"),
            std::string::npos)
      << r.out;
}

TEST(ToolConfig, IkToolTakesSixNumbersOrAPresetAndDefaultsToTheFlange) {
  const std::filesystem::path dir = own_dir("ik_tool");
  const std::filesystem::path poses = dir / "poses.csv";
  std::ofstream(poses) << "x_mm,y_mm,z_mm,qw,qx,qy,qz\n500,0,400,0,1,0,0\n";
  const std::string base = "ik --robot kuka_kr6_r700 --poses " + poses.string();
  const CliResult flange = cli(base, "ik_flange");
  const CliResult numbers = cli(base + " --tool 0 0 150 0 0 0", "ik_numbers");
  const CliResult preset = cli(base + " --tool straight_gun_150", "ik_preset");
  ASSERT_EQ(flange.code, 0) << flange.err;
  ASSERT_EQ(numbers.code, 0) << numbers.err;
  ASSERT_EQ(preset.code, 0) << preset.err;
  EXPECT_EQ(numbers.out, preset.out);
  EXPECT_NE(flange.out, preset.out);
  EXPECT_EQ(cli(base + " --tool glue_cannon", "ik_unknown").code, 2);
}

}  // namespace
}  // namespace solepath::test
