// report.html's plots, as inline SVG: joint angles, joint speeds against their limits and TCP
// speed from the trajectory, the simulation's tracking errors, and the margins along the path.
// Each plot carries its data ranges in data-* attributes, from which the page's script reads the
// values under the pointer.
#include "report_parts.hpp"

#include "solepath/kinematics/robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

namespace solepath::pipeline::report {
namespace {

constexpr std::array<const char*, 6> kJointColours{"#1f77b4", "#ff7f0e", "#2ca02c",
                                                   "#d62728", "#9467bd", "#8c564b"};

struct Series {
  std::string name, colour;
  std::vector<double> x, y;
  bool dashed = false;
};

struct Plot {
  std::string id, title, x_label, y_label;
  std::vector<Series> series;
  std::vector<std::pair<double, double>> bands;           ///< shaded x ranges
  std::vector<std::pair<double, std::string>> y_lines;    ///< reference lines
  std::optional<double> y_min, y_max;
  std::string band_label;
};

/// A plot's drawing area (SVG pixels) and its data ranges, rounded out to whole tick steps.
struct Axes {
  int width = 0;
  static constexpr int height = 300;
  static constexpr double left = 66, right = 18, top = 44, bottom = 42;
  double pw = 0, ph = 0;  ///< the drawing area's width and height
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0, x_step = 1, y_step = 1;
  double px(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * pw; }
  double py(double y) const { return top + (y_hi - y) / (y_hi - y_lo) * ph; }
};

/// The axes for the plot's finite values and reference lines; nullopt when there is no x range.
std::optional<Axes> axes_for(const Plot& plot, int width) {
  Axes a;
  a.width = width;
  a.pw = width - Axes::left - Axes::right;
  a.ph = Axes::height - Axes::top - Axes::bottom;
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const auto& s : plot.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x_lo = std::min(x_lo, s.x[k]);
      x_hi = std::max(x_hi, s.x[k]);
      y_lo = std::min(y_lo, s.y[k]);
      y_hi = std::max(y_hi, s.y[k]);
    }
  }
  for (const auto& [value, label] : plot.y_lines) {
    y_lo = std::min(y_lo, value);
    y_hi = std::max(y_hi, value);
  }
  if (!(x_hi > x_lo)) return std::nullopt;
  if (plot.y_min) y_lo = std::min(y_lo, *plot.y_min);
  if (plot.y_max) y_hi = std::max(y_hi, *plot.y_max);
  if (!(y_hi > y_lo)) {
    const double half = std::max(std::abs(y_lo) * 0.1, 1e-3);
    y_lo -= half;
    y_hi += half;
  }
  const double y_step = nice_step(y_hi - y_lo, 5);
  if (!plot.y_min) y_lo = std::floor(y_lo / y_step) * y_step;
  if (!plot.y_max) y_hi = std::ceil(y_hi / y_step) * y_step;
  if (plot.y_min) y_lo = *plot.y_min;
  a.x_lo = x_lo;
  a.x_hi = x_hi;
  a.y_lo = y_lo;
  a.y_hi = y_hi;
  a.y_step = y_step;
  a.x_step = nice_step(x_hi - x_lo, 8);
  return a;
}

/// The title, and the legend on the title line with its entries right-aligned.
void draw_title_and_legend(std::ostringstream& svg, const Plot& plot, const Axes& a) {
  svg << "<text x=\"" << a.left << "\" y=\"16\" font-size=\"14\" font-weight=\"600\" fill=\"#222\">"
      << escape(plot.title) << "</text>\n";
  double lx = a.left + a.pw;
  svg << "<g class=\"legend\" font-size=\"11\" fill=\"#333\">";
  for (auto it = plot.series.rbegin(); it != plot.series.rend(); ++it) {
    const double text_w = 6.5 * static_cast<double>(it->name.size());
    lx -= text_w + 30;
    svg << "<line x1=\"" << fixed(lx, 1) << "\" y1=\"30\" x2=\"" << fixed(lx + 18, 1) << "\" y2=\"30\" stroke=\""
        << it->colour << "\" stroke-width=\"2\"" << (it->dashed ? " stroke-dasharray=\"4 3\"" : "") << "/><text x=\""
        << fixed(lx + 22, 1) << "\" y=\"34\">" << escape(it->name) << "</text>";
  }
  svg << "</g>\n";
}

/// The shaded bands, the grid, the tick labels, the axis labels, the frame and the reference lines.
void draw_axes(std::ostringstream& svg, const Plot& plot, const Axes& a) {
  const double left = a.left, top = a.top, pw = a.pw, ph = a.ph;
  const double x_lo = a.x_lo, x_hi = a.x_hi, y_lo = a.y_lo, y_hi = a.y_hi, x_step = a.x_step, y_step = a.y_step;
  for (const auto& [from, to] : plot.bands) {
    svg << "<rect x=\"" << fixed(a.px(std::max(from, x_lo)), 1) << "\" y=\"" << top << "\" width=\""
        << fixed(std::max(0.0, a.px(std::min(to, x_hi)) - a.px(std::max(from, x_lo))), 1) << "\" height=\"" << ph
        << "\" fill=\"#f3f0e8\"><title>" << escape(plot.band_label) << "</title></rect>\n";
  }
  svg << "<g class=\"grid\" stroke=\"#e2e2e2\" stroke-width=\"1\">";
  for (double y = std::ceil(y_lo / y_step - 1e-9) * y_step; y <= y_hi + 1e-9 * y_step; y += y_step) {
    svg << "<line x1=\"" << left << "\" y1=\"" << fixed(a.py(y), 1) << "\" x2=\"" << left + pw << "\" y2=\""
        << fixed(a.py(y), 1) << "\"/>";
  }
  for (double x = std::ceil(x_lo / x_step - 1e-9) * x_step; x <= x_hi + 1e-9 * x_step; x += x_step) {
    svg << "<line x1=\"" << fixed(a.px(x), 1) << "\" y1=\"" << top << "\" x2=\"" << fixed(a.px(x), 1) << "\" y2=\""
        << top + ph << "\"/>";
  }
  svg << "</g>\n<g class=\"ticks\" font-size=\"11\" fill=\"#444\">";
  const int y_decimals = std::max(0, -static_cast<int>(std::floor(std::log10(y_step) + 1e-9)));
  const int x_decimals = std::max(0, -static_cast<int>(std::floor(std::log10(x_step) + 1e-9)));
  for (double y = std::ceil(y_lo / y_step - 1e-9) * y_step; y <= y_hi + 1e-9 * y_step; y += y_step) {
    svg << "<text x=\"" << left - 6 << "\" y=\"" << fixed(a.py(y) + 4, 1) << "\" text-anchor=\"end\">"
        << fixed(std::abs(y) < 1e-12 * y_step ? 0 : y, y_decimals) << "</text>";
  }
  for (double x = std::ceil(x_lo / x_step - 1e-9) * x_step; x <= x_hi + 1e-9 * x_step; x += x_step) {
    svg << "<text x=\"" << fixed(a.px(x), 1) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">"
        << fixed(x, x_decimals) << "</text>";
  }
  svg << "</g>\n<text x=\"" << left + pw / 2 << "\" y=\"" << Axes::height - 6
      << "\" font-size=\"12\" text-anchor=\"middle\" fill=\"#333\">" << escape(plot.x_label)
      << "</text>\n<text transform=\"translate(16," << top + ph / 2
      << ") rotate(-90)\" font-size=\"12\" text-anchor=\"middle\" fill=\"#333\">" << escape(plot.y_label) << "</text>\n";
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (const auto& [value, label] : plot.y_lines) {
    svg << "<line x1=\"" << left << "\" y1=\"" << fixed(a.py(value), 1) << "\" x2=\"" << left + pw << "\" y2=\""
        << fixed(a.py(value), 1) << "\" stroke=\"#b22\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/><text x=\""
        << left + pw - 4 << "\" y=\"" << fixed(a.py(value) - top < 16 ? a.py(value) + 13 : a.py(value) - 4, 1)
        << "\" font-size=\"11\" text-anchor=\"end\" fill=\"#b22\">" << escape(label) << "</text>\n";
  }
}

/// One series as polylines in pixels, broken at non-finite values; a series with more than three
/// points a pixel column keeps only each column's lowest and highest point, in x order.
std::vector<std::vector<Eigen::Vector2d>> series_runs(const Series& s, const Axes& a) {
  std::vector<std::vector<Eigen::Vector2d>> runs(1);
  const std::size_t count = std::min(s.x.size(), s.y.size());
  const bool thin = count > static_cast<std::size_t>(3 * a.pw);
  int column = std::numeric_limits<int>::min();
  Eigen::Vector2d lo_point, hi_point;
  auto flush = [&] {
    if (column == std::numeric_limits<int>::min()) return;
    if (lo_point.x() <= hi_point.x()) {
      runs.back().push_back(lo_point);
      if (hi_point != lo_point) runs.back().push_back(hi_point);
    } else {
      runs.back().push_back(hi_point);
      runs.back().push_back(lo_point);
    }
    column = std::numeric_limits<int>::min();
  };
  for (std::size_t k = 0; k < count; ++k) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
      flush();
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    const Eigen::Vector2d p(a.px(s.x[k]), a.py(std::clamp(s.y[k], a.y_lo, a.y_hi)));
    if (!thin) {
      runs.back().push_back(p);
      continue;
    }
    const int c = static_cast<int>(std::floor(p.x()));
    if (c != column) {
      flush();
      column = c;
      lo_point = hi_point = p;
    } else {
      if (p.y() < lo_point.y()) lo_point = p;
      if (p.y() > hi_point.y()) hi_point = p;
    }
  }
  flush();
  return runs;
}

std::string svg_plot(const Plot& plot, int width) {
  std::ostringstream svg;
  const std::optional<Axes> axes = axes_for(plot, width);
  if (!axes) {
    svg << "<p class=\"missing\">" << escape(plot.title) << ": no data</p>\n";
    return svg.str();
  }
  const Axes& a = *axes;
  svg << "<svg class=\"plot\" id=\"" << plot.id << "\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << width
      << " " << Axes::height << "\" width=\"" << width << "\" height=\"" << Axes::height << "\" data-x0=\""
      << significant(a.x_lo, 10) << "\" data-x1=\"" << significant(a.x_hi, 10) << "\" data-y0=\""
      << significant(a.y_lo, 10) << "\" data-y1=\"" << significant(a.y_hi, 10) << "\" data-px0=\"" << a.left
      << "\" data-px1=\"" << a.left + a.pw << "\" data-py0=\"" << a.top + a.ph << "\" data-py1=\"" << a.top
      << "\" data-xlabel=\"" << escape(plot.x_label) << "\">\n";
  draw_title_and_legend(svg, plot, a);
  draw_axes(svg, plot, a);
  for (const auto& s : plot.series) {
    for (const auto& run : series_runs(s, a)) {
      if (run.empty()) continue;
      svg << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.4\""
          << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << " data-name=\"" << escape(s.name) << "\" points=\"";
      for (const auto& p : run) svg << fixed(p.x(), 1) << "," << fixed(p.y(), 1) << " ";
      svg << "\"/>\n";
    }
  }
  svg << "<line class=\"cursor\" x1=\"0\" y1=\"" << a.top << "\" x2=\"0\" y2=\"" << a.top + a.ph
      << "\" stroke=\"#555\" stroke-width=\"0.8\" visibility=\"hidden\"/>\n</svg>\n";
  return svg.str();
}

std::string plot_box(const Plot& plot, int width, const std::string& note) {
  return "<figure class=\"plot-box\">" + svg_plot(plot, width) + "<figcaption><span class=\"tip\">" +
         escape(note) + "</span></figcaption></figure>\n";
}

// ---------------------------------------------------------------------------------------------
// The plots of the page's data

/// Shades the trajectory's process segment (glue on) in a plot against time.
struct ProcessBand {
  double start = INFINITY, end = -INFINITY;
  explicit ProcessBand(const ReportData& data) {
    if (!data.trajectory) return;
    for (const auto& p : data.trajectory->points) {
      if (p.segment == kinematics::Segment::process) {
        start = std::min(start, p.t);
        end = std::max(end, p.t);
      }
    }
  }
  void shade(Plot& plot) const {
    if (end > start) {
      plot.bands.push_back({start, end});
      plot.band_label = "process segment (glue on)";
    }
  }
};

/// Joint angles, joint speeds over their limits and TCP speed, sampled from the interpolated
/// joint reference.
std::string trajectory_plots(const ReportData& data, const ProcessBand& band, const ReportHtmlOptions& options) {
  const auto& traj = *data.trajectory;
  const auto& robot = *data.robot;
  const int width = options.view_width_px;
  const double total = traj.points.back().t;
  const int samples = std::max(2, static_cast<int>(std::ceil(total * options.plot_samples_per_s)) + 1);
  Plot angles{"plot-joints", "Joint angles", "time (s)", "angle (deg)", {}, {}, {}, {}, {}, ""};
  Plot speeds{"plot-joint-speed", "Joint speeds against their limits", "time (s)", "speed / limit (%)", {}, {}, {}, 0.0, {}, ""};
  Plot tcp{"plot-tcp-speed", "TCP speed", "time (s)", "speed (mm/s)", {}, {}, {}, 0.0, {}, ""};
  for (int j = 0; j < 6; ++j) {
    std::string name = "J";
    name += std::to_string(j + 1);
    angles.series.push_back({name, kJointColours[j], {}, {}, false});
    speeds.series.push_back({name, kJointColours[j], {}, {}, false});
  }
  tcp.series.push_back({"TCP", "#333", {}, {}, false});
  // TCP speed as trajectory.cpp measures it: FK of the interpolated reference 1 ms apart.
  constexpr double kSpeedStepS = 0.001;
  auto tcp_at = [&](double t) {
    const kinematics::JointReference ref = kinematics::interpolate_joints(traj, t);
    return Eigen::Vector3d((kinematics::forward_kinematics(robot, ref.q) * data.cell.T_flange_tcp).translation());
  };
  for (int k = 0; k < samples; ++k) {
    const double t = std::min(total, k / static_cast<double>(options.plot_samples_per_s));
    const kinematics::JointReference ref = kinematics::interpolate_joints(traj, t);
    for (int j = 0; j < 6; ++j) {
      angles.series[j].x.push_back(t);
      angles.series[j].y.push_back(ref.q[j] * kDeg);
      speeds.series[j].x.push_back(t);
      speeds.series[j].y.push_back(robot.max_speed[j] > 0 ? 100 * std::abs(ref.dq[j]) / robot.max_speed[j] : kNaN);
    }
    const double t0 = std::min(t, total - kSpeedStepS);
    tcp.series[0].x.push_back(t);
    tcp.series[0].y.push_back((tcp_at(t0 + kSpeedStepS) - tcp_at(t0)).norm() / kSpeedStepS);
  }
  for (Plot* p : {&angles, &speeds, &tcp}) band.shade(*p);
  speeds.y_lines.push_back({100, "limit"});
  if (traj.tcp_speed_mm_s > 0) tcp.y_lines.push_back({traj.tcp_speed_mm_s, "process mean " + fixed(traj.tcp_speed_mm_s, 2) + " mm/s"});
  std::string html =
      "<p class=\"hint\">Shaded: the process segment (approach before it, retract after). Move the pointer over a plot for its values.</p>\n";
  html += plot_box(angles, width, "the joint reference as the controller follows it (cubic Hermite through the rows)");
  html += plot_box(speeds, width, "|joint speed| over the robot's speed limit; 100 % is the limit");
  html += plot_box(tcp, width, "FK of the interpolated reference, 1 ms differences");
  return html;
}

/// The simulation's tracking errors, position (X, Y, Z, total) and orientation.
std::string tracking_plots(const ReportData& data, const ProcessBand& band, const ReportHtmlOptions& options) {
  const int width = options.view_width_px;
  Plot position{"plot-tracking-position", "Tracking error, position (simulated - planned TCP, base frame)", "time (s)", "error (mm)", {}, {}, {}, {}, {}, ""};
  Plot orientation{"plot-tracking-orientation", "Tracking error, orientation (angle between tool axes)", "time (s)", "error (deg)", {}, {}, {}, 0.0, {}, ""};
  const char* names[4] = {"X", "Y", "Z", "total"};
  const char* colours[4] = {"#d62728", "#2ca02c", "#1f77b4", "#222"};
  for (int k = 0; k < 4; ++k) position.series.push_back({names[k], colours[k], {}, {}, false});
  orientation.series.push_back({"orientation", "#9467bd", {}, {}, false});
  for (const auto& s : data.tracking->samples) {
    for (int k = 0; k < 3; ++k) {
      position.series[k].x.push_back(s.t);
      position.series[k].y.push_back(s.position_error_mm[k]);
    }
    position.series[3].x.push_back(s.t);
    position.series[3].y.push_back(s.position_error_mm.norm());
    orientation.series[0].x.push_back(s.t);
    orientation.series[0].y.push_back(s.orientation_error_deg);
  }
  band.shade(position);
  band.shade(orientation);
  return plot_box(position, width, "the seed paper's Figs. 12-15 counterpart; controller " + data.tracking->controller +
                                       ", plant " + data.tracking->plant) +
         plot_box(orientation, width, "the seed paper's Fig. 16 counterpart");
}

/// The three parts of the margin along the path, against arc length.
std::string margin_plot(const ReportData& data, const Scene& scene, const ReportHtmlOptions& options) {
  Plot margin{"plot-margin", "Margin from the joint limits and the singularities along the path", "arc length s (mm)",
              "margin (1 = best)", {}, {}, {}, 0.0, 1.0, ""};
  margin.series.push_back({"joint limits", "#1f77b4", {}, {}, false});
  margin.series.push_back({"wrist", "#ff7f0e", {}, {}, false});
  margin.series.push_back({"elbow", "#2ca02c", {}, {}, false});
  for (std::size_t i = 0; i < scene.margins.size(); ++i) {
    const double values[3] = {scene.margins[i].limit, scene.margins[i].wrist, scene.margins[i].elbow};
    for (int k = 0; k < 3; ++k) {
      margin.series[k].x.push_back(data.path->s[i]);
      margin.series[k].y.push_back(values[k]);
    }
  }
  return plot_box(margin, options.view_width_px,
                  "joint limits: 2 x distance to the nearer limit over the range (least joint); "
                  "wrist, elbow: distance from the singularity over 90 deg; the least of the "
                  "three is ik's clearance");
}

}  // namespace

std::string plots_section(const ReportData& data, const Scene& scene, const ReportHtmlOptions& options) {
  std::ostringstream html;
  html << "<section id=\"plots\"><h2>Plots</h2>\n";
  const ProcessBand band(data);
  bool any = false;
  if (data.trajectory && data.trajectory->points.size() >= 2 && data.robot) {
    html << trajectory_plots(data, band, options);
    any = true;
  }
  if (data.tracking && !data.tracking->samples.empty()) {
    html << tracking_plots(data, band, options);
    any = true;
  }
  if (!scene.margins.empty() && data.path && data.path->s.size() == scene.margins.size()) {
    html << margin_plot(data, scene, options);
    any = true;
  }
  if (!any) html << "<p class=\"missing\">The run did not get to a trajectory; nothing to plot.</p>\n";
  html << "</section>\n";
  return html.str();
}

}  // namespace solepath::pipeline::report
