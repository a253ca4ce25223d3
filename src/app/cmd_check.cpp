// omokage check FILE.yaml|DIR: validates an actor manifest or a timeline, and lists
// the direction each of an actor's photos was taken from.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "actor/actor_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "geometry/pose.h"
#include "render/check_timeline.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

constexpr const char* kActorFormat = "omokage-actor/1";
constexpr const char* kTimelineFormat = "omokage-timeline/1";

constexpr const char* kUsage =
    "usage: omokage check FILE.yaml|ACTOR_DIR [FILE.yaml|ACTOR_DIR...]\n"
    "\n"
    "Validates an actor manifest (format: omokage-actor/1) with every photo and .pts file it\n"
    "names, or a timeline (format: omokage-timeline/1) with its actor and speech. A folder\n"
    "is an actor folder: its actor.yaml is checked. Prints one 'ok: ...' line per file and\n"
    "exits 0, or prints the first error and exits 2. A timeline's line gives its length:\n"
    "  ok: timeline t.yaml, 90 frames at 30 fps (3 s)\n"
    "a sweep's (a timeline with a `sweep:` section) its variations, every one checked:\n"
    "  ok: sweep s.yaml, 100 variations, 9000 frames in all at 30 fps\n"
    "then one line per speech line saying how its mouth is timed (spoken by espeak-ng, from\n"
    "its timing file, phonemes recognised in its recording, or the loudness of it):\n"
    "  speech t.yaml:7:5: phonemes recognised from the audio by PocketSphinx (en-us ...\n"
    "\n"
    "For an actor, the 'ok' line is followed by one line per photo: its file, expression\n"
    "and the direction it was taken from, as the photos' points show it:\n"
    "  neutral-0.png  neutral  yaw  -30.0  pitch   5.0  roll    0.0\n"
    "Angles are degrees, as POSE takes them: positive yaw moves the nose right in the image,\n"
    "positive pitch moves it up, positive roll turns the face clockwise on the screen; a\n"
    "photo from the front is yaw 0, pitch 0, roll 0. A last line says where the 3D reference\n"
    "of the stable points, which defines what is frontal, comes from: given in the\n"
    "manifest, or estimated from the photos (the angles are then relative to the first\n"
    "photo, which counts as frontal; with photos from two directions only, the angle\n"
    "between them is a guess: add a 'reference' or a photo from a third direction).\n";

// The value of the file's top-level `format:` key.
std::string FormatOf(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  const std::string formats =
      std::string(kActorFormat) + " (an actor manifest) or " + kTimelineFormat + " (a timeline)";
  const YAML::Node root = ParseYaml(text, path);
  if (!root.IsMap() || !root["format"]) {
    throw InputError(FileLoc{path, 1, 1},
                     "missing the 'format:' key; start the file with "
                     "'format: " +
                         formats);
  }
  const YAML::Node format = root["format"];
  const YAML::Mark mark = format.Mark();
  const std::string value = format.IsScalar() ? format.Scalar() : "";
  if (value != kActorFormat && value != kTimelineFormat) {
    throw InputError(FileLoc{path, mark.line + 1, mark.column + 1},
                     "unknown format '" + value + "'; check reads " + formats);
  }
  return value;
}

// An angle for a column: one decimal, and never "-0.0".
double Rounded(double degrees) { return std::round(degrees * 10) / 10 + 0.0; }

int WidestName(const std::vector<std::string>& names) {
  size_t widest = 0;
  for (const std::string& name : names) widest = std::max(widest, name.size());
  return static_cast<int>(widest);
}

// One line per photo: its file, expression and the direction factorization found, in
// aligned columns; then where the 3D reference (the frame of those angles) comes from.
void PrintViewDirections(const Actor& actor, const FaceGeometry& geometry) {
  std::vector<std::string> files;
  for (const ActorView& view : actor.views) files.push_back(view.image_file);
  const int file_width = WidestName(files);
  const int expression_width = WidestName(actor.expressions);
  for (size_t v = 0; v < actor.views.size(); ++v) {
    const Pose pose = PoseFromRotation(geometry.view_rotations()[v]);
    std::printf("  %-*s  %-*s  yaw %6.1f  pitch %5.1f  roll %6.1f\n", file_width, files[v].c_str(),
                expression_width, actor.expressions[actor.views[v].expression].c_str(),
                Rounded(pose.yaw), Rounded(pose.pitch), Rounded(pose.roll));
  }
  if (geometry.reference_is_estimated()) {
    std::printf(
        "  3D reference of the stable points: estimated from the photos (the manifest "
        "has none); angles relative to the first photo\n");
  } else {
    std::printf("  3D reference of the stable points: given in the manifest\n");
  }
}

void CheckFile(const std::string& given) {
  const std::string path = ActorManifestPath(given);
  if (FormatOf(path) == kTimelineFormat) {
    const TimelineCheck check = CheckTimelineFile(path);
    for (const std::string& warning : check.warnings) Warn(path + ": " + warning);
    if (check.variations > 0) {
      std::printf("ok: sweep %s, %d variations, %d frames in all at %g fps\n", path.c_str(),
                  check.variations, check.frames, check.fps);
    } else {
      std::printf("ok: timeline %s, %d frames at %g fps (%g s)\n", path.c_str(), check.frames,
                  check.fps, check.frames / check.fps);
    }
    // How each speech line's mouth is timed (docs/contract.md, "Speech").
    for (const std::string& note : check.notes) std::printf("  speech %s\n", note.c_str());
    return;
  }
  const Actor actor = LoadActor(path);
  const FaceGeometry geometry = BuildFaceGeometry(actor);
  std::printf("ok: actor %s, %zu views, %zu expressions, %d points\n", actor.name.c_str(),
              actor.views.size(), actor.expressions.size(), actor.point_count);
  PrintViewDirections(actor, geometry);
}

}  // namespace

int RunCheck(const Args& args) {
  const ParsedArgs parsed = ParseArgs("check", args, {}, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.empty()) {
    throw InputError(
        "check: give a file to check, an actor manifest (or its folder) or a "
        "timeline (see 'omokage check --help')");
  }
  // In order, stopping at the first bad file: its error is the one line printed.
  for (const std::string& path : parsed.positional) CheckFile(path);
  return 0;
}

}  // namespace omokage
