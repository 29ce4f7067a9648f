// Private to the report_*.cpp files: what the page (report_page.cpp), its views (report_views.cpp)
// and its plots (report_plots.cpp) share - text and number formatting (report_format.cpp), the
// margin colours, the scene in the sole frame, and each section's writer.
#pragma once

#include "report_html.hpp"

#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace solepath::pipeline::report {

using Json = nlohmann::ordered_json;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = 180 / kPi;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- text (report_format.cpp)

/// `text` with & < > " ' as HTML entities: safe in element text and in quoted attributes.
std::string escape(std::string_view text);
/// Fixed-point text with at most `decimals` decimals, trailing zeros dropped; locale-free; "0"
/// for a non-finite value.
std::string fixed(double value, int decimals);
/// About `digits` significant digits, for tables and readouts; "nan", "inf", "-inf" as such.
std::string significant(double value, int digits = 6);
/// A JSON value as one line of text for a table cell.
std::string cell_text(const Json& value);
/// Margin 0 (at a limit or singular) red, 0.5 amber, 1 green; grey when unknown. "#rrggbb".
std::string margin_colour(double margin);
/// A step of 1, 2 or 5 times a power of ten giving about `count` intervals over `range`; 1 for
/// a range that is not positive and finite.
double nice_step(double range, double count);

/// The page's script and style sheet, pipeline/assets/report.js and report.css as they are,
/// keyed by file name; compiled in by cmake/embed_files.cmake.
const std::map<std::string, std::string>& report_assets();

// ---- the scene (report_views.cpp)

/// The parts of the page's data the two views, the 3D view and the plots share, in the sole frame.
struct Scene {
  Eigen::Isometry3d T_sole_mesh = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> mesh_sole;  ///< every vertex
  std::vector<Eigen::Vector3d> path_sole;
  std::vector<Eigen::Vector3d> tangent_sole;
  std::vector<JointMargin> margins;        ///< one per path point, or none
  std::vector<std::size_t> frame_points;   ///< path indices whose tool frames are drawn
};
Scene make_scene(const ReportData& data, const ReportHtmlOptions& options);

// ---- sections, each a <section> element

std::string summary_section(const ReportData& data, const Scene& scene);   // report_page.cpp
std::string warnings_section(const ReportData& data);                      // report_page.cpp
std::string timings_section(const ReportData& data);                       // report_page.cpp
std::string config_section(const ReportData& data);                        // report_page.cpp
std::string views_section(const ReportData& data, const Scene& scene,      // report_views.cpp
                          const ReportHtmlOptions& options);
std::string plots_section(const ReportData& data, const Scene& scene,      // report_plots.cpp
                          const ReportHtmlOptions& options);

/// The 3D view's section and the JSON object its script draws from (the decimated mesh, the
/// path, its margin colours, the tool frames). report_views.cpp.
struct View3d {
  std::string section;
  std::string data;
};
View3d view3d(const ReportData& data, const Scene& scene, const ReportHtmlOptions& options);

}  // namespace solepath::pipeline::report
