#include "app/pose_args.h"

#include <charconv>
#include <cmath>

#include "actor/pts_file.h"
#include "engine/gaze.h"
#include "util/did_you_mean.h"
#include "util/error.h"

namespace omokage {
namespace {

// One "NAME=W" item of --expression.
std::pair<std::string, double> ParseWeightItem(const std::string& item) {
  const size_t eq = item.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--expression wants NAME=W[,NAME=W...], e.g. neutral=0.5,smiling=0.5; got '" +
                     item + "'");
  }
  std::string name = item.substr(0, eq);
  std::string text = item.substr(eq + 1);
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  double weight = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), weight);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
      !std::isfinite(weight)) {
    throw InputError("--expression: the weight of '" + name + "' must be a finite number, got '" +
                     item.substr(eq + 1) + "'");
  }
  // As in timelines: beyond, the extrapolated face is no face, and sums can overflow.
  if (std::abs(weight) > 10) {
    throw InputError("--expression: the weight of '" + name + "' is " + item.substr(eq + 1) +
                     "; give a weight from -10 to 10");
  }
  return {name, weight};
}

// Angles beyond a full turn are surely slips, and huge ones lose all precision in sin/cos.
double AngleArg(const ParsedArgs& args, const std::string& name) {
  const double angle = args.GetDouble(name).value_or(0);
  if (std::abs(angle) > 360) {
    throw InputError("--" + name + " is " + *args.Get(name) +
                     "; give an angle from -360 to 360 degrees");
  }
  return angle;
}

}  // namespace

std::optional<Pose> PoseFromArgs(const ParsedArgs& args) {
  const bool has_angle = args.Has("yaw") || args.Has("pitch") || args.Has("roll");
  if (args.Has("sample")) {
    if (has_angle) {
      throw InputError("give POSE either as --yaw/--pitch/--roll or as --sample, not both");
    }
    return std::nullopt;
  }
  Pose pose;
  pose.yaw = AngleArg(args, "yaw");
  pose.pitch = AngleArg(args, "pitch");
  pose.roll = AngleArg(args, "roll");
  return pose;
}

StableTarget TargetFromArgs(const ParsedArgs& args, const FaceGeometry& geometry) {
  if (const auto pose = PoseFromArgs(args)) return geometry.TargetFromPose(*pose);
  const std::string path = *args.Get("sample");
  const Eigen::MatrixX2d sample = LoadPts(path, /*allow_nan=*/true);
  try {
    const StableTarget target = geometry.TargetFromSample(sample);
    // A sample that fixes no head direction (its points in one spot or on a line) would
    // give a face squashed flat; `frame` needs the direction anyway.
    geometry.TargetRotation(target);
    return target;
  } catch (const InputError& e) {
    throw e.WithFileIfMissing(FileLoc{path});
  }
}

Eigen::VectorXd ExpressionWeightsFromArgs(const ParsedArgs& args,
                                          const std::vector<std::string>& expressions) {
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(expressions.size()));
  const auto text = args.Get("expression");
  if (!text) {
    if (weights.size() > 0) weights[0] = 1;
    return weights;
  }
  std::vector<bool> given(expressions.size(), false);
  size_t start = 0;
  while (start <= text->size()) {
    const size_t comma = std::min(text->find(',', start), text->size());
    const auto [name, weight] = ParseWeightItem(text->substr(start, comma - start));
    const auto it = std::find(expressions.begin(), expressions.end(), name);
    if (it == expressions.end()) {
      throw InputError("--expression: the actor has no expression '" + name + "'" +
                       DidYouMeanHint(name, expressions) +
                       " (its expressions: " + JoinedList(expressions) + ")");
    }
    const size_t e = it - expressions.begin();
    if (given[e]) throw InputError("--expression gives '" + name + "' twice; give it once");
    given[e] = true;
    weights[static_cast<Eigen::Index>(e)] = weight;
    start = comma + 1;
  }
  if (std::abs(weights.sum()) < 1e-9) {
    throw InputError(
        "--expression weights sum to 0; give weights whose sum is not zero "
        "(they are normalised to sum 1)");
  }
  return weights;
}

double BlinkFromArgs(const ParsedArgs& args) {
  const double blink = args.GetDouble("blink").value_or(0);
  if (blink < 0 || blink > 1) {
    throw InputError("--blink wants 0 (eyes open) .. 1 (closed), got " + *args.Get("blink"));
  }
  return blink;
}

Eigen::Vector2d GazeFromArgs(const ParsedArgs& args) {
  const auto text = args.Get("gaze");
  if (!text) return Eigen::Vector2d::Zero();
  const std::vector<double> angles = ParseNumberList("gaze", *text, -90, 90, 2, "10,-5");
  if (angles.size() != 2) throw InputError("--gaze wants YAW,PITCH in degrees, e.g. 10,-5");
  const Eigen::Vector2d gaze(angles[0], angles[1]);
  try {
    CheckGaze(gaze);
  } catch (const InputError& e) {
    throw InputError("--gaze: " + e.detail());
  }
  return gaze;
}

}  // namespace omokage
