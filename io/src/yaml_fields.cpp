#include "yaml_fields.hpp"

#include "solepath/io/error.hpp"
#include "solepath/io/message_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace solepath::io::detail {

void YamlFields::fail(const std::string& message) const {
  // One line whatever the file holds: YAML's messages and the keys quoted may carry its bytes.
  throw std::invalid_argument(one_line(kind_ + " " + origin_ + ": " + message));
}

std::string YamlFields::at_line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

YAML::Node YamlFields::load_map(const std::string& yaml_text, const std::string& what) const {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail("not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!root.IsMap()) fail("must be a YAML mapping of " + what + " keys");
  return root;
}

void YamlFields::check_keys(const YAML::Node& map, const std::vector<std::string>& known,
                            const std::string& prefix) const {
  std::set<std::string> seen;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail("unknown key '" + prefix + key + "'" + at_line(entry.first) + " (known: " + list + ")");
    }
    if (!seen.insert(key).second) fail("key '" + prefix + key + "' appears twice" + at_line(entry.first));
  }
}

YAML::Node YamlFields::required(const YAML::Node& map, const std::string& key,
                                const std::string& prefix) const {
  YAML::Node node = map[key];
  if (!node.IsDefined()) fail("missing key '" + prefix + key + "'");
  return node;
}

double YamlFields::number(const YAML::Node& node, const std::string& key) const {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail("key '" + key + "' must be a number" + at_line(node));
  }
  return value;
}

double YamlFields::non_negative(const YAML::Node& node, const std::string& key) const {
  const double value = number(node, key);
  if (!(std::isfinite(value) && value >= 0)) fail("key '" + key + "' must be 0 or positive" + at_line(node));
  return value;
}

std::string YamlFields::text(const YAML::Node& node, const std::string& key) const {
  if (node.IsNull()) return "";
  if (!node.IsScalar()) fail("key '" + key + "' must be a string" + at_line(node));
  return node.Scalar();
}

bool YamlFields::boolean(const YAML::Node& node, const std::string& key) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail("key '" + key + "' must be true or false" + at_line(node));
  }
  return value;
}

std::vector<double> YamlFields::numbers(const YAML::Node& node, const std::string& key,
                                        std::size_t count) const {
  if (!node.IsSequence() || node.size() != count) {
    fail("key '" + key + "' must be a list of " + std::to_string(count) + " numbers" + at_line(node));
  }
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i) {
    values[i] = number(node[i], key);
    if (!std::isfinite(values[i])) fail("key '" + key + "' must hold finite numbers" + at_line(node[i]));
  }
  return values;
}

bool names_a_file(const std::string& name) {
  auto ends_with = [&](const std::string& suffix) {
    if (name.size() < suffix.size()) return false;
    std::string tail = name.substr(name.size() - suffix.size());
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return tail == suffix;
  };
  return name.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".yml");
}

std::string description_text(const std::string& name_or_path,
                             const std::map<std::string, std::string>& presets,
                             const std::string& kind, std::string& origin) {
  if (!names_a_file(name_or_path)) {
    const auto it = presets.find(name_or_path);
    if (it == presets.end()) {
      std::string known;
      for (const auto& [name, text] : presets) known += (known.empty() ? "" : ", ") + name;
      throw FileError("unknown " + kind + " preset '" + one_line(name_or_path) + "' (known: " + known +
                      "; a " + kind + " file needs a '/' or a .yaml suffix)");
    }
    origin = it->first + ".yaml (built-in preset)";
    return it->second;
  }
  const std::filesystem::path path(name_or_path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(kind + " file not found: " + name_or_path);
  if (std::filesystem::is_directory(path, ec)) {
    throw FileError(kind + " file " + name_or_path + " is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) throw FileError("cannot read " + kind + " file " + name_or_path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError("cannot read " + kind + " file " + name_or_path);
  origin = name_or_path;
  return text.str();
}

}  // namespace solepath::io::detail
