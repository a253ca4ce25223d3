// Strict reading of YAML nodes: every error names file:line:col and says what to write.
// Numbers, locations and quoted values are read as the speech lines read them
// (util/yaml_node.h), so both parts of a timeline file agree.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "util/error.h"

namespace omokage {

/// Reads values from the nodes of one YAML file.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// Where `node` starts (1-based line and column).
  FileLoc Loc(const YAML::Node& node) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what_and_fix) const;

  /// InputError unless `node` is a map whose keys are all in `known` (with a did-you-mean).
  void CheckMap(const YAML::Node& node, const std::string& what,
                const std::vector<std::string>& known) const;
  /// A finite number in [lo, hi]; `key` names it in messages.
  double Number(const YAML::Node& node, const std::string& key, double lo, double hi) const;
  /// A whole number in [lo, hi].
  int Integer(const YAML::Node& node, const std::string& key, int lo, int hi) const;
  std::string String(const YAML::Node& node, const std::string& key) const;
  bool Bool(const YAML::Node& node, const std::string& key) const;
  /// [x, y]: two finite numbers.
  Eigen::Vector2d Pair(const YAML::Node& node, const std::string& key) const;
  /// A colour "#rrggbb", "#rgb" or [r, g, b] (0..255), as RGB.
  Eigen::Vector3d Colour(const YAML::Node& node, const std::string& key) const;

 private:
  std::string file_;
};

}  // namespace omokage
