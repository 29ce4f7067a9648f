// The extract_rim stage (docs/stages/extract_rim.md).
#include "stage.hpp"

#include "saved_state.hpp"
#include "solepath/io/error.hpp"

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

/// The inset and the outline as they lie in the mesh: the section loops at their heights, the
/// outline and the inset at the top's height, to lay over the mesh in MeshLab or CloudCompare.
void dump_mesh_frame(const geometry::Rim& r, const geometry::SoleFrame& frame,
                     const fs::path& dir) {
  auto to_mesh = [&](const Eigen::Vector2d& p, double z) {
    return Eigen::Vector3d(frame.T_mesh_sole * Eigen::Vector3d(p.x(), p.y(), z));
  };
  io::CsvWriter sections({"loop", "i", "x_mm", "y_mm", "z_mm"});
  for (std::size_t k = 0; k < r.section_loops.size(); ++k) {
    const auto& loop = r.section_loops[k].points;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      sections.add(k).add(i).add(to_mesh(loop[i], r.section_loop_z[k]));
      sections.end_row();
    }
  }
  io::write_file_atomic(dir / "sections_mesh.csv", sections.text());
  for (const auto& [name, loop] :
       {std::pair{"outline_mesh.csv", &r.outline}, std::pair{"inset_mesh.csv", &r.inset}}) {
    io::CsvWriter csv({"i", "x_mm", "y_mm", "z_mm"});
    for (std::size_t i = 0; i < loop->points.size(); ++i) {
      csv.add(i).add(to_mesh(loop->points[i], r.top_z));
      csv.end_row();
    }
    io::write_file_atomic(dir / name, csv.text());
  }
}

class ExtractRimStage final : public Stage {
 public:
  std::string_view name() const override { return names::kExtractRim; }
  std::vector<std::string_view> sections() const override { return {names::kRimSection}; }

  void run(ChainState& state) const override {
    state.rim =
        geometry::extract_rim(*state.imported.caster, state.frame, state.config.extract_rim);
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const geometry::Rim& r = state.rim;
    Json summary;

    state.report[names::kRimSection] = {{"method", r.method},
                                        {"inset_mm", state.config.extract_rim.inset_mm},
                                        {"length_mm", r.length_mm},
                                        {"closed", r.rim.closed},
                                        {"section_z_mm", r.section_z},
                                        {"outline_points", r.outline.points.size()},
                                        {"rim_points", r.rim.points.size()},
                                        {"warnings", r.warnings}};
    summary = state.report[names::kRimSection];
    if (dir.empty()) return summary;
    io::write_file_atomic(dir / "outline_sole.csv", loop2_csv(r.outline));
    io::write_file_atomic(dir / "inset_sole.csv", loop2_csv(r.inset));
    io::write_file_atomic(dir / "rim.ply", io::ply_points(r.rim.points, r.rim.normals));
    dump_mesh_frame(r, state.frame, dir);
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const geometry::Rim& r = chain.rim;

    state = {{"method", r.method},
             {"section_z_mm", number(r.section_z)},
             {"top_z_mm", number(r.top_z)},
             {"length_mm", number(r.length_mm)},
             {"rim_closed", r.rim.closed},
             {"outline_closed", r.outline.closed},
             {"inset_closed", r.inset.closed},
             {"warnings", r.warnings},
             {"rim_file", "rim.ply"},
             {"outline_file", "outline_sole.csv"},
             {"inset_file", "inset_sole.csv"},
             {"section_loops_file", "state_section_loops.csv"}};
    write_if_missing(dir / "rim.ply", [&] { return io::ply_points(r.rim.points, r.rim.normals); });
    io::CsvWriter loops({"loop", "closed", "z_mm", "x_mm", "y_mm"});
    for (std::size_t l = 0; l < r.section_loops.size(); ++l) {
      const double z = l < r.section_loop_z.size() ? r.section_loop_z[l] : std::nan("");
      for (const auto& p : r.section_loops[l].points) {
        loops.add(l).add(r.section_loops[l].closed ? 1 : 0).add(z).add(p.x()).add(p.y());
        loops.end_row();
      }
    }
    io::write_file_atomic(dir / "state_section_loops.csv", loops.text());
    write_if_missing(dir / "outline_sole.csv", [&] { return loop2_csv(r.outline); });
    write_if_missing(dir / "inset_sole.csv", [&] { return loop2_csv(r.inset); });
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    geometry::Rim& r = chain.rim;

    const fs::path rim_file = dir / read<std::string>(state, "rim_file", dir);
    io::PlyData ply = io::read_ply_data(rim_file);
    if (ply.normals.size() != ply.points.size())
      throw io::FileError(rim_file.string() + ": no normals");
    r.rim.points = std::move(ply.points);
    r.rim.normals = std::move(ply.normals);
    r.rim.closed = read<bool>(state, "rim_closed", dir);
    r.outline = read_loop2(dir / read<std::string>(state, "outline_file", dir),
                           read<bool>(state, "outline_closed", dir));
    r.inset = read_loop2(dir / read<std::string>(state, "inset_file", dir),
                         read<bool>(state, "inset_closed", dir));
    r.method = read<std::string>(state, "method", dir);
    r.section_z = get_number(state, "section_z_mm", dir);
    r.top_z = get_number(state, "top_z_mm", dir);
    r.length_mm = get_number(state, "length_mm", dir);
    const fs::path loops_file = dir / read<std::string>(state, "section_loops_file", dir);
    const io::CsvTable loops = io::read_csv(loops_file);
    const std::size_t loop = loops.column("loop"), closed = loops.column("closed"),
                      z = loops.column("z_mm"), x = loops.column("x_mm"), y = loops.column("y_mm");
    for (std::size_t row = 0; row < loops.rows(); ++row) {
      const auto l = static_cast<std::size_t>(loops.integer(row, loop));
      if (l > r.section_loops.size())
        throw io::FileError(loops_file.string() + ": loops out of order");
      if (l == r.section_loops.size()) {
        r.section_loops.emplace_back();
        r.section_loops.back().closed = loops.integer(row, closed) != 0;
        r.section_loop_z.push_back(loops.number(row, z));
      }
      r.section_loops.back().points.emplace_back(loops.number(row, x), loops.number(row, y));
    }
    r.warnings = read<std::vector<std::string>>(state, "warnings", dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.rim); }
};

}  // namespace

const Stage& extract_rim_stage() {
  static const ExtractRimStage stage;
  return stage;
}

}  // namespace solepath::pipeline
