#include "timeline/sweep.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "timeline/output_name.h"
#include "util/did_you_mean.h"
#include "util/file_io.h"
#include "util/file_name.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

const std::vector<std::string> kSweepKeys = {"count",  "seed", "variables",
                                             "output", "data", "manifest"};
const std::vector<std::string> kVariableKeys = {"path", "paths", "list", "range", "step"};
// Columns every manifest row has; a variable may not take their names.
const std::vector<std::string> kManifestColumns = {"variation", "video", "data"};
constexpr double kMaxSeed = 9007199254740991.0;  // 2^53 - 1: every such seed is exact

bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// `keyframes[1].yaw`: keys joined by dots, list indices in brackets.
SweepTarget ParseTarget(const YamlReader& r, const YAML::Node& node) {
  SweepTarget target;
  target.text = r.String(node, "a variable's path");
  target.loc = r.Loc(node);
  const std::string& s = target.text;
  const auto fail = [&](const std::string& why) {
    r.Fail(node, "path '" + s + "' " + why +
                     "; write keys and list indices joined by dots, e.g. keyframes.1.yaw or "
                     "speech.0.text (or keyframes[1].yaw)");
  };
  size_t i = 0;
  if (i < s.size() && s[i] == '-') {
    target.negated = true;
    ++i;
  }
  while (i < s.size()) {
    if (s[i] == '[') {
      const size_t close = s.find(']', i);
      if (close == std::string::npos || close == i + 1) fail("has an unclosed or empty [");
      const std::string digits = s.substr(i + 1, close - i - 1);
      for (char c : digits) {
        if (!std::isdigit(static_cast<unsigned char>(c))) fail("has a non-number index");
      }
      if (digits.size() > 6) fail("has an index too large for a timeline");
      target.steps.push_back({"", std::stoi(digits)});
      i = close + 1;
    } else {
      if (!target.steps.empty()) {
        if (s[i] != '.') fail("needs a dot before each key");
        ++i;
      }
      const size_t start = i;
      while (i < s.size() && IsWordChar(s[i])) ++i;
      if (i == start) fail("has an empty key");
      const std::string key = s.substr(start, i - start);
      // `keyframes.1.yaw` is `keyframes[1].yaw`, and needs no quotes inside [...] in YAML.
      if (std::all_of(key.begin(), key.end(),
                      [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        if (key.size() > 6) fail("has an index too large for a timeline");
        target.steps.push_back({"", std::stoi(key)});
      } else {
        target.steps.push_back({key, 0});
      }
    }
  }
  if (target.steps.empty() || target.steps.front().key.empty()) {
    fail("must start with a key of the timeline");
  }
  if (target.steps.front().key == "sweep" || target.steps.front().key == "format") {
    r.Fail(node, "path '" + s +
                     "' names the sweep's own file format; a variable changes the "
                     "timeline's values (keyframes, speech, background, video, actor, ...)");
  }
  return target;
}

std::string PathText(const std::vector<SweepTarget::Step>& steps, size_t count) {
  std::string text;
  for (size_t i = 0; i < count; ++i) {
    if (steps[i].key.empty()) {
      text += "[" + std::to_string(steps[i].index) + "]";
    } else {
      text += (text.empty() ? "" : ".") + steps[i].key;
    }
  }
  return text;
}

// The node at `target` in a timeline's tree; InputError at the path when the timeline
// has no value there (a variable replaces a value; it does not add one).
YAML::Node Find(const YAML::Node& root, const SweepTarget& target) {
  YAML::Node node;
  node.reset(root);
  for (size_t i = 0; i < target.steps.size(); ++i) {
    const SweepTarget::Step& step = target.steps[i];
    const std::string here = PathText(target.steps, i);
    const std::string where = here.empty() ? "the timeline" : here;
    YAML::Node next;
    if (step.key.empty()) {
      if (!node.IsSequence()) {
        throw InputError(target.loc, "path '" + target.text + "': " + where +
                                         " is not a list, so it has no [" +
                                         std::to_string(step.index) + "]");
      }
      if (step.index >= static_cast<int>(node.size())) {
        throw InputError(target.loc, "path '" + target.text + "': " + where + " has " +
                                         std::to_string(node.size()) + " entries, so no [" +
                                         std::to_string(step.index) + "] (indices start at 0)");
      }
      next.reset(node[step.index]);
    } else {
      std::vector<std::string> keys;
      if (node.IsMap()) {
        for (const auto& entry : node) keys.push_back(entry.first.Scalar());
      }
      if (!node.IsMap() || !node[step.key]) {
        const std::string known = JoinedList(keys);
        throw InputError(target.loc,
                         "path '" + target.text + "': " + where + " has no '" + step.key + "'" +
                             DidYouMeanHint(step.key, keys) +
                             (known.empty() ? "" : " (it has " + known + ")") +
                             "; a variable replaces a value the timeline writes, so write a "
                             "value there first");
      }
      next.reset(node[step.key]);
    }
    node.reset(next);
  }
  return node;
}

// A new scalar node that YAML places at `mark`, so the timeline's strict reader names
// the range a generated value came from when it refuses it.
YAML::Node ScalarAt(const std::string& text, const YAML::Mark& mark) {
  const std::string padding = std::string(static_cast<size_t>(std::max(0, mark.line)), '\n') +
                              std::string(static_cast<size_t>(std::max(0, mark.column)), ' ');
  return YAML::Load(padding + text);
}

// Numbers as a timeline writes them: at most 6 decimals, which keeps a manifest readable
// and makes the value substituted exactly the value listed.
std::string NumberText(double value) {
  double rounded = std::round(value * 1e6) / 1e6;
  if (rounded == 0) rounded = 0;  // no "-0"
  char text[64];
  std::snprintf(text, sizeof text, "%.15g", rounded);
  return text;
}

void ReadRange(const YamlReader& r, const YAML::Node& spec, SweepVariable& v) {
  const YAML::Node range = spec["range"];
  if (!range.IsSequence() || range.size() != 2) {
    r.Fail(range, "range must be [low, high], two numbers, e.g. range: [-30, 30]");
  }
  v.lo = r.Number(range[0], "the range's low end", -1e9, 1e9);
  v.hi = r.Number(range[1], "the range's high end", -1e9, 1e9);
  v.range_mark = range.Mark();
  if (v.lo > v.hi) {
    r.Fail(range, "range [" + NumberText(v.lo) + ", " + NumberText(v.hi) +
                      "] is empty: its low end is above its high end; write [" + NumberText(v.hi) +
                      ", " + NumberText(v.lo) + "]");
  }
  if (spec["step"]) {
    v.step = r.Number(spec["step"], "step", 1e-6, 1e9);
    if (v.ValueCount() > kMaxSweepVariations) {
      r.Fail(spec["step"], "step " + NumberText(*v.step) + " makes " +
                               std::to_string(v.ValueCount()) + " values, more than " +
                               std::to_string(kMaxSweepVariations) + "; take a larger step");
    }
  }
}

SweepVariable ReadVariable(const YamlReader& r, const YAML::Node& name, const YAML::Node& spec) {
  SweepVariable v;
  v.name = r.String(name, "a variable's name");
  v.loc = r.Loc(name);
  for (char c : v.name) {
    if (!IsWordChar(c)) {
      r.Fail(name, "variable name '" + v.name +
                       "' may have letters, digits, _ and - only "
                       "(it names a manifest column)");
    }
  }
  for (const auto& column : kManifestColumns) {
    if (v.name == column) {
      r.Fail(name, "variable name '" + v.name +
                       "' is a column every manifest row has "
                       "(variation, video, data); give the variable another name");
    }
  }
  r.CheckMap(spec, "variable '" + v.name + "'", kVariableKeys);
  if (spec["path"].IsDefined() == spec["paths"].IsDefined()) {
    r.Fail(spec, "variable '" + v.name +
                     "' needs `path: keyframes[1].yaw` (where its value "
                     "goes in the timeline) or `paths: [...]` for several places, not both");
  }
  if (spec["path"]) {
    v.targets.push_back(ParseTarget(r, spec["path"]));
  } else {
    if (!spec["paths"].IsSequence() || spec["paths"].size() == 0) {
      r.Fail(spec["paths"],
             "paths must be a list of one or more paths, e.g. "
             "[keyframes[1].yaw, -keyframes[2].yaw]");
    }
    for (const auto& path : spec["paths"]) v.targets.push_back(ParseTarget(r, path));
  }
  if (spec["list"].IsDefined() == spec["range"].IsDefined()) {
    r.Fail(spec, "variable '" + v.name +
                     "' needs its values: `list: [a, b, ...]` or "
                     "`range: [low, high]`, one of the two");
  }
  if (spec["list"]) {
    const YAML::Node list = spec["list"];
    if (!list.IsSequence()) r.Fail(list, "list must be a list of values, e.g. [en, de, fr]");
    if (list.size() == 0) {
      r.Fail(list, "variable '" + v.name + "' has an empty list: give it one value or more");
    }
    if (list.size() > static_cast<size_t>(kMaxSweepVariations)) {
      r.Fail(list, "a list of more than " + std::to_string(kMaxSweepVariations) + " values");
    }
    for (const auto& item : list) v.list.push_back(item);
    if (spec["step"]) r.Fail(spec["step"], "step goes with a range, not a list");
  } else {
    ReadRange(r, spec, v);
  }
  for (const SweepTarget& target : v.targets) {
    if (!target.negated) continue;
    for (const auto& item : v.list) {
      if (!YamlNumber(item)) {
        r.Fail(item, "path '" + target.text +
                         "' negates the value, so every value must be "
                         "a number; this one is " +
                         YamlShown(item));
      }
    }
  }
  return v;
}

// `output:`, `data:` and `manifest:`: in the timeline's folder or below (as a timeline's
// `output:`), with a number for each variation where the name needs one.
std::string ReadName(const YamlReader& r, const YAML::Node& node, const std::string& key,
                     bool numbered, const std::vector<std::string>& extensions) {
  const std::string written = r.String(node, key);
  const std::filesystem::path path = std::filesystem::path(written).lexically_normal();
  if (path.is_absolute() || path.empty() || *path.begin() == "..") {
    r.Fail(node, key + " '" + written +
                     "' is outside the timeline's folder; give a path "
                     "inside it, or write elsewhere with the command's option");
  }
  std::string kinds;
  bool fits = false;
  for (const auto& ext : extensions) {
    kinds += (kinds.empty() ? "" : ", ") + ext;
    fits = fits || LowerExtension(written) == ext;
  }
  if (!fits) r.Fail(node, key + " '" + written + "' must end in " + kinds);
  if (numbered && !ParseNumberedName(written)) {
    r.Fail(node, key + " '" + written +
                     "' needs the variation's number in its file name, "
                     "e.g. clips/%03d" +
                     extensions.front());
  }
  if (!numbered && written.find('%') != std::string::npos) {
    r.Fail(node, key + " '" + written + "' is one file for the whole sweep; leave out the %");
  }
  return (std::filesystem::path(r.file()).parent_path() / path).lexically_normal().string();
}

std::int64_t GridSize(const YamlReader& r, const YAML::Node& variables,
                      const std::vector<SweepVariable>& vars) {
  std::int64_t size = 1;
  for (const SweepVariable& v : vars) {
    if (v.ValueCount() == 0) {
      throw InputError(v.loc, "variable '" + v.name +
                                  "' is a range of any number, so a sweep "
                                  "without `count` (every combination) cannot list its values; "
                                  "give it a `step`, or give the sweep a `count`");
    }
    size *= v.ValueCount();
    if (size > kMaxSweepVariations) {
      r.Fail(variables, "every combination of these variables makes more than the " +
                            std::to_string(kMaxSweepVariations) +
                            " variations a sweep may have; give fewer values, or a `count` "
                            "to draw that many at random");
    }
  }
  return size;
}

// SplitMix64's mixing: well spread 64-bit values from consecutive inputs, the same on
// every machine (unlike the standard library's distributions).
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A number in [0, 1) for variable `variable` of variation `index`.
double Uniform(std::uint64_t seed, int index, size_t variable) {
  const std::uint64_t bits = Mix(Mix(Mix(seed) + std::uint64_t(index)) + variable);
  return double(bits >> 11) * 0x1p-53;
}

// The value's position among the variable's values, drawn or from the grid.
std::int64_t PickedIndex(std::int64_t value_count, double u) {
  return std::min(value_count - 1, static_cast<std::int64_t>(u * double(value_count)));
}

YAML::Node ValueOf(const SweepVariable& v, std::int64_t picked, double u) {
  if (!v.is_range()) return v.list[static_cast<size_t>(picked)];
  const double value = v.step ? v.lo + double(picked) * *v.step : v.lo + u * (v.hi - v.lo);
  return ScalarAt(NumberText(std::min(value, v.hi)), v.range_mark);
}

YAML::Node Negated(const YAML::Node& value) {
  return ScalarAt(NumberText(-*YamlNumber(value)), value.Mark());
}

void Substitute(YAML::Node& root, const SweepTarget& target, const YAML::Node& value) {
  YAML::Node node = Find(root, target);
  // Assigning to a node of the tree makes it that value (yaml-cpp's reference semantics),
  // with the value's place in the sweep section for messages.
  node = target.negated ? Negated(value) : value;
}

}  // namespace

std::int64_t SweepVariable::ValueCount() const {
  if (!is_range()) return static_cast<std::int64_t>(list.size());
  if (!step) return 0;
  return static_cast<std::int64_t>(std::floor((hi - lo) / *step + 1e-9)) + 1;
}

bool IsSweepText(const std::string& yaml_text) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    return root.IsMap() && root["sweep"];
  } catch (const YAML::Exception&) {
    return false;  // the timeline's reader says what is wrong
  }
}

Sweep ParseSweep(const std::string& yaml_text, const std::string& file) {
  const YamlReader r(file);
  const YAML::Node root = ParseTimelineText(yaml_text, file);
  if (!root.IsMap() || !root["sweep"]) {
    throw InputError(FileLoc{file}, "this timeline has no `sweep:` section");
  }
  const YAML::Node section = root["sweep"];
  r.CheckMap(section, "the sweep", kSweepKeys);
  Sweep sweep;
  sweep.file = file;
  sweep.text = yaml_text;
  if (section["seed"]) {
    const double seed = r.Number(section["seed"], "seed", 0, kMaxSeed);
    if (seed != std::floor(seed)) r.Fail(section["seed"], "seed must be a whole number");
    sweep.seed = static_cast<std::uint64_t>(seed);
  }
  if (section["output"]) {
    sweep.output = ReadName(r, section["output"], "output", true, {".mp4", ".mov", ".webm"});
  }
  if (section["data"]) sweep.data = ReadName(r, section["data"], "data", true, {".jsonl", ".csv"});
  if (section["manifest"]) {
    sweep.manifest = ReadName(r, section["manifest"], "manifest", false, {".jsonl", ".csv"});
  }
  const YAML::Node variables = section["variables"];
  if (!variables || !variables.IsMap() || variables.size() == 0) {
    r.Fail(variables ? variables : section,
           "the sweep needs `variables:`, a map of name: {path: ..., list: [...] or range: "
           "[low, high]}");
  }
  std::set<std::string> paths;
  for (const auto& entry : variables) {
    sweep.variables.push_back(ReadVariable(r, entry.first, entry.second));
    for (const SweepTarget& target : sweep.variables.back().targets) {
      const std::string path = PathText(target.steps, target.steps.size());
      if (!paths.insert(path).second) {
        throw InputError(target.loc, "path '" + path +
                                         "' is set by two variables; give "
                                         "each place one variable");
      }
      Find(root, target);
    }
  }
  if (section["count"]) {
    const YAML::Node count = section["count"];
    const double n = r.Number(count, "count", 1, 1e12);
    if (n != std::floor(n)) r.Fail(count, "count must be a whole number of variations");
    if (n > kMaxSweepVariations) {
      r.Fail(count, "count " + NumberText(n) + " is more than the " +
                        std::to_string(kMaxSweepVariations) +
                        " variations a sweep may have; split it into sweeps of other seeds");
    }
    sweep.count = static_cast<int>(n);
  } else {
    sweep.grid = true;
    sweep.count = static_cast<int>(GridSize(r, variables, sweep.variables));
  }
  return sweep;
}

Sweep LoadSweep(const std::string& path) { return ParseSweep(ReadWholeFile(path), path); }

Variation MakeVariation(const Sweep& sweep, int index) {
  Variation variation;
  variation.index = index;
  // Each variation reads the file afresh: a tree of its own whose untouched values keep
  // their places in the file for messages.
  YAML::Node root = YAML::Load(sweep.text);
  std::int64_t rest = index;  // the grid's mixed-radix digits, the last variable fastest
  std::vector<std::int64_t> digits(sweep.variables.size());
  for (size_t j = sweep.variables.size(); j-- > 0;) {
    if (!sweep.grid) break;
    const std::int64_t n = sweep.variables[j].ValueCount();
    digits[j] = rest % n;
    rest /= n;
  }
  for (size_t j = 0; j < sweep.variables.size(); ++j) {
    const SweepVariable& v = sweep.variables[j];
    const double u = Uniform(sweep.seed, index, j);
    const std::int64_t picked =
        sweep.grid ? digits[j] : (v.is_range() && !v.step ? 0 : PickedIndex(v.ValueCount(), u));
    const YAML::Node value = ValueOf(v, picked, u);
    for (const SweepTarget& target : v.targets) Substitute(root, target, value);
    variation.values.push_back({v.name, value});
  }
  root.remove("sweep");
  variation.timeline = ParseTimelineYaml(root, sweep.file);
  return variation;
}

std::string ShownValue(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value;
  return out.c_str();
}

}  // namespace omokage
