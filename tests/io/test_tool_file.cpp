// Tool files: the compiled-in presets against the geometry docs/tools.md states (checked with
// elementary rotations typed in here), and the strict reader's errors naming file and field.
#include "solepath/io/error.hpp"
#include "solepath/io/tool_file.hpp"
#include "test_common.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace solepath::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// flange -> TCP of a tool's [x, y, z, A, B, C], R = Rz(A) Ry(B) Rx(C), built by hand.
Eigen::Isometry3d flange_tcp(const Tool& tool) {
  const auto& p = tool.tcp;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(p[3] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p[4] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p[5] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return T;
}

std::string message_of(const std::string& yaml) {
  try {
    parse_tool(yaml, "my_gun.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const char* kGoodTool =
    "name: g\ntcp: [0, 0, 100, 0, 0, 0]\nnozzle_length_mm: 5\n"
    "body:\n  - {from_mm: [0, 0, -5], to_mm: [0, 0, -100], radius_mm: 12}\n"
    "mass_kg: 0.8\ncom_mm: [0, 0, 40]\n";

TEST(ToolFile, ThreePresetsListed) {
  EXPECT_EQ(tool_preset_names(), (std::vector<std::string>{"angled_gun_45", "paper_gun", "straight_gun_150"}));
  for (const std::string& name : tool_preset_names()) {
    const Tool tool = load_tool(name);
    EXPECT_EQ(tool.name, name);
    EXPECT_FALSE(tool.notes.empty()) << name << ": the numbers' source is stated";
    EXPECT_GT(tool.mass_kg, 0) << name;
    ASSERT_FALSE(tool.body.empty()) << name;
  }
}

TEST(ToolFile, PaperGunIsTheFlangeWithTheBodySolepathAlwaysChecked) {
  const Tool tool = load_tool("paper_gun");
  for (double v : tool.tcp) EXPECT_EQ(v, 0);
  ASSERT_EQ(tool.body.size(), 1u);
  EXPECT_EQ(tool.body[0].radius_mm, 15);
  EXPECT_EQ(tool.body[0].from_mm, Eigen::Vector3d(0, 0, -10));
  EXPECT_EQ(tool.body[0].to_mm, Eigen::Vector3d(0, 0, -160));
}

TEST(ToolFile, StraightGunBodyRunsFromTheNozzlesBackToTheFlange) {
  const Tool tool = load_tool("straight_gun_150");
  const Eigen::Isometry3d T = flange_tcp(tool);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0, 0, 150)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12) << "tool axis = flange z";
  ASSERT_EQ(tool.body.size(), 1u);
  EXPECT_NEAR((T * tool.body[0].from_mm).z(), 150 - tool.nozzle_length_mm, 1e-12);
  EXPECT_NEAR(tool.nozzle_length_mm, 10, 1e-12);
  EXPECT_LT((T * tool.body[0].to_mm).norm(), 1e-12) << "the body ends at the flange";
}

TEST(ToolFile, AngledGunIsBent45DegreesAndItsBodyReachesTheFlange) {
  const Tool tool = load_tool("angled_gun_45");
  const Eigen::Isometry3d T = flange_tcp(tool);
  // The tool axis turned 45 deg from the flange axis about the flange's y.
  const Eigen::Vector3d axis = T.linear().col(2);
  EXPECT_NEAR(std::acos(axis.dot(Eigen::Vector3d::UnitZ())) / kDeg, 45, 1e-9);
  EXPECT_NEAR(axis.y(), 0, 1e-12);
  ASSERT_EQ(tool.body.size(), 2u);
  // Front part on the tool axis behind the nozzle, ending at the bend; the bend on the flange
  // axis 100 mm out; the rear part from the bend to the flange's origin.
  const Eigen::Vector3d bend = T * tool.body[0].to_mm;
  EXPECT_LT((bend - Eigen::Vector3d(0, 0, 100)).norm(), 2e-3);
  EXPECT_LT((T * tool.body[1].from_mm - bend).norm(), 1e-9);
  EXPECT_LT((T * tool.body[1].to_mm).norm(), 2e-3);
  // The TCP 90 mm from the bend along the axis (80 mm front part + 10 mm nozzle).
  EXPECT_NEAR((T.translation() - bend).norm(), 90, 2e-3);
  EXPECT_NEAR((tool.body[0].to_mm - tool.body[0].from_mm).norm() + tool.nozzle_length_mm, 90, 1e-9);
}

TEST(ToolFile, BadFieldsNameTheFileAndTheField) {
  EXPECT_EQ(message_of(kGoodTool), "");
  std::string yaml = kGoodTool;
  const auto bad = [&](const std::string& from, const std::string& to) {
    std::string text = kGoodTool;
    text.replace(text.find(from), from.size(), to);
    return message_of(text);
  };
  EXPECT_NE(bad("mass_kg: 0.8", "mass_kg: -1").find("tool file my_gun.yaml: key 'mass_kg' must be 0 or positive"),
            std::string::npos);
  EXPECT_NE(bad("mass_kg", "weight_kg").find("unknown key 'weight_kg'"), std::string::npos);
  EXPECT_NE(bad("tcp: [0, 0, 100, 0, 0, 0]", "tcp: [0, 0, 100]").find("key 'tcp' must be a list of 6 numbers"),
            std::string::npos);
  EXPECT_NE(bad("radius_mm: 12", "radius_mm: 0").find("key 'body[0].radius_mm' must be positive"),
            std::string::npos);
  EXPECT_NE(bad("from_mm: [0, 0, -5]", "from_mm: [3, 0, -5]").find("key 'body[0]' must lie on the tool axis"),
            std::string::npos);
  EXPECT_NE(bad("from_mm: [0, 0, -5]", "from_mm: [0, 0, -8]").find("key 'body[0]' must lie on the tool axis"),
            std::string::npos);
  EXPECT_NE(bad("com_mm: [0, 0, 40]\n", "").find("missing key 'com_mm'"), std::string::npos);
  EXPECT_NE(bad("to_mm: [0, 0, -100]", "to_mm: [0, 0, -5]").find("body[0].to_mm' must differ"),
            std::string::npos);
  EXPECT_NE(message_of("[1, 2]").find("must be a YAML mapping"), std::string::npos);
  // A further cylinder may lie anywhere, the first only on the axis.
  EXPECT_EQ(message_of(std::string(kGoodTool) + "  - {from_mm: [0, 0, -100], to_mm: [40, 0, -140], radius_mm: 20}\n")
                .find("must"),
            std::string::npos);
}

TEST(ToolFile, UnknownPresetsAndMissingFilesAreFileErrors) {
  try {
    load_tool("hot_melt_9000");
    ADD_FAILURE() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown tool preset 'hot_melt_9000' (known: angled_gun_45, paper_gun, straight_gun_150"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_tool("no/such/gun.yaml"), FileError);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "solepath_tool_test.yaml";
  std::ofstream(file) << kGoodTool;
  EXPECT_EQ(load_tool(file.string()).tcp[2], 100);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace solepath::io
