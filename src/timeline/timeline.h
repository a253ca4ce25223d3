// A keyframe timeline (docs/contract.md, "Timeline"): what a video shows at every instant.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "speech/speech_line.h"
#include "timeline/easing.h"
#include "util/error.h"
#include "util/video_settings.h"

namespace YAML {
class Node;
}

namespace omokage {

/// One `name: weight` of a keyframe's expression map, with where it was written.
struct ExpressionWeight {
  std::string name;
  double weight = 0;
  FileLoc loc;
};

/// Where a keyframe's eyes look (docs/contract.md, "Timeline"): degrees relative to the
/// head, or into the lens whichever way the head turns.
struct Gaze {
  bool camera = false;
  Eigen::Vector2d degrees = Eigen::Vector2d::Zero();  ///< (yaw, pitch), when not `camera`
};

/// A keyframe: every channel it sets; unset channels are interpolated around it.
struct Keyframe {
  double time = 0;                         ///< seconds
  FileLoc loc;                             ///< of the keyframe's map
  std::optional<double> yaw, pitch, roll;  ///< degrees (docs/contract.md, "Angles")
  std::optional<std::vector<ExpressionWeight>> expression;
  FileLoc expression_loc;
  Easing ease;  ///< the segment that starts here (timeline default when not written)
  std::optional<double> scale;                ///< framing: 1 = the actor's photo fits the canvas
  std::optional<Eigen::Vector2d> offset;      ///< framing: output pixels from the centred position
  std::optional<Eigen::Vector3d> background;  ///< colour, RGB 0..255
  std::optional<std::string> texture;         ///< "blend" or an expression name; holds
  FileLoc texture_loc;
  std::optional<double> blink;  ///< the lids: 0 open .. 1 closed
  std::optional<Gaze> gaze;     ///< where the eyes look
};

/// The top-level `blink:` (docs/contract.md, "Timeline"): natural blinks added on top of
/// what keyframes set, or none.
struct BlinkSettings {
  bool automatic = true;   ///< `auto` (the default) or a map; false for `off`
  std::uint64_t seed = 0;  ///< another seed, other blink times
  double per_minute = 17;  ///< the average rate
  FileLoc loc;
};

/// The top-level `idle:` (docs/contract.md, "Timeline"): head sway and breathing added
/// on top of what keyframes set (timeline/idle_motion.h).
struct IdleSettings {
  double amount = 1;       ///< 0 (`off`: exactly the keyframes) .. kIdleMaxAmount
  std::uint64_t seed = 0;  ///< another seed, other motion
  FileLoc loc;
};

struct Timeline {
  std::string file;   ///< the timeline's path, for messages and relative paths
  std::string actor;  ///< "builtin:synthetic" or a manifest path (resolved)
  FileLoc actor_loc;
  VideoSettings video;
  std::string output;              ///< resolved path, empty when not given
  std::optional<double> duration;  ///< seconds, when written (see VideoLength)
  FileLoc duration_loc;
  bool smooth = false;           ///< angles and framing through a smooth curve (see Track)
  std::string background_image;  ///< resolved path, empty for a plain colour
  FileLoc background_image_loc;
  /// `background: none`: nothing behind the person, transparent where an output has
  /// alpha and black where it has none (keyframes then set no background).
  bool background_none = false;
  FileLoc background_none_loc;
  BlinkSettings blink;
  IdleSettings idle;
  std::vector<Keyframe> keyframes;  ///< at least one, strictly increasing times
  std::vector<SpeechLine> speech;

  /// Frame i is shown at i / fps seconds. How many frames there are depends on the
  /// speech too: see VideoLength (timeline/video_length.h).
  double FrameTime(int frame) const { return frame / video.fps; }
};

/// Whether `path` names a kind of output render writes (timeline/output_name.h).
bool IsVideoFileName(const std::string& path);

/// The libx264 presets, fastest first.
const std::vector<std::string>& X264Presets();

/// Loads and validates a timeline file (everything but what needs the actor: expression
/// names are checked by TimelineSampler). InputError with file:line:col and the fix.
Timeline LoadTimeline(const std::string& path);
/// The same from YAML text; `file` names it in messages and anchors relative paths.
Timeline ParseTimeline(const std::string& yaml_text, const std::string& file);
/// The two halves of ParseTimeline: the YAML text read (syntax, keys given twice), and
/// its tree read as a timeline (a sweep changes the tree in between, timeline/sweep.h).
YAML::Node ParseTimelineText(const std::string& yaml_text, const std::string& file);
Timeline ParseTimelineYaml(const YAML::Node& root, const std::string& file);

}  // namespace omokage
