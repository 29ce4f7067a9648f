// Scans: a procedural sole's visible surface sampled as a scanner over a
// conveyor would see it - top and walls, Gaussian noise of sigma 0.2 mm, stray outliers and the
// floor around the sole - written as PCD, PLY point set and XYZ, run through the CLI. The rim
// found on each scan must lie within 0.5 mm everywhere of the rim found on the clean mesh (both
// ways, so it neither strays nor leaves out a stretch).
#include "pipeline/run_cli.hpp"
#include "scan_fixtures.hpp"
#include "solepath/geometry/sample_scan.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/writers.hpp"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>

namespace solepath::test {
namespace {

Points read_path(const std::filesystem::path& csv) {
  Points points;
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    points.emplace_back(v[2], v[3], v[4]);
  }
  return points;
}

double distance_to_closed_polyline(const Points& polyline, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const Eigen::Vector3d& a = polyline[i];
    const Eigen::Vector3d& b = polyline[(i + 1) % polyline.size()];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

/// Both ways: the larger of the two directed Hausdorff distances.
double rim_distance(const Points& a, const Points& b) {
  double worst = 0;
  for (const auto& p : a) worst = std::max(worst, distance_to_closed_polyline(b, p));
  for (const auto& p : b) worst = std::max(worst, distance_to_closed_polyline(a, p));
  return worst;
}

/// Every console line is solepath's own: a lower-case stage or command prefix (issue 17: PCL's
/// Poisson printed "Vertex pair not in list" lines of its own).
void expect_only_own_lines(const CliResult& r) {
  static const std::regex own("^[a-z_-]+: .*");
  for (const std::string* text : {&r.out, &r.err}) {
    std::istringstream lines(*text);
    std::string line;
    while (std::getline(lines, line)) EXPECT_TRUE(std::regex_match(line, own)) << line;
  }
}

constexpr const char* kJob =
    "orient: {up: \"+z\", toe: \"+x\"}\n"
    "resample: {spacing_mm: 1}\n"
    "frames: {spin: fixed}\n"
    "cell: {part_pose: [300, 0, 221, 90, 0, 0]}\n"
    "export: {formats: [krl]}\n";

class ScanImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of this suite in its own process, in parallel.
    dir_ = new std::filesystem::path(own_dir("scan_import"));
    geometry::SampleOptions options;
    options.triangles = 20000;
    sole_ = new geometry::SampleSole(geometry::make_sample_sole(options));
    write(*dir_ / "job.yaml", kJob);
    write(*dir_ / "clean.stl", io::stl_binary(sole_->mesh, "clean sole"));
    const CliResult r = run_cli("run '" + (*dir_ / "clean.stl").string() + "' -c '" +
                                    (*dir_ / "job.yaml").string() + "' -o '" +
                                    (*dir_ / "clean_out").string() + "'",
                                "scan_clean");
    ASSERT_EQ(r.code, 0) << r.err;
    clean_rim_ = new Points(read_path(*dir_ / "clean_out" / "path.csv"));
    scan_ = new Scan(simulate_scan(*sole_, 3.0, 0.2, 2024));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete sole_;
    delete clean_rim_;
    delete scan_;
  }

  /// Runs the scan file through the CLI; returns the rim distance to the clean rim.
  double run_scan(const std::string& file, const std::string& extra = "") {
    const auto out = *dir_ / (file + "_out");
    const CliResult r = run_cli("run '" + (*dir_ / file).string() + "' -c '" +
                                    (*dir_ / "job.yaml").string() + "' -o '" + out.string() + "' " +
                                    extra,
                                "scan_" + file);
    EXPECT_EQ(r.code, 0) << r.err;
    expect_only_own_lines(r);
    if (r.code != 0) return INFINITY;
    const auto report = nlohmann::json::parse(read_file(out / "report.json"));
    EXPECT_EQ(report["input"]["kind"], "scan");
    EXPECT_EQ(report["input"]["units"], "mm");
    RecordProperty(file + "_import_ms", std::to_string(report["timings_ms"]["import"].get<double>()));
    const double d = rim_distance(read_path(out / "path.csv"), *clean_rim_);
    RecordProperty(file + "_rim_distance_mm", std::to_string(d));
    return d;
  }

  static std::filesystem::path* dir_;
  static geometry::SampleSole* sole_;
  static Points* clean_rim_;
  static Scan* scan_;
};
std::filesystem::path* ScanImport::dir_ = nullptr;
geometry::SampleSole* ScanImport::sole_ = nullptr;
Points* ScanImport::clean_rim_ = nullptr;
Scan* ScanImport::scan_ = nullptr;

TEST_F(ScanImport, PcdRimMatchesTheCleanMesh) {
  write(*dir_ / "scan.pcd", pcd(scan_->points));
  EXPECT_LE(run_scan("scan.pcd"), tol::scan_rim_mm);
}

/// In doubles, with a few points that are finite as doubles but not as floats, or once a unit's
/// scale is applied (issue 17: such points aborted the program in PCL's kd-tree): they are
/// dropped with a warning and the rest is served.
TEST_F(ScanImport, PlyPointSetRimMatchesTheCleanMesh) {
  Points points = scan_->points;
  for (double big : {1e301, -1e301, 1e37, 3e38, 2e300}) points.emplace_back(big, 10, big);
  write(*dir_ / "scan.ply", io::ply_points(points));
  EXPECT_LE(run_scan("scan.ply"), tol::scan_rim_mm);
  const auto report = nlohmann::json::parse(read_file(*dir_ / "scan.ply_out" / "report.json"));
  bool warned = false;
  for (const auto& w : report["input"]["warnings"]) {
    warned = warned || w.get<std::string>().find("5 scan points dropped") != std::string::npos;
  }
  EXPECT_TRUE(warned) << report["input"]["warnings"].dump();
}

/// Two different scans reconstructed at the same time in one process (run-batch's threads, as
/// watch's workers): PCL's Poisson keeps global state, so they must not run at once. Before the
/// import serialised them, this printed "NonLinearSplatOrientedPoint error" and hung.
TEST_F(ScanImport, TwoScansAtOnceInOneProcessBothServed) {
  const auto batch = *dir_ / "two_scans";
  std::filesystem::create_directories(batch);
  Points shifted = scan_->points;
  for (auto& p : shifted) p.x() += 1.0;
  write(batch / "a.pcd", pcd(scan_->points));
  write(batch / "b.pcd", pcd(shifted));
  const auto out = *dir_ / "two_scans_out";
  const CliResult r = run_cli("run-batch '" + batch.string() + "' -c '" + (*dir_ / "job.yaml").string() +
                                  "' -o '" + out.string() + "' --threads 2",
                              "scan_two_at_once");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("NonLinearSplat"), std::string::npos) << r.err;
  for (const char* name : {"a", "b"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name / "path.csv")) << name;
  }
}

TEST_F(ScanImport, XyzRimMatchesTheCleanMesh) {
  write(*dir_ / "scan.xyz", xyz(scan_->points));
  EXPECT_LE(run_scan("scan.xyz"), tol::scan_rim_mm);
}

/// The same scan in metres: units auto must find them from the sole, not from the floor.
TEST_F(ScanImport, UnitsAutoDecidesFromTheSoleNotTheFloor) {
  Points metres = scan_->points;
  for (auto& p : metres) p /= 1000;
  write(*dir_ / "metres.xyz", xyz(metres));
  const auto out = *dir_ / "metres_out";
  const CliResult r = run_cli("run '" + (*dir_ / "metres.xyz").string() + "' -c '" +
                                  (*dir_ / "job.yaml").string() + "' -o '" + out.string() + "'",
                              "scan_metres");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(read_file(out / "report.json"));
  EXPECT_EQ(report["input"]["units"], "m");
  EXPECT_LE(rim_distance(read_path(out / "path.csv"), *clean_rim_), tol::scan_rim_mm);
}

TEST(ScanFiles, TooFewPointsOrGarbageExit3) {
  const auto dir = scratch_dir("scan_bad");
  write(dir / "few.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  write(dir / "text.csv", "a,b,c\n1,2,x\n");
  for (const char* file : {"few.xyz", "text.csv"}) {
    const CliResult r = run_cli("run '" + (dir / file).string() + "' -o '" +
                                    (dir / "out").string() + "'",
                                std::string("scan_bad_") + file);
    EXPECT_EQ(r.code, 3) << file << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  }
}

/// The noise and spacing import reports (report.json input.scan) against the generator's known
/// sigma and density: for points uniform by area at density rho, the distance to the nearest
/// neighbour has P(R > r) = exp(-rho pi r^2), so its median is sqrt(ln 2 / (pi rho)).
/// (A coarse Poisson depth: the estimates come before the surface, which is not scored here.)
TEST(ScanStatistics, NoiseAndSpacingMatchTheGenerator) {
  const auto dir = scratch_dir("scan_statistics");
  geometry::SampleOptions sample;
  sample.shape = "classic";
  sample.triangles = 4000;
  const geometry::SampleSole sole = geometry::make_sample_sole(sample);
  io::ImportOptions import;
  import.scan_poisson_depth = 5;
  import.scan_smooth_mm = 0;  // normals only: the cheapest fit
  struct Case {
    double density, sigma;
  };
  for (const Case c : {Case{0.5, 0.0}, Case{0.5, 0.2}, Case{0.5, 0.5}}) {
    geometry::ScanOptions options;
    options.density = c.density;
    options.noise_mm = c.sigma;
    options.table_margin_mm = 10;
    options.stray_fraction = 0;
    const auto file = dir / ("scan_" + std::to_string(c.sigma) + ".ply");
    write(file, io::ply_points(geometry::sample_scan(sole.mesh, options).points));
    const io::ImportedMesh m = io::import_mesh(file.string(), import);
    if (c.sigma == 0) {
      const double expected = std::sqrt(std::log(2.0) / (std::numbers::pi * c.density));
      EXPECT_NEAR(m.scan.spacing_mm, expected, 0.1 * expected);
      EXPECT_LT(m.scan.noise_mm, 0.05);
    } else {
      EXPECT_NEAR(m.scan.noise_mm, c.sigma, 0.1 * c.sigma) << "density " << c.density;
    }
    EXPECT_EQ(m.scan.points_read, static_cast<long long>(m.faces_in_file));
    EXPECT_GT(m.scan.floor, 0);
    EXPECT_EQ(m.scan_clouds.size(), 2u);
  }
}

/// The bad clouds of issue 17: each one line, exit 3, naming the file and the problem, quickly
/// and without a console line that is not solepath's. (The header that lies about its count and
/// the PLY of 1e301 coordinates are stored inputs: tests/bad_inputs/regressions.)
TEST(ScanFiles, BadCloudsExit3InOneLine) {
  const auto dir = scratch_dir("scan_bad_clouds");
  std::mt19937 random(17);
  std::uniform_real_distribution<double> uniform(0, 1);
  write(dir / "empty.pcd", pcd({}));
  write(dir / "one.xyz", "1 2 3\n");
  {
    std::string nan;
    for (int i = 0; i < 500; ++i) nan += "nan nan nan\n";
    write(dir / "all_nan.xyz", nan);
  }
  {
    Points huge;
    for (int i = 0; i < 500; ++i) huge.emplace_back(1e301 * (1 + uniform(random)), 1e39, -1e300);
    write(dir / "overflow.ply", io::ply_points(huge));
  }
  {
    Points plane;  // a 250 x 100 mm sheet, exactly flat: nothing stands on it
    for (int i = 0; i < 250; ++i) {
      for (int j = 0; j < 100; ++j) plane.emplace_back(i, j, 5);
    }
    write(dir / "plane.xyz", xyz(plane));
  }
  {
    Points wide;  // 10 km across, points far apart: no object in it
    for (int i = 0; i < 3000; ++i) wide.emplace_back(1e7 * uniform(random), 1e7 * uniform(random), 50 * uniform(random));
    write(dir / "ten_km.xyz", xyz(wide));
  }
  {
    geometry::SampleOptions sample;
    sample.triangles = 4000;
    const geometry::SampleSole sole = geometry::make_sample_sole(sample);
    geometry::ScanOptions options;
    options.density = 0.5;
    options.table_margin_mm = 0;
    geometry::SampleScan scan = geometry::sample_scan(sole.mesh, options);
    const std::size_t one = scan.points.size();
    for (std::size_t i = 0; i < one; ++i) scan.points.push_back(scan.points[i] + Eigen::Vector3d(0, 150, 0));
    write(dir / "two_soles.xyz", xyz(scan.points));
  }
  const std::pair<const char*, const char*> cases[] = {
      {"empty.pcd", "no points"},         {"one.xyz", "only 1 usable points"},
      {"all_nan.xyz", "only 0 usable"},   {"overflow.ply", "usable points (of 500"},
      {"plane.xyz", "one plane"},         {"ten_km.xyz", "no unit explains"},
      {"two_soles.xyz", "two soles side by side"}};
  for (const auto& [file, words] : cases) {
    const CliResult r = run_cli("run '" + (dir / file).string() + "' -o '" +
                                    (dir / (std::string(file) + "_out")).string() + "'",
                                std::string("scan_bad_cloud_") + file);
    EXPECT_EQ(r.code, 3) << file << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << file << ": " << r.err;
    expect_only_own_lines(r);
  }
}

}  // namespace
}  // namespace solepath::test
