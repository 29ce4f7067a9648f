// The import stage (docs/stages/import.md).
#include "stage.hpp"

#include "saved_state.hpp"
#include "solepath/io/error.hpp"

#include <algorithm>

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

/// The mesh checks' counts, in report.json and in the saved state alike.
Json checks_json(const io::MeshChecks& c) {
  return {{"degenerate_faces", c.degenerate_faces},
          {"duplicate_faces", c.duplicate_faces},
          {"parts", c.parts},
          {"dropped_parts", c.dropped_parts},
          {"flipped_faces", c.flipped_faces},
          {"holes", c.holes},
          {"open_edges", c.open_edges},
          {"non_manifold_edges", c.non_manifold_edges}};
}

/// A scan's cleaning counts and radii (report.json input.scan, and the saved state).
Json scan_json(const io::ScanStats& s) {
  return {{"points_read", s.points_read},
          {"removed", {{"unusable", s.unusable},
                       {"outliers", s.outliers},
                       {"voxel_grid", std::max(0LL, s.points_read - s.unusable - s.outliers - s.voxel_points)},
                       {"floor", s.floor},
                       {"strays", s.strays},
                       {"other_clusters", s.other_clusters}}},
          {"points_kept", s.kept},
          {"noise_mm", number(s.noise_mm)},
          {"spacing_mm", number(s.spacing_mm)},
          {"radii_mm", {{"voxel", number(s.voxel_mm)}, {"smooth", number(s.smooth_mm)},
                        {"cluster", number(s.cluster_mm)}}}};
}

io::ScanStats read_scan(const Json& j, const fs::path& dir) {
  auto section = [&](const char* key) -> const Json& {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_object()) {
      throw io::FileError((dir / "stage.json").string() + ": state.scan." + key +
                          " is missing or not a mapping");
    }
    return *it;
  };
  io::ScanStats s;
  s.points_read = read<long long>(j, "points_read", dir);
  const Json& removed = section("removed");
  s.unusable = read<long long>(removed, "unusable", dir);
  s.outliers = read<long long>(removed, "outliers", dir);
  s.voxel_points = s.points_read - s.unusable - s.outliers - read<long long>(removed, "voxel_grid", dir);
  s.floor = read<long long>(removed, "floor", dir);
  s.strays = read<long long>(removed, "strays", dir);
  s.other_clusters = read<long long>(removed, "other_clusters", dir);
  s.kept = read<long long>(j, "points_kept", dir);
  s.noise_mm = get_number(j, "noise_mm", dir);
  s.spacing_mm = get_number(j, "spacing_mm", dir);
  const Json& radii = section("radii_mm");
  s.voxel_mm = get_number(radii, "voxel", dir);
  s.smooth_mm = get_number(radii, "smooth", dir);
  s.cluster_mm = get_number(radii, "cluster", dir);
  return s;
}

io::MeshChecks read_checks(const Json& state, const fs::path& dir) {
  const auto it = state.find("checks");
  if (it == state.end() || !it->is_object()) {
    throw io::FileError((dir / "stage.json").string() +
                        ": state.checks is missing or not a mapping");
  }
  io::MeshChecks c;
  for (auto& [key, field] :
       {std::pair{"degenerate_faces", &c.degenerate_faces},
        std::pair{"duplicate_faces", &c.duplicate_faces}, std::pair{"parts", &c.parts},
        std::pair{"dropped_parts", &c.dropped_parts}, std::pair{"flipped_faces", &c.flipped_faces},
        std::pair{"holes", &c.holes}, std::pair{"open_edges", &c.open_edges},
        std::pair{"non_manifold_edges", &c.non_manifold_edges}}) {
    *field = static_cast<int>(read<long long>(*it, key, dir));
  }
  return c;
}

class ImportStage final : public Stage {
 public:
  std::string_view name() const override { return names::kImport; }
  std::vector<std::string_view> sections() const override { return {names::kInputSection}; }

  void run(ChainState& state) const override {
    state.imported = io::import_mesh(state.request.mesh, state.config.import);
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const io::ImportedMesh& m = state.imported;
    Json summary;

    const Eigen::AlignedBox3d box = geometry::bounding_box(*m.mesh);
    state.report[names::kInputSection] = {{"path", m.path},
                                          {"format", m.format},
                                          {"kind", m.kind},
                                          {"reader", m.reader},
                                          {"triangles", m.mesh->triangles.size()},
                                          {"vertices", m.mesh->vertices.size()},
                                          {"faces_in_file", m.faces_in_file},
                                          {"units", m.units},
                                          {"units_reason", m.units_reason},
                                          {"scale_to_mm", m.scale_to_mm},
                                          {"bbox_mm", {vec(box.min()), vec(box.max())}},
                                          {"sha256", m.sha256},
                                          {"checks", checks_json(m.checks)},
                                          {"warnings", m.warnings}};
    if (m.kind == "scan") {
      state.report[names::kInputSection]["scan_points_kept"] = m.scan_points_kept;
      state.report[names::kInputSection]["scan"] = scan_json(m.scan);
    }
    summary = state.report[names::kInputSection];
    summary["path"] = fs::path(m.path).filename().string();  // no absolute paths
    if (!dir.empty()) {
      io::write_file_atomic(dir / "mesh.ply", io::ply_mesh(*m.mesh));
      // A scan's steps (not in the saved state: run-stage never needs them to go on).
      for (const auto& cloud : m.scan_clouds) {
        io::write_file_atomic(dir / ("scan_" + cloud.name + ".ply"), io::ply_points(cloud.points, cloud.normals));
      }
    }
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const io::ImportedMesh& m = chain.imported;

    state = {{"file_name", fs::path(m.path).filename().string()},  // never an absolute path
             {"format", m.format},
             {"units", m.units},
             {"scale_to_mm", number(m.scale_to_mm)},
             {"sha256", m.sha256},
             {"removed_triangles", m.removed_triangles},
             {"warnings", m.warnings},
             {"kind", m.kind},
             {"reader", m.reader},
             {"units_reason", m.units_reason},
             {"faces_in_file", m.faces_in_file},
             {"scan_points_kept", m.scan_points_kept},
             {"checks", checks_json(m.checks)},
             {"mesh_file", "mesh.ply"}};
    if (m.kind == "scan") state["scan"] = scan_json(m.scan);
    write_if_missing(dir / "mesh.ply", [&] { return io::ply_mesh(*m.mesh); });
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    io::ImportedMesh& m = chain.imported;

    io::PlyData ply = io::read_ply_data(dir / read<std::string>(state, "mesh_file", dir));
    if (ply.triangles.empty()) throw io::FileError((dir / "mesh.ply").string() + ": no faces");
    auto mesh = std::make_shared<geometry::TriMesh>();
    mesh->vertices = std::move(ply.points);
    mesh->triangles = std::move(ply.triangles);
    m.mesh = mesh;
    m.caster = std::make_shared<const geometry::RayCaster>(m.mesh);
    m.path = read<std::string>(state, "file_name", dir);
    m.format = read<std::string>(state, "format", dir);
    m.units = read<std::string>(state, "units", dir);
    m.scale_to_mm = get_number(state, "scale_to_mm", dir);
    m.sha256 = read<std::string>(state, "sha256", dir);
    m.removed_triangles = static_cast<int>(read<long long>(state, "removed_triangles", dir));
    m.warnings = read<std::vector<std::string>>(state, "warnings", dir);
    m.kind = read<std::string>(state, "kind", dir);
    m.reader = read<std::string>(state, "reader", dir);
    m.units_reason = read<std::string>(state, "units_reason", dir);
    m.faces_in_file = static_cast<int>(read<long long>(state, "faces_in_file", dir));
    m.scan_points_kept = static_cast<int>(read<long long>(state, "scan_points_kept", dir));
    m.checks = read_checks(state, dir);
    if (state.contains("scan")) m.scan = read_scan(state["scan"], dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.imported); }
};

}  // namespace

const Stage& import_stage() {
  static const ImportStage stage;
  return stage;
}

}  // namespace solepath::pipeline
