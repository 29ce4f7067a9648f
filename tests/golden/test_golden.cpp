// Golden-file regression tests (tests/golden/README.md). Each tests/golden/CASE/ holds a job
// (job.yaml), the mesh it runs on (mesh.txt: a path relative to the source folder) and the
// expected outputs (expected/: a run folder as run-stage reads it - path.csv, trajectory.csv,
// config.effective.json, report.json and the --dump tree).
//
// - Golden/FullRun.Matches/CASE runs the whole job with --dump and compares everything in expected/.
// - Golden/Stage.Matches/CASE_STAGE runs `run-stage STAGE` from the previous stage's *expected*
//   dump and compares STAGE's own folder (and the result file it writes beside debug/), so a change
//   to one stage fails that stage's test, not only every test after it.
//
// Numbers compare with the named tolerances, text exactly, except the one header line of a program
// that carries solepath's version, and report.json's solepath_version. A few big CSV files for
// people are kept cut (kCuts); the produced file is cut the same way before it is compared.
// SOLEPATH_UPDATE_GOLDEN=1 rewrites expected/, prints what changed in each file (a summary for the
// commit message) and reports the test as skipped, never as passed.
#include "pipeline/run_cli.hpp"

#include "solepath/io/writers.hpp"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <regex>
#include <set>
#include <vector>

namespace solepath::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kStages[] = {"import", "orient", "extract_rim", "resample", "frames",
                                   "ik",     "trajectory", "simulate", "export"};
constexpr int kStageCount = static_cast<int>(std::size(kStages));
constexpr const char* kCases[] = {"paper", "classic"};

/// Big CSV files for people whose every value is also in a file compared in full (or is a
/// resampling of one): the golden keeps every `every`-th row from the first, the last row, and each
/// column's maximum and minimum over all rows (cut_csv). The state_*.csv files are never cut:
/// run-stage reads them back.
struct Cut {
  const char* file;
  std::size_t every;
};
constexpr Cut kCuts[] = {
    {"debug/03_extract_rim/sections_mesh.csv", 10},  // state_section_loops.csv in the mesh frame
    {"debug/07_trajectory/reference.csv", 10},       // the reference at 10 ms; knots: state_rows.csv
    {"debug/08_simulate/tracking.csv", 10},          // state_samples.csv in mm and deg
};

std::string stage_folder(int stage) {
  char name[32];
  std::snprintf(name, sizeof name, "%02d_%s", stage + 1, kStages[stage]);
  return name;
}

/// The results a stage writes beside debug/ (run-stage copies them for a loaded stage).
std::vector<fs::path> results_beside_debug(int stage) {
  if (std::string(kStages[stage]) == "resample") return {"path.csv"};
  if (std::string(kStages[stage]) == "trajectory") return {"trajectory.csv"};
  return {};
}

bool update_requested() {
  const char* update = std::getenv("SOLEPATH_UPDATE_GOLDEN");
  return update && std::string(update) == "1";
}

/// Other build trees may run this suite at the same time in the same temporary folder.
std::string own(const std::string& name) { return name + "_" + std::to_string(::getpid()); }

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << file;
}

// ---------------------------------------------------------------------------------------------
// Comparison

bool numbers_match(double expected, double actual) {
  if (std::isnan(expected) || std::isnan(actual)) return std::isnan(expected) && std::isnan(actual);
  return std::abs(expected - actual) <= tol::golden_abs + tol::golden_rel * std::abs(expected);
}

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return parts;
}

/// Lines without the empty one after the final newline.
std::vector<std::string> lines_of(const std::string& text) {
  auto lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? separator : "") + parts[i];
  return out;
}

/// Compares token by token: numbers with tolerance, everything else exactly. Reports the first
/// mismatch as "line L, column C".
std::string compare_csv(const std::string& expected, const std::string& actual) {
  const auto e_lines = split(expected, '\n'), a_lines = split(actual, '\n');
  if (e_lines.size() != a_lines.size()) {
    return "line count " + std::to_string(a_lines.size()) + ", expected " +
           std::to_string(e_lines.size());
  }
  for (std::size_t l = 0; l < e_lines.size(); ++l) {
    const auto e = split(e_lines[l], ','), a = split(a_lines[l], ',');
    if (e.size() != a.size()) return "line " + std::to_string(l + 1) + ": column count differs";
    for (std::size_t c = 0; c < e.size(); ++c) {
      double x, y;
      const bool both_numbers = parse_number(e[c], x) && parse_number(a[c], y);
      if (both_numbers ? !numbers_match(x, y) : e[c] != a[c]) {
        return "line " + std::to_string(l + 1) + ", column " + std::to_string(c + 1) + ": '" +
               a[c] + "', expected '" + e[c] + "'";
      }
    }
  }
  return "";
}

std::string compare_json(const Json& e, const Json& a, const std::string& where) {
  if (e.is_number() && a.is_number()) {
    return numbers_match(e.get<double>(), a.get<double>())
               ? ""
               : where + ": " + a.dump() + ", expected " + e.dump();
  }
  if (e.type() != a.type()) return where + ": type differs";
  if (e.is_object()) {
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (!a.contains(it.key())) return where + "." + it.key() + ": missing";
      const std::string d = compare_json(*it, a[it.key()], where + "." + it.key());
      if (!d.empty()) return d;
    }
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!e.contains(it.key())) return where + "." + it.key() + ": unexpected";
    }
    return "";
  }
  if (e.is_array()) {
    if (e.size() != a.size()) return where + ": length differs";
    for (std::size_t i = 0; i < e.size(); ++i) {
      const std::string d = compare_json(e[i], a[i], where + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  return e == a ? "" : where + ": " + a.dump() + ", expected " + e.dump();
}

/// Binary PLY as written by io::ply_mesh / ply_points: the header exactly; the body as doubles
/// (vertices) and exact integers (face lists).
std::string compare_ply(const std::string& expected, const std::string& actual) {
  const auto e_end = expected.find("end_header\n"), a_end = actual.find("end_header\n");
  if (e_end == std::string::npos || a_end == std::string::npos) return "no PLY header";
  if (expected.substr(0, e_end) != actual.substr(0, a_end)) return "PLY header differs";
  if (expected.size() != actual.size()) return "PLY body size differs";
  std::size_t vertices = 0, properties = 0;
  for (const auto& line : split(expected.substr(0, e_end), '\n')) {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (line.rfind("property double ", 0) == 0) ++properties;
  }
  const std::size_t body = e_end + std::strlen("end_header\n");
  for (std::size_t i = 0; i < vertices * properties; ++i) {
    double x, y;
    std::memcpy(&x, expected.data() + body + 8 * i, 8);
    std::memcpy(&y, actual.data() + body + 8 * i, 8);
    if (!numbers_match(x, y)) {
      return "vertex " + std::to_string(i / properties) + " property " +
             std::to_string(i % properties) + " differs";
    }
  }
  const std::size_t faces = body + 8 * vertices * properties;
  if (expected.compare(faces, std::string::npos, actual, faces, std::string::npos) != 0) {
    return "faces differ";
  }
  return "";
}

const std::regex& version_pattern() {
  static const std::regex version(R"(solepath \d+\.\d+\.\d+)");
  return version;
}

/// Program text: exact, except that on the one header line naming solepath's version the version
/// number itself may differ.
std::string compare_program(const std::string& expected, const std::string& actual) {
  const auto e = split(expected, '\n'), a = split(actual, '\n');
  if (e.size() != a.size()) return "line count differs";
  bool version_seen = false;
  for (std::size_t l = 0; l < e.size(); ++l) {
    if (e[l] == a[l]) continue;
    const bool only_version = !version_seen && std::regex_search(e[l], version_pattern()) &&
                              std::regex_replace(e[l], version_pattern(), "solepath V") ==
                                  std::regex_replace(a[l], version_pattern(), "solepath V");
    if (!only_version) return "line " + std::to_string(l + 1) + ": '" + a[l] + "'";
    version_seen = true;
  }
  return "";
}

/// report.json's solepath_version may differ, as the programs' version line may.
Json comparable_json(const fs::path& file, const std::string& text) {
  Json j = Json::parse(text);
  if (file == "report.json") j.erase("solepath_version");
  return j;
}

/// "" when `actual` matches `expected` under the rules above; else the first difference.
std::string compare_text(const fs::path& file, const std::string& e, const std::string& a) {
  const std::string ext = file.extension().string();
  if (ext == ".csv") return compare_csv(e, a);
  if (ext == ".json") return compare_json(comparable_json(file, e), comparable_json(file, a), "$");
  if (ext == ".ply") return compare_ply(e, a);
  return compare_program(e, a);
}

std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> files;
  if (!fs::is_directory(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

// ---------------------------------------------------------------------------------------------
// The golden form of a produced file

/// Keeps the header, data rows 0, every, 2 * every, ... and the last, then a note naming the cut
/// and the row count, then two rows: each column's maximum and minimum over all rows (the value's
/// own text; NaNs ignored; empty for a column that is not all numbers).
std::string cut_csv(const std::string& text, std::size_t every) {
  const auto lines = lines_of(text);
  if (lines.empty()) return text;
  const std::size_t columns = split(lines[0], ',').size(), rows = lines.size() - 1;
  std::string out = lines[0] + "\n";
  std::vector<std::string> max_text(columns, "nan"), min_text(columns, "nan");
  std::vector<double> max_value(columns, -INFINITY), min_value(columns, INFINITY);
  std::vector<bool> numeric(columns, true);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::string& line = lines[r + 1];
    if (r % every == 0 || r + 1 == rows) out += line + "\n";
    const auto tokens = split(line, ',');
    for (std::size_t c = 0; c < columns; ++c) {
      double v;
      if (c >= tokens.size() || !parse_number(tokens[c], v)) {
        numeric[c] = false;
        continue;
      }
      if (std::isnan(v)) continue;
      if (v > max_value[c]) max_value[c] = v, max_text[c] = tokens[c];
      if (v < min_value[c]) min_value[c] = v, min_text[c] = tokens[c];
    }
  }
  for (std::size_t c = 0; c < columns; ++c) {
    if (!numeric[c]) max_text[c] = min_text[c] = "";
  }
  out += "# golden cut of " + std::to_string(rows) + " rows: above, one row in " + std::to_string(every) +
         " from the first, and the last; below, each column's maximum, then its minimum\n";
  out += join(max_text, ",") + "\n" + join(min_text, ",") + "\n";
  return out;
}

/// What expected/ holds of a produced file: its bytes, except the cut CSVs and report.json, whose
/// timings_ms (the clock) is left out.
std::string golden_form(const fs::path& file, const std::string& text) {
  for (const auto& cut : kCuts) {
    if (file == cut.file) return cut_csv(text, cut.every);
  }
  if (file == "report.json") {
    OrderedJson report = OrderedJson::parse(text);
    report.erase("timings_ms");
    return report.dump(2) + "\n";
  }
  return text;
}

/// Copies `files` of the run folder `run` into a fresh scratch folder, in their golden form.
fs::path golden_forms(const fs::path& run, const std::vector<fs::path>& files, const std::string& name) {
  const fs::path staged = scratch_dir(name);
  for (const auto& file : files) write_text(staged / file, golden_form(file, read_file(run / file)));
  return staged;
}

// ---------------------------------------------------------------------------------------------
// What changed: the summary SOLEPATH_UPDATE_GOLDEN=1 prints

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string quoted(const std::string& line) {
  return "'" + (line.size() > 100 ? line.substr(0, 97) + "..." : line) + "'";
}

/// Rows added or removed, then per column the largest absolute change of a number (and where) or
/// how many text values changed; the columns whose changes are all within the golden tolerance in
/// one line. Rows compare in order; lines starting with '#' are notes.
std::vector<std::string> summarize_csv(const std::string& expected, const std::string& actual) {
  const auto e_lines = lines_of(expected), a_lines = lines_of(actual);
  if (e_lines.empty() || a_lines.empty()) return {"was " + std::to_string(e_lines.size()) + " lines, now " + std::to_string(a_lines.size())};
  std::vector<std::string> out;
  const auto e_head = split(e_lines[0], ','), a_head = split(a_lines[0], ',');
  std::vector<std::string> removed, added;
  for (const auto& c : e_head) {
    if (std::find(a_head.begin(), a_head.end(), c) == a_head.end()) removed.push_back(c);
  }
  for (const auto& c : a_head) {
    if (std::find(e_head.begin(), e_head.end(), c) == e_head.end()) added.push_back(c);
  }
  if (!removed.empty()) out.push_back("columns removed: " + join(removed, ", "));
  if (!added.empty()) out.push_back("columns added: " + join(added, ", "));

  struct Row {
    std::size_t line;
    std::vector<std::string> tokens;
  };
  auto rows_and_notes = [](const std::vector<std::string>& lines, std::vector<Row>& rows,
                           std::vector<std::string>& notes) {
    for (std::size_t l = 1; l < lines.size(); ++l) {
      if (lines[l].starts_with("#")) notes.push_back(lines[l]);
      else rows.push_back({l + 1, split(lines[l], ',')});
    }
  };
  std::vector<Row> e_rows, a_rows;
  std::vector<std::string> e_notes, a_notes;
  rows_and_notes(e_lines, e_rows, e_notes);
  rows_and_notes(a_lines, a_rows, a_notes);
  if (e_rows.size() != a_rows.size()) {
    const long long d = static_cast<long long>(a_rows.size()) - static_cast<long long>(e_rows.size());
    out.push_back("rows " + std::to_string(e_rows.size()) + " -> " + std::to_string(a_rows.size()) + " (" +
                  (d > 0 ? "+" : "") + std::to_string(d) +
                  "; rows compare in order, so a row added or removed inside shifts those after it)");
  }
  for (std::size_t n = 0; n < std::max(e_notes.size(), a_notes.size()); ++n) {
    const std::string e = n < e_notes.size() ? e_notes[n] : "", a = n < a_notes.size() ? a_notes[n] : "";
    if (e == a) continue;
    if (n >= e_notes.size()) out.push_back("note added: " + quoted(a));
    else if (n >= a_notes.size()) out.push_back("note removed: " + quoted(e));
    else out.push_back("note " + quoted(e) + " -> " + quoted(a));
  }

  std::vector<std::string> within;  // columns whose every change is within the golden tolerance
  for (std::size_t ca = 0; ca < a_head.size(); ++ca) {
    const auto at = std::find(e_head.begin(), e_head.end(), a_head[ca]);
    if (at == e_head.end()) continue;
    const std::size_t ce = static_cast<std::size_t>(at - e_head.begin());
    double largest = 0;
    std::size_t largest_line = 0, text_changes = 0;
    bool beyond = false;
    for (std::size_t r = 0; r < std::min(e_rows.size(), a_rows.size()); ++r) {
      const auto& e = e_rows[r].tokens;
      const auto& a = a_rows[r].tokens;
      if (ce >= e.size() || ca >= a.size() || e[ce] == a[ca]) continue;
      double x, y;
      if (parse_number(e[ce], x) && parse_number(a[ca], y)) {
        const double d = std::isnan(x) && std::isnan(y) ? 0
                         : std::isnan(x) || std::isnan(y) ? INFINITY
                                                          : std::abs(x - y);
        if (d > largest) largest = d, largest_line = a_rows[r].line;
        beyond |= !numbers_match(x, y);
      } else {
        ++text_changes;
      }
    }
    if (largest_line != 0 && !beyond && !text_changes) {
      within.push_back(a_head[ca]);
      continue;
    }
    std::string what;
    if (largest_line != 0) what = "largest change " + short_number(largest) + " (line " + std::to_string(largest_line) + ")";
    if (text_changes) what += (what.empty() ? "" : ", ") + std::to_string(text_changes) + " text values changed";
    if (!what.empty()) out.push_back(a_head[ca] + ": " + what);
  }
  if (!within.empty()) out.push_back("changed within tolerance: " + join(within, ", "));
  if (out.empty()) out.push_back("same values, written differently");
  return out;
}

std::string json_brief(const OrderedJson& j) {
  if (j.is_object()) return "{" + std::to_string(j.size()) + " keys}";
  if (j.is_array()) return "[" + std::to_string(j.size()) + " items]";
  const std::string text = j.dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

/// In the files' own key order (ordered_json), as a reviewer reads them.
void json_changes(const OrderedJson& e, const OrderedJson& a, const std::string& path,
                  std::vector<std::string>& out) {
  if (e == a) return;
  const std::string at = path.empty() ? "$" : path;
  if (e.is_object() && a.is_object()) {
    for (auto it = e.begin(); it != e.end(); ++it) {
      const std::string key = path.empty() ? it.key() : path + "." + it.key();
      if (!a.contains(it.key())) out.push_back(key + ": removed (was " + json_brief(*it) + ")");
      else json_changes(*it, a[it.key()], key, out);
    }
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string key = path.empty() ? it.key() : path + "." + it.key();
      if (!e.contains(it.key())) out.push_back(key + ": added (" + json_brief(*it) + ")");
    }
  } else if (e.is_array() && a.is_array() && e.size() == a.size()) {
    for (std::size_t i = 0; i < e.size(); ++i) json_changes(e[i], a[i], path + "[" + std::to_string(i) + "]", out);
  } else if (e.is_array() && a.is_array()) {
    out.push_back(at + ": " + std::to_string(e.size()) + " -> " + std::to_string(a.size()) + " items");
  } else {
    const bool within = e.is_number() && a.is_number() && numbers_match(e.get<double>(), a.get<double>());
    out.push_back(at + ": " + json_brief(e) + " -> " + json_brief(a) + (within ? " (within tolerance)" : ""));
  }
}

/// The changed keys as dotted paths, with old -> new for scalars; at most 20 of them.
std::vector<std::string> summarize_json(const std::string& expected, const std::string& actual) {
  std::vector<std::string> out;
  json_changes(OrderedJson::parse(expected), OrderedJson::parse(actual), "", out);
  constexpr std::size_t kShown = 20;
  if (out.size() > kShown) {
    const std::size_t more = out.size() - kShown;
    out.resize(kShown);
    out.push_back("... and " + std::to_string(more) + " more changed keys");
  }
  if (out.empty()) out.push_back("same values, written differently");
  return out;
}

struct PlyLayout {
  bool ok = false;
  std::size_t body = 0, vertices = 0, faces = 0;
  std::vector<std::string> properties;  ///< the vertex properties, all doubles
};

PlyLayout ply_layout(const std::string& bytes) {
  PlyLayout p;
  const auto end = bytes.find("end_header\n");
  if (end == std::string::npos) return p;
  for (const auto& line : split(bytes.substr(0, end), '\n')) {
    if (line.rfind("element vertex ", 0) == 0) p.vertices = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) p.faces = std::stoul(line.substr(13));
    if (line.rfind("property double ", 0) == 0) p.properties.push_back(line.substr(16));
  }
  p.body = end + std::strlen("end_header\n");
  p.ok = bytes.size() >= p.body + 8 * p.vertices * p.properties.size();
  return p;
}

/// Vertex and face counts, the largest vertex move (x, y, z), the largest change of every other
/// vertex property, and how many faces changed.
std::vector<std::string> summarize_ply(const std::string& expected, const std::string& actual) {
  const PlyLayout e = ply_layout(expected), a = ply_layout(actual);
  if (!e.ok || !a.ok) return {"not a PLY this test reads"};
  std::vector<std::string> out;
  if (e.vertices != a.vertices) out.push_back("vertices " + std::to_string(e.vertices) + " -> " + std::to_string(a.vertices));
  if (e.faces != a.faces) out.push_back("faces " + std::to_string(e.faces) + " -> " + std::to_string(a.faces));
  if (e.properties != a.properties) {
    out.push_back("vertex properties " + join(e.properties, " ") + " -> " + join(a.properties, " "));
  }
  if (!out.empty()) return out;
  const std::size_t n = e.properties.size();
  auto value = [n](const std::string& bytes, const PlyLayout& p, std::size_t v, std::size_t k) {
    double x;
    std::memcpy(&x, bytes.data() + p.body + 8 * (v * n + k), 8);
    return x;
  };
  const auto index = [&](const char* name) {
    const auto it = std::find(e.properties.begin(), e.properties.end(), name);
    return it == e.properties.end() ? n : static_cast<std::size_t>(it - e.properties.begin());
  };
  const std::size_t ix = index("x"), iy = index("y"), iz = index("z");
  const bool positions = ix < n && iy < n && iz < n;
  double largest_move = 0;
  std::size_t move_vertex = 0;
  std::vector<double> largest(n, 0);
  for (std::size_t v = 0; v < e.vertices; ++v) {
    double move2 = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = std::abs(value(actual, a, v, k) - value(expected, e, v, k));
      largest[k] = std::max(largest[k], d);
      if (k == ix || k == iy || k == iz) move2 += d * d;
    }
    if (positions && std::sqrt(move2) > largest_move) largest_move = std::sqrt(move2), move_vertex = v;
  }
  if (positions && largest_move > 0) {
    out.push_back("largest vertex move " + short_number(largest_move) + " mm (vertex " + std::to_string(move_vertex) + ")");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (k != ix && k != iy && k != iz && largest[k] > 0) out.push_back(e.properties[k] + ": largest change " + short_number(largest[k]));
  }
  // Faces: a count byte, then that many 32-bit indices (io::ply_mesh).
  std::size_t at = e.body + 8 * e.vertices * n, changed = 0;
  for (std::size_t f = 0; f < e.faces && at < expected.size() && at < actual.size(); ++f) {
    const std::size_t size = 1 + 4 * static_cast<unsigned char>(expected[at]);
    if (expected.compare(at, size, actual, at, size) != 0) ++changed;
    at += size;
  }
  if (changed) out.push_back(std::to_string(changed) + " faces changed");
  if (out.empty()) out.push_back("same values, written differently");
  return out;
}

/// Lines added and removed (a longest common subsequence of the lines that differ), and the first
/// few of them.
std::vector<std::string> summarize_text(const std::string& expected, const std::string& actual) {
  const auto e = lines_of(expected), a = lines_of(actual);
  std::size_t first = 0;
  while (first < e.size() && first < a.size() && e[first] == a[first]) ++first;
  std::size_t e_end = e.size(), a_end = a.size();
  while (e_end > first && a_end > first && e[e_end - 1] == a[a_end - 1]) --e_end, --a_end;
  const std::size_t n = e_end - first, m = a_end - first;
  std::vector<std::string> changes;  // "- line" / "+ line", in order
  std::size_t removed = 0, added = 0;
  if (n * m <= 4'000'000) {
    // lcs[i][j]: the longest common subsequence of e[first + i ..] and a[first + j ..].
    std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
    const auto at = [m](std::size_t i, std::size_t j) { return i * (m + 1) + j; };
    for (std::size_t i = n; i-- > 0;) {
      for (std::size_t j = m; j-- > 0;) {
        lcs[at(i, j)] = e[first + i] == a[first + j] ? lcs[at(i + 1, j + 1)] + 1
                                                     : std::max(lcs[at(i + 1, j)], lcs[at(i, j + 1)]);
      }
    }
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && e[first + i] == a[first + j]) {
        ++i, ++j;
      } else if (i < n && (j == m || lcs[at(i + 1, j)] >= lcs[at(i, j + 1)])) {
        changes.push_back("- " + quoted(e[first + i++]));
        ++removed;
      } else {
        changes.push_back("+ " + quoted(a[first + j++]));
        ++added;
      }
    }
  } else {
    removed = n, added = m;
    changes.push_back("- " + quoted(e[first]) + " ... (a block of " + std::to_string(n) + " lines)");
    changes.push_back("+ " + quoted(a[first]) + " ... (a block of " + std::to_string(m) + " lines)");
  }
  std::vector<std::string> out{std::to_string(added) + " lines added, " + std::to_string(removed) +
                               " removed (from line " + std::to_string(first + 1) + ")"};
  constexpr std::size_t kShown = 8;
  for (std::size_t k = 0; k < std::min(changes.size(), kShown); ++k) out.push_back(changes[k]);
  if (changes.size() > kShown) out.push_back("... and " + std::to_string(changes.size() - kShown) + " more");
  return out;
}

/// What changed between two versions of a golden file; empty when the bytes are the same.
std::vector<std::string> summarize_change(const fs::path& file, const std::string& expected,
                                          const std::string& actual) {
  if (expected == actual) return {};
  const std::string ext = file.extension().string();
  try {
    if (ext == ".csv") return summarize_csv(expected, actual);
    if (ext == ".json") return summarize_json(expected, actual);
    if (ext == ".ply") return summarize_ply(expected, actual);
  } catch (const std::exception& error) {
    return {std::string("cannot read it (") + error.what() + ")"};
  }
  return summarize_text(expected, actual);
}

/// The summary of every file of `old_root` and `new_root`: changed files with what changed (and
/// whether the change is within the golden tolerance), added and removed files, and one line
/// counting the unchanged ones.
std::string update_summary(const fs::path& old_root, const fs::path& new_root) {
  const auto old_files = files_under(old_root), new_files = files_under(new_root);
  std::set<fs::path> all(old_files.begin(), old_files.end());
  all.insert(new_files.begin(), new_files.end());
  std::string out;
  std::size_t unchanged = 0;
  for (const auto& file : all) {
    const bool was = fs::exists(old_root / file), is = fs::exists(new_root / file);
    if (!was || !is) {
      out += "  " + file.string() + ": " + (was ? "removed" : "added") + "\n";
      continue;
    }
    const std::string e = read_file(old_root / file), a = read_file(new_root / file);
    const auto changes = summarize_change(file, e, a);
    if (changes.empty()) {
      ++unchanged;
      continue;
    }
    std::string verdict;
    try {
      verdict = compare_text(file, e, a).empty() ? "within tolerance" : "beyond tolerance";
    } catch (const std::exception&) {
      verdict = "unreadable";
    }
    out += "  " + file.string() + " (" + verdict + ")\n";
    for (const auto& change : changes) out += "    " + change + "\n";
  }
  if (unchanged) out += "  unchanged: " + std::to_string(unchanged) + " files\n";
  return out;
}

// ---------------------------------------------------------------------------------------------
// The tests

fs::path case_dir(const std::string& name) { return source_dir() / "tests/golden" / name; }

std::string mesh_of(const std::string& name) {
  std::string mesh = read_file(case_dir(name) / "mesh.txt");
  while (!mesh.empty() && (mesh.back() == '\n' || mesh.back() == ' ')) mesh.pop_back();
  return mesh;
}

/// Every file of `files` in `staged` (the produced files in their golden form) matches its
/// expected/ version, and `staged` holds no other file.
void expect_matches(const fs::path& expected, const std::vector<fs::path>& files, const fs::path& staged,
                    const std::string& what) {
  ASSERT_FALSE(files.empty()) << expected << " holds none of the files " << what << " compares";
  const auto produced = files_under(staged);
  std::vector<std::string> missing, unexpected;
  for (const auto& file : files) {
    if (!std::binary_search(produced.begin(), produced.end(), file)) missing.push_back(file.string());
  }
  for (const auto& file : produced) {
    if (!std::binary_search(files.begin(), files.end(), file)) unexpected.push_back(file.string());
  }
  EXPECT_TRUE(missing.empty()) << what << ": not produced: " << join(missing, ", ");
  EXPECT_TRUE(unexpected.empty()) << what << ": produced, not in expected/: " << join(unexpected, ", ");
  for (const auto& file : files) {
    if (!fs::exists(staged / file)) continue;
    const std::string difference = compare_text(file, read_file(expected / file), read_file(staged / file));
    EXPECT_TRUE(difference.empty()) << what << ": " << file.string() << ": " << difference;
  }
}

class FullRun : public ::testing::TestWithParam<std::string> {};

TEST_P(FullRun, Matches) {
  const std::string name = GetParam();
  const std::string mesh = mesh_of(name);
  ASSERT_FALSE(mesh.empty()) << "mesh.txt is missing or empty in " << case_dir(name);

  const fs::path out = scratch_dir(own("golden_" + name));
  const CliResult r = run_cli("run '" + mesh + "' -c '" + (case_dir(name) / "job.yaml").string() +
                                  "' --dump -o '" + out.string() + "'",
                              own("golden_" + name));
  ASSERT_EQ(r.code, 0) << r.err;

  // The run folder as run-stage reads it; not programs/ (the same files as debug/09_export) nor
  // report.html.
  std::vector<fs::path> files{"config.effective.json", "path.csv", "report.json", "trajectory.csv"};
  for (const auto& file : files_under(out / "debug")) files.push_back("debug" / file);
  std::sort(files.begin(), files.end());
  const fs::path staged = golden_forms(out, files, own("golden_" + name + "_produced"));

  const fs::path expected = case_dir(name) / "expected";
  if (update_requested()) {
    std::cout << "golden update of " << name << " (SOLEPATH_UPDATE_GOLDEN=1):\n"
              << update_summary(expected, staged) << std::flush;
    fs::remove_all(expected);
    fs::copy(staged, expected, fs::copy_options::recursive);
    GTEST_SKIP() << "golden files of '" << name << "' rewritten; the summary above is for the commit message";
  }
  ASSERT_TRUE(fs::is_directory(expected))
      << expected << " is missing; run with SOLEPATH_UPDATE_GOLDEN=1 to create it";
  expect_matches(expected, files_under(expected), staged, name);
  if (!HasFailure()) fs::remove_all(out), fs::remove_all(staged);
}

std::string full_run_name(const ::testing::TestParamInfo<std::string>& test) { return test.param; }

INSTANTIATE_TEST_SUITE_P(Golden, FullRun, ::testing::ValuesIn(std::vector<std::string>(std::begin(kCases), std::end(kCases))),
                         full_run_name);

struct StageCase {
  std::string name;  ///< the case
  int stage;         ///< index into kStages, from 1 (orient): import has no dump before it
};

std::vector<StageCase> stage_cases() {
  std::vector<StageCase> cases;
  for (const char* name : kCases) {
    for (int s = 1; s < kStageCount; ++s) cases.push_back({name, s});
  }
  return cases;
}

void PrintTo(const StageCase& c, std::ostream* os) { *os << c.name << " " << kStages[c.stage]; }

class Stage : public ::testing::TestWithParam<StageCase> {};

TEST_P(Stage, Matches) {
  const auto& [name, stage] = GetParam();
  const std::string test = name + "_" + kStages[stage];
  if (update_requested()) {
    GTEST_SKIP() << "expected/ of '" << name << "' is rewritten by Golden/FullRun.Matches/" << name;
  }
  const fs::path expected = case_dir(name) / "expected";
  ASSERT_TRUE(fs::is_directory(expected / "debug" / stage_folder(stage - 1)))
      << expected << " has no dump of " << kStages[stage - 1] << "; run with SOLEPATH_UPDATE_GOLDEN=1";

  // As a user would: run-stage STAGE from the dump of the stage before it.
  const fs::path out = scratch_dir(own("golden_" + test));
  const CliResult r = run_cli("run-stage " + std::string(kStages[stage]) + " --input '" +
                                  (expected / "debug" / stage_folder(stage - 1)).string() + "' -o '" +
                                  out.string() + "'",
                              own("golden_" + test));
  ASSERT_EQ(r.code, 0) << r.err;

  // STAGE's own folder and results; the later stages ran too, but their folders are the later tests'.
  std::vector<fs::path> produced = results_beside_debug(stage), wanted = produced;
  const fs::path folder = fs::path("debug") / stage_folder(stage);
  for (const auto& file : files_under(out / folder)) produced.push_back(folder / file);
  for (const auto& file : files_under(expected / folder)) wanted.push_back(folder / file);
  std::sort(produced.begin(), produced.end());
  std::sort(wanted.begin(), wanted.end());
  for (const auto& file : produced) {
    ASSERT_TRUE(fs::exists(out / file)) << file << " was not written by run-stage " << kStages[stage];
  }
  const fs::path staged = golden_forms(out, produced, own("golden_" + test + "_produced"));
  expect_matches(expected, wanted, staged, test);
  if (!HasFailure()) fs::remove_all(out), fs::remove_all(staged);
}

std::string stage_name(const ::testing::TestParamInfo<StageCase>& test) {
  return test.param.name + "_" + kStages[test.param.stage];
}

INSTANTIATE_TEST_SUITE_P(Golden, Stage, ::testing::ValuesIn(stage_cases()), stage_name);

// The comparison itself must catch what it is meant to catch.
TEST(GoldenCompare, DetectsNumericAndTextDifferences) {
  EXPECT_EQ(compare_csv("a_mm,b\n1.5,x\n", "a_mm,b\n1.5000000000001,x\n"), "");
  EXPECT_NE(compare_csv("a_mm,b\n1.5,x\n", "a_mm,b\n1.5001,x\n"), "");
  EXPECT_NE(compare_csv("a_mm,b\n1.5,x\n", "a_mm,b\n1.5,y\n"), "");
  EXPECT_NE(compare_csv("a_mm\n1\n", "a_mm\n1\n2\n"), "");
  EXPECT_EQ(compare_json(Json::parse(R"({"a": [1, 2.5]})"), Json::parse(R"({"a": [1, 2.5000000000001]})"), "$"), "");
  EXPECT_NE(compare_json(Json::parse(R"({"a": 1})"), Json::parse(R"({"a": 1, "b": 2})"), "$"), "");
  EXPECT_NE(compare_json(Json::parse(R"({"a": "x"})"), Json::parse(R"({"a": "y"})"), "$"), "");
  EXPECT_EQ(compare_program("; solepath 0.1.0\nLIN P1\n", "; solepath 9.9.9\nLIN P1\n"), "");
  EXPECT_NE(compare_program("; solepath 0.1.0\nLIN P1\n", "; solepath 0.1.0\nLIN P2\n"), "");
  EXPECT_NE(compare_program("; solepath 0.1.0 a\n", "; solepath 0.1.0 b\n"), "");
  // report.json: the version may differ, as in the programs' header; nothing else.
  EXPECT_EQ(compare_text("report.json", R"({"solepath_version": "0.1.0", "a": 1})",
                         R"({"solepath_version": "9.9.9", "a": 1})"), "");
  EXPECT_NE(compare_text("report.json", R"({"solepath_version": "0.1.0", "a": 1})",
                         R"({"solepath_version": "0.1.0", "a": 2})"), "");
  EXPECT_NE(compare_text("debug/02_orient/stage.json", R"({"solepath_version": "0.1.0"})",
                         R"({"solepath_version": "9.9.9"})"), "");
}

// A cut keeps its power: a change in a row that is kept, or in a row that is not but moves a
// column's maximum or minimum, or in the row count, fails the comparison.
TEST(GoldenCut, KeepsEveryNthRowTheLastAndEachColumnsExtremes) {
  const std::string table = "t_s,e_mm,name\n0,1,a\n1,-2,b\n2,5,c\n3,0,d\n4,nan,e\n5,3,f\n6,1,g\n";
  EXPECT_EQ(cut_csv(table, 3),
            "t_s,e_mm,name\n0,1,a\n3,0,d\n6,1,g\n"
            "# golden cut of 7 rows: above, one row in 3 from the first, and the last; below, each "
            "column's maximum, then its minimum\n"
            "6,5,\n0,-2,\n");
  const auto changed = [&](const std::string& from, const std::string& to) {
    std::string t = table;
    t.replace(t.find(from), from.size(), to);
    return compare_csv(cut_csv(table, 3), cut_csv(t, 3));
  };
  EXPECT_NE(changed("3,0,d", "3,0.1,d"), "");  // a kept row
  EXPECT_NE(changed("2,5,c", "2,5.5,c"), "");  // the maximum, in a row that is not kept
  EXPECT_NE(changed("1,-2,b", "1,-3,b"), "");  // the minimum
  EXPECT_EQ(changed("5,3,f", "5,4,f"), "");    // neither: what the cut gives up
  EXPECT_NE(changed("6,1,g\n", "6,1,g\n7,1,h\n"), "");  // the row count
  EXPECT_EQ(cut_csv("a\n", 10).substr(0, 26), "a\n# golden cut of 0 rows: ");
}

// The update's summary says what changed, in terms a reviewer can check against the diff.
TEST(GoldenSummary, SaysWhatChanged) {
  using Lines = std::vector<std::string>;
  EXPECT_EQ(summarize_change("a.csv", "x\n1\n", "x\n1\n"), Lines{});

  EXPECT_EQ(summarize_change("a.csv", "t_s,x_mm,name\n0,1,a\n1,2,b\n", "t_s,x_mm,name\n0,1.5,a\n1,2.25,c\n2,3,d\n"),
            (Lines{"rows 2 -> 3 (+1; rows compare in order, so a row added or removed inside shifts those after it)",
                   "x_mm: largest change 0.5 (line 2)", "name: 1 text values changed"}));
  EXPECT_EQ(summarize_change("a.csv", "a,b,c\n1,2,3\n", "a,b,c\n1.5,2.0000000000001,3.0000000000001\n"),
            (Lines{"a: largest change 0.5 (line 2)", "changed within tolerance: b, c"}));
  EXPECT_EQ(summarize_change("a.csv", "a,b\n1,2\n3,4\n", "a,c\n1,2\n3,4\n"),
            (Lines{"columns removed: b", "columns added: c"}));
  EXPECT_EQ(summarize_change("a.csv", "a\n1\n2\n", "a\n1.0\n2\n"), Lines{"same values, written differently"});
  EXPECT_EQ(summarize_change("a.csv", "a\n1\n# cut of 3 rows\n", "a\n1\n# cut of 4 rows\n"),
            Lines{"note '# cut of 3 rows' -> '# cut of 4 rows'"});

  EXPECT_EQ(summarize_change("s.json", R"({"rim": {"length_mm": 581.9, "method": "outline"}, "w": [1, 2], "s": [1]})",
                             R"({"rim": {"length_mm": 582, "method": "outline"}, "w": [1, 2, 3], "s": [2], "n": {"k": 1}})"),
            (Lines{"rim.length_mm: 581.9 -> 582", "w: 2 -> 3 items", "s[0]: 1 -> 2", "n: added ({1 keys})"}));
  EXPECT_EQ(summarize_change("s.json", R"({"a": {"b": 1}})", R"({})"), Lines{"a: removed (was {1 keys})"});
  EXPECT_EQ(summarize_change("s.json", R"({"e": 1e-13, "t": "x"})", R"({"e": 3e-13, "t": 1})"),
            (Lines{"e: 1e-13 -> 3e-13 (within tolerance)", "t: \"x\" -> 1"}));

  const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
      normals{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  std::vector<Eigen::Vector3d> moved = points, turned = normals;
  moved[1] = {1, 0.003, 0.004};
  turned[2] = {0, 0.001, 1};
  EXPECT_EQ(summarize_change("r.ply", io::ply_points(points, normals), io::ply_points(moved, turned)),
            (Lines{"largest vertex move 0.005 mm (vertex 1)", "ny: largest change 0.001"}));
  EXPECT_EQ(summarize_change("r.ply", io::ply_points(points), io::ply_points({points[0]})),
            Lines{"vertices 3 -> 1"});

  EXPECT_EQ(summarize_change("p.src", "; solepath 0.1.0\nLIN P1\nLIN P2\nEND\n", "; solepath 0.1.0\nLIN P1\nLIN P3\nLIN P4\nEND\n"),
            (Lines{"2 lines added, 1 removed (from line 3)", "- 'LIN P2'", "+ 'LIN P3'", "+ 'LIN P4'"}));
  EXPECT_EQ(summarize_change("p.src", "a\nb\n", "a\n"), (Lines{"0 lines added, 1 removed (from line 2)", "- 'b'"}));
}

TEST(GoldenSummary, ListsChangedAddedRemovedAndCountsTheUnchanged) {
  const fs::path before = scratch_dir(own("golden_summary_before")), after = scratch_dir(own("golden_summary_after"));
  write_text(before / "same.csv", "a\n1\n");
  write_text(after / "same.csv", "a\n1\n");
  write_text(before / "debug/x.csv", "a\n1\n");
  write_text(after / "debug/x.csv", "a\n1.0000000001\n");
  write_text(before / "gone.json", "{}");
  write_text(after / "new.json", "{}");
  write_text(before / "p.src", "LIN P1\n");
  write_text(after / "p.src", "LIN P2\n");
  EXPECT_EQ(update_summary(before, after),
            "  debug/x.csv (within tolerance)\n"
            "    changed within tolerance: a\n"
            "  gone.json: removed\n"
            "  new.json: added\n"
            "  p.src (beyond tolerance)\n"
            "    1 lines added, 1 removed (from line 1)\n"
            "    - 'LIN P1'\n"
            "    + 'LIN P2'\n"
            "  unchanged: 1 files\n");
  fs::remove_all(before);
  fs::remove_all(after);
}

}  // namespace
}  // namespace solepath::test
