// `solepath calibrate part|tcp|scanner` as a user meets it: CSV files from a known cell in, the
// snippet on stdout read back as a job gives the cell's true frames; bad files exit 3, bad usage
// 2, data that cannot determine a frame 4 with nothing on stdout. And cell.mesh_pose: a run with
// it equals the run with the part pose it implies.
#include "pipeline/run_cli.hpp"
#include "scan_fixtures.hpp"

#include "solepath/pipeline/config.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

namespace solepath::test {
namespace {

using Json = nlohmann::json;
constexpr double deg = std::numbers::pi / 180;
// The snippet prints 1e-6 mm and 1e-6 deg.
constexpr double kPrintedMm = 1e-6, kPrintedDeg = 1e-6;

/// R = Rz(A) Ry(B) Rx(C), written out (independent of the library's from_zyx).
Eigen::Matrix3d zyx(double a_deg, double b_deg, double c_deg) {
  const double a = a_deg * deg, b = b_deg * deg, c = c_deg * deg;
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  Ry << std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b);
  Rx << 1, 0, 0, 0, std::cos(c), -std::sin(c), 0, std::sin(c), std::cos(c);
  return Rz * Ry * Rx;
}

Eigen::Isometry3d pose(const std::vector<double>& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = zyx(v[3], v[4], v[5]);
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

/// A, B, C of R (B within +-90 deg), deg.
std::vector<double> abc_of(const Eigen::Matrix3d& R) {
  const double b = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  return {std::atan2(R(1, 0), R(0, 0)) / deg, b / deg, std::atan2(R(2, 1), R(2, 2)) / deg};
}

std::string full(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string csv_row(std::initializer_list<double> values) {
  std::string row;
  for (double v : values) row += (row.empty() ? "" : ",") + full(v);
  return row + "\n";
}

std::string pose_row(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const std::vector<double> abc = abc_of(T.linear());
  return csv_row({p.x(), p.y(), p.z(), abc[0], abc[1], abc[2]});
}

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

/// The snippet pasted into a job file, read by the job loader itself.
pipeline::JobConfig job_of(const std::filesystem::path& dir, const std::string& snippet) {
  return pipeline::load_job(write(dir, "snippet.yaml", snippet).string(), {});
}

void expect_pose(const std::vector<double>& got, const Eigen::Isometry3d& truth) {
  ASSERT_EQ(got.size(), 6u);
  const Eigen::Isometry3d T = pose(got);
  EXPECT_LT((T.translation() - truth.translation()).cwiseAbs().maxCoeff(), kPrintedMm * 2);
  // Rotations compared as matrices: A,B,C near B = +-90 deg are not unique.
  EXPECT_LT((T.linear() - truth.linear()).cwiseAbs().maxCoeff(), kPrintedDeg * deg * 4);
}

/// The snippet is comments and YAML only; the residual report is on stderr.
void expect_clean_snippet(const CliResult& r, const std::string& section,
                          const std::string& report = "residual rms") {
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(line.rfind("#", 0) == 0 || line.rfind(section + ":", 0) == 0 || line.rfind("  ", 0) == 0)
        << line;
  }
  EXPECT_NE(r.err.find(report), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("KUKA"), std::string::npos);
  EXPECT_NE(r.out.find("ABB"), std::string::npos);
  EXPECT_NE(r.out.find("Fanuc"), std::string::npos);
  EXPECT_NE(r.out.find("UR"), std::string::npos);
}

const Eigen::Isometry3d kTruePart = pose({812.5, -96.25, 240.75, 97.5, -3.25, 1.5});

TEST(CalibrateCli, PartThreePointSnippetIsTheTrueMeshPose) {
  const auto dir = own_dir("calibrate_part3");
  std::string text = "x_mm,y_mm,z_mm\n";
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(150, 0, 0), Eigen::Vector3d(30, 90, 0)}) {
    const Eigen::Vector3d b = kTruePart * p;
    text += csv_row({b.x(), b.y(), b.z()});
  }
  const CliResult r = cli("calibrate part --points '" + write(dir, "points.csv", text).string() + "'", "calibrate_part3");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean_snippet(r, "cell", "no residual");
  EXPECT_NE(r.out.find("BASE_DATA[1]="), std::string::npos);
  expect_pose(job_of(dir, r.out).cell.mesh_pose, kTruePart);
  EXPECT_TRUE(job_of(dir, r.out).cell.part_pose.empty());
}

TEST(CalibrateCli, PartKnownPointsAndScannerPairsSnippetsAreTheTrueFrames) {
  const auto dir = own_dir("calibrate_fit");
  const std::vector<Eigen::Vector3d> mesh = {{0, 0, 0},    {180, 0, 0},  {0, 120, 0}, {0, 0, 60},
                                             {180, 120, 0}, {90, 60, 60}, {20, 110, 40}};
  std::string part = "part_x_mm,part_y_mm,part_z_mm,x_mm,y_mm,z_mm\n";  // another column order
  for (const auto& p : mesh) {
    const Eigen::Vector3d b = kTruePart * p;
    part += csv_row({p.x(), p.y(), p.z(), b.x(), b.y(), b.z()});
  }
  const CliResult r = cli("calibrate part --points '" + write(dir, "part.csv", part).string() + "'", "calibrate_fit");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean_snippet(r, "cell");
  expect_pose(job_of(dir, r.out).cell.mesh_pose, kTruePart);

  const Eigen::Isometry3d T_base_scanner = pose({400, 650, 1200, -30, 170, 4});
  std::string pairs = "scanner_x_mm,scanner_y_mm,scanner_z_mm,base_x_mm,base_y_mm,base_z_mm\n";
  for (const auto& p : mesh) {
    const Eigen::Vector3d s = p + Eigen::Vector3d(-90, -60, 400);
    const Eigen::Vector3d b = T_base_scanner * s;
    pairs += csv_row({s.x(), s.y(), s.z(), b.x(), b.y(), b.z()});
  }
  const CliResult s = cli("calibrate scanner --pairs '" + write(dir, "pairs.csv", pairs).string() + "'",
                          "calibrate_scanner");
  ASSERT_EQ(s.code, 0) << s.err;
  expect_clean_snippet(s, "cell");
  expect_pose(job_of(dir, s.out).cell.scanner_pose, T_base_scanner);
}

TEST(CalibrateCli, TcpSixPointSnippetIsTheTrueTool) {
  const auto dir = own_dir("calibrate_tcp");
  const Eigen::Isometry3d T_flange_tcp = pose({35, -12, 185, 10, 25, -5});
  const Eigen::Vector3d point(760, 80, 210);
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  std::string poses = "x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n";
  std::vector<Eigen::Isometry3d> T_base_tcp;
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = zyx(60 * i, 0, 0) * zyx(0, 25, 0) * zyx(-60 * i, 0, 0) * down * zyx(40 * i - 100, 0, 0);
    T.translation() = point;
    T_base_tcp.push_back(T);
    poses += pose_row(T * T_flange_tcp.inverse());
  }
  // From the first pose: the tool moved back 120 mm along its z, then 100 mm along -x (the point
  // then lies on +x).
  std::string axis = "axis,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n";
  for (const auto& [name, direction] : {std::pair{"z", Eigen::Vector3d(0, 0, 120)}, std::pair{"x", Eigen::Vector3d(100, 0, 0)}}) {
    Eigen::Isometry3d moved = T_base_tcp[0];
    moved.translation() -= moved.linear() * direction;
    axis += std::string(name) + "," + pose_row(moved * T_flange_tcp.inverse());
  }
  const CliResult r = cli("calibrate tcp --poses '" + write(dir, "poses.csv", poses).string() + "' --axis '" +
                              write(dir, "axis.csv", axis).string() + "'",
                          "calibrate_tcp");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_clean_snippet(r, "tool");
  EXPECT_NE(r.out.find("TOOL_DATA[1]="), std::string::npos);
  expect_pose(job_of(dir, r.out).tool.tcp, T_flange_tcp);

  // Without --axis: the position alone, orientation 0 (said in a comment).
  const CliResult position = cli("calibrate tcp --poses '" + (dir / "poses.csv").string() + "'", "calibrate_tcp4");
  ASSERT_EQ(position.code, 0) << position.err;
  Eigen::Isometry3d T_position = Eigen::Isometry3d::Identity();
  T_position.translation() = T_flange_tcp.translation();
  expect_pose(job_of(dir, position.out).tool.tcp, T_position);
  EXPECT_NE(position.out.find("orientation not measured"), std::string::npos);
}

TEST(CalibrateCli, BadFilesExitThreeBadUsageTwoDegenerateDataFour) {
  const auto dir = own_dir("calibrate_bad");
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::string header = "x_mm,y_mm,z_mm\n";
  const std::vector<Case> cases = {
      {"part --points '" + (dir / "missing.csv").string() + "'", 3, "cannot open"},
      {"part --points '" + write(dir, "header.csv", "x,y,z\n1,2,3\n").string() + "'", 3, "header must be"},
      {"part --points '" + write(dir, "word.csv", header + "1,2,abc\n").string() + "'", 3, "line 2: z_mm 'abc'"},
      {"part --points '" + write(dir, "short.csv", header + "1,2\n").string() + "'", 3, "line 2: 2 cells"},
      {"part --points '" + write(dir, "empty.csv", "").string() + "'", 3, "empty"},
      {"tcp --poses '" + write(dir, "noposes.csv", "x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n").string() + "' --axis '" +
           write(dir, "axis.csv", "axis,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\ny,0,0,0,0,0,0\n").string() + "'",
       4, "at least 4 flange poses"},
      {"part", 2, "points"},
      {"part --points '" + (dir / "header.csv").string() + "' --noise-mm -1", 2, "noise"},
      {"wobble --points x", 2, ""},
      {"part --points '" + write(dir, "collinear.csv", header + "0,0,0\n100,0,0\n200,0.5,0\n").string() + "'", 4,
       "point 3"},
      {"part --points '" + write(dir, "four.csv", header + "0,0,0\n100,0,0\n0,100,0\n5,5,5\n").string() + "'", 4,
       "exactly 3"},
      {"scanner --pairs '" +
           write(dir, "pairs.csv",
                 "scanner_x_mm,scanner_y_mm,scanner_z_mm,base_x_mm,base_y_mm,base_z_mm\n0,0,0,0,0,0\n100,0,0,100,0,0\n")
               .string() +
           "'",
       4, "at least 3"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const CliResult r = cli("calibrate " + c.args, "calibrate_bad_" + std::to_string(n++));
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
}

TEST(CalibrateCli, MeshPoseExcludesPartPose) {
  EXPECT_THROW(pipeline::load_job(std::nullopt, {"cell.part_pose=[1,2,3,0,0,0]", "cell.mesh_pose=[1,2,3,0,0,0]"}),
               pipeline::ConfigError);
  EXPECT_NO_THROW(pipeline::load_job(std::nullopt, {"cell.part_pose=auto", "cell.mesh_pose=[1,2,3,0,0,0]"}));
}

/// trajectory.csv's cells, row by row.
std::vector<std::vector<std::string>> csv_cells(const std::filesystem::path& file) {
  std::istringstream lines(read_file(file));
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line)) {
    std::vector<std::string> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

/// Runs the paper case with `sets` into dir/name, one program format (the others add time, not
/// evidence); returns report.json.
Json run_paper(const std::filesystem::path& dir, const std::string& name, const std::string& sets) {
  const CliResult r = cli("run samples/paper_sole.stl -c samples/paper.yaml --set 'export.formats=[krl]' " + sets +
                              " -o '" + (dir / name).string() + "'",
                          "mesh_pose_" + name);
  EXPECT_EQ(r.code, 0) << r.err;
  return Json::parse(read_file(dir / name / "report.json"));
}

Eigen::Isometry3d T_mesh_sole_of(const Json& report) {
  const auto& m = report["orient"]["T_mesh_sole"];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(m[0].get<double>(), m[1].get<double>(), m[2].get<double>());
  T.linear() = Eigen::Quaterniond(m[3].get<double>(), m[4].get<double>(), m[5].get<double>(), m[6].get<double>())
                   .toRotationMatrix();
  return T;
}

std::string list_of(const Eigen::Isometry3d& T) {
  const std::vector<double> abc = abc_of(T.linear());
  const Eigen::Vector3d t = T.translation();
  return "[" + full(t.x()) + "," + full(t.y()) + "," + full(t.z()) + "," + full(abc[0]) + "," + full(abc[1]) +
         "," + full(abc[2]) + "]";
}

/// The largest difference between the numbers of two trajectory.csv files; their text cells
/// (header, segment names) must be equal.
double trajectory_difference(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto rows_a = csv_cells(a), rows_b = csv_cells(b);
  EXPECT_EQ(rows_a.size(), rows_b.size());
  EXPECT_GT(rows_a.size(), 100u);
  double worst = 0;
  for (std::size_t i = 0; i < std::min(rows_a.size(), rows_b.size()); ++i) {
    EXPECT_EQ(rows_a[i].size(), rows_b[i].size()) << "row " << i;
    for (std::size_t k = 0; k < std::min(rows_a[i].size(), rows_b[i].size()); ++k) {
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double va = std::strtod(rows_a[i][k].c_str(), &end_a), vb = std::strtod(rows_b[i][k].c_str(), &end_b);
      if (*end_a != '\0' || *end_b != '\0' || rows_a[i][k].empty()) {
        EXPECT_EQ(rows_a[i][k], rows_b[i][k]) << "row " << i << " column " << k;
      } else {
        worst = std::max(worst, std::abs(va - vb));
      }
    }
  }
  return worst;
}

TEST(CalibrateCli, RunWithMeshPoseEqualsRunWithTheEquivalentPartPose) {
  // The sole's pose chosen; the mesh pose that puts it there computed here from the sole frame
  // orient found (report.json orient.T_mesh_sole): T_base_mesh = T_base_sole * T_mesh_sole^-1.
  const auto dir = own_dir("calibrate_mesh_pose");

  // Turned about z: composing in the wrong order would move the sole. With frames.spin: fixed,
  // since the optimal spin of a round nozzle is a near tie that the last bit of the part pose
  // can tip (the two poses differ by the rounding of a product, 1e-13 mm).
  const std::string turned = "[164.5,-505.75,221,-157.5,0,0]";
  const Json part = run_paper(dir, "turned_part", "--set frames.spin=fixed --set 'cell.part_pose=" + turned + "'");
  const Eigen::Isometry3d T_base_mesh = pose({164.5, -505.75, 221, -157.5, 0, 0}) * T_mesh_sole_of(part).inverse();
  const Json mesh = run_paper(dir, "turned_mesh", "--set frames.spin=fixed --set 'cell.mesh_pose=" + list_of(T_base_mesh) + "'");
  EXPECT_EQ(mesh["cell"]["placement"], "mesh_pose");
  EXPECT_LT(trajectory_difference(dir / "turned_part" / "trajectory.csv", dir / "turned_mesh" / "trajectory.csv"),
            tol::across_threads);

  // Not turned, every product is exact (identity rotations, the sole frame's translation float32
  // data and the pose a round number): the default job, spin chosen by ik, gives the very same
  // trajectory.csv.
  const Json straight = run_paper(dir, "straight_part", "--set 'cell.part_pose=[300,-450,221,0,0,0]'");
  const Eigen::Isometry3d T_base_mesh_straight = pose({300, -450, 221, 0, 0, 0}) * T_mesh_sole_of(straight).inverse();
  run_paper(dir, "straight_mesh", "--set 'cell.mesh_pose=" + list_of(T_base_mesh_straight) + "'");
  EXPECT_EQ(read_file(dir / "straight_part" / "trajectory.csv"), read_file(dir / "straight_mesh" / "trajectory.csv"));
}

// Cut from CI: two scan imports (Poisson reconstruction) take about 10 s each in release. Run it
// with `build/tests/pipeline_tests --gtest_also_run_disabled_tests
// --gtest_filter='CalibrateCli.DISABLED_*'` after changing how a scan is placed.
TEST(CalibrateCli, DISABLED_ScanUsesScannerPoseAndRefusesItBesidePartPose) {
  // A scan of the paper sole in its own frame, 1 point per mm^2.
  const auto dir = own_dir("calibrate_scanner_pose");
  geometry::SampleOptions sole;
  sole.triangles = 20000;
  const Scan scan = simulate_scan(geometry::make_sample_sole(sole), 1.0, 0.05, 7);
  const auto scan_file = write(dir, "scan.pcd", pcd(scan.points));
  const std::string run = "run '" + scan_file.string() + "' -c samples/paper.yaml --set 'export.formats=[krl]' ";
  const std::string scanner_pose = "[282.5,-452.75,200,-157.5,0,0]";
  const CliResult placed = cli(run + "--set 'cell.scanner_pose=" + scanner_pose + "' -o '" + (dir / "placed").string() + "'",
                               "scanner_pose_placed");
  ASSERT_EQ(placed.code, 0) << placed.err;
  const Json report = Json::parse(read_file(dir / "placed" / "report.json"));
  EXPECT_EQ(report["cell"]["placement"], "scanner_pose");
  // report.json poses are [x, y, z, qw, qx, qy, qz].
  const auto& used = report["cell"]["mesh_pose_base"];
  const Eigen::Isometry3d truth = pose({282.5, -452.75, 200, -157.5, 0, 0});
  const Eigen::Quaterniond q(truth.linear());
  EXPECT_NEAR(used[0].get<double>(), 282.5, tol::exact_zero * 1000);
  EXPECT_NEAR(used[1].get<double>(), -452.75, tol::exact_zero * 1000);
  EXPECT_NEAR(used[2].get<double>(), 200, tol::exact_zero * 1000);
  EXPECT_NEAR(std::abs(used[3].get<double>()), std::abs(q.w()), 1e-12);
  EXPECT_NEAR(std::abs(used[6].get<double>()), std::abs(q.z()), 1e-12);

  const CliResult both = cli(run + "--set 'cell.scanner_pose=" + scanner_pose +
                                 "' --set 'cell.part_pose=[164.5,-505.75,221,-157.5,0,0]' -o '" +
                                 (dir / "both").string() + "'",
                             "scanner_pose_both");
  EXPECT_EQ(both.code, 2) << both.err;
  EXPECT_NE(both.err.find("cell.scanner_pose"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace solepath::test
