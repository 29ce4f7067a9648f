// `solepath calibrate part|tcp|scanner` (docs/calibration.md): CSV files of touched points and
// flange poses in, on stdout only a YAML snippet to paste into a job (with the controllers' own
// frame data as comments), the residual report on stderr.
#include "csv_table.hpp"
#include "exit_code.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"
#include "solepath/io/programs.hpp"
#include "solepath/kinematics/calibration.hpp"
#include "solepath/kinematics/rotation.hpp"
#include "solepath/pipeline/commands.hpp"
#include "solepath/pipeline/config.hpp"

#include <charconv>
#include <iostream>
#include <numbers>
#include <sstream>

namespace solepath::pipeline {

namespace {

using kinematics::CalibrationOptions;
using Points = std::vector<Eigen::Vector3d>;
constexpr double kDeg = 180 / std::numbers::pi;

const std::vector<std::string> kPoseColumns = {"x_mm", "y_mm", "z_mm", "a_deg", "b_deg", "c_deg"};

/// A job value: 1e-6 mm and 1e-6 deg, far finer than any measurement, trailing zeros dropped.
std::string yaml_number(double value) {
  char text[400];  // room for any double in fixed notation (up to 309 digits before the point)
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 6).ptr;
  std::string s(text, end);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string pose_list(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d abc = kinematics::to_zyx(T.linear()) * kDeg;
  std::string list = "[";
  for (double v : {p.x(), p.y(), p.z(), abc[0], abc[1], abc[2]}) {
    list += (list.size() > 1 ? ", " : "") + yaml_number(v);
  }
  return list + "]";
}

/// The columns of `table` in the order of `names`; io::FileError naming the file when one is
/// missing or the header has one no method reads.
std::vector<std::size_t> columns_of(const CsvTable& table, const std::vector<std::string>& names,
                                    const std::string& expected) {
  if (table.header.size() != names.size()) {
    throw io::FileError(table.origin + ": header must be " + expected);
  }
  std::vector<std::size_t> columns;
  for (const std::string& name : names) {
    const auto column = table.column(name);
    if (!column) throw io::FileError(table.origin + ": header must be " + expected + " (no " + name + ")");
    columns.push_back(*column);
  }
  return columns;
}

Eigen::Vector3d point_at(const CsvTable& table, std::size_t row, const std::vector<std::size_t>& columns,
                         std::size_t first) {
  return {table.number(row, columns[first]), table.number(row, columns[first + 1]),
          table.number(row, columns[first + 2])};
}

/// The six columns from `first` of `columns` (x_mm,y_mm,z_mm,a_deg,b_deg,c_deg) as a pose.
Eigen::Isometry3d pose_at(const CsvTable& table, std::size_t row, const std::vector<std::size_t>& columns,
                          std::size_t first) {
  std::vector<double> values;
  for (std::size_t k = 0; k < 6; ++k) values.push_back(table.number(row, columns[first + k]));
  return pose_from_xyzabc(values, table.where(row));
}

void print_residuals(const std::string& command, const std::string& what,
                     const kinematics::Residuals& r, const CalibrationOptions& options) {
  std::cerr << command << ": " << r.per_point_mm.size() << " " << what << "s, residual rms "
            << yaml_number(r.rms_mm) << " mm, max " << yaml_number(r.max_mm) << " mm (" << what
            << " " << r.worst + 1 << "); noise_mm " << yaml_number(options.noise_mm) << "\n";
  for (std::size_t i = 0; i < r.per_point_mm.size(); ++i) {
    std::cerr << "  " << what << " " << i + 1 << ": " << yaml_number(r.per_point_mm[i]) << " mm\n";
  }
}

void print_frame_comments(std::ostream& out, const Eigen::Isometry3d& T, io::FrameRole role) {
  for (const std::string& line : io::vendor_frame_lines(T, role)) out << "#   " << line << "\n";
}

int calibrate_part(const CalibrateRequest& request, const CalibrationOptions& options,
                   std::ostream& out) {
  const CsvTable table = read_csv_table(request.points);
  const bool with_part = table.column("part_x_mm").has_value();
  const std::string expected = with_part ? "x_mm,y_mm,z_mm,part_x_mm,part_y_mm,part_z_mm"
                                         : "x_mm,y_mm,z_mm (or with part_x_mm,part_y_mm,part_z_mm)";
  const auto columns =
      with_part ? columns_of(table, {"x_mm", "y_mm", "z_mm", "part_x_mm", "part_y_mm", "part_z_mm"}, expected)
                : columns_of(table, {"x_mm", "y_mm", "z_mm"}, expected);
  Points base, part;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    base.push_back(point_at(table, row, columns, 0));
    if (with_part) part.push_back(point_at(table, row, columns, 3));
  }
  const kinematics::FrameCalibration fit =
      with_part ? kinematics::fit_frame(part, base, options) : kinematics::three_point_frame(base, options);
  if (with_part) {
    print_residuals("calibrate part", "point", fit.residuals, options);
  } else {
    std::cerr << "calibrate part: three-point frame: three points fix it exactly, so there is no "
                 "residual to check (known points with part_x_mm,part_y_mm,part_z_mm give one)\n";
  }
  out << "# solepath calibrate part --points " << io::one_line(request.points) << ": T_base_mesh, "
            << (with_part ? "least-squares fit of " + std::to_string(base.size()) + " points"
                          : std::string("three-point frame"))
            << "\n# the mesh frame as frame data (the programs' base is the sole frame, "
               "T_base_mesh * T_mesh_sole, given in their headers):\n";
  print_frame_comments(out, fit.T, io::FrameRole::base);
  out << "cell:\n  mesh_pose: " << pose_list(fit.T) << "\n";
  return kExitDone;
}

int calibrate_tcp(const CalibrateRequest& request, const CalibrationOptions& options,
                  std::ostream& out) {
  const CsvTable table = read_csv_table(request.poses);
  const auto columns = columns_of(table, kPoseColumns, "x_mm,y_mm,z_mm,a_deg,b_deg,c_deg");
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t row = 0; row < table.rows.size(); ++row) poses.push_back(pose_at(table, row, columns, 0));
  const kinematics::TcpCalibration position = kinematics::calibrate_tcp_position(poses, options);
  print_residuals("calibrate tcp", "pose", position.residuals, options);
  std::cerr << "calibrate tcp: the poses amplify the noise " << yaml_number(position.noise_gain)
            << " x into the tip (at most " << yaml_number(kinematics::kMaxTcpNoiseGain)
            << "); the fixed point at [" << yaml_number(position.p_base_point.x()) << ", "
            << yaml_number(position.p_base_point.y()) << ", " << yaml_number(position.p_base_point.z())
            << "] (base, mm)\n";

  Eigen::Isometry3d T_flange_tcp = Eigen::Isometry3d::Identity();
  T_flange_tcp.translation() = position.p_flange_tcp;
  if (request.axis) {
    const CsvTable axis_table = read_csv_table(*request.axis);
    std::vector<std::string> names = kPoseColumns;
    names.insert(names.begin(), "axis");
    const auto axis_columns = columns_of(axis_table, names, "axis,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg");
    std::vector<kinematics::AxisPose> axis_poses;
    for (std::size_t row = 0; row < axis_table.rows.size(); ++row) {
      const std::string& axis = axis_table.rows[row][axis_columns[0]];
      if (axis != "z" && axis != "x") {
        throw io::FileError(axis_table.where(row) + ": axis '" + io::one_line(axis) + "' must be z or x");
      }
      axis_poses.push_back({axis == "z" ? kinematics::ToolAxis::z : kinematics::ToolAxis::x,
                            pose_at(axis_table, row, axis_columns, 1)});
    }
    const kinematics::TcpOrientation orientation =
        kinematics::calibrate_tcp_orientation(position, axis_poses, options);
    print_residuals("calibrate tcp --axis", "axis pose", orientation.residuals, options);
    T_flange_tcp.linear() = orientation.R_flange_tcp;
  }
  out << "# solepath calibrate tcp --poses " << io::one_line(request.poses)
            << ": T_flange_tcp, 4-point fit of " << poses.size() << " poses";
  if (request.axis) {
    out << ", orientation from " << io::one_line(*request.axis) << "\n";
  } else {
    out << "\n# orientation not measured (A, B, C = 0, the flange's): give --axis FILE for an angled gun\n";
  }
  out << "# the tool as frame data:\n";
  print_frame_comments(out, T_flange_tcp, io::FrameRole::tool);
  out << "tool:\n  tcp: " << pose_list(T_flange_tcp) << "\n";
  return kExitDone;
}

int calibrate_scanner(const CalibrateRequest& request, const CalibrationOptions& options,
                      std::ostream& out) {
  const CsvTable table = read_csv_table(request.pairs);
  const auto columns = columns_of(
      table, {"scanner_x_mm", "scanner_y_mm", "scanner_z_mm", "base_x_mm", "base_y_mm", "base_z_mm"},
      "scanner_x_mm,scanner_y_mm,scanner_z_mm,base_x_mm,base_y_mm,base_z_mm");
  Points scanner, base;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    scanner.push_back(point_at(table, row, columns, 0));
    base.push_back(point_at(table, row, columns, 3));
  }
  const kinematics::FrameCalibration fit = kinematics::fit_frame(scanner, base, options);
  print_residuals("calibrate scanner", "pair", fit.residuals, options);
  out << "# solepath calibrate scanner --pairs " << io::one_line(request.pairs)
            << ": T_base_scanner, least-squares fit of " << scanner.size() << " pairs\n"
            << "# the scanner frame as frame data:\n";
  print_frame_comments(out, fit.T, io::FrameRole::base);
  out << "cell:\n  scanner_pose: " << pose_list(fit.T) << "\n";
  return kExitDone;
}

}  // namespace

int calibrate(const CalibrateRequest& request) {
  const std::string command = "calibrate " + request.what;
  try {
    CalibrationOptions options;
    options.noise_mm = request.noise_mm;
    try {
      options.validate();
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("--noise-mm: ") + e.what());
    }
    // The snippet goes out only once complete: a refused calibration prints nothing on stdout.
    std::ostringstream snippet;
    int code = kExitUsage;
    if (request.what == "part") code = calibrate_part(request, options, snippet);
    else if (request.what == "tcp") code = calibrate_tcp(request, options, snippet);
    else if (request.what == "scanner") code = calibrate_scanner(request, options, snippet);
    else throw ConfigError("unknown calibration '" + io::one_line(request.what) + "' (part, tcp or scanner)");
    std::cout << snippet.str();
    return code;
  } catch (const std::exception& e) {
    std::cerr << command << ": " << io::one_line(e.what()) << "\n";
    return exit_code_for(e);
  }
}

}  // namespace solepath::pipeline
