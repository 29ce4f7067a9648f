// report.html's views of the sole: the scene in the sole frame with each path point's margin, the
// top and side views as inline SVG (the mesh's silhouette and height contours from a raster, the
// outline and inset, the path, its tool frames and its start), and the 3D view's data (a
// decimated copy of the mesh) for the page's script.
#include "report_parts.hpp"

#include "solepath/geometry/raster.hpp"
#include "solepath/geometry/simplify.hpp"
#include "solepath/kinematics/robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>

namespace solepath::pipeline {
namespace report {
namespace {

// ---------------------------------------------------------------------------------------------
// Views: the mesh rasterised in view coordinates (u right, v up, w toward the viewer).

struct View {
  Eigen::Matrix3d R_view_sole;  ///< rows: u, v, w axes in the sole frame
  std::string name;
};

/// Maps view coordinates (mm) to SVG pixels.
struct ViewMap {
  double u_min = 0, v_max = 0, scale = 1, pad = 24;
  double x(double u) const { return pad + (u - u_min) * scale; }
  double y(double v) const { return pad + (v_max - v) * scale; }
  std::string xy(const Eigen::Vector2d& p) const { return fixed(x(p.x()), 1) + "," + fixed(y(p.y()), 1); }
};

Eigen::Vector3d project(const View& view, const Eigen::Vector3d& p_sole) {
  return Eigen::Vector3d(view.R_view_sole * p_sole);
}

/// Each line simplified (Douglas-Peucker) to within `tolerance`.
std::vector<geometry::Polyline2> simplified(std::vector<geometry::Polyline2> lines, double tolerance) {
  for (auto& line : lines) line.points = geometry::simplify_polyline(line.points, line.closed, tolerance);
  return lines;
}

/// SVG path data for the lines: M, L, and Z where a line is closed.
std::string lines_path(const std::vector<geometry::Polyline2>& lines, const ViewMap& map) {
  std::string d;
  for (const auto& line : lines) {
    if (line.points.size() < 2) continue;
    for (std::size_t k = 0; k < line.points.size(); ++k) {
      d += k ? 'L' : 'M';
      d += map.xy(line.points[k]);
    }
    if (line.closed) d += "Z";
  }
  return d;
}

std::string margin_title(const Scene& scene, const ReportData& data, std::size_t i) {
  std::string text = "point " + std::to_string(i);
  if (data.path && i < data.path->s.size()) text += ", s = " + fixed(data.path->s[i], 1) + " mm";
  if (i < scene.margins.size()) {
    const JointMargin& m = scene.margins[i];
    text += ", margin " + fixed(m.margin, 3) + " (limits " + fixed(m.limit, 3);
    if (m.joint >= 0) text += " at J" + std::to_string(m.joint + 1);
    text += ", wrist " + fixed(m.wrist, 3) + ", elbow " + fixed(m.elbow, 3) + ")";
  }
  return text;
}

/// The mesh: its silhouette, and for the top view the bonding surface's height contours.
void draw_mesh(std::ostringstream& svg, const ReportData& data, const Scene& scene, const View& view,
               const ReportHtmlOptions& options, const ViewMap& map) {
  std::vector<Eigen::Vector3d> uvw(scene.mesh_sole.size());
  Eigen::AlignedBox2d mesh_box;
  for (std::size_t k = 0; k < uvw.size(); ++k) {
    uvw[k] = project(view, scene.mesh_sole[k]);
    mesh_box.extend(uvw[k].head<2>());
  }
  const geometry::Raster raster = geometry::rasterise(uvw, data.mesh->triangles, mesh_box, options.raster_cells);
  const auto outline = simplified(geometry::silhouette_lines(raster), 0.6 * raster.cell);
  svg << "<path class=\"silhouette\" fill-rule=\"evenodd\" fill=\"#ebe6dc\" stroke=\"#a89f8c\" "
         "stroke-width=\"1\" d=\""
      << lines_path(outline, map) << "\"/>\n";
  if (view.name != "top") return;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < raster.inside.size(); ++k) {
    if (raster.inside[k]) {
      lo = std::min<double>(lo, raster.depth[k]);
      hi = std::max<double>(hi, raster.depth[k]);
    }
  }
  const double step = nice_step(hi - lo, 8);
  std::string d;
  if (hi > lo) {
    for (double level = std::ceil(lo / step) * step; level < hi; level += step) {
      d += lines_path(simplified(geometry::depth_lines(raster, level), 0.5 * raster.cell), map);
    }
  }
  if (!d.empty()) {
    svg << "<path class=\"contours\" fill=\"none\" stroke=\"#c9bfab\" stroke-width=\"0.8\" d=\"" << d
        << "\"><title>height contours of the bonding surface every " << significant(step, 3)
        << " mm</title></path>\n";
  }
}

/// The rim's outline and inset (sole xy), for the top view.
void draw_outline_and_inset(std::ostringstream& svg, const geometry::Rim& rim, const View& view,
                            const ViewMap& map) {
  auto loop = [&](const geometry::Polyline2& l, const char* cls, const char* style) {
    if (l.points.size() < 2) return;
    svg << "<polyline class=\"" << cls << "\" fill=\"none\" " << style << " points=\"";
    for (const auto& p : l.points) svg << map.xy(project(view, {p.x(), p.y(), 0}).head<2>()) << " ";
    if (l.closed) svg << map.xy(project(view, {l.points[0].x(), l.points[0].y(), 0}).head<2>());
    svg << "\"/>\n";
  };
  loop(rim.outline, "outline", "stroke=\"#3b3b3b\" stroke-width=\"1.3\"");
  loop(rim.inset, "inset", "stroke=\"#6d6d6d\" stroke-width=\"1\" stroke-dasharray=\"5 3\"");
}

/// The tool frames at scene.frame_points: x red, y green, the approach axis z blue.
void draw_tool_axes(std::ostringstream& svg, const geometry::ToolPath& tools, const Scene& scene, const View& view,
                    const ReportHtmlOptions& options, const ViewMap& map) {
  const double L = options.axis_length_mm;
  for (std::size_t i : scene.frame_points) {
    if (i >= tools.T_part_tcp.size()) continue;
    const Eigen::Isometry3d& T = tools.T_part_tcp[i];
    const Eigen::Vector3d p = T.translation();
    auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* colour) {
      svg << "<line x1=\"" << fixed(map.x(project(view, a).x()), 1) << "\" y1=\""
          << fixed(map.y(project(view, a).y()), 1) << "\" x2=\"" << fixed(map.x(project(view, b).x()), 1)
          << "\" y2=\"" << fixed(map.y(project(view, b).y()), 1) << "\" stroke=\"" << colour << "\"/>";
    };
    line(p, p + L * T.linear().col(0), "#d62728");
    line(p, p + L * T.linear().col(1), "#2ca02c");
    // The approach axis points into the surface: drawn from where the tool comes from.
    line(p - L * T.linear().col(2), p, "#1f5fbf");
    svg << "\n";
  }
}

/// The start point, labelled, and an arrow along the direction of travel.
void draw_start(std::ostringstream& svg, const Scene& scene, const View& view, const ViewMap& map) {
  const std::size_t n = scene.path_sole.size();
  const Eigen::Vector3d s = project(view, scene.path_sole[0]);
  Eigen::Vector3d along = scene.tangent_sole.empty() ? Eigen::Vector3d(scene.path_sole[1 % n] - scene.path_sole[0])
                                                     : scene.tangent_sole[0];
  Eigen::Vector2d dir = (view.R_view_sole * along).head<2>();
  if (dir.norm() > 1e-9) {
    dir.normalize();
    const double arrow_mm = 28 / map.scale;  // 28 px whatever the scale
    const Eigen::Vector2d tip = s.head<2>() + arrow_mm * dir;
    svg << "<line class=\"direction\" x1=\"" << fixed(map.x(s.x()), 1) << "\" y1=\"" << fixed(map.y(s.y()), 1)
        << "\" x2=\"" << fixed(map.x(tip.x()), 1) << "\" y2=\"" << fixed(map.y(tip.y()), 1)
        << "\" stroke=\"#111\" stroke-width=\"1.6\" marker-end=\"url(#arrow-" << view.name << ")\"/>\n";
  }
  svg << "<circle class=\"start\" cx=\"" << fixed(map.x(s.x()), 1) << "\" cy=\"" << fixed(map.y(s.y()), 1)
      << "\" r=\"5.5\" fill=\"none\" stroke=\"#111\" stroke-width=\"1.6\"><title>start (point 0)</title></circle>"
      << "<text x=\"" << fixed(map.x(s.x()) - 8, 1) << "\" y=\"" << fixed(map.y(s.y()) - 9, 1)
      << "\" font-size=\"12\" text-anchor=\"end\" fill=\"#111\">start</text>\n";
}

/// The path, its tool frames, its points in their margin colours, and its start.
void draw_path(std::ostringstream& svg, const ReportData& data, const Scene& scene, const View& view,
               const ReportHtmlOptions& options, const ViewMap& map) {
  const std::size_t n = scene.path_sole.size();
  double mean_w = 0;
  for (const auto& p : scene.path_sole) mean_w += project(view, p).z() / static_cast<double>(n);
  svg << "<polyline class=\"path\" fill=\"none\" stroke=\"#333\" stroke-width=\"0.9\" points=\"";
  for (std::size_t i = 0; i <= n; ++i) svg << map.xy(project(view, scene.path_sole[i % n]).head<2>()) << " ";
  svg << "\"/>\n<g class=\"axes\" stroke-width=\"1.2\" stroke-linecap=\"round\">\n";
  if (data.tools) draw_tool_axes(svg, *data.tools, scene, view, options, map);
  svg << "</g>\n<g class=\"points\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = project(view, scene.path_sole[i]);
    const double margin = i < scene.margins.size() ? scene.margins[i].margin : kNaN;
    // In the side view the far half of the loop lies behind the sole: drawn fainter.
    const bool far = view.name != "top" && q.z() < mean_w;
    svg << "<circle cx=\"" << fixed(map.x(q.x()), 1) << "\" cy=\"" << fixed(map.y(q.y()), 1)
        << "\" r=\"2.6\" fill=\"" << margin_colour(margin) << "\"" << (far ? " opacity=\"0.45\"" : "")
        << "><title>" << escape(margin_title(scene, data, i)) << "</title></circle>\n";
  }
  svg << "</g>\n";
  draw_start(svg, scene, view, map);
}

std::string view_svg(const ReportData& data, const Scene& scene, const View& view,
                     const ReportHtmlOptions& options, double scale, const Eigen::AlignedBox2d& bounds,
                     const std::string& caption) {
  ViewMap map;
  map.u_min = bounds.min().x();
  map.v_max = bounds.max().y();
  map.scale = scale;
  const int width = static_cast<int>(std::ceil(2 * map.pad + bounds.sizes().x() * scale));
  const int height = static_cast<int>(std::ceil(2 * map.pad + bounds.sizes().y() * scale)) + 18;
  std::ostringstream svg;
  svg << "<svg class=\"view\" id=\"view-" << view.name << "\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "
      << width << " " << height << "\" width=\"" << width << "\" height=\"" << height
      << "\" role=\"img\" aria-label=\"" << escape(caption) << "\">\n";
  svg << "<defs><marker id=\"arrow-" << view.name
      << "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
         "orient=\"auto-start-reverse\"><path d=\"M0,0L10,5L0,10z\" fill=\"#111\"/></marker></defs>\n";
  if (data.mesh && !scene.mesh_sole.empty()) draw_mesh(svg, data, scene, view, options, map);
  if (view.name == "top" && data.rim) draw_outline_and_inset(svg, *data.rim, view, map);
  if (!scene.path_sole.empty()) draw_path(svg, data, scene, view, options, map);

  // Scale bar and caption.
  const double bar_mm = nice_step(bounds.sizes().x(), 5);
  const double bar_px = bar_mm * scale;
  const double y_bar = height - 10;
  svg << "<g class=\"scale\" font-size=\"11\" fill=\"#333\"><line x1=\"" << fixed(map.pad, 1) << "\" y1=\""
      << fixed(y_bar, 1) << "\" x2=\"" << fixed(map.pad + bar_px, 1) << "\" y2=\"" << fixed(y_bar, 1)
      << "\" stroke=\"#333\" stroke-width=\"2\"/><text x=\"" << fixed(map.pad + bar_px + 6, 1) << "\" y=\""
      << fixed(y_bar + 4, 1) << "\">" << significant(bar_mm, 3) << " mm</text><text x=\"" << width - 8
      << "\" y=\"" << fixed(y_bar + 4, 1) << "\" text-anchor=\"end\">" << escape(caption) << "</text></g>\n";
  svg << "</svg>\n";
  return svg.str();
}

// ---------------------------------------------------------------------------------------------
// Decimated mesh for the 3D view: vertex clustering on a grid, cells grown until the triangle
// count is near the target. Crude at sharp edges, but linear in the mesh size and stable.

struct SmallMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

SmallMesh decimate(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles,
                   int target) {
  SmallMesh out;
  if (static_cast<int>(triangles.size()) <= target) {
    out.vertices = vertices;
    out.triangles = triangles;
    return out;
  }
  double area = 0;
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  for (const auto& t : triangles) {
    area += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  }
  double h = std::sqrt(2 * std::max(area, 1e-9) / target);
  for (int attempt = 0; attempt < 12; ++attempt, h *= 1.2) {
    std::unordered_map<long long, int> cluster_of_cell;
    std::vector<int> cluster(vertices.size());
    std::vector<Eigen::Vector3d> sum;
    std::vector<int> count;
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const Eigen::Vector3d c = ((vertices[k] - box.min()) / h).array().floor();
      const long long key = (static_cast<long long>(c.x()) << 42) ^ (static_cast<long long>(c.y()) << 21) ^
                            static_cast<long long>(c.z());
      const auto [it, added] = cluster_of_cell.try_emplace(key, static_cast<int>(sum.size()));
      if (added) {
        sum.push_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      cluster[k] = it->second;
      sum[it->second] += vertices[k];
      ++count[it->second];
    }
    std::set<std::array<int, 3>> seen;
    std::vector<Eigen::Vector3i> kept;
    for (const auto& t : triangles) {
      const Eigen::Vector3i c(cluster[t[0]], cluster[t[1]], cluster[t[2]]);
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
      std::array<int, 3> key{c[0], c[1], c[2]};
      std::sort(key.begin(), key.end());
      if (seen.insert(key).second) kept.push_back(c);
    }
    if (static_cast<double>(kept.size()) <= 1.3 * target || attempt == 11) {
      out.vertices.resize(sum.size());
      for (std::size_t k = 0; k < sum.size(); ++k) out.vertices[k] = sum[k] / count[k];
      out.triangles = std::move(kept);
      return out;
    }
  }
  return out;
}

/// Numbers for the page's JSON with a fixed number of decimals, as a JSON array text.
std::string number_array(const std::vector<double>& values, int decimals) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) text += ',';
    text += fixed(values[k], decimals);
  }
  return text + "]";
}

std::string vec3(const Eigen::Vector3d& v, int decimals) {
  std::string text = "[";
  text += fixed(v.x(), decimals);
  text += ',';
  text += fixed(v.y(), decimals);
  text += ',';
  text += fixed(v.z(), decimals);
  return text + "]";
}

/// The page data's "path", "margin" and "frames" members, each followed by a comma.
std::string path_data(const ReportData& data, const Scene& scene) {
  std::string path_json = "[";
  for (std::size_t i = 0; i < scene.path_sole.size(); ++i) {
    if (i) path_json += ',';
    path_json += vec3(scene.path_sole[i], 3);
  }
  std::string margin_json = "[";
  for (std::size_t i = 0; i < scene.margins.size(); ++i) {
    if (i) margin_json += ',';
    margin_json += '"';
    margin_json += margin_colour(scene.margins[i].margin);
    margin_json += '"';
  }
  std::string frames_json = "[";
  if (data.tools) {
    bool first = true;
    for (std::size_t i : scene.frame_points) {
      if (i >= data.tools->T_part_tcp.size()) continue;
      const auto& T = data.tools->T_part_tcp[i];
      frames_json += std::string(first ? "" : ",") + "{\"i\":" + std::to_string(i) + ",\"p\":" +
                     vec3(T.translation(), 3) + ",\"x\":" + vec3(T.linear().col(0), 4) + ",\"y\":" +
                     vec3(T.linear().col(1), 4) + ",\"z\":" + vec3(T.linear().col(2), 4) + "}";
      first = false;
    }
  }
  return "\"path\":" + path_json + "],\"margin\":" + margin_json + "],\"frames\":" + frames_json + "],";
}

}  // namespace

Scene make_scene(const ReportData& data, const ReportHtmlOptions& options) {
  Scene scene;
  if (data.frame) scene.T_sole_mesh = data.frame->T_mesh_sole.inverse();
  if (data.mesh) {
    scene.mesh_sole.reserve(data.mesh->vertices.size());
    for (const auto& v : data.mesh->vertices) scene.mesh_sole.push_back(scene.T_sole_mesh * v);
  }
  if (data.path) {
    for (const auto& p : data.path->points) scene.path_sole.push_back(scene.T_sole_mesh * p);
    for (const auto& t : data.path->tangents) scene.tangent_sole.push_back(scene.T_sole_mesh.linear() * t);
  }
  if (data.joints && data.robot) {
    for (const auto& q : data.joints->q) scene.margins.push_back(joint_margin(*data.robot, q));
  }
  if (scene.margins.size() != scene.path_sole.size()) scene.margins.clear();
  if (!scene.path_sole.empty()) {
    const std::size_t step = std::max<std::size_t>(1, scene.path_sole.size() / options.axes_drawn);
    for (std::size_t i = 0; i < scene.path_sole.size(); i += step) scene.frame_points.push_back(i);
  }
  return scene;
}

std::string views_section(const ReportData& data, const Scene& scene, const ReportHtmlOptions& options) {
  std::ostringstream html;
  html << "<section id=\"views\"><h2>Views</h2>\n";
  if (!data.mesh && scene.path_sole.empty()) {
    html << "<p class=\"missing\">The run stopped before the mesh was read.</p>\n</section>\n";
    return html.str();
  }
  // Top and side share the horizontal scale, so x lines up between them.
  const View top{Eigen::Matrix3d::Identity(), "top"};
  Eigen::Matrix3d side_rows;
  side_rows << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // u = x, v = z, w = -y: seen from the -y side
  const View side{side_rows, "side"};
  auto bounds_of = [&](const View& view) {
    Eigen::AlignedBox2d box;
    for (const auto& v : scene.mesh_sole) box.extend((view.R_view_sole * v).head<2>());
    for (const auto& p : scene.path_sole) box.extend((view.R_view_sole * p).head<2>());
    if (data.tools) {
      for (std::size_t i : scene.frame_points) {
        if (i >= data.tools->T_part_tcp.size()) continue;
        const auto& T = data.tools->T_part_tcp[i];
        box.extend((view.R_view_sole * (T.translation() - options.axis_length_mm * T.linear().col(2))).head<2>());
      }
    }
    return box;
  };
  const Eigen::AlignedBox2d top_box = bounds_of(top), side_box = bounds_of(side);
  const double width_mm = std::max({top_box.sizes().x(), side_box.sizes().x(), 1e-6});
  const double scale = (options.view_width_px - 48) / width_mm;
  html << "<div class=\"legend-row\"><span>margin from joint limits and the wrist singularity: 0 "
          "<span class=\"gradient\"></span> 1</span><span><span class=\"key\" style=\"border-color:#3b3b3b\"></span>outline</span>"
          "<span><span class=\"key\" style=\"border-color:#6d6d6d;border-top-style:dashed\"></span>inset</span>"
          "<span><span class=\"key\" style=\"border-color:#d62728\"></span>tool x</span>"
          "<span><span class=\"key\" style=\"border-color:#2ca02c\"></span>tool y</span>"
          "<span><span class=\"key\" style=\"border-color:#1f5fbf\"></span>tool z (approach)</span>"
          "<span>&#9675; start, arrow: direction of travel</span></div>\n";
  html << view_svg(data, scene, top, options, scale, top_box,
                   "top view, seen from the tool (sole frame: x heel to toe, y left)");
  html << view_svg(data, scene, side, options, scale, side_box, "side view, from -y (sole frame x and z)");
  html << "<p class=\"hint\">Hover a point for its index, arc length and margin. Tool frames every "
       << (scene.frame_points.size() > 1 ? scene.frame_points[1] - scene.frame_points[0] : 1) << " points, axes "
       << fixed(options.axis_length_mm, 1) << " mm; the far side of the loop is faint in the side view.</p>\n";
  html << "</section>\n";
  return html.str();
}

View3d view3d(const ReportData& data, const Scene& scene, const ReportHtmlOptions& options) {
  std::ostringstream html;
  html << "<section id=\"view3d\"><h2>3D view</h2>\n";
  std::string page_data = "{";
  if (data.mesh) {
    const SmallMesh small = decimate(scene.mesh_sole, data.mesh->triangles, options.mesh_triangles_3d);
    std::vector<double> v;
    v.reserve(small.vertices.size() * 3);
    for (const auto& p : small.vertices) v.insert(v.end(), {p.x(), p.y(), p.z()});
    std::string f = "[";
    for (std::size_t k = 0; k < small.triangles.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        if (k || c) f += ',';
        f += std::to_string(small.triangles[k][c]);
      }
    }
    f += "]";
    page_data += "\"mesh\":{\"v\":" + number_array(v, 2) + ",\"f\":" + f + "},";
    html << "<div><button type=\"button\" data-view=\"iso\">3D</button><button type=\"button\" data-view=\"top\">top</button>"
            "<button type=\"button\" data-view=\"side\">side</button> <span class=\"hint\">drag to turn, wheel to zoom; "
         << small.triangles.size() << " of " << data.mesh->triangles.size() << " triangles</span></div>\n"
         << "<canvas id=\"view3d-canvas\" width=\"960\" height=\"520\">The 3D view needs JavaScript.</canvas>\n";
  } else {
    html << "<p class=\"missing\">No mesh.</p>\n";
  }
  html << "</section>\n";
  page_data += path_data(data, scene) + "\"axis_mm\":" + fixed(options.axis_length_mm, 3) + "}";
  return {html.str(), page_data};
}

}  // namespace report

JointMargin joint_margin(const kinematics::Robot& robot, const kinematics::Joints& q) {
  JointMargin m;
  m.limit = INFINITY;
  for (int j = 0; j < 6; ++j) {
    const double range = robot.upper[j] - robot.lower[j];
    if (!(range > 0)) continue;
    const double part = 2 * std::min(q[j] - robot.lower[j], robot.upper[j] - q[j]) / range;
    if (part < m.limit) {
      m.limit = part;
      m.joint = j;
    }
  }
  const kinematics::SingularityDistance singular = kinematics::singularity_distance(robot, q);
  m.wrist = singular.wrist / (report::kPi / 2);
  m.elbow = singular.elbow / (report::kPi / 2);
  m.margin = std::max(0.0, std::min({m.limit, m.wrist, m.elbow}));
  return m;
}

}  // namespace solepath::pipeline
