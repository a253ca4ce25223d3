#include "util/yaml_keys.h"

#include <map>

#include "util/error.h"

namespace omokage {
namespace {

FileLoc LocOf(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? FileLoc{file} : FileLoc{file, mark.line + 1, mark.column + 1};
}

void CheckNode(const YAML::Node& node, const std::string& file) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckNode(item, file);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& pair : node) {
    if (pair.first.IsScalar()) {
      const auto [at, fresh] = seen.emplace(pair.first.Scalar(), pair.first);
      if (!fresh) {
        throw InputError(LocOf(pair.first, file),
                         "the key '" + pair.first.Scalar() +
                             "' is given twice in this map (first on line " +
                             std::to_string(LocOf(at->second, file).line) + "); keep one of them");
      }
    } else {
      CheckNode(pair.first, file);
    }
    CheckNode(pair.second, file);
  }
}

}  // namespace

void CheckUniqueKeys(const YAML::Node& root, const std::string& file) { CheckNode(root, file); }

}  // namespace omokage
