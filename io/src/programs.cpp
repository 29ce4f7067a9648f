// Robot programs: options, program names, the number formatting every writer shares, and the
// dispatch: plan (program_plan.cpp), then the four writers (program_krl.cpp, ...).
#include "solepath/io/programs.hpp"

#include "program_writers.hpp"
#include "solepath/kinematics/rotation.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace solepath::io {

namespace {

constexpr std::array<std::string_view, 4> kFormats = {"krl", "rapid", "urscript", "fanuc"};

// KRL allows 24 characters in a name (KUKA System Software 8, Expert Programming, "Names");
// RAPID 32, URScript more, Fanuc R-30iB 36 (R-30iA before V7.70: 8 - set export.name short).
constexpr std::size_t kMaxIdentifier = 24;

// Words a program name must not be in any of the four languages (compared without case: KRL,
// RAPID and Fanuc ignore case), plus the names the writers give their own data and routines.
constexpr std::string_view kReserved[] = {
    // KRL
    "def", "end", "defdat", "enddat", "deffct", "endfct", "decl", "global", "public", "if",
    "then", "else", "endif", "for", "endfor", "while", "endwhile", "loop", "endloop", "repeat",
    "until", "switch", "case", "default", "endswitch", "goto", "halt", "wait", "sec", "ptp",
    "lin", "circ", "trigger", "when", "distance", "delay", "do", "int", "real", "bool", "char",
    "struc", "enum", "signal", "continue", "exit", "return", "interrupt",
    // RAPID
    "module", "endmodule", "proc", "endproc", "func", "endfunc", "trap", "endtrap", "const",
    "pers", "var", "local", "task", "test", "endtest", "from", "step", "main",
    // URScript (def, end, if, else, while, for, return above)
    "elif", "thread", "run", "kill", "true", "false",
    // the writers' own names (and below, their numbered ones: XPn, pn, spdn)
    "gun_on", "gun_off", "gun_on_thread", "gun_off_thread", "xjstart", "jstart", "tgun", "wsole",
    "doglue", "zblend", "trgunon", "trgunoff"};
constexpr std::string_view kNumberedNames[] = {"xp", "p", "spd"};

bool is_reserved(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(std::begin(kReserved), std::end(kReserved), lower) != std::end(kReserved)) {
    return true;
  }
  for (std::string_view prefix : kNumberedNames) {
    if (lower.size() > prefix.size() && lower.compare(0, prefix.size(), prefix) == 0 &&
        lower.find_first_not_of("0123456789", prefix.size()) == std::string::npos) {
      return true;
    }
  }
  return false;
}

bool is_known_format(std::string_view format) {
  return std::find(kFormats.begin(), kFormats.end(), format) != kFormats.end();
}

}  // namespace

// ---- options ----------------------------------------------------------------------------------

namespace {

/// The flow output against what `format`'s controller takes; `whose` says where the format came
/// from in the message (" (the format of robot X)" or "").
void check_flow_output(const FlowOutput& flow, const std::string& format, const std::string& whose) {
  if (!flow.enabled()) return;
  const detail::FlowRange range = detail::flow_range(format);
  if (flow.index < range.lowest || flow.index > range.highest) {
    throw std::invalid_argument("flow_output.index = " + std::to_string(flow.index) + ": " + format +
                                whose + " accepts analog outputs " + std::to_string(range.lowest) +
                                " to " + std::to_string(range.highest));
  }
  if (flow.at_target > range.max_value) {
    throw std::invalid_argument("flow_output.at_target = " + detail::message_number(flow.at_target) +
                                ": " + format + whose + " takes analog values up to " +
                                detail::message_number(range.max_value));
  }
}

}  // namespace

void FlowOutput::validate() const {
  options::check_fields(*this);
  if (enabled() && !(min <= at_target)) {
    throw std::invalid_argument("min = " + detail::message_number(min) + ": must not exceed at_target = " +
                                detail::message_number(at_target));
  }
}

void ExportOptions::validate() const {
  options::check_fields(*this);
  for (std::size_t i = 0; i < formats.size(); ++i) {
    if (!is_known_format(formats[i])) {
      throw std::invalid_argument("formats[" + std::to_string(i) + "] = '" + formats[i] +
                                  "': must be krl, rapid, urscript or fanuc");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (formats[j] == formats[i]) {
        throw std::invalid_argument("formats[" + std::to_string(i) + "] = '" + formats[i] +
                                    "': listed twice");
      }
    }
  }
  for (const std::string& format : formats) {
    const detail::OutputRange range = detail::output_range(format);
    if (glue_output < range.lowest || glue_output > range.highest) {
      throw std::invalid_argument("glue_output = " + std::to_string(glue_output) + ": " + format +
                                  " accepts outputs " + std::to_string(range.lowest) + " to " +
                                  std::to_string(range.highest));
    }
  }
  for (const std::string& format : formats) check_flow_output(flow_output, format, "");
  if (!name.empty()) {
    try {
      program_identifier(name);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("name = '" + detail::ascii_text(name) +
                                  "': has no letter or digit, so no program name can be made of it");
    }
  }
}

std::vector<std::string> default_formats(const kinematics::Robot& robot) {
  if (robot.vendor == "kuka") return {"krl"};
  if (robot.vendor == "abb") return {"rapid"};
  if (robot.vendor == "fanuc") return {"fanuc"};
  if (detail::is_universal_robot(robot)) return {"urscript"};
  // No vendor (the paper's arm), or one without a writer (Staubli): every format, so each can be
  // inspected; the URScript then says it is a format demonstration.
  return {kFormats.begin(), kFormats.end()};
}

std::string program_identifier(const std::string& stem) {
  std::string id;
  for (unsigned char c : stem) {
    const bool word = (c < 128 && std::isalnum(c)) != 0;
    if (word) {
      id += static_cast<char>(c);
    } else if (!id.empty() && id.back() != '_') {
      id += '_';  // any run of other characters (spaces, '-', UTF-8 bytes) becomes one '_'
    }
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  if (id.empty()) {
    throw std::invalid_argument("program name '" + detail::ascii_text(stem) +
                                "' has no letter or digit: no identifier can be made of it "
                                "(set export.name)");
  }
  // Every language wants a letter first.
  if (std::isdigit(static_cast<unsigned char>(id.front()))) id = "p_" + id;
  if (id.size() > kMaxIdentifier) id.resize(kMaxIdentifier);
  while (id.back() == '_') id.pop_back();
  if (is_reserved(id)) {
    const std::string suffix = "_prog";
    if (id.size() + suffix.size() > kMaxIdentifier) id.resize(kMaxIdentifier - suffix.size());
    id += suffix;
  }
  return id;
}

namespace detail {

// ---- formatting --------------------------------------------------------------------------------

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    throw std::runtime_error("cannot write the number " + message_number(value) +
                             " into a program");
  }
  // 1e15 mm is far beyond any cell; the buffer then never overflows.
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::fixed, decimals);
  if (result.ec != std::errc() || std::abs(value) > 1e15) {
    throw std::runtime_error("the number " + message_number(value) +
                             " is too large for a program");
  }
  std::string text(buffer, result.ptr);
  // A negative number that rounds to zero prints as "-0.000"; controllers accept it, but it is
  // noise in a diff and in a read-back.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string degrees(double radians, int decimals) { return fixed(radians * kRadToDeg, decimals); }

std::string message_number(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::general, 6);
  return std::string(buffer, result.ptr);
}

std::string row_label(std::size_t i, kinematics::Segment segment) {
  return "row " + std::to_string(i) + " (" + kinematics::to_string(segment) + ")";
}

std::string ascii_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char c : text) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out;
}

std::string pose_text(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Vector3d abc = kinematics::to_zyx(T.linear());
  return "X " + fixed(p.x(), kMmDecimals) + " Y " + fixed(p.y(), kMmDecimals) + " Z " +
         fixed(p.z(), kMmDecimals) + " mm, A " + degrees(abc[0], kDegDecimals) + " B " +
         degrees(abc[1], kDegDecimals) + " C " + degrees(abc[2], kDegDecimals) + " deg";
}

OutputRange output_range(std::string_view format) {
  // KUKA KSS 8: $OUT[1..8192] (KRC4); Fanuc DO[n] from 1 (the upper end depends on the I/O
  // assignment; 32767 is the largest index a TP instruction takes); URScript
  // set_digital_out(n, b): n in [0:7], the control box's standard outputs (URScript manual);
  // RAPID addresses signals by name, and the writer names it do<n>.
  if (format == "krl") return {1, 8192};
  if (format == "fanuc") return {1, 32767};
  if (format == "urscript") return {0, 7};
  return {0, 32767};
}

FlowRange flow_range(std::string_view format) {
  // KUKA KSS 8: $ANOUT[1..32], a fraction of full scale in [-1, 1]; URScript
  // set_standard_analog_out(n, f): n in [0:1], f in [0, 1] of the range; Fanuc AO[n] from 1, in
  // the I/O's own units; RAPID names the signal ao<n>, in its logical units.
  constexpr double kAny = std::numeric_limits<double>::max();
  if (format == "krl") return {1, 32, 1.0};
  if (format == "urscript") return {0, 1, 1.0};
  if (format == "fanuc") return {1, 32767, kAny};
  return {0, 32767, kAny};
}

}  // namespace detail

// ---- dispatch ----------------------------------------------------------------------------------

std::vector<ProgramSet> make_programs(const kinematics::Trajectory& trajectory,
                                      const kinematics::Robot& robot,
                                      const kinematics::Cell& cell, const ExportOptions& options,
                                      const std::string& name, const ProgramContext& context) {
  options.validate();
  const std::vector<std::string> formats =
      options.formats.empty() ? default_formats(robot) : options.formats;
  for (const std::string& format : formats) {
    if (!is_known_format(format)) {
      throw std::invalid_argument("formats: unknown format '" + format +
                                  "': must be krl, rapid, urscript or fanuc");
    }
    const detail::OutputRange range = detail::output_range(format);
    if (options.glue_output < range.lowest || options.glue_output > range.highest) {
      throw std::invalid_argument("glue_output = " + std::to_string(options.glue_output) + ": " +
                                  format + " (the format of robot " + robot.name +
                                  ") accepts outputs " + std::to_string(range.lowest) + " to " +
                                  std::to_string(range.highest));
    }
    check_flow_output(options.flow_output, format, " (the format of robot " + robot.name + ")");
  }
  // export.name wins over the name the caller derived from the mesh file.
  const std::string identifier = program_identifier(options.name.empty() ? name : options.name);
  const detail::ProgramPlan plan = detail::plan_program(trajectory, cell, options, identifier);

  std::vector<ProgramSet> sets;
  for (const std::string& format : formats) {
    if (format == "krl") sets.push_back(detail::write_krl(plan, robot, cell, options, context));
    if (format == "rapid") sets.push_back(detail::write_rapid(plan, robot, cell, options, context));
    if (format == "urscript") sets.push_back(detail::write_urscript(plan, robot, cell, options, context));
    if (format == "fanuc") sets.push_back(detail::write_fanuc(plan, robot, cell, options, context));
  }
  return sets;
}

}  // namespace solepath::io
