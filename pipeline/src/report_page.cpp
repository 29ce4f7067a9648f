// report.html: one self-contained page (docs/report.md). Everything is drawn in C++ as inline
// SVG, so the page shows its views and plots even with scripts off; the inline script
// (pipeline/assets/report.js) only adds the interactive 3D view and the value readout under each
// plot. No external resource of any kind: a Content-Security-Policy of default-src 'none' makes
// the browser refuse one should an edit ever add it by mistake. This file writes the page's frame
// and its text sections (summary, warnings, timings, configuration); report_views.cpp and
// report_plots.cpp the rest. report.json's sections are read by the names in stages/names.hpp.
#include "report_parts.hpp"

#include "stages/names.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace solepath::pipeline {
namespace report {
namespace {

/// The key under which report.json carries the program's version (written by the runner).
constexpr std::string_view kVersionKey = "solepath_version";

/// The number at report[section][key], if there is one.
std::optional<double> number_at(const Json& report, std::string_view section, std::string_view key) {
  if (report.contains(section) && report[section].is_object() && report[section].contains(key) &&
      report[section][key].is_number()) {
    return report[section][key].get<double>();
  }
  return std::nullopt;
}

/// One report.json section as a table: an object's fields (one level of nesting flattened to
/// "field.sub"), an array's items (a programs list as format and files), or a single value.
void section_table(std::ostringstream& html, const std::string& key, const Json& value) {
  html << "<table class=\"kv\"><caption>" << escape(key) << "</caption>\n";
  if (value.is_object()) {
    for (auto field = value.begin(); field != value.end(); ++field) {
      if (field->is_object()) {
        for (auto sub = field->begin(); sub != field->end(); ++sub) {
          html << "<tr><th>" << escape(field.key() + "." + sub.key()) << "</th><td>" << escape(cell_text(*sub))
               << "</td></tr>\n";
        }
      } else {
        html << "<tr><th>" << escape(field.key()) << "</th><td>" << escape(cell_text(*field)) << "</td></tr>\n";
      }
    }
  } else if (value.is_array()) {
    for (const auto& item : value) {
      if (item.is_object() && item.contains("format")) {
        html << "<tr><th>" << escape(cell_text(item["format"])) << "</th><td>"
             << escape(item.contains("files") ? cell_text(item["files"]) : "") << "</td></tr>\n";
      } else {
        html << "<tr><td colspan=\"2\">" << escape(cell_text(item)) << "</td></tr>\n";
      }
    }
  } else {
    html << "<tr><td colspan=\"2\">" << escape(cell_text(value)) << "</td></tr>\n";
  }
  html << "</table>\n";
}

void collect_warnings(const Json& value, const std::string& where, std::vector<std::string>& out) {
  if (!value.is_object()) return;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string name = where.empty() ? it.key() : where + "." + it.key();
    if (it.key() == "warnings" && it->is_array()) {
      for (const auto& w : *it) out.push_back((where.empty() ? std::string("run") : where) + ": " + cell_text(w));
    } else if (it->is_object()) {
      collect_warnings(*it, name, out);
    }
  }
}

/// The page's head and its header: title, version, robot, status, and the section links.
std::string page_head(const ReportData& data) {
  const std::string title = data.input_name.empty() ? "solepath report" : "solepath report: " + data.input_name;
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
          "style-src 'unsafe-inline'; img-src data:\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<link rel=\"icon\" href=\"data:,\">\n<title>" << escape(title) << "</title>\n<style>\n"
       << report_assets().at("report.css") << "</style>\n</head>\n<body>\n<header><h1>" << escape(title)
       << "</h1><p>";
  const Json& r = data.report;
  if (r.contains(kVersionKey)) html << "solepath " << escape(cell_text(r[kVersionKey])) << " &middot; ";
  if (r.contains(names::kRobotSection) && r[names::kRobotSection].contains("name")) {
    html << "robot " << escape(cell_text(r[names::kRobotSection]["name"])) << " &middot; ";
  }
  if (r.contains(names::kErrorKey)) {
    html << "<span class=\"failed\">failed: " << escape(cell_text(r[names::kErrorKey])) << "</span>";
  } else {
    html << "done";
  }
  html << "</p><nav><a href=\"#summary\">summary</a><a href=\"#warnings\">warnings</a><a href=\"#views\">views</a>"
          "<a href=\"#view3d\">3D</a><a href=\"#plots\">plots</a><a href=\"#timings\">timings</a><a href=\"#config\">config</a></nav>"
          "</header>\n<main>\n";
  return html.str();
}

}  // namespace

std::string summary_section(const ReportData& data, const Scene& scene) {
  const Json& r = data.report;
  std::ostringstream html;
  html << "<section id=\"summary\"><h2>Summary</h2>\n<div class=\"cards\">";
  auto card = [&](const std::string& label, const std::string& value, const std::string& note = "") {
    html << "<div class=\"card\"><div class=\"label\">" << escape(label) << "</div><div class=\"value\">"
         << escape(value) << "</div>" << (note.empty() ? "" : "<div class=\"note\">" + escape(note) + "</div>")
         << "</div>";
  };
  card("status", r.contains(names::kErrorKey) ? "failed" : "done");
  if (auto v = number_at(r, names::kPathSection, "points")) card("path points", fixed(*v, 0));
  if (auto v = number_at(r, names::kRimSection, "length_mm")) card("rim length", fixed(*v, 1) + " mm");
  if (auto v = number_at(r, names::kTrajectorySection, "duration_s")) card("process time", fixed(*v, 2) + " s");
  if (auto v = number_at(r, names::kTrajectorySection, "tcp_speed_mm_s")) {
    card("TCP speed (mean)", fixed(*v, 1) + " mm/s");
  }
  if (auto v = number_at(r, names::kTrajectorySection, "max_joint_speed_ratio")) {
    card("peak joint speed", fixed(100 * *v, 1) + " % of limit");
  }
  if (auto v = number_at(r, names::kSimulationSection, "max_position_error_mm")) {
    card("max tracking error", significant(*v, 3) + " mm");
  }
  if (!scene.margins.empty()) {
    double worst = INFINITY;
    std::size_t at = 0;
    for (std::size_t i = 0; i < scene.margins.size(); ++i) {
      if (scene.margins[i].margin < worst) {
        worst = scene.margins[i].margin;
        at = i;
      }
    }
    card("smallest margin", fixed(worst, 3), "at point " + std::to_string(at));
  }
  html << "</div>\n<div class=\"tables\">\n";
  for (auto it = r.begin(); it != r.end(); ++it) {
    const std::string& key = it.key();
    if (key == names::kTimingsSection || key == kVersionKey || key == names::kErrorKey) continue;
    section_table(html, key, *it);
  }
  html << "</div></section>\n";
  return html.str();
}

std::string warnings_section(const ReportData& data) {
  std::ostringstream html;
  html << "<section id=\"warnings\"><h2>Warnings</h2>\n";
  if (data.report.contains(names::kErrorKey)) {
    html << "<p class=\"error\">" << escape(cell_text(data.report[names::kErrorKey])) << "</p>\n";
  }
  std::vector<std::string> warnings;
  collect_warnings(data.report, "", warnings);
  if (warnings.empty()) {
    html << "<p>No warnings.</p>\n";
  } else {
    html << "<ul>\n";
    for (const auto& w : warnings) html << "<li>" << escape(w) << "</li>\n";
    html << "</ul>\n";
  }
  html << "</section>\n";
  return html.str();
}

std::string timings_section(const ReportData& data) {
  std::ostringstream html;
  html << "<section id=\"timings\"><h2>Stage timings</h2>\n";
  const Json& timings =
      data.report.contains(names::kTimingsSection) ? data.report[names::kTimingsSection] : Json::object();
  double longest = 0;
  for (auto it = timings.begin(); it != timings.end(); ++it) {
    if (it.key() != "total" && it->is_number()) longest = std::max(longest, it->get<double>());
  }
  if (timings.empty()) {
    html << "<p>No stage was run.</p>\n";
  } else {
    html << "<table class=\"timings\"><tr><th>stage</th><th>ms</th><th></th></tr>\n";
    for (auto it = timings.begin(); it != timings.end(); ++it) {
      if (!it->is_number()) continue;
      const double ms = it->get<double>();
      const double share = it.key() == "total" || longest <= 0 ? 0 : 100 * ms / longest;
      html << "<tr><td>" << escape(it.key()) << "</td><td class=\"num\">" << fixed(ms, 1)
           << "</td><td><div class=\"bar\" style=\"width:" << fixed(share, 1) << "%\"></div></td></tr>\n";
    }
    html << "</table>\n";
  }
  if (data.report.contains(names::kRunStageSection)) {
    html << "<p>run-stage: " << escape(cell_text(data.report[names::kRunStageSection]))
         << " (loaded stages have no time)</p>\n";
  }
  html << "</section>\n";
  return html.str();
}

std::string config_section(const ReportData& data) {
  return "<section id=\"config\"><h2>Effective configuration</h2>\n<pre>" + escape(data.effective.dump(2)) +
         "</pre></section>\n";
}

}  // namespace report

void ReportHtmlOptions::validate() const {
  auto positive = [](const char* name, double value) {
    if (!(value > 0)) {
      throw std::invalid_argument(std::string(name) + " = " + report::significant(value) + ": must be positive");
    }
  };
  positive("view_width_px", view_width_px);
  positive("raster_cells", raster_cells);
  positive("mesh_triangles_3d", mesh_triangles_3d);
  positive("plot_samples_per_s", plot_samples_per_s);
  positive("axis_length_mm", axis_length_mm);
  positive("axes_drawn", axes_drawn);
}

std::string report_html(const ReportData& data, const ReportHtmlOptions& options) {
  using namespace report;
  options.validate();
  const Scene scene = make_scene(data, options);
  const View3d view3d_parts = view3d(data, scene, options);
  std::ostringstream html;
  html << page_head(data) << summary_section(data, scene) << warnings_section(data)
       << views_section(data, scene, options) << view3d_parts.section << plots_section(data, scene, options)
       << timings_section(data) << config_section(data);
  html << "</main>\n<script type=\"application/json\" id=\"solepath-data\">" << view3d_parts.data
       << "</script>\n<script>\n" << report_assets().at("report.js") << "</script>\n</body>\n</html>\n";
  return html.str();
}

}  // namespace solepath::pipeline
