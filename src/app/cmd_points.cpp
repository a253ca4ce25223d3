// omokage points ACTOR.yaml|DIR POSE [EXPR]: the synthesized feature points as JSON.
#include <charconv>
#include <cstdio>
#include <string>

#include "actor/actor_file.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "app/pose_args.h"
#include "engine/eyelids.h"
#include "engine/gaze.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr const char* kUsage =
    "usage: omokage points ACTOR.yaml POSE [EXPR]\n"
    "\n"
    "Prints the synthesized feature points, in the pixel frame of the actor's photos and in\n"
    "point order, as JSON on stdout: {\"points\": [[x, y], ...]}\n"
    "ACTOR.yaml may also be the actor's folder (its actor.yaml is read).\n"
    "\n"
    "POSE  --yaw DEG --pitch DEG [--roll DEG]   (missing angles are 0), or\n"
    "      --sample SAMPLE.pts   (all points, or the stable points in order; 'nan nan' = hidden;\n"
    "      'omokage actor points PHOTO -o SAMPLE.pts' finds them in a photo)\n"
    "EXPR  --expression NAME=W[,NAME=W...]      (default: the actor's first expression at 1;\n"
    "      weights are normalised to sum 1, weights outside [0, 1] extrapolate)\n"
    "      and --blink B: the eyelids, 0 open (default) .. 1 closed\n"
    "      and --gaze YAW,PITCH: where the eyes look relative to the head, degrees\n";

// The shortest text that reads back as exactly `value` (valid JSON for finite values).
std::string JsonNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

int RunPoints(const Args& args) {
  const ParsedArgs parsed = ParseArgs("points", args, kPoseAndExpressionOptions, {"help"});
  if (parsed.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (parsed.positional.size() != 1) {
    throw InputError(
        "points: give exactly one actor manifest or folder, then POSE and EXPR "
        "options (see 'omokage points --help')");
  }
  PoseFromArgs(parsed);  // usage errors before any file is read
  LoadActorOptions options;
  options.load_images = false;
  // With the closed-eyes views the engine adds (their points only), as the engine draws.
  const Actor actor = WithBlinkPhotos(LoadActor(ActorManifestPath(parsed.positional[0]), options));
  const Eigen::VectorXd weights = ExpressionWeightsFromArgs(parsed, actor.expressions);
  const double blink = BlinkFromArgs(parsed);
  const Eigen::Vector2d gaze = GazeFromArgs(parsed);
  const FaceGeometry geometry = BuildFaceGeometry(actor);
  const StableTarget target = TargetFromArgs(parsed, geometry);
  const Eigen::MatrixX2d points = geometry.Synthesize(
      target,
      BlinkGeometryWeights(EyelidsOf(actor),
                           GazeGeometryWeights(GazeExpressionsOf(actor), weights, gaze), blink));
  if (!points.allFinite()) {
    throw Failure(
        "the synthesized points are not finite; the actor's views may be nearly "
        "identical in direction");
  }
  std::string json = "{\"points\": [";
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    json +=
        (i ? ",\n  [" : "\n  [") + JsonNumber(points(i, 0)) + ", " + JsonNumber(points(i, 1)) + "]";
  }
  json += "\n]}\n";
  std::fwrite(json.data(), 1, json.size(), stdout);
  if (std::fflush(stdout) != 0) throw Failure("cannot write the points to stdout");
  return 0;
}

}  // namespace omokage
