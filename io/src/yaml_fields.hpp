// Internal to the strict YAML file readers (robot_file.cpp, tool_file.cpp): the key and value
// checks every description file gets, and reading a preset or a file by its name. Errors are
// one line and name the file and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace solepath::io::detail {

class YamlFields {
 public:
  /// `kind`: "robot file", "tool file"; `origin`: the file or preset named in every message.
  YamlFields(std::string kind, std::string origin)
      : kind_(std::move(kind)), origin_(std::move(origin)) {}

  /// Throws std::invalid_argument "KIND ORIGIN: message" on one line.
  [[noreturn]] void fail(const std::string& message) const;
  static std::string at_line(const YAML::Node& node);
  /// The document's root mapping; fails for bad YAML or another kind of node.
  YAML::Node load_map(const std::string& yaml_text, const std::string& what) const;
  /// Every key of `map` must be in `known`, and none may repeat (yaml-cpp keeps duplicates).
  void check_keys(const YAML::Node& map, const std::vector<std::string>& known,
                  const std::string& prefix) const;
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& prefix) const;
  double number(const YAML::Node& node, const std::string& key) const;
  /// A finite number >= 0.
  double non_negative(const YAML::Node& node, const std::string& key) const;
  std::string text(const YAML::Node& node, const std::string& key) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t count) const;

 private:
  std::string kind_, origin_;
};

/// True when `name` names a file rather than a preset: it holds a '/' or ends in .yaml / .yml.
bool names_a_file(const std::string& name);

/// The text of a preset (from `presets`, keyed by name) or of a file. `kind`: "robot", "tool".
/// Throws FileError for an unknown preset (listing the known ones), a missing or unreadable
/// file. `origin` receives the name messages use for it.
std::string description_text(const std::string& name_or_path,
                             const std::map<std::string, std::string>& presets,
                             const std::string& kind, std::string& origin);

}  // namespace solepath::io::detail
