#include "util/yaml_read.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "util/did_you_mean.h"
#include "util/yaml_keys.h"

namespace omokage {

YAML::Node ParseYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const FileLoc loc =
        e.mark.is_null() ? FileLoc{file} : FileLoc{file, e.mark.line + 1, e.mark.column + 1};
    throw InputError(loc, "not valid YAML: " + e.msg + "; fix the syntax");
  }
  CheckUniqueKeys(root, file);
  return root;
}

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
      Fail(entry.first, "'" + key +
                            "' has no value; give it one (a value starting with # "
                            "must be quoted, e.g. \"#1c2230\": YAML reads # as a comment)");
    }
    if (ok) continue;
    Fail(entry.first, "unknown key '" + key + "' in " + what + DidYouMeanHint(key, known) +
                          " (known keys: " + JoinedList(known) + ")");
  }
}

std::map<std::string, YAML::Node> YamlReader::Keys(const YAML::Node& node, const std::string& what,
                                                   const std::vector<std::string>& known) const {
  CheckMap(node, what, known);
  std::map<std::string, YAML::Node> keys;
  for (const auto& entry : node) keys[entry.first.Scalar()] = entry.second;
  return keys;
}

YAML::Node YamlReader::Required(const YAML::Node& map,
                                const std::map<std::string, YAML::Node>& keys,
                                const std::string& key, const std::string& example) const {
  const auto it = keys.find(key);
  if (it == keys.end()) Fail(map, "missing key '" + key + "'; add '" + example + "'");
  return it->second;
}

namespace {

// YAML's own spellings of NaN, and C's.
bool IsNanText(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  std::string text = node.Scalar();
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.erase(0, 1);
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text == ".nan" || text == "nan";
}

}  // namespace

double YamlReader::Number(const YAML::Node& node, const std::string& key, double lo,
                          double hi) const {
  const std::optional<double> number = YamlNumber(node);
  if (!number && IsNanText(node)) Fail(node, key + " is NaN; give a finite number");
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
  const std::optional<double> value = YamlNumber(node);
  if (!value || *value != std::floor(*value) || *value < lo || *value > hi) {
    Fail(node, key + " must be a whole number from " + std::to_string(lo) + " to " +
                   std::to_string(hi) + ", got " + YamlShown(node));
  }
  return static_cast<int>(*value);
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
  const std::string fix = key +
                          " must be a colour \"#rrggbb\" (quoted: YAML starts a comment at #), "
                          "\"#rgb\" or [r, g, b] with 0..255";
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
