// Job files: YAML or JSON, converted to one JSON tree, then bound field by field to the options
// structs. The keys are each struct's field table (visit_fields beside the struct) in the job's
// section order (visit_sections); the same tables serve reading, the unknown-key check, the
// derived fields, validation, the effective config and `solepath help config`.
#include "solepath/pipeline/config.hpp"

#include "stages/names.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"
#include "solepath/io/tool_file.hpp"
#include "solepath/kinematics/rotation.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>

namespace solepath::pipeline {

using Json = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------------------------------------
// YAML -> JSON, keeping scalar types: plain scalars that read as integers, numbers or booleans
// become those; quoted scalars stay strings.
/// `key` is the dotted key of the node (empty at the root), for the message about a number
/// too large for a double.
Json yaml_to_json(const YAML::Node& node, const std::string& where, const std::string& key = {}) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      Json array = Json::array();
      for (const auto& item : node) array.push_back(yaml_to_json(item, where, key));
      return array;
    }
    case YAML::NodeType::Map: {
      Json object = Json::object();
      for (const auto& item : node) {
        const std::string name = item.first.as<std::string>();
        if (object.contains(name)) throw ConfigError(where + ": key '" + name + "' appears twice");
        object[name] = yaml_to_json(item.second, where, key.empty() ? name : key + "." + name);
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
      char* end = nullptr;
      errno = 0;
      const double number = std::strtod(text.c_str(), &end);
      if (!text.empty() && end == text.c_str() + text.size() && !std::isspace(static_cast<unsigned char>(text[0]))) {
        if (errno == ERANGE && std::isinf(number)) {
          const std::string named = key.empty() ? std::string() : " key '" + key + "'";
          throw ConfigError(where + ":" + named + " " + io::one_line(text) +
                            " is a number out of range (beyond +-1.8e308)");
        }
        if (std::isfinite(number)) return number;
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
// The job's sections, in job-file order. Each struct's own fields come from its visit_fields
// table beside it; the visitors below read them from JSON, write them back, fill the derived
// ones and list them for help.

template <typename Self, typename Visitor>
  requires std::same_as<std::remove_const_t<Self>, JobConfig>
void visit_sections(Self& c, Visitor& v) {
  v.section(names::kImport, c.import);
  v.section(names::kOrient, c.orient);
  v.section(names::kExtractRim, c.extract_rim);
  v.section(names::kResample, c.resample);
  v.section(names::kFrames, c.frames);
  v.section(names::kIk, c.ik);
  v.section(names::kTrajectory, c.trajectory);
  v.section(names::kSimulate, c.simulate);
  v.section(names::kExport, c.export_options);
  v.text({"robot", "", "robot preset name (solepath robots) or path to a robot YAML file (--robot overrides)"}, c.robot);
  v.section("cell", c.cell);
  v.section("tool", c.tool);
  v.derived_section(c.safety);  // export's safety gate: every option from another section
}

/// Fills the structs from the job's JSON tree (`derived_only`: only the derived fields, each from
/// its source key in the tree, which is then the effective config).
class Reader {
 public:
  Reader(const Json& root, std::string origin, bool derived_only = false)
      : root_(root), origin_(std::move(origin)), derived_only_(derived_only) {
    stack_.push_back(&root);
  }

  template <typename Options>
  void section(std::string_view name, Options& options) {
    const Json* value = derived_only_ ? &root_ : find_own(name);
    if (!value || value->is_null()) return;  // an empty section keeps the defaults
    if (!value->is_object()) fail(name, "must be a mapping, not " + type_name(*value));
    prefix_.emplace_back(name);
    stack_.push_back(value);
    visit_fields(options, *this);
    stack_.pop_back();
    prefix_.pop_back();
  }
  template <typename Options>
  void derived_section(Options& options) {
    if (derived_only_) visit_fields(options, *this);
  }

  void number(const options::Info& info, double& value, options::Range) {
    if (const Json* v = find(info)) {
      if (!v->is_number()) fail(info.key, "must be a number, not " + type_name(*v));
      value = v->get<double>();
    }
  }
  void number_or_word(const options::Info& info, std::optional<double>& value,
                      options::NumberOrWord shape, options::Range) {
    if (const Json* v = find(info)) {
      if (v->is_string()) {
        if (v->get_ref<const std::string&>() != shape.word) {
          fail(info.key, "must be " + std::string(shape.word) + " or a number");
        }
        value.reset();
        return;
      }
      if (!v->is_number()) {
        fail(info.key, "must be " + std::string(shape.word) + " or a number, not " + type_name(*v));
      }
      value = v->get<double>();
    }
  }
  void integer(const options::Info& info, int& value, options::Range) {
    if (const Json* v = find(info)) {
      if (!v->is_number_integer()) fail(info.key, "must be an integer, not " + type_name(*v));
      const long long n = v->get<long long>();
      if (n < -2147483647 || n > 2147483647) fail(info.key, "is out of range");
      value = static_cast<int>(n);
    }
  }
  void flag(const options::Info& info, bool& value) {
    if (const Json* v = find(info)) {
      if (!v->is_boolean()) fail(info.key, "must be true or false, not " + type_name(*v));
      value = v->get<bool>();
    }
  }
  void text(const options::Info& info, std::string& value) {
    if (const Json* v = find(info)) {
      if (!v->is_string()) fail(info.key, "must be a string, not " + type_name(*v));
      value = utf8_text(info.key, *v);
    }
  }
  template <typename E, std::size_t N>
  void choice(const options::Info& info, E& value, const options::Choices<E, N>& choices) {
    if (const Json* v = find(info)) {
      if (!v->is_string()) fail(info.key, "must be a string, not " + type_name(*v));
      const std::string word = utf8_text(info.key, *v);
      for (const auto& c : choices) {
        if (c.name == word) {
          value = c.value;
          return;
        }
      }
      fail(info.key, "= '" + io::one_line(word) + "': must be " + options::list_names(choices));
    }
  }
  void texts(const options::Info& info, std::vector<std::string>& value) {
    if (const Json* v = find(info)) {
      if (v->is_string()) {  // a single name is a list of one
        value = {utf8_text(info.key, *v)};
        return;
      }
      if (!v->is_array()) fail(info.key, "must be a list of strings, not " + type_name(*v));
      value.clear();
      for (const auto& item : *v) {
        if (!item.is_string()) fail(info.key, "must be a list of strings");
        value.push_back(utf8_text(info.key, item));
      }
    }
  }
  template <typename List>
  void numbers(const options::Info& info, List& value, options::ListShape shape, options::Range) {
    const Json* v = find(info);
    if (!v) return;
    if (v->is_string() && !shape.empty_word.empty()) {
      if (v->get_ref<const std::string&>() != shape.empty_word) {
        fail(info.key, "must be " + std::string(shape.empty_word) + " or a list of " +
                           std::to_string(shape.count) + " numbers");
      }
      value = List{};
      return;
    }
    if (!v->is_array()) fail(info.key, "must be a list of numbers, not " + type_name(*v));
    std::vector<double> list;
    for (const auto& item : *v) {
      if (!item.is_number()) fail(info.key, "must be a list of numbers");
      list.push_back(item.get<double>());
    }
    const bool empty_ok = shape.may_be_empty && list.empty();
    if (!empty_ok && shape.count > 0 && list.size() != shape.count) {
      fail(info.key, "must be a list of " + std::to_string(shape.count) + " numbers, not " +
                         std::to_string(list.size()));
    }
    if constexpr (requires { value.assign(list.begin(), list.end()); }) {
      value.assign(list.begin(), list.end());
    } else {
      std::copy(list.begin(), list.end(), value.begin());
    }
  }

  /// A list of mappings, each read by its item's own field table; a key no field of the item
  /// claims is refused here (check_unknown does not look inside lists).
  template <typename Item>
  void records(const options::Info& info, std::vector<Item>& value) {
    const Json* v = find(info);
    if (!v) return;
    if (!v->is_array()) fail(info.key, "must be a list of mappings, not " + type_name(*v));
    std::vector<Item> items;
    for (std::size_t i = 0; i < v->size(); ++i) {
      const Json& item = (*v)[i];
      const std::string key = std::string(info.key) + "[" + std::to_string(i) + "]";
      if (!item.is_object()) fail(key, "must be a mapping, not " + type_name(item));
      Item record{};
      prefix_.push_back(key);
      stack_.push_back(&item);
      visit_fields(record, *this);
      for (auto it = item.begin(); it != item.end(); ++it) {
        if (!seen_.count(dotted(it.key()))) {
          throw ConfigError(origin_ + ": unknown key '" + dotted(it.key()) + "'");
        }
      }
      stack_.pop_back();
      prefix_.pop_back();
      items.push_back(std::move(record));
    }
    value = std::move(items);
  }

  /// Keys present in the input that no field claimed, with their full dotted names.
  void check_unknown() const {
    std::vector<std::string> unknown;
    collect_unknown(root_, "", unknown);
    if (!unknown.empty()) {
      throw ConfigError(origin_ + ": unknown key '" + unknown.front() + "'");
    }
  }

  bool was_set(const std::string& dotted) const { return seen_.count(dotted) > 0; }

 private:
  const Json& root_;
  std::string origin_;
  bool derived_only_;
  std::vector<const Json*> stack_;
  std::vector<std::string> prefix_;
  std::set<std::string> seen_;

  std::string dotted(std::string_view key) const {
    std::string name;
    for (const auto& p : prefix_) name += p + ".";
    return name + std::string(key);
  }

  /// A field's value: its own key in the section being read, or a derived field's source key in
  /// the whole tree; null when absent or not this pass's.
  const Json* find(const options::Info& info) {
    if (info.source.empty()) return derived_only_ ? nullptr : find_own(info.key);
    if (!derived_only_) return nullptr;
    const Json* node = &root_;
    std::string_view rest = info.source;
    while (node) {
      const auto dot = rest.find('.');
      const auto it = node->find(std::string(rest.substr(0, dot)));
      node = it == node->end() ? nullptr : &*it;
      if (dot == std::string_view::npos) break;
      rest.remove_prefix(dot + 1);
    }
    if (!node) throw std::logic_error("derived field " + std::string(info.key) + ": no option " + std::string(info.source));
    return node;
  }

  const Json* find_own(std::string_view key) {
    const Json& object = *stack_.back();
    auto it = object.find(std::string(key));
    if (it == object.end()) return nullptr;
    seen_.insert(dotted(key));
    return &*it;
  }

  [[noreturn]] void fail(std::string_view key, const std::string& problem) const {
    throw ConfigError(origin_ + ": key '" + dotted(key) + "' " + problem);
  }

  /// A string value; YAML lets other bytes through, and the effective config (JSON) is UTF-8 only.
  std::string utf8_text(std::string_view key, const Json& v) const {
    const std::string& text = v.get_ref<const std::string&>();
    if (!io::is_utf8(text)) fail(key, "is not valid UTF-8 text");
    return text;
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

/// Writes every option (derived ones aside) into a JSON tree nested like the job file.
class Writer {
 public:
  Json root = Json::object();

  Writer() { stack_.push_back(&root); }

  template <typename Options>
  void section(std::string_view name, const Options& options) {
    Json& child = (*stack_.back())[std::string(name)] = Json::object();
    stack_.push_back(&child);
    visit_fields(options, *this);
    stack_.pop_back();
  }
  template <typename Options>
  void derived_section(const Options&) {}

  void number(const options::Info& info, const double& value, options::Range) { put(info, value); }
  void number_or_word(const options::Info& info, const std::optional<double>& value,
                      options::NumberOrWord shape, options::Range) {
    if (value) {
      put(info, *value);
    } else {
      put(info, std::string(shape.word));
    }
  }
  void integer(const options::Info& info, const int& value, options::Range) { put(info, value); }
  void flag(const options::Info& info, const bool& value) { put(info, value); }
  void text(const options::Info& info, const std::string& value) { put(info, value); }
  void texts(const options::Info& info, const std::vector<std::string>& value) { put(info, value); }
  template <typename E, std::size_t N>
  void choice(const options::Info& info, const E& value, const options::Choices<E, N>& choices) {
    put(info, std::string(options::name_of(choices, value)));
  }
  template <typename List>
  void numbers(const options::Info& info, const List& value, options::ListShape shape,
               options::Range) {
    if (value.size() == 0 && !shape.empty_word.empty()) {
      put(info, std::string(shape.empty_word));
    } else {
      put(info, std::vector<double>(value.begin(), value.end()));
    }
  }
  template <typename Item>
  void records(const options::Info& info, const std::vector<Item>& value) { put(info, records_json(value)); }

  /// Each item as the mapping its field table writes.
  template <typename Item>
  static Json records_json(const std::vector<Item>& items) {
    Json list = Json::array();
    for (const Item& item : items) {
      Writer writer;
      visit_fields(item, writer);
      list.push_back(writer.root);
    }
    return list;
  }

 private:
  std::vector<Json*> stack_;
  template <typename T>
  void put(const options::Info& info, const T& value) {
    if (info.source.empty()) (*stack_.back())[std::string(info.key)] = value;
  }
};

/// Lists every option with its default (the value in the struct visited), unit, values and help.
class Lister {
 public:
  std::vector<OptionRow> rows;

  template <typename Options>
  void section(std::string_view name, const Options& options) {
    // Nested for a mapping inside a section (export.flow_output.index).
    const std::string outer = section_;
    section_ = outer + std::string(name) + ".";
    visit_fields(options, *this);
    section_ = outer;
  }
  template <typename Options>
  void derived_section(const Options&) {}

  void number(const options::Info& info, const double& value, options::Range range) {
    add(info, Json(value), range.describe());
  }
  void number_or_word(const options::Info& info, const std::optional<double>& value,
                      options::NumberOrWord shape, options::Range range) {
    add(info, value ? Json(*value) : Json(std::string(shape.word)),
        std::string(shape.word) + ", or a number (" + range.describe() + ")");
  }
  void integer(const options::Info& info, const int& value, options::Range range) {
    add(info, Json(value), "integer, " + range.describe());
  }
  void flag(const options::Info& info, const bool& value) { add(info, Json(value), "true or false"); }
  void text(const options::Info& info, const std::string& value) { add(info, Json(value), "text"); }
  void texts(const options::Info& info, const std::vector<std::string>& value) {
    add(info, Json(value), "list of names");
  }
  template <typename E, std::size_t N>
  void choice(const options::Info& info, const E& value, const options::Choices<E, N>& choices) {
    add(info, Json(std::string(options::name_of(choices, value))), options::list_names(choices));
  }
  template <typename List>
  void numbers(const options::Info& info, const List& value, options::ListShape shape,
               options::Range range) {
    std::string values = shape.count > 0 ? std::to_string(shape.count) + " numbers" : "numbers";
    if (!shape.empty_word.empty()) values = std::string(shape.empty_word) + ", or " + values;
    else if (shape.may_be_empty) values = "empty, or " + values;
    if (std::isfinite(range.min) || std::isfinite(range.max)) values += ", each " + range.describe();
    const Json shown = value.size() == 0 && !shape.empty_word.empty()
                           ? Json(std::string(shape.empty_word))
                           : Json(std::vector<double>(value.begin(), value.end()));
    add(info, shown, values);
  }
  template <typename Item>
  void records(const options::Info& info, const std::vector<Item>& value) {
    add(info, Writer::records_json(value), "list of mappings");
  }

 private:
  std::string section_;
  void add(const options::Info& info, const Json& value, std::string values) {
    if (!info.source.empty()) return;
    rows.push_back({section_ + std::string(info.key), std::string(info.unit), value.dump(),
                    std::move(values), std::string(info.help)});
  }
};

/// The source keys of one section's derived fields.
class SourceCollector {
 public:
  explicit SourceCollector(std::string section) : section_(std::move(section)) {}
  std::vector<std::string> sources;

  template <typename Options>
  void section(std::string_view name, const Options& options) {
    if (name == section_) visit_fields(options, *this);
  }
  template <typename Options>
  void derived_section(const Options&) {}
  template <typename... Rest>
  void number(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void number_or_word(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void integer(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void flag(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void text(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void texts(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void choice(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void numbers(const options::Info& info, Rest&&...) { add(info); }
  template <typename... Rest>
  void records(const options::Info& info, Rest&&...) { add(info); }

 private:
  std::string section_;
  void add(const options::Info& info) {
    if (!info.source.empty()) sources.emplace_back(info.source);
  }
};

/// Runs each struct's validate() in job-file order, naming the section (or, for a derived field,
/// the option it comes from) in the error.
class Validator {
 public:
  template <typename Options>
  void section(std::string_view name, const Options& options) {
    run(std::string(name) + ".", options);
  }
  template <typename Options>
  void derived_section(const Options& options) {
    run("", options);
  }
  void text(const options::Info&, const std::string&) {}

 private:
  template <typename Options>
  static void run(const std::string& prefix, const Options& options) {
    try {
      options.validate();
    } catch (const options::FieldError& e) {
      // A nested mapping's error (export.flow_output.min) comes whole, with no problem of its own.
      std::string message = e.what();
      while (!message.empty() && message.back() == ' ') message.pop_back();
      throw ConfigError(e.qualified() ? message : prefix + message);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(prefix + e.what());
    }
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

/// A JSON job file. nlohmann reports a number too large for a double as out_of_range, without
/// the key; the callback keeps the path of keys so the error can name it.
Json parse_json_job(const std::string& text, const std::string& origin) {
  std::vector<std::string> path;
  auto track = [&path](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) path.emplace_back();
    if (event == Json::parse_event_t::object_end && !path.empty()) path.pop_back();
    if (event == Json::parse_event_t::key && !path.empty()) path.back() = parsed.get<std::string>();
    return true;
  };
  try {
    return Json::parse(text, track);
  } catch (const Json::parse_error& e) {
    throw ConfigError(origin + ": JSON syntax error: " + e.what());
  } catch (const Json::out_of_range& e) {
    std::string key;
    for (const auto& part : path) key += (key.empty() ? "" : ".") + part;
    throw ConfigError(origin + ": key '" + key + "' is a number out of range (" + e.what() + ")");
  }
}

/// Pairs of which only one may be set; setting one switches the other's default off. Setting a
/// key to 0 unsets it, so `--set resample.points=0 --set resample.spacing_mm=2` can switch a job.
void resolve_exclusive_pairs(const Reader& reader, const std::string& origin, JobConfig& config) {
  const auto pairs = exclusive_pairs();
  auto exclusive = [&](const ExclusivePair& pair, auto& value_a, auto& value_b) {
    const std::string a = pair.section + "." + pair.a, b = pair.section + "." + pair.b;
    const bool set_a = reader.was_set(a) && value_a != 0, set_b = reader.was_set(b) && value_b != 0;
    if (set_a && set_b) {
      throw ConfigError(origin + ": set '" + a + "' or '" + b + "', not both");
    }
    if (set_b) value_a = 0;
    if (set_a) value_b = 0;
  };
  exclusive(pairs[0], config.resample.spacing_mm, config.resample.points);
  exclusive(pairs[1], config.trajectory.speed_mm_s, config.trajectory.sample_time_s);
  // Lists: set = not empty (part_pose's "auto" reads as empty, so it never conflicts).
  const ExclusivePair& poses = pairs[2];
  if (!config.cell.part_pose.empty() && !config.cell.mesh_pose.empty()) {
    throw ConfigError(origin + ": set '" + poses.section + "." + poses.a + "' or '" + poses.section +
                      "." + poses.b + "', not both");
  }
}

// The robot whose own last link reaches the gun's tip (its d7), so its tool is the flange.
constexpr const char* kFlangeToolRobot = "paper2014";

std::string default_tool_preset(const std::string& robot) {
  return robot == kFlangeToolRobot ? "paper_gun" : "straight_gun_150";
}

/// The tool section's values from its preset (or the robot's default one), with every tool key
/// the job sets read over them; then the refusal of a zero TCP on a real arm.
void resolve_tool(const Json& root, const std::string& origin, const Reader& reader,
                  JobConfig& config) {
  const bool named = reader.was_set("tool.preset") && !config.tool.preset.empty();
  const std::string name = named ? config.tool.preset : default_tool_preset(config.robot);
  io::Tool tool;
  try {
    tool = io::load_tool(name);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(origin + ": key 'tool.preset': " + e.what());
  } catch (const io::FileError& e) {
    if (io::names_a_tool_file(name)) throw;  // a missing file: an input file's problem
    throw ConfigError(origin + ": key 'tool.preset': " + e.what());
  }
  ToolConfig from_preset;
  from_preset.tcp.assign(tool.tcp.begin(), tool.tcp.end());
  from_preset.standoff_mm = config.tool.standoff_mm;
  from_preset.nozzle_length_mm = tool.nozzle_length_mm;
  from_preset.body_radius_mm = 0;
  from_preset.body_length_mm = 0;
  for (std::size_t k = 0; k < tool.body.size(); ++k) {
    const geometry::GunCylinder& c = tool.body[k];
    if (k == 0) {  // on the tool axis (the tool reader checks): the shorthand's cylinder
      from_preset.body_radius_mm = c.radius_mm;
      from_preset.body_length_mm = (c.to_mm - c.from_mm).norm();
      continue;
    }
    for (const Eigen::Vector3d& p : {c.from_mm, c.to_mm}) {
      from_preset.extra_cylinders.insert(from_preset.extra_cylinders.end(), {p.x(), p.y(), p.z()});
    }
    from_preset.extra_cylinders.push_back(c.radius_mm);
  }
  from_preset.mass_kg = tool.mass_kg;
  from_preset.com_mm = {tool.com_mm.x(), tool.com_mm.y(), tool.com_mm.z()};
  config.tool = from_preset;
  Reader(root, origin).section("tool", config.tool);
  config.tool.preset = name;

  const bool zero_tcp = std::all_of(config.tool.tcp.begin(), config.tool.tcp.end(),
                                    [](double v) { return v == 0; });
  if (zero_tcp && config.robot != kFlangeToolRobot && !reader.was_set("tool.tcp") && !named) {
    throw ConfigError(origin + ": key 'tool.tcp' is the flange itself (all zeros) on robot '" +
                      io::one_line(config.robot) +
                      "': the programs would put the flange on the glue line; name a tool "
                      "(tool.preset) or set tool.tcp explicitly");
  }
}

JobConfig load_job_unchecked(const std::optional<std::string>& job_file,
                             const std::vector<std::string>& overrides) {
  Json root = Json::object();
  std::string origin = "job";
  if (job_file) {
    origin = *job_file;
    const std::string text = read_text(*job_file);
    if (std::filesystem::path(*job_file).extension() == ".json") {
      root = parse_json_job(text, origin);
    } else {
      root = parse_yaml_text(text, origin);
    }
    if (root.is_null()) root = Json::object();
    if (!root.is_object()) throw ConfigError(origin + ": the job must be a mapping of sections");
  }
  for (const auto& assignment : overrides) apply_override(root, assignment);

  JobConfig config;
  Reader reader(root, origin);
  visit_sections(config, reader);
  reader.check_unknown();
  resolve_exclusive_pairs(reader, origin, config);
  resolve_tool(root, origin, reader, config);

  // Derived fields (tool.* into frames and the safety gate, extract_rim.normal_radius_mm into
  // resample, ...) take their values from the effective config, defaults included.
  Writer effective;
  visit_sections(std::as_const(config), effective);
  Reader derived(effective.root, origin, true);
  visit_sections(config, derived);
  if (!config.cell.workspace_mm.empty() && config.cell.workspace_mm.size() == 6) {
    const std::vector<double>& box = config.cell.workspace_mm;
    config.safety.workspace_base_mm = Eigen::AlignedBox3d(Eigen::Vector3d(box[0], box[1], box[2]),
                                                          Eigen::Vector3d(box[3], box[4], box[5]));
  }

  Validator validator;
  visit_sections(std::as_const(config), validator);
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

std::string yaml_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::string effective_config_json(const JobConfig& config) {
  Writer writer;
  visit_sections(config, writer);
  return writer.root.dump(2) + "\n";
}

void CellConfig::validate() const {
  options::check_fields(*this);
  placement.validate();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    const int kinds = int(!o.box.empty()) + int(!o.cylinder.empty()) + int(!o.mesh.empty());
    if (kinds != 1) {
      throw std::invalid_argument("obstacles[" + std::to_string(i) +
                                  "]: give exactly one of box, cylinder and mesh");
    }
  }
  if (!workspace_mm.empty()) {
    for (int k = 0; k < 3; ++k) {
      if (!(workspace_mm[k] < workspace_mm[k + 3])) {
        std::string list;
        for (double v : workspace_mm) list += (list.empty() ? "" : ", ") + options::Checker::format(v);
        throw std::invalid_argument("workspace_mm = [" + list + "]: must have min below max on every axis");
      }
    }
  }
}

std::vector<geometry::GunCylinder> ToolConfig::body() const {
  return geometry::gun_body(body_radius_mm, body_length_mm, nozzle_length_mm, extra_cylinders);
}

void ToolConfig::validate() const {
  options::check_fields(*this);
  geometry::check_extra_cylinders(extra_cylinders);
  if (body_radius_mm > 0 && !(body_length_mm > 0)) {
    throw std::invalid_argument("body_length_mm = " + options::Checker::format(body_length_mm) +
                                ": must be positive when body_radius_mm is set");
  }
}

std::vector<OptionRow> option_rows(const std::string& section) {
  Lister lister;
  const JobConfig defaults{};
  visit_sections(defaults, lister);
  if (section.empty()) return lister.rows;
  std::vector<OptionRow> rows;
  for (const auto& row : lister.rows) {
    if (row.key == section || row.key.starts_with(section + ".")) rows.push_back(row);
  }
  if (rows.empty()) {
    throw ConfigError("help config: unknown section '" + io::one_line(section) +
                      "' (the stages, robot, cell or tool)");
  }
  return rows;
}

std::vector<ExclusivePair> exclusive_pairs() {
  return {{std::string(names::kResample), "spacing_mm", "points"},
          {std::string(names::kTrajectory), "speed_mm_s", "sample_time_s"},
          {"cell", "part_pose", "mesh_pose"}};
}

std::vector<std::string> derived_sources(const std::string& section) {
  SourceCollector collector(section);
  const JobConfig defaults{};
  visit_sections(defaults, collector);
  return collector.sources;
}

std::string options_help(const std::string& section) {
  std::ostringstream text;
  for (const auto& row : option_rows(section)) {
    text << row.key << "  " << (row.unit.empty() ? "-" : row.unit) << "  default " << row.default_value
         << "  (" << row.values << ")  " << row.help << "\n";
  }
  return text.str();
}

std::string options_markdown(const std::string& section) {
  std::ostringstream text;
  text << "| key | default | unit | values | meaning |\n|---|---|---|---|---|\n";
  for (const auto& row : option_rows(section)) {
    text << "| `" << row.key << "` | `" << row.default_value << "` | " << row.unit << " | "
         << row.values << " | " << row.help << " |\n";
  }
  return text.str();
}

}  // namespace solepath::pipeline
