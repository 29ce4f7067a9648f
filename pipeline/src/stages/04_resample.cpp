// The resample stage (docs/stages/resample.md).
#include "stage.hpp"

#include "saved_state.hpp"

#include <algorithm>
#include <cmath>

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

/// Spacing between neighbouring points round the loop: mean, smallest and largest.
Json spacing_stats(const geometry::RimPath& path) {
  const std::size_t n = path.points.size();
  double sum = 0, lo = INFINITY, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (path.points[(i + 1) % n] - path.points[i]).norm();
    sum += d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {{"mean", sum / n}, {"min", lo}, {"max", hi}};
}

class ResampleStage final : public Stage {
 public:
  std::string_view name() const override { return names::kResample; }
  std::vector<std::string_view> sections() const override { return {names::kPathSection}; }
  std::vector<std::string_view> results() const override { return {"path.csv"}; }

  void run(ChainState& state) const override {
    state.path =
        geometry::resample(state.rim, *state.imported.caster, state.frame, state.config.resample);
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const geometry::RimPath& p = state.path;
    Json summary;

    state.report[names::kPathSection] = {
        {"points", p.points.size()}, {"spacing_mm", spacing_stats(p)}, {"length_mm", p.length}};
    summary = state.report[names::kPathSection];
    const std::string csv = io::path_csv(p);
    io::write_file_atomic(state.request.out / "path.csv", csv);
    if (dir.empty()) return summary;
    io::write_file_atomic(dir / "path.csv", csv);
    io::write_file_atomic(dir / "path.ply", io::ply_points(p.points, p.normals));
    return summary;
  }

  bool save(const ChainState& chain, Json& state, const fs::path& dir) const override {
    const geometry::RimPath& p = chain.path;

    state = {{"length_mm", number(p.length)}, {"path_file", "path.csv"}};
    write_if_missing(dir / "path.csv", [&] { return io::path_csv(p); });
    return true;
  }

  void load(const fs::path& dir, const Json& state, ChainState& chain) const override {
    geometry::RimPath& p = chain.path;

    const fs::path file = dir / read<std::string>(state, "path_file", dir);
    const io::CsvTable table = io::read_csv(file);
    const std::size_t s = table.column("s_mm"),
                      x = columns_of(table, {"x_mm", "y_mm", "z_mm"}, file),
                      n = columns_of(table, {"nx", "ny", "nz"}, file),
                      t = columns_of(table, {"tx", "ty", "tz"}, file);
    for (std::size_t r = 0; r < table.rows(); ++r) {
      p.s.push_back(table.number(r, s));
      p.points.emplace_back(table.number(r, x), table.number(r, x + 1), table.number(r, x + 2));
      p.normals.emplace_back(table.number(r, n), table.number(r, n + 1), table.number(r, n + 2));
      p.tangents.emplace_back(table.number(r, t), table.number(r, t + 1), table.number(r, t + 2));
    }
    p.length = get_number(state, "length_mm", dir);
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.path); }
};

}  // namespace

const Stage& resample_stage() {
  static const ResampleStage stage;
  return stage;
}

}  // namespace solepath::pipeline
