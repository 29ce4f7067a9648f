// Job files: YAML or JSON, converted to one JSON tree, then bound field by field to the options
// structs. The list of keys is written once (bind_job) and serves reading, the effective config
// and the unknown-key check alike.
#include "solepath/pipeline/config.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"
#include "solepath/kinematics/rotation.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------------------------------------
// YAML -> JSON, keeping scalar types: plain scalars that read as integers, numbers or booleans
// become those; quoted scalars stay strings.
Json yaml_to_json(const YAML::Node& node, const std::string& where) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      Json array = Json::array();
      for (const auto& item : node) array.push_back(yaml_to_json(item, where));
      return array;
    }
    case YAML::NodeType::Map: {
      Json object = Json::object();
      for (const auto& item : node) {
        const std::string key = item.first.as<std::string>();
        if (object.contains(key)) throw ConfigError(where + ": key '" + key + "' appears twice");
        object[key] = yaml_to_json(item.second, where);
      }
      return object;
    }
    case YAML::NodeType::Scalar: {
      const std::string text = node.Scalar();
      if (node.Tag() == "!") return text;  // quoted
      if (text == "true" || text == "True" || text == "TRUE") return true;
      if (text == "false" || text == "False" || text == "FALSE") return false;
      if (text == "~" || text == "null") return nullptr;
      try {
        std::size_t used = 0;
        const long long integer = std::stoll(text, &used);
        if (used == text.size()) return integer;
      } catch (const std::exception&) {
      }
      try {
        std::size_t used = 0;
        const double number = std::stod(text, &used);
        if (used == text.size()) return number;
      } catch (const std::exception&) {
      }
      return text;
    }
  }
  return nullptr;
}

Json parse_yaml_text(const std::string& text, const std::string& where) {
  try {
    return yaml_to_json(YAML::Load(text), where);
  } catch (const YAML::Exception& e) {
    std::ostringstream message;
    message << where << ": YAML syntax error at line " << e.mark.line + 1 << ", column "
            << e.mark.column + 1 << ": " << e.msg;
    throw ConfigError(message.str());
  }
}

std::string type_name(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number_integer()) return "an integer";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "a list";
  return "a mapping";
}

// ---------------------------------------------------------------------------------------------
// Binding. A Binder visits every option once; the Reader fills the structs from JSON, the Writer
// writes them out.
class Binder {
 public:
  virtual ~Binder() = default;
  virtual void section(const std::string& name, const std::function<void()>& body) = 0;
  virtual void field(const std::string& key, double& value) = 0;
  virtual void field(const std::string& key, int& value) = 0;
  virtual void field(const std::string& key, bool& value) = 0;
  virtual void field(const std::string& key, std::string& value) = 0;
  virtual void field(const std::string& key, std::vector<std::string>& value) = 0;
  virtual void field(const std::string& key, std::vector<double>& value) = 0;
  virtual void field(const std::string& key, kinematics::Joints& value) = 0;
  /// A key that takes a string mode or a pose list, like cell.part_pose (auto | [x,y,z,A,B,C]).
  virtual void mode_or_list(const std::string& key, std::string& mode, std::vector<double>& list) = 0;
};

/// The one list of every key of the job file.
void bind_job(Binder& b, JobConfig& c) {
  b.section("import", [&] {
    b.field("units", c.import.units);
    b.field("reader", c.import.reader);
    b.field("scan_outlier_k", c.import.scan_outlier_k);
    b.field("scan_outlier_std", c.import.scan_outlier_std);
    b.field("scan_voxel_mm", c.import.scan_voxel_mm);
    b.field("scan_remove_floor", c.import.scan_remove_floor);
    b.field("scan_floor_distance_mm", c.import.scan_floor_distance_mm);
    b.field("scan_cluster_mm", c.import.scan_cluster_mm);
    b.field("scan_smooth_mm", c.import.scan_smooth_mm);
    b.field("scan_surface", c.import.scan_surface);
    b.field("scan_max_edge_mm", c.import.scan_max_edge_mm);
    b.field("scan_poisson_depth", c.import.scan_poisson_depth);
  });
  b.section("orient", [&] {
    b.field("up", c.orient.up);
    b.field("toe", c.orient.toe);
  });
  b.section("extract_rim", [&] {
    b.field("method", c.extract_rim.method);
    b.field("inset_mm", c.extract_rim.inset_mm);
    b.field("outline_depth_mm", c.extract_rim.outline_depth_mm);
    b.field("section_step_mm", c.extract_rim.section_step_mm);
    b.field("section_depth_mm", c.extract_rim.section_depth_mm);
    b.field("outline_tolerance_mm", c.extract_rim.outline_tolerance_mm);
    b.field("drape_spacing_mm", c.extract_rim.drape_spacing_mm);
    b.field("normal_radius_mm", c.extract_rim.normal_radius_mm);
  });
  b.section("resample", [&] {
    b.field("spacing_mm", c.resample.spacing_mm);
    b.field("points", c.resample.points);
    b.field("start", c.resample.start);
  });
  b.section("frames", [&] {
    b.field("method", c.frames.method);
    b.field("spin", c.frames.spin);
    b.field("lead_deg", c.frames.lead_deg);
    b.field("tilt_deg", c.frames.tilt_deg);
    b.field("smooth_mm", c.frames.smooth_mm);
    b.field("clear_body_mm", c.frames.clear_body_mm);
  });
  b.section("ik", [&] {
    b.field("max_step_deg", c.ik.max_step_deg);
    b.field("closed", c.ik.closed);
    b.field("spin_samples", c.ik.spin_samples);
    b.field("wrist_margin_deg", c.ik.wrist_margin_deg);
    b.field("clearance_weight", c.ik.clearance_weight);
    b.field("smooth_spin", c.ik.smooth_spin);
  });
  b.section("trajectory", [&] {
    b.field("speed_mm_s", c.trajectory.speed_mm_s);
    b.field("sample_time_s", c.trajectory.sample_time_s);
    b.field("approach_mm", c.trajectory.approach_mm);
    b.field("approach_speed_mm_s", c.trajectory.approach_speed_mm_s);
    b.field("overlap_mm", c.trajectory.overlap_mm);
    b.field("ramp_accel_mm_s2", c.trajectory.ramp_accel_mm_s2);
  });
  b.section("simulate", [&] {
    b.field("plant", c.simulate.plant);
    b.field("step_s", c.simulate.step_s);
    b.field("kp", c.simulate.kp);
    b.field("ki", c.simulate.ki);
    b.field("kd", c.simulate.kd);
    b.field("filter_n", c.simulate.filter_n);
    b.field("feedforward", c.simulate.feedforward);
    b.field("paper_start", c.simulate.paper_start);
    b.field("settle_fraction", c.simulate.settle_fraction);
    b.field("record_period_s", c.simulate.record_period_s);
  });
  b.section("export", [&] {
    b.field("formats", c.export_options.formats);
    b.field("name", c.export_options.name);
    b.field("glue_output", c.export_options.glue_output);
    b.field("gun_on_lead_ms", c.export_options.gun_on_lead_ms);
    b.field("gun_off_lead_ms", c.export_options.gun_off_lead_ms);
    b.field("blend_mm", c.export_options.blend_mm);
    b.field("force", c.export_options.force);
    b.field("joint_margin_deg", c.safety.joint_margin_deg);
    b.field("wrist_margin_deg", c.safety.wrist_margin_deg);
  });
  b.field("robot", c.robot);
  b.section("cell", [&] {
    b.mode_or_list("part_pose", c.cell.part_pose_mode, c.cell.part_pose);
    b.field("table_z_mm", c.cell.placement.table_z_mm);
    b.field("azimuth_range_deg", c.cell.placement.azimuth_range_deg);
    b.field("workspace_mm", c.cell.workspace_mm);
  });
  b.section("tool", [&] {
    b.field("tcp", c.tool.tcp);
    b.field("standoff_mm", c.tool.standoff_mm);
    b.field("body_radius_mm", c.tool.body_radius_mm);
    b.field("body_length_mm", c.tool.body_length_mm);
    b.field("nozzle_length_mm", c.tool.nozzle_length_mm);
  });
}

class Reader final : public Binder {
 public:
  Reader(const Json& root, std::string origin) : origin_(std::move(origin)) { stack_.push_back(&root); }

  void section(const std::string& name, const std::function<void()>& body) override {
    const Json* value = find(name);
    if (!value || value->is_null()) return;  // an empty section keeps the defaults
    if (!value->is_object()) fail(name, "must be a mapping, not " + type_name(*value));
    prefix_.push_back(name);
    stack_.push_back(value);
    body();
    stack_.pop_back();
    prefix_.pop_back();
  }

  void field(const std::string& key, double& value) override {
    if (const Json* v = find(key)) {
      if (!v->is_number()) fail(key, "must be a number, not " + type_name(*v));
      value = v->get<double>();
    }
  }
  void field(const std::string& key, int& value) override {
    if (const Json* v = find(key)) {
      if (!v->is_number_integer()) fail(key, "must be an integer, not " + type_name(*v));
      const long long n = v->get<long long>();
      if (n < -2147483647 || n > 2147483647) fail(key, "is out of range");
      value = static_cast<int>(n);
    }
  }
  void field(const std::string& key, bool& value) override {
    if (const Json* v = find(key)) {
      if (!v->is_boolean()) fail(key, "must be true or false, not " + type_name(*v));
      value = v->get<bool>();
    }
  }
  void field(const std::string& key, std::string& value) override {
    if (const Json* v = find(key)) {
      if (!v->is_string()) fail(key, "must be a string, not " + type_name(*v));
      value = utf8_text(key, *v);
    }
  }
  void field(const std::string& key, std::vector<std::string>& value) override {
    if (const Json* v = find(key)) {
      if (v->is_string()) {  // a single name is a list of one
        value = {utf8_text(key, *v)};
        return;
      }
      if (!v->is_array()) fail(key, "must be a list of strings, not " + type_name(*v));
      value.clear();
      for (const auto& item : *v) {
        if (!item.is_string()) fail(key, "must be a list of strings");
        value.push_back(utf8_text(key, item));
      }
    }
  }
  void field(const std::string& key, std::vector<double>& value) override {
    if (const Json* v = find(key)) value = numbers(key, *v, value.size());
  }
  void field(const std::string& key, kinematics::Joints& value) override {
    if (const Json* v = find(key)) {
      const auto list = numbers(key, *v, 6);
      std::copy(list.begin(), list.end(), value.begin());
    }
  }
  void mode_or_list(const std::string& key, std::string& mode, std::vector<double>& list) override {
    if (const Json* v = find(key)) {
      if (v->is_string()) {
        mode = utf8_text(key, *v);
        list.clear();
      } else {
        list = numbers(key, *v, 6);
        mode = "fixed";
      }
    }
  }

  /// Keys present in the input that no field claimed, with their full dotted names.
  void check_unknown(const Json& root) const {
    std::vector<std::string> unknown;
    collect_unknown(root, "", unknown);
    if (!unknown.empty()) {
      throw ConfigError(origin_ + ": unknown key '" + unknown.front() + "'");
    }
  }

  bool was_set(const std::string& dotted) const { return seen_.count(dotted) > 0; }

 private:
  std::string origin_;
  std::vector<const Json*> stack_;
  std::vector<std::string> prefix_;
  std::set<std::string> seen_;

  std::string dotted(const std::string& key) const {
    std::string name;
    for (const auto& p : prefix_) name += p + ".";
    return name + key;
  }

  const Json* find(const std::string& key) {
    const Json& object = *stack_.back();
    auto it = object.find(key);
    if (it == object.end()) return nullptr;
    seen_.insert(dotted(key));
    return &*it;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw ConfigError(origin_ + ": key '" + dotted(key) + "' " + problem);
  }

  /// A string value; YAML lets other bytes through, and the effective config (JSON) is UTF-8 only.
  std::string utf8_text(const std::string& key, const Json& v) const {
    const std::string& text = v.get_ref<const std::string&>();
    if (!io::is_utf8(text)) fail(key, "is not valid UTF-8 text");
    return text;
  }

  std::vector<double> numbers(const std::string& key, const Json& v, std::size_t expected) const {
    if (!v.is_array()) fail(key, "must be a list of numbers, not " + type_name(v));
    std::vector<double> list;
    for (const auto& item : v) {
      if (!item.is_number()) fail(key, "must be a list of numbers");
      list.push_back(item.get<double>());
    }
    if (expected > 0 && list.size() != expected) {
      fail(key, "must be a list of " + std::to_string(expected) + " numbers, not " +
                    std::to_string(list.size()));
    }
    return list;
  }

  void collect_unknown(const Json& object, const std::string& path,
                       std::vector<std::string>& unknown) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string name = path.empty() ? it.key() : path + "." + it.key();
      if (!seen_.count(name)) {
        unknown.push_back(name);
      } else if (it->is_object()) {
        collect_unknown(*it, name, unknown);
      }
    }
  }
};

class Writer final : public Binder {
 public:
  Json root = Json::object();

  Writer() { stack_.push_back(&root); }

  void section(const std::string& name, const std::function<void()>& body) override {
    Json& child = (*stack_.back())[name] = Json::object();
    stack_.push_back(&child);
    body();
    stack_.pop_back();
  }
  void field(const std::string& key, double& value) override { put(key, value); }
  void field(const std::string& key, int& value) override { put(key, value); }
  void field(const std::string& key, bool& value) override { put(key, value); }
  void field(const std::string& key, std::string& value) override { put(key, value); }
  void field(const std::string& key, std::vector<std::string>& value) override { put(key, value); }
  void field(const std::string& key, std::vector<double>& value) override { put(key, value); }
  void field(const std::string& key, kinematics::Joints& value) override { put(key, value); }
  void mode_or_list(const std::string& key, std::string& mode, std::vector<double>& list) override {
    if (list.empty()) put(key, mode);
    else put(key, list);
  }

 private:
  std::vector<Json*> stack_;
  template <typename T>
  void put(const std::string& key, const T& value) {
    (*stack_.back())[key] = value;
  }
};

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw io::FileError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw io::FileError(path + ": is a folder, not a job file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::FileError(path + ": cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// Applies "a.b.c=value" to the tree, creating sections as needed.
void apply_override(Json& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + assignment + "': expected STAGE.KEY=VALUE");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value = parse_yaml_text(text, "--set " + key);
  Json* node = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError("--set '" + assignment + "': empty key part");
    if (!node->is_object()) *node = Json::object();
    if (dot == std::string::npos) {
      (*node)[part] = value;
      break;
    }
    node = &(*node)[part];
    start = dot + 1;
  }
}

/// Runs one struct's validate(), naming the section in the error.
template <typename Options>
void validate_section(const char* section, const Options& options) {
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string(section) + "." + e.what());
  }
}

/// The safety options live under three sections; each validate() message names its field, which
/// maps back to the key the user wrote.
void gather_safety(JobConfig& config, const std::string& origin) {
  io::SafetyOptions& safety = config.safety;
  safety.max_step_deg = config.ik.max_step_deg;
  safety.body_radius_mm = config.tool.body_radius_mm;
  safety.body_length_mm = config.tool.body_length_mm;
  safety.nozzle_length_mm = config.tool.nozzle_length_mm;
  const std::vector<double>& box = config.cell.workspace_mm;
  safety.workspace_base_mm.reset();
  if (!box.empty()) {
    if (box.size() != 6) {
      throw ConfigError(origin + ": key 'cell.workspace_mm' must be [xmin, ymin, zmin, xmax, " +
                        "ymax, zmax], not a list of " + std::to_string(box.size()));
    }
    safety.workspace_base_mm = Eigen::AlignedBox3d(Eigen::Vector3d(box[0], box[1], box[2]),
                                                   Eigen::Vector3d(box[3], box[4], box[5]));
  }
  try {
    safety.validate();
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    const std::pair<const char*, const char*> keys[] = {
        {"joint_margin_deg", "export."}, {"wrist_margin_deg", "export."},
        {"max_step_deg", "ik."},         {"body_", "tool."},
        {"nozzle_", "tool."}};
    std::string section = "export.";
    for (const auto& [field, prefix] : keys) {
      if (message.rfind(field, 0) == 0) section = prefix;
    }
    const std::string workspace = "workspace_base_mm";
    if (message.rfind(workspace, 0) == 0) {
      throw ConfigError("cell.workspace_mm" + message.substr(workspace.size()));
    }
    throw ConfigError(section + message);
  }
}

}  // namespace

Eigen::Isometry3d pose_from_xyzabc(const std::vector<double>& pose, const std::string& key) {
  if (pose.size() != 6) throw ConfigError(key + ": must be [x, y, z, A, B, C]");
  for (double v : pose) {
    if (!std::isfinite(v)) throw ConfigError(key + ": every value must be finite");
  }
  constexpr double deg = std::numbers::pi / 180;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  T.linear() = kinematics::from_zyx(Eigen::Vector3d(pose[3], pose[4], pose[5]) * deg);
  return T;
}

namespace {

JobConfig load_job_unchecked(const std::optional<std::string>& job_file,
                             const std::vector<std::string>& overrides) {
  Json root = Json::object();
  std::string origin = "job";
  if (job_file) {
    origin = *job_file;
    const std::string text = read_text(*job_file);
    if (std::filesystem::path(*job_file).extension() == ".json") {
      try {
        root = Json::parse(text);
      } catch (const Json::parse_error& e) {
        throw ConfigError(origin + ": JSON syntax error: " + e.what());
      }
    } else {
      root = parse_yaml_text(text, origin);
    }
    if (root.is_null()) root = Json::object();
    if (!root.is_object()) throw ConfigError(origin + ": the job must be a mapping of sections");
  }
  for (const auto& assignment : overrides) apply_override(root, assignment);

  JobConfig config;
  Reader reader(root, origin);
  bind_job(reader, config);
  reader.check_unknown(root);

  // Pairs of which only one may be set; setting one switches the other's default off. Setting a
  // key to 0 unsets it, so `--set resample.points=0 --set resample.spacing_mm=2` can switch a job.
  auto exclusive = [&](const char* a, const char* b, auto& value_a, auto& value_b) {
    const bool set_a = reader.was_set(a) && value_a != 0, set_b = reader.was_set(b) && value_b != 0;
    if (set_a && set_b) {
      throw ConfigError(origin + ": set '" + a + "' or '" + b + "', not both");
    }
    if (set_b) value_a = 0;
    if (set_a) value_b = 0;
  };
  exclusive("resample.spacing_mm", "resample.points", config.resample.spacing_mm,
            config.resample.points);
  exclusive("trajectory.speed_mm_s", "trajectory.sample_time_s", config.trajectory.speed_mm_s,
            config.trajectory.sample_time_s);
  if (!std::isfinite(config.tool.standoff_mm) || config.tool.standoff_mm < 0) {
    throw ConfigError(origin + ": key 'tool.standoff_mm' = " + std::to_string(config.tool.standoff_mm) +
                      ": must be zero or positive");
  }
  config.frames.standoff_mm = config.tool.standoff_mm;
  // frames.clear_body_mm leans the axis away from the body export's safety check tests: one body.
  config.frames.body_radius_mm = config.tool.body_radius_mm;
  config.frames.body_length_mm = config.tool.body_length_mm;
  config.frames.nozzle_length_mm = config.tool.nozzle_length_mm;
  config.resample.normal_radius_mm = config.extract_rim.normal_radius_mm;  // one neighbourhood

  validate_section("import", config.import);
  validate_section("orient", config.orient);
  validate_section("extract_rim", config.extract_rim);
  validate_section("resample", config.resample);
  validate_section("frames", config.frames);
  validate_section("ik", config.ik);
  validate_section("trajectory", config.trajectory);
  validate_section("simulate", config.simulate);
  validate_section("export", config.export_options);
  gather_safety(config, origin);
  if (config.cell.part_pose.empty() && config.cell.part_pose_mode != "auto") {
    throw ConfigError(origin + ": key 'cell.part_pose' must be auto or [x, y, z, A, B, C]");
  }
  if (!config.cell.part_pose.empty()) pose_from_xyzabc(config.cell.part_pose, "cell.part_pose");
  pose_from_xyzabc(config.tool.tcp, "tool.tcp");
  if (config.robot.empty()) throw ConfigError(origin + ": key 'robot' must not be empty");
  return config;
}

}  // namespace

JobConfig load_job(const std::optional<std::string>& job_file,
                   const std::vector<std::string>& overrides) {
  try {
    return load_job_unchecked(job_file, overrides);
  } catch (const ConfigError& e) {
    // Messages quote keys, values and YAML's own text, any of which may hold line breaks or
    // bytes that are not UTF-8; the error policy's message is one line (and goes into report.json).
    throw ConfigError(io::one_line(e.what()));
  }
}

std::string effective_config_json(const JobConfig& config) {
  Writer writer;
  JobConfig copy = config;
  bind_job(writer, copy);
  return writer.root.dump(2) + "\n";
}

}  // namespace solepath::pipeline
