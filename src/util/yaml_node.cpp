#include "util/yaml_node.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>

namespace omokage {

FileLoc YamlLoc(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return FileLoc{file};
  return FileLoc{file, mark.line + 1, mark.column + 1};
}

std::string YamlShown(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::optional<double> YamlNumber(const YAML::Node& node) {
  if (!node.IsScalar() || node.Scalar().empty()) return std::nullopt;
  const std::string& text = node.Scalar();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace omokage
