#include "timeline/timeline.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/gaze.h"
#include "timeline/idle_motion.h"
#include "timeline/output_name.h"
#include "util/did_you_mean.h"
#include "util/file_io.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

constexpr char kFormat[] = "omokage-timeline/1";
constexpr double kMaxSeconds = 24 * 3600;  // a day of video is already absurd
constexpr int kMaxSide = 8192;

const std::vector<std::string> kTopKeys = {"format",    "actor",  "video", "output",
                                           "duration",  "smooth", "ease",  "background",
                                           "keyframes", "speech", "blink", "idle"};
const std::vector<std::string> kVideoKeys = {"width", "height", "fps", "crf", "preset"};
const std::vector<std::string> kKeyframeKeys = {"time",       "yaw",     "pitch", "roll",
                                                "expression", "ease",    "scale", "offset",
                                                "background", "texture", "blink", "gaze"};

/// `path` as written in `file`, made relative to the file's folder.
std::string Resolve(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

Easing ReadEasing(const YamlReader& r, const YAML::Node& node) {
  try {
    return Easing::Parse(r.String(node, "ease"));
  } catch (const InputError& e) {
    throw e.WithFileIfMissing(r.Loc(node));
  }
}

int EvenSide(const YamlReader& r, const YAML::Node& node, const std::string& key) {
  const int side = r.Integer(node, "video " + key, 16, kMaxSide);
  if (side % 2 != 0) {
    r.Fail(node, "video " + key + " is " + std::to_string(side) +
                     ", but H.264 in yuv420p needs even sizes; use " + std::to_string(side - 1) +
                     " or " + std::to_string(side + 1));
  }
  return side;
}

// H.264's largest level (6.2) codes frames of up to 139264 macroblocks of 16x16 pixels
// (8192x4352); libx264 would try a larger one anyway and run out of memory midway.
void CheckH264FrameSize(const YamlReader& r, const YAML::Node& node, const VideoSettings& v) {
  constexpr long kMaxMacroblocks = 139264;
  const long macroblocks = long((v.width + 15) / 16) * ((v.height + 15) / 16);
  if (macroblocks <= kMaxMacroblocks) return;
  r.Fail(node, "video " + std::to_string(v.width) + "x" + std::to_string(v.height) + " is " +
                   std::to_string(macroblocks) + " macroblocks, more than H.264 codes (" +
                   std::to_string(kMaxMacroblocks) +
                   ", e.g. 8192x4352 or 7680x4320); make it smaller");
}

VideoSettings ReadVideo(const YamlReader& r, const YAML::Node& node) {
  r.CheckMap(node, "video", kVideoKeys);
  VideoSettings v;
  if (node["width"]) v.width = EvenSide(r, node["width"], "width");
  if (node["height"]) v.height = EvenSide(r, node["height"], "height");
  if (node["fps"]) v.fps = r.Number(node["fps"], "video fps (frames per second)", 1, 240);
  CheckH264FrameSize(r, node, v);
  if (node["crf"]) v.crf = r.Integer(node["crf"], "video crf", 0, 51);
  if (node["preset"]) {
    v.preset = r.String(node["preset"], "video preset");
    const auto& presets = X264Presets();
    if (std::find(presets.begin(), presets.end(), v.preset) == presets.end()) {
      r.Fail(node["preset"], "unknown preset '" + v.preset + "'" +
                                 DidYouMeanHint(v.preset, presets) +
                                 " (libx264 presets: " + JoinedList(presets) + ")");
    }
  }
  return v;
}

std::vector<ExpressionWeight> ReadExpression(const YamlReader& r, const YAML::Node& node) {
  if (!node.IsMap() || node.size() == 0) {
    r.Fail(node, "expression must be a map of name: weight, e.g. {neutral: 0.5, smiling: 0.5}");
  }
  std::vector<ExpressionWeight> weights;
  double sum = 0;
  for (const auto& entry : node) {
    ExpressionWeight w;
    w.name = r.String(entry.first, "an expression name");
    w.weight = r.Number(entry.second, "the weight of '" + w.name + "'", -10, 10);
    w.loc = r.Loc(entry.first);
    for (const auto& other : weights) {
      if (other.name == w.name) r.Fail(entry.first, "expression '" + w.name + "' is given twice");
    }
    sum += w.weight;
    weights.push_back(w);
  }
  if (std::abs(sum) < 1e-6) {
    r.Fail(node,
           "the expression weights sum to 0, so they cannot be normalised; give at "
           "least one expression a positive weight");
  }
  return weights;
}

Gaze ReadGaze(const YamlReader& r, const YAML::Node& node) {
  Gaze gaze;
  if (node.IsScalar() && node.Scalar() == "camera") {
    gaze.camera = true;
    return gaze;
  }
  if (!node.IsSequence() || node.size() != 2) {
    r.Fail(node,
           "gaze is [yaw, pitch] in degrees relative to the head, e.g. [10, -5], or "
           "`camera` (the eyes look into the lens)");
  }
  gaze.degrees = Eigen::Vector2d(r.Number(node[0], "gaze yaw", -kMaxGazeYaw, kMaxGazeYaw),
                                 r.Number(node[1], "gaze pitch", -kMaxGazePitch, kMaxGazePitch));
  return gaze;
}

Keyframe ReadKeyframe(const YamlReader& r, const YAML::Node& node, const Easing& default_ease) {
  r.CheckMap(node, "a keyframe", kKeyframeKeys);
  Keyframe k;
  k.loc = r.Loc(node);
  if (!node["time"]) r.Fail(node, "this keyframe has no time; add e.g. `time: 1.5` (seconds)");
  k.time = r.Number(node["time"], "time", 0, kMaxSeconds);
  if (node["yaw"]) k.yaw = r.Number(node["yaw"], "yaw", -90, 90);
  if (node["pitch"]) k.pitch = r.Number(node["pitch"], "pitch", -90, 90);
  if (node["roll"]) k.roll = r.Number(node["roll"], "roll", -180, 180);
  if (node["expression"]) {
    k.expression = ReadExpression(r, node["expression"]);
    k.expression_loc = r.Loc(node["expression"]);
  }
  k.ease = node["ease"] ? ReadEasing(r, node["ease"]) : default_ease;
  if (node["scale"]) k.scale = r.Number(node["scale"], "scale", 0.01, 100);
  if (node["offset"]) k.offset = r.Pair(node["offset"], "offset");
  if (node["background"]) {
    if (node["background"].IsMap()) {
      r.Fail(node["background"],
             "a keyframe's background is a colour; a background image is "
             "set once, at the top level: `background: {image: FILE}`");
    }
    k.background = r.Colour(node["background"], "background");
  }
  if (node["texture"]) {
    k.texture = r.String(node["texture"], "texture");
    k.texture_loc = r.Loc(node["texture"]);
  }
  if (node["blink"]) k.blink = r.Number(node["blink"], "blink (0 open .. 1 closed)", 0, 1);
  if (node["gaze"]) k.gaze = ReadGaze(r, node["gaze"]);
  return k;
}

void ReadKeyframes(const YamlReader& r, const YAML::Node& node, const Easing& default_ease,
                   Timeline& t) {
  if (!node.IsSequence() || node.size() == 0) {
    r.Fail(node, "keyframes must be a list of at least one keyframe, e.g. `- {time: 0, yaw: 0}`");
  }
  for (const auto& item : node) {
    Keyframe k = ReadKeyframe(r, item, default_ease);
    if (!t.keyframes.empty() && k.time <= t.keyframes.back().time) {
      std::ostringstream os;
      os << "keyframe time " << k.time << " is not after the previous keyframe's "
         << t.keyframes.back().time << " (" << t.keyframes.back().loc
         << "); keyframes must be listed in increasing time order";
      r.Fail(item["time"], os.str());
    }
    t.keyframes.push_back(std::move(k));
  }
}

void ReadBackground(const YamlReader& r, const YAML::Node& node, Timeline& t,
                    std::optional<Eigen::Vector3d>& colour) {
  if (node.IsScalar() && node.Scalar() == "none") {
    t.background_none = true;
    t.background_none_loc = r.Loc(node);
    return;
  }
  if (!node.IsMap()) {
    colour = r.Colour(node, "background");
    return;
  }
  r.CheckMap(node, "background", {"image", "colour", "color"});
  if (node["image"]) {
    t.background_image = Resolve(t.file, r.String(node["image"], "background image"));
    t.background_image_loc = r.Loc(node["image"]);
  }
  if (node["colour"]) colour = r.Colour(node["colour"], "background colour");
  if (node["color"]) colour = r.Colour(node["color"], "background color");
}

// `blink: auto`, `blink: off`, or `blink: {seed: N, per_minute: R}` (auto with those).
BlinkSettings ReadBlink(const YamlReader& r, const YAML::Node& node) {
  BlinkSettings b;
  b.loc = r.Loc(node);
  if (node.IsScalar() && (node.Scalar() == "auto" || node.Scalar() == "off")) {
    b.automatic = node.Scalar() == "auto";
    return b;
  }
  if (!node.IsMap()) {
    r.Fail(node,
           "blink is `auto`, `off` or `{seed: N, per_minute: R}` (natural blinks "
           "with that seed and rate); keyframes set the lids with `blink: 0..1`");
  }
  r.CheckMap(node, "blink", {"seed", "per_minute"});
  if (node["seed"])
    b.seed = static_cast<std::uint64_t>(r.Integer(node["seed"], "blink seed", 0, 2147483647));
  if (node["per_minute"]) b.per_minute = r.Number(node["per_minute"], "blinks per_minute", 2, 40);
  return b;
}

// `idle: on`, `idle: off` (amount 0), or `idle: {amount: A, seed: N}`.
IdleSettings ReadIdle(const YamlReader& r, const YAML::Node& node) {
  IdleSettings idle;
  idle.loc = r.Loc(node);
  if (node.IsScalar() && (node.Scalar() == "on" || node.Scalar() == "off")) {
    idle.amount = node.Scalar() == "on" ? 1 : 0;
    return idle;
  }
  if (!node.IsMap()) {
    r.Fail(node,
           "idle is `on`, `off` or `{amount: A, seed: N}` (head sway and breathing: "
           "amount 1 natural, 0 none, at most 5; seed a whole number), got " +
               YamlShown(node));
  }
  r.CheckMap(node, "idle", {"amount", "seed"});
  if (node["amount"])
    idle.amount = r.Number(node["amount"], "idle amount (1 natural, 0 none)", 0, kIdleMaxAmount);
  if (node["seed"])
    idle.seed = static_cast<std::uint64_t>(r.Integer(node["seed"], "idle seed", 0, 2147483647));
  return idle;
}

// With `background: none` there is no colour channel for keyframes to move.
void CheckNoKeyframeBackground(const YamlReader& r, const YAML::Node& keyframes,
                               const Timeline& t) {
  for (const auto& item : keyframes) {
    if (!item["background"]) continue;
    std::ostringstream os;
    os << "the timeline's background is none (" << t.background_none_loc
       << "), so a keyframe cannot set a colour; remove this one, or give the timeline a "
          "background colour";
    r.Fail(item["background"], os.str());
  }
}

// `output:` is a video file in the timeline's folder or below it: a timeline from
// elsewhere must not write anywhere else (-o can), and the name says the format.
std::string ReadOutput(const YamlReader& r, const YAML::Node& node) {
  const std::string written = r.String(node, "output");
  const std::filesystem::path path = std::filesystem::path(written).lexically_normal();
  if (path.is_absolute() || path.empty() || *path.begin() == "..") {
    r.Fail(node, "output '" + written +
                     "' is outside the timeline's folder; give a path "
                     "inside it (relative to the timeline), or write elsewhere with -o OUT.mp4");
  }
  if (!IsVideoFileName(written)) {
    r.Fail(node, "output '" + written + "' is not a kind of output render writes; name it " +
                     kOutputNames);
  }
  return Resolve(r.file(), written);
}

// A written duration cuts speech that runs past it; a line starting at or after the end
// would not be heard at all, which is more likely a slip than a wish.
void CheckSpeechStartsBeforeTheEnd(const Timeline& t) {
  if (!t.duration) return;
  for (const SpeechLine& line : t.speech) {
    if (line.time < *t.duration) continue;
    std::ostringstream os;
    os << "this line starts at " << line.time << " s, when the video has ended (duration "
       << *t.duration << " s at " << t.duration_loc
       << "); start it earlier, or lengthen or remove the duration (without one, the video "
          "lasts until the speech ends)";
    throw InputError(line.loc, os.str());
  }
}

}  // namespace

bool IsVideoFileName(const std::string& path) { return OutputKindOfName(path).has_value(); }

const std::vector<std::string>& X264Presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",
                                                   "fast",      "medium",    "slow",     "slower",
                                                   "veryslow",  "placebo"};
  return presets;
}

Timeline ParseTimeline(const std::string& yaml_text, const std::string& file) {
  return ParseTimelineYaml(ParseTimelineText(yaml_text, file), file);
}

YAML::Node ParseTimelineText(const std::string& yaml_text, const std::string& file) {
  return ParseYaml(yaml_text, file);
}

Timeline ParseTimelineYaml(const YAML::Node& root, const std::string& file) {
  const YamlReader r(file);
  if (!root.IsMap()) {
    throw InputError(r.Loc(root), "a timeline must be a YAML map starting with `format: " +
                                      std::string(kFormat) + "`");
  }
  // A sweep's variations come through timeline/sweep.h, which takes the section away.
  if (root["sweep"]) {
    r.Fail(root["sweep"],
           "this timeline is a sweep (many videos); `omokage render` renders its "
           "variations, `omokage render FILE --variation K` one of them");
  }
  r.CheckMap(root, "the timeline", kTopKeys);
  if (!root["format"]) {
    r.Fail(root,
           "missing the 'format:' key; start the file with 'format: " + std::string(kFormat) + "'");
  }
  if (r.String(root["format"], "format") != kFormat) {
    r.Fail(root["format"], "unknown format '" + root["format"].Scalar() +
                               "'; a timeline starts with `format: " + kFormat + "`");
  }
  Timeline t;
  t.file = file;
  if (!root["actor"]) {
    r.Fail(root,
           "the timeline names no actor; add `actor: builtin:synthetic` or the path of "
           "an actor manifest");
  }
  t.actor = r.String(root["actor"], "actor");
  if (t.actor.rfind("builtin:", 0) != 0) t.actor = Resolve(file, t.actor);
  t.actor_loc = r.Loc(root["actor"]);
  if (root["video"]) t.video = ReadVideo(r, root["video"]);
  if (root["output"]) t.output = ReadOutput(r, root["output"]);
  if (root["smooth"]) t.smooth = r.Bool(root["smooth"], "smooth");
  const Easing default_ease = root["ease"] ? ReadEasing(r, root["ease"]) : Easing::Linear();
  std::optional<Eigen::Vector3d> background;
  if (root["background"]) ReadBackground(r, root["background"], t, background);
  if (!root["keyframes"]) {
    r.Fail(root,
           "the timeline has no keyframes; add `keyframes:` with a list of "
           "`- {time: SECONDS, yaw: DEG, ...}`");
  }
  ReadKeyframes(r, root["keyframes"], default_ease, t);
  if (t.background_none) CheckNoKeyframeBackground(r, root["keyframes"], t);
  // A top-level colour is the background channel's value before its first keyframe.
  if (background && !t.keyframes.front().background) t.keyframes.front().background = background;
  if (root["duration"]) {
    t.duration = r.Number(root["duration"], "duration", 0, kMaxSeconds);
    t.duration_loc = r.Loc(root["duration"]);
    if (*t.duration <= 0 || *t.duration < t.keyframes.back().time) {
      std::ostringstream os;
      os << "duration " << *t.duration << " s must be positive and not before the last "
         << "keyframe (time " << t.keyframes.back().time << " s); make it longer or remove it";
      r.Fail(root["duration"], os.str());
    }
  }
  if (root["blink"]) t.blink = ReadBlink(r, root["blink"]);
  if (root["idle"]) t.idle = ReadIdle(r, root["idle"]);
  if (root["speech"]) t.speech = ParseSpeechLines(root["speech"], file);
  CheckSpeechStartsBeforeTheEnd(t);
  return t;
}

Timeline LoadTimeline(const std::string& path) { return ParseTimeline(ReadWholeFile(path), path); }

}  // namespace omokage
