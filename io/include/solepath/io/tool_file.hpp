// Tool descriptions (glue guns): YAML presets compiled in from kinematics/tools/*.yaml, or a
// user's file. Schema: docs/tools.md.
#pragma once

#include "solepath/geometry/tool_body.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace solepath::io {

struct Tool {
  std::string name;
  std::string notes;
  std::array<double, 6> tcp{};  ///< flange -> TCP as [x, y, z, A, B, C] (mm, deg, Z-Y'-X'')
  double nozzle_length_mm = 0;  ///< TCP to the body's front face along the tool axis
  /// The body in the TCP frame; the first cylinder (if any) lies on the tool axis from the
  /// nozzle's back, z = -nozzle_length_mm, toward -z (the one-cylinder shorthand's cylinder).
  std::vector<geometry::GunCylinder> body;
  double mass_kg = 0;
  Eigen::Vector3d com_mm = Eigen::Vector3d::Zero();  ///< centre of mass in the flange frame
};

/// A preset name (e.g. "straight_gun_150") or a path to a YAML file (anything containing '/' or
/// ending in .yaml/.yml). Throws FileError for an unknown preset or a missing or unreadable file,
/// std::invalid_argument naming the file and the key when its content is invalid.
Tool load_tool(const std::string& name_or_path);

/// Parse tool YAML text; `origin` names the source in error messages.
Tool parse_tool(const std::string& yaml_text, const std::string& origin);

/// True when load_tool reads `name` as a file (it holds a '/' or ends in .yaml / .yml).
bool names_a_tool_file(const std::string& name);

/// Names of the compiled-in presets, sorted.
std::vector<std::string> tool_preset_names();

}  // namespace solepath::io
