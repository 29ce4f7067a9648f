// extract_rim's and resample's dumps (issue 4, item 6) are in the mesh frame, so they lie over
// the mesh in MeshLab or CloudCompare: checked on a sample whose file is turned and moved, so
// that a dump in the sole frame would be off the mesh.
#include "pipeline/run_cli.hpp"
#include "solepath/geometry/sample_sole.hpp"
#include "solepath/io/dump_readers.hpp"
#include "solepath/io/writers.hpp"

#include <numbers>

namespace solepath::test {
namespace {

double distance_to_mesh(const geometry::TriMesh& mesh, const Eigen::Vector3d& p) {
  double nearest = INFINITY;
  for (const auto& t : mesh.triangles) {
    nearest = std::min(nearest, point_triangle_distance(p, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                        mesh.vertices[t[2]]));
  }
  return nearest;
}

std::vector<Eigen::Vector3d> csv_points(const std::filesystem::path& file) {
  const io::CsvTable table = io::read_csv(file);
  const auto x = table.numbers("x_mm"), y = table.numbers("y_mm"), z = table.numbers("z_mm");
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < x.size(); ++i) points.emplace_back(x[i], y[i], z[i]);
  return points;
}

TEST(RimDumps, SectionsOutlineInsetHitsAndPathAreInTheMeshFrame) {
  geometry::SampleOptions options;
  options.shape = "classic";
  options.triangles = 4000;
  const geometry::SampleSole sole = geometry::make_sample_sole(options);
  // The file: the sole turned by 90 deg about z (its toe along +y) and moved.
  Eigen::Isometry3d T_file_own = Eigen::Isometry3d::Identity();
  T_file_own.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_file_own.translation() = Eigen::Vector3d(100, -50, 30);
  geometry::TriMesh file_mesh = sole.mesh;
  for (auto& v : file_mesh.vertices) v = T_file_own * v;
  const auto dir = scratch_dir("rim_dumps");
  {
    std::ofstream(dir / "sole.stl", std::ios::binary) << io::stl_binary(file_mesh, "turned sole");
  }
  const CliResult r = run_cli("run '" + (dir / "sole.stl").string() +
                                  "' --set orient.up=+z --set orient.toe=+y --set frames.spin=fixed --dump -o '" +
                                  (dir / "out").string() + "'",
                              "rim_dumps");
  ASSERT_LT(r.code, 128) << r.err;
  const auto rim_dir = dir / "out/debug/03_extract_rim";
  const auto path_dir = dir / "out/debug/04_resample";

  // Section loops: points of the mesh's surface (the STL file holds float32 coordinates).
  const auto sections = csv_points(rim_dir / "sections_mesh.csv");
  ASSERT_GT(sections.size(), 100u);
  for (std::size_t i = 0; i < sections.size(); i += 7) {
    ASSERT_LT(distance_to_mesh(file_mesh, sections[i]), tol::import_float32_mm) << "section point " << i;
  }
  // Outline and inset at the top's height; the inset over the true rim (the sample's own
  // coordinates, seen along z).
  double top = -INFINITY;
  for (const auto& v : file_mesh.vertices) top = std::max(top, v.z());
  for (const char* name : {"outline_mesh.csv", "inset_mesh.csv"}) {
    const auto points = csv_points(rim_dir / name);
    ASSERT_GT(points.size(), 10u) << name;
    for (const auto& p : points) ASSERT_NEAR(p.z(), top, tol::import_float32_mm) << name;
  }
  for (const auto& p_file : csv_points(rim_dir / "inset_mesh.csv")) {
    const Eigen::Vector2d p = (T_file_own.inverse() * p_file).head<2>();
    double nearest = INFINITY;
    const auto& truth = sole.rim.points;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector2d a = truth[i].head<2>(), b = truth[(i + 1) % truth.size()].head<2>();
      const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (a + u * (b - a) - p).norm());
    }
    ASSERT_LT(nearest, tol::rim_mm) << "inset point " << p.transpose() << " of the sole's own xy";
  }
  // The draped hits with their normals, and the resampled path: on the mesh, normals toward +z.
  const io::PlyData hits = io::read_ply_data(rim_dir / "rim.ply");
  const io::PlyData path = io::read_ply_data(path_dir / "path.ply");
  ASSERT_GT(hits.points.size(), 100u);
  ASSERT_EQ(hits.normals.size(), hits.points.size());
  ASSERT_EQ(csv_points(path_dir / "path.csv").size(), path.points.size());
  for (const io::PlyData* ply : {&hits, &path}) {
    for (std::size_t i = 0; i < ply->points.size(); i += 5) {
      ASSERT_LT(distance_to_mesh(file_mesh, ply->points[i]), tol::import_float32_mm) << "point " << i;
      if (!ply->normals.empty()) {
        ASSERT_GT(ply->normals[i].z(), 0.5) << "normal " << i;
      }
    }
  }
}

}  // namespace
}  // namespace solepath::test
