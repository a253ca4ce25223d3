// A sweep (docs/sweeps.md): one timeline file that describes many videos. Its `sweep:`
// section names values of the timeline to vary, each by its path in the timeline
// (`keyframes[1].yaw`) and a list or a range to take it from, and how many variations
// to make. Variation k's values follow from the sweep's seed and k alone, so any one
// variation can be made by itself, on any machine, and is the same every time.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "timeline/timeline.h"
#include "util/error.h"

namespace omokage {

/// The most variations one sweep may have.
inline constexpr int kMaxSweepVariations = 10000;

/// One place in the timeline a variable's value goes to: `keyframes[1].yaw`, or with a
/// leading minus `-keyframes[2].yaw`, the value negated.
struct SweepTarget {
  struct Step {
    std::string key;  ///< a map's key, or empty for a list's index
    int index = 0;
  };
  std::string text;  ///< as written
  FileLoc loc;
  std::vector<Step> steps;
  bool negated = false;
};

struct SweepVariable {
  std::string name;
  FileLoc loc;
  std::vector<SweepTarget> targets;
  std::vector<YAML::Node> list;  ///< the values to pick from; empty for a range
  // A range [lo, hi]: any number in it, or with `step` lo, lo + step, ... up to hi.
  double lo = 0, hi = 0;
  std::optional<double> step;
  YAML::Mark range_mark;  ///< where the range is written: its values' location

  bool is_range() const { return list.empty(); }
  /// How many values it can take: the list's length, the steps of a range with a step;
  /// 0 for a range without one (any number).
  std::int64_t ValueCount() const;
};

struct Sweep {
  std::string file;  ///< the timeline file, for messages and relative paths
  std::string text;  ///< its YAML: every variation is read afresh from it
  /// Random sampling makes `count` variations; without `count` the sweep is a grid of
  /// every combination of the variables' values (`grid` true).
  int count = 0;
  bool grid = false;
  std::uint64_t seed = 0;
  // Numbered names (%03d), resolved against the file's folder; empty when not written.
  std::string output, data, manifest;
  std::vector<SweepVariable> variables;
};

/// The value one variable got in one variation.
struct SweepValue {
  std::string variable;
  YAML::Node value;  ///< as substituted (before a target's negation)
};

struct Variation {
  int index = 0;
  std::vector<SweepValue> values;  ///< in the order of the sweep's variables
  Timeline timeline;               ///< the timeline with those values
};

/// Whether the timeline file's text has a `sweep:` section (it need not be valid).
bool IsSweepText(const std::string& yaml_text);

/// Reads and checks the sweep of a timeline file: the section itself, that every path
/// names a value of the timeline and every list and range has values. InputError at
/// file:line:col.
Sweep ParseSweep(const std::string& yaml_text, const std::string& file);
Sweep LoadSweep(const std::string& path);

/// The variation `index` (0 <= index < count): its values and its timeline, read by the
/// timeline's strict reader, so that a value the timeline refuses is an InputError at
/// the list item or the range it came from.
Variation MakeVariation(const Sweep& sweep, int index);

/// A value as a manifest's CSV shows it: a scalar's text (`0.5`, `en`), a list or map
/// in YAML's flow style (`{smiling: 1}`).
std::string ShownValue(const YAML::Node& value);

}  // namespace omokage
