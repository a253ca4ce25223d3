// Small strict readers of YAML nodes, shared by the files made of YAML: timelines,
// speech lines and actor manifests.
#pragma once

#include <optional>
#include <string>

#include "util/error.h"

namespace YAML {
class Node;
}

namespace omokage {

/// Where `node` starts in `file` (1-based line and column; just the file when unknown).
FileLoc YamlLoc(const YAML::Node& node, const std::string& file);

/// `node` as messages show it: 'its text', a list, a map, or nothing.
std::string YamlShown(const YAML::Node& node);

/// The finite number a scalar is wholly written as ("2", "-0.5", "1e3"); nullopt for
/// anything else (words, "1.5x", "inf", "nan", lists, maps, nothing).
std::optional<double> YamlNumber(const YAML::Node& node);

}  // namespace omokage
