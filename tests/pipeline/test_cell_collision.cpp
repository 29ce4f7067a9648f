// The whole-arm collision check as the pipeline runs it (issue 18, parts 1-2): the paper sample
// is collision-clear_run and says its smallest clearance; with its part pose fixed, a thin wall
// standing across the rim and a small box round the forearm at mid-path are each refused naming
// cell.obstacles[0] (exit 4, nothing written). The distances themselves are tested against hand
// geometry in tests/kinematics/test_collision.cpp and tests/io/test_program_safety.cpp.
#include "run_cli.hpp"
#include "solepath/io/robot_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct CellRun {
  CliResult cli;
  fs::path out;
  Json report;
};

CellRun run_paper(const std::string& name, const std::string& sets) {
  CellRun run;
  run.out = scratch_dir("cell_collision_" + name);
  run.cli = run_cli("run samples/paper_sole.stl -c samples/paper.yaml -o '" + run.out.string() +
                        "' " + sets,
                    "cell_collision_" + name);
  if (fs::exists(run.out / "report.json")) run.report = Json::parse(read_file(run.out / "report.json"));
  return run;
}

/// trajectory.csv's rows as numbers (the header skipped), and the column index of each name.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table read_csv(const fs::path& path) {
  Table t;
  std::istringstream in(read_file(path));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(cells, cell, ',')) {
      if (header) {
        t.names.push_back(cell);
      } else {
        row.push_back(std::strtod(cell.c_str(), nullptr));
      }
    }
    if (!header) t.rows.push_back(row);
    header = false;
  }
  return t;
}

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(10);
  s << "[";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

std::string obstacle_set(const std::string& shape, const std::vector<double>& size,
                         const std::vector<double>& pose) {
  return "--set 'cell.obstacles=[{" + shape + ": " + list(size) + ", pose: " + list(pose) + "}]'";
}

TEST(CellCollisionRun, ThePaperSampleIsCollisionFreeAndTheObstaclesAcrossItsPathAreRefused) {
  // 1. The default run: safe, every pair's clearance at least the 5 mm margin, the smallest said.
  const CellRun clear_run = run_paper("clear_run", "");
  ASSERT_EQ(clear_run.cli.code, 0) << clear_run.cli.err;
  const Json& safety = clear_run.report.at("safety");
  ASSERT_FALSE(safety.at("clearance").empty());
  double smallest = INFINITY;
  bool table = false, sole = false, self = false;
  for (const Json& pair : safety.at("clearance")) {
    const double d = pair.at("min_distance_mm").get<double>();
    EXPECT_GE(d, 5) << pair.dump();
    smallest = std::min(smallest, d);
    table |= pair.at("b") == "table";
    sole |= pair.at("b") == "sole";
    self |= pair.at("b").get<std::string>().rfind("link", 0) == 0 || pair.at("b") == "tool";
    EXPECT_EQ(pair.at("pose").size(), 6u);
  }
  EXPECT_TRUE(table && sole && self);
  EXPECT_DOUBLE_EQ(safety.at("min_clearance_mm").get<double>(), smallest);

  // 2. The part pose fixed where the search put it, so the obstacles can be placed from this run.
  // part_pose_base is [x, y, z, qw, qx, qy, qz]; the job takes [x, y, z, A, B, C] (Z-Y'-X'').
  const Json& part = clear_run.report.at("cell").at("part_pose_base");
  ASSERT_EQ(part.size(), 7u);
  const Eigen::Quaterniond turn(part[3].get<double>(), part[4].get<double>(), part[5].get<double>(),
                                part[6].get<double>());
  const Eigen::Vector3d abc = turn.toRotationMatrix().eulerAngles(2, 1, 0) * 180 / 3.14159265358979323846;
  const std::vector<double> pose = {part[0].get<double>(), part[1].get<double>(), part[2].get<double>(),
                                    abc.x(), abc.y(), abc.z()};
  const std::string fixed = "--set 'cell.part_pose=" + list(pose) + "' ";

  const Table rows = read_csv(clear_run.out / "trajectory.csv");
  ASSERT_GT(rows.rows.size(), 20u);
  const std::vector<double>& mid = rows.rows[rows.rows.size() / 2];
  const Eigen::Vector3d tcp(mid[rows.column("x_mm")], mid[rows.column("y_mm")], mid[rows.column("z_mm")]);

  // A wall 2 mm thick, 60 mm long and 100 mm high standing on the rim's mid point: the nozzle
  // passes through it, so the gun (link 6 of paper2014) meets it.
  const CellRun wall = run_paper("wall", fixed + obstacle_set("box", {2, 60, 100}, {tcp.x(), tcp.y(), tcp.z() + 50, 0, 0, 0}));
  EXPECT_EQ(wall.cli.code, 4) << wall.cli.err;
  EXPECT_NE(wall.cli.err.find("cell.obstacles[0]"), std::string::npos) << wall.cli.err;
  EXPECT_FALSE(fs::exists(wall.out / "programs" / "paper_sole.src"));

  // A 20 mm box round the forearm's middle at mid-path (link 3's frame by forward kinematics
  // from that row's joints, half way along c3 = 260 mm toward the wrist).
  const kinematics::Robot robot = io::load_robot("paper2014");
  kinematics::Joints q{};
  for (std::size_t j = 0; j < 6; ++j) {
    q[j] = mid[rows.column("j" + std::to_string(j + 1) + "_deg")] * 3.14159265358979323846 / 180;
  }
  const Eigen::Vector3d forearm = kinematics::link_frames(robot, q)[2] * Eigen::Vector3d(-60, 0, 130);
  const CellRun box = run_paper("forearm", fixed + obstacle_set("box", {20, 20, 20}, {forearm.x(), forearm.y(), forearm.z(), 0, 0, 0}));
  EXPECT_EQ(box.cli.code, 4) << box.cli.err;
  EXPECT_NE(box.cli.err.find("link3 and cell.obstacles[0]"), std::string::npos) << box.cli.err;
}

TEST(CellCollisionRun, ObstacleKeysAreCheckedAndNamed) {
  const CellRun both = run_paper("both_kinds", "--set 'cell.obstacles=[{box: [1, 2, 3], cylinder: [1, 2]}]'");
  EXPECT_EQ(both.cli.code, 2);
  EXPECT_NE(both.cli.err.find("cell.obstacles[0]: give exactly one of box, cylinder and mesh"),
            std::string::npos)
      << both.cli.err;
  const CellRun unknown = run_paper("unknown_key", "--set 'cell.obstacles=[{box: [1, 2, 3], size: 4}]'");
  EXPECT_EQ(unknown.cli.code, 2);
  EXPECT_NE(unknown.cli.err.find("cell.obstacles[0].size"), std::string::npos) << unknown.cli.err;
  const CellRun negative = run_paper("negative", "--set 'cell.obstacles=[{box: [1, -2, 3]}]'");
  EXPECT_EQ(negative.cli.code, 2);
  EXPECT_NE(negative.cli.err.find("cell.obstacles[0].box [1] = -2"), std::string::npos) << negative.cli.err;
  const CellRun missing = run_paper("missing_mesh", "--set 'cell.obstacles=[{mesh: no_such_fixture.stl}]'");
  EXPECT_EQ(missing.cli.code, 3);
  EXPECT_NE(missing.cli.err.find("no_such_fixture.stl"), std::string::npos) << missing.cli.err;
  const CellRun home = run_paper("home_outside", "--set 'cell.home_joints_deg=[0, 0, 0, 0, 179, 0]'");
  EXPECT_EQ(home.cli.code, 2);
  EXPECT_NE(home.cli.err.find("cell.home_joints_deg[4] = 179"), std::string::npos) << home.cli.err;
}

}  // namespace
}  // namespace solepath::test
