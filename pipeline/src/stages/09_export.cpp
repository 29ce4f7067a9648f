// The export stage (docs/stages/export.md).
#include "stage.hpp"

#include "../cell_model.hpp"

#include "saved_state.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/io/sha256.hpp"
#include "solepath/pipeline/commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace solepath::pipeline {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;
using namespace state;

/// safety.clearance: one entry per pair checked, its nearest approach and where.
Json clearance_json(const io::SafetyReport& safety) {
  Json list = Json::array();
  for (const kinematics::PairClearance& p : safety.clearance) {
    if (!std::isfinite(p.min_distance_mm)) continue;
    list.push_back({{"a", p.a}, {"b", p.b}, {"min_distance_mm", p.min_distance_mm},
                    {"pose", joints_deg(p.q)}, {"where", p.where}});
  }
  return list;
}

/// safety.min_clearance_mm: the smallest of them, null when the check did not run.
Json min_clearance_json(const io::SafetyReport& safety) {
  double smallest = INFINITY;
  for (const kinematics::PairClearance& p : safety.clearance) smallest = std::min(smallest, p.min_distance_mm);
  return std::isfinite(smallest) ? Json(smallest) : Json(nullptr);
}

class ExportStage final : public Stage {
 public:
  std::string_view name() const override { return names::kExport; }
  std::vector<std::string_view> sections() const override {
    return {names::kProgramsSection, names::kSafetySection};
  }

  void run(ChainState& state) const override {
    const JobConfig& config = state.config;
    const std::string mesh = state.request.mesh;
    io::ProgramContext context;
    context.version = version();
    context.input_name = fs::path(mesh).filename().string();
    context.input_sha256 = state.imported.sha256;
    context.config_hash = io::sha256_hex(state.effective.dump());
    const std::string name = config.export_options.name.empty()
                                 ? io::program_identifier(fs::path(mesh).stem().string())
                                 : config.export_options.name;
    // The last line before a program exists (docs/safety.md): the rows as the controller will
    // run them, and the gun's body against the sole mesh.
    // The whole arm, the tool and the cell (table, obstacles, sole) apart by cell.clearance_mm.
    const std::optional<io::CollisionSetup> collision =
        collision_setup(config, state.robot, state.cell, state.imported.mesh.get(),
                        state.frame.T_mesh_sole);
    state.safety = io::require_safe_program(state.trajectory, state.robot, state.cell,
                                            state.imported.caster.get(), state.frame.T_mesh_sole,
                                            config.safety, config.export_options.force,
                                            collision ? &*collision : nullptr);
    constexpr std::size_t kListed = 10;
    for (std::size_t k = 0; k < std::min(state.safety.problems.size(), kListed); ++k) {
      context.warnings.push_back(state.safety.problems[k]);
    }
    state.programs = io::make_programs(state.trajectory, state.robot, state.cell,
                                       config.export_options, name, context);
    // All texts exist before the first file is written; a write failure removes them all.
    const fs::path out = state.request.out;
    try {
      for (const auto& set : state.programs) {
        for (const auto& file : set.files) {
          io::write_file_atomic(out / "programs" / file.file_name, file.text);
        }
      }
    } catch (...) {
      clear_programs(out);
      throw;
    }
  }

  Json report(ChainState& state, const fs::path& dir) const override {
    const std::vector<io::ProgramSet>& sets = state.programs;
    Json summary;

    Json programs = Json::array();
    for (const auto& set : sets) {
      Json files = Json::array();
      for (const auto& file : set.files) {
        files.push_back("programs/" + file.file_name);
        if (!dir.empty()) io::write_file_atomic(dir / file.file_name, file.text);
      }
      programs.push_back({{"format", set.format}, {"files", files}});
    }
    state.report[names::kProgramsSection] = programs;
    // Where the bead slows below its target and no analog output lowers the flow with it, the
    // bead thickens there: say so (export.flow_output, docs/programs.md).
    Json warnings = Json::array();
    if (!state.config.export_options.flow_output.enabled()) {
      for (const kinematics::SlowDown& sd : state.trajectory.slowdowns) {
        char text[320];
        std::snprintf(text, sizeof text,
                      "the bead slows to %.1f mm/s (target %.1f) from %.1f to %.1f mm along the "
                      "rim (joint %d, %s limit) with the gun's flow unchanged: set "
                      "export.flow_output to scale it with the speed",
                      sd.min_speed_mm_s, state.trajectory.target_speed_mm_s, sd.from_mm, sd.to_mm,
                      sd.joint, sd.limit.c_str());
        warnings.push_back(std::string(text));
      }
    }
    state.report[names::kSafetySection] = {
        {"safe", state.safety.safe()},
        {"problems", state.safety.problems},
        {"min_joint_margin_deg", state.safety.min_joint_margin_deg},
        {"max_joint_step_deg", state.safety.max_joint_step_deg},
        {"max_line_step_deg", state.safety.max_line_step_deg},
        {"min_wrist_deg", state.safety.min_wrist_deg},
        {"poses_checked", state.safety.poses_checked},
        {"body_rays", state.safety.body_rays},
        {"warnings", warnings},
        {"clearance", clearance_json(state.safety)},
        {"min_clearance_mm", min_clearance_json(state.safety)},
        {"collision_poses", state.safety.collision_poses}};
    summary = {{names::kProgramsSection, programs},
               {names::kSafetySection, state.report[names::kSafetySection]}};
    return summary;
  }

  bool save(const ChainState&, Json&, const fs::path&) const override { return false; }
  void load(const fs::path&, const Json&, ChainState&) const override {
    throw std::logic_error("export is never loaded from a dump");
  }

  void show(const ChainState& state, ReportData& page) const override { page.add(state.programs); }
};

}  // namespace

const Stage& export_stage() {
  static const ExportStage stage;
  return stage;
}

}  // namespace solepath::pipeline
