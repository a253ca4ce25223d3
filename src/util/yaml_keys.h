// YAML allows no key twice in one map, but yaml-cpp reads such a file anyway and keeps
// the first value: a timeline with `yaw:` written twice in a keyframe would silently
// ignore the second. The loaders check the whole tree first.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace omokage {

/// InputError at the second of two equal keys in any map of `root` (read from `file`),
/// naming the key and the line of the first.
void CheckUniqueKeys(const YAML::Node& root, const std::string& file);

}  // namespace omokage
