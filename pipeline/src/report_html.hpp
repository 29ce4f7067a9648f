// Private to pipeline/: report.html, one self-contained page (inline SVG, inline JavaScript, no
// network) that shows what a run made: top and side views of the sole with the outline, the inset,
// the path coloured by the robot's limit and singularity margin, the tool axes and the start; an
// interactive 3D view; plots of joints, joint speeds against their limits, TCP speed and tracking
// errors; the report.json summary, warnings, stage timings and the effective config.
// docs/report.md describes the page; report_page.cpp, report_views.cpp and report_plots.cpp write
// it. Units inside: mm, rad, s (degrees only on the page).
#pragma once

#include "solepath/geometry/types.hpp"
#include "solepath/io/mesh_import.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/stages.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace solepath::pipeline {

/// Everything the page is drawn from. The chain's runner adds each stage's output as it is made
/// (or loaded, for run-stage), so a run that fails half-way still gets a page of what it has.
struct ReportData {
  nlohmann::ordered_json report = nlohmann::ordered_json::object();     ///< report.json
  nlohmann::ordered_json effective = nlohmann::ordered_json::object();  ///< config.effective.json
  std::string input_name;  ///< the mesh file's name, for the title

  std::shared_ptr<const geometry::TriMesh> mesh;  ///< mesh frame, mm
  std::optional<geometry::SoleFrame> frame;
  std::optional<geometry::Rim> rim;
  std::optional<geometry::RimPath> path;
  std::optional<geometry::ToolPath> tools;
  std::optional<kinematics::Robot> robot;
  kinematics::Cell cell;
  std::optional<kinematics::JointPath> joints;
  std::optional<kinematics::Trajectory> trajectory;
  std::optional<kinematics::TrackingResult> tracking;

  void add(const io::ImportedMesh& m) { mesh = m.mesh; }
  void add(const geometry::SoleFrame& f) { frame = f; }
  void add(const geometry::Rim& r) { rim = r; }
  void add(const geometry::RimPath& p) { path = p; }
  void add(const geometry::ToolPath& t) { tools = t; }
  void add(const kinematics::JointPath& j) { joints = j; }
  void add(const kinematics::Trajectory& t) { trajectory = t; }
  void add(const kinematics::TrackingResult& r) { tracking = r; }
  void add(const std::vector<io::ProgramSet>&) {}  // listed from report.json
};

/// Limits of the page's size: the mesh is drawn from a silhouette raster and a decimated copy, so
/// a 4-million-triangle scan gives a page about as large as a 20-thousand-triangle sample.
struct ReportHtmlOptions {
  int view_width_px = 960;          ///< width of the top and side views
  int raster_cells = 640;           ///< silhouette raster cells along the longer side
  int mesh_triangles_3d = 5000;     ///< target triangle count of the 3D view's decimated mesh
  int plot_samples_per_s = 100;     ///< sampling of the interpolated reference for the plots
  double axis_length_mm = 12;       ///< tool axes drawn this long
  int axes_drawn = 36;              ///< about this many tool frames drawn along the path
  void validate() const;            ///< throws std::invalid_argument naming the field
};

/// The page as one string (UTF-8). Never throws for missing parts: a section without its data
/// says so.
std::string report_html(const ReportData& data, const ReportHtmlOptions& options = {});

/// How far robot joints q are from trouble, each part 0..1, as solve_ik measures a branch's
/// clearance (JointPath::min_clearance is the least `margin` along the path): `limit` = min over
/// the joints of 2 * distance to the nearer limit / range (1 mid-range, 0 at a limit), `wrist` and
/// `elbow` = kinematics::singularity_distance / (pi / 2) (1 at 90 deg from the singularity, 0 on
/// it), `margin` = the least of the three, never below 0. `joint` is the 0-based index of the joint
/// nearest its limit.
struct JointMargin {
  double margin = 0, limit = 0, wrist = 0, elbow = 0;
  int joint = -1;
};
JointMargin joint_margin(const kinematics::Robot& robot, const kinematics::Joints& q);

}  // namespace solepath::pipeline
