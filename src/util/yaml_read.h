// Strict reading of YAML nodes, the one way the files made of YAML (timelines, their
// speech lines, actor manifests) are read: every error names file:line:col and says
// what to write.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "util/error.h"

namespace omokage {

/// The YAML document `text` read from `file`: InputError at the fault when it is not
/// valid YAML or a map repeats a key (util/yaml_keys.h).
YAML::Node ParseYaml(const std::string& text, const std::string& file);

/// Where `node` starts in `file` (1-based line and column; just the file when unknown).
FileLoc YamlLoc(const YAML::Node& node, const std::string& file);

/// `node` as messages show it: 'its text', a list, a map, or nothing.
std::string YamlShown(const YAML::Node& node);

/// The finite number a scalar is wholly written as ("2", "-0.5", "1e3"); nullopt for
/// anything else (words, "1.5x", "inf", "nan", lists, maps, nothing).
std::optional<double> YamlNumber(const YAML::Node& node);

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
  /// CheckMap, then the map's entries by key.
  std::map<std::string, YAML::Node> Keys(const YAML::Node& node, const std::string& what,
                                         const std::vector<std::string>& known) const;
  /// keys[key]; InputError at `map` when it is missing, suggesting `example`.
  YAML::Node Required(const YAML::Node& map, const std::map<std::string, YAML::Node>& keys,
                      const std::string& key, const std::string& example) const;
  /// A finite number in [lo, hi]; `key` names it in messages (NaN is named as such).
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
