#include "timeline/yaml_read.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "util/yaml_node.h"
#include "util/did_you_mean.h"

namespace omokage {
namespace {

std::string Joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

}  // namespace

FileLoc YamlReader::Loc(const YAML::Node& node) const { return YamlLoc(node, file_); }

void YamlReader::Fail(const YAML::Node& node, const std::string& what_and_fix) const {
  throw InputError(Loc(node), what_and_fix);
}

void YamlReader::CheckMap(const YAML::Node& node, const std::string& what,
                          const std::vector<std::string>& known) const {
  if (!node.IsMap()) Fail(node, what + " must be a map of key: value, got " + YamlShown(node));
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    bool ok = false;
    for (const auto& k : known) ok = ok || k == key;
    if (ok && entry.second.IsNull()) {
      Fail(entry.first, "'" + key + "' has no value; give it one (a value starting with # "
                        "must be quoted, e.g. \"#1c2230\": YAML reads # as a comment)");
    }
    if (ok) continue;
    const std::string guess = DidYouMean(key, known);
    Fail(entry.first, "unknown key '" + key + "' in " + what +
                          (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                          " (known keys: " + Joined(known) + ")");
  }
}

double YamlReader::Number(const YAML::Node& node, const std::string& key, double lo,
                          double hi) const {
  const std::optional<double> number = YamlNumber(node);
  if (!number) Fail(node, key + " must be a number, got " + YamlShown(node));
  const double value = *number;
  if (value < lo || value > hi) {
    std::ostringstream os;
    os << key << " is " << value << "; it must be between " << lo << " and " << hi;
    Fail(node, os.str());
  }
  return value;
}

int YamlReader::Integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
  const double value = Number(node, key, lo, hi);
  if (value != std::floor(value)) {
    Fail(node, key + " must be a whole number, got " + YamlShown(node));
  }
  return static_cast<int>(value);
}

std::string YamlReader::String(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) {
    Fail(node, key + " must be a text value, got " + YamlShown(node));
  }
  return node.Scalar();
}

bool YamlReader::Bool(const YAML::Node& node, const std::string& key) const {
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  Fail(node, key + " must be true or false, got " + YamlShown(node));
}

Eigen::Vector2d YamlReader::Pair(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 2) {
    Fail(node, key + " must be a pair [x, y], got " + YamlShown(node));
  }
  return {Number(node[0], key + " x", -1e6, 1e6), Number(node[1], key + " y", -1e6, 1e6)};
}

Eigen::Vector3d YamlReader::Colour(const YAML::Node& node, const std::string& key) const {
  const std::string fix = key + " must be a colour \"#rrggbb\" (quoted: YAML starts a comment at #), \"#rgb\" or [r, g, b] with 0..255";
  if (node.IsSequence()) {
    if (node.size() != 3) Fail(node, fix + ", got a list of " + std::to_string(node.size()));
    return {Number(node[0], key + " red", 0, 255), Number(node[1], key + " green", 0, 255),
            Number(node[2], key + " blue", 0, 255)};
  }
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '#') {
    std::string hex = node.Scalar().substr(1);
    if (hex.size() == 3) hex = {hex[0], hex[0], hex[1], hex[1], hex[2], hex[2]};
    unsigned r = 0, g = 0, b = 0;
    char extra = 0;
    if (hex.size() == 6 && std::sscanf(hex.c_str(), "%2x%2x%2x%c", &r, &g, &b, &extra) == 3) {
      return {double(r), double(g), double(b)};
    }
  }
  Fail(node, fix + ", got " + YamlShown(node));
}

}  // namespace omokage
