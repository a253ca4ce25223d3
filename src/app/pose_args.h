// POSE and EXPR of the contract, read from a subcommand's parsed arguments.
//   POSE: --yaw DEG --pitch DEG [--roll DEG], or --sample SAMPLE.pts
//   EXPR: --expression NAME=W[,NAME=W...] [--blink B] [--gaze YAW,PITCH]; default: the
//         first expression at 1, eyes open and straight ahead
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "geometry/face_geometry.h"
#include "geometry/pose.h"

namespace omokage {

/// The angles of POSE (missing ones are 0), or nullopt when --sample is given.
/// InputError when both --sample and an angle are given.
std::optional<Pose> PoseFromArgs(const ParsedArgs& args);

/// The stable target POSE asks for: angles through the reference points, or the sample's
/// points (file errors name the sample file and line).
StableTarget TargetFromArgs(const ParsedArgs& args, const FaceGeometry& geometry);

/// EXPR as weights over `expressions` (#E, in that order, not normalised). Unknown names
/// are InputErrors listing the known ones; non-finite weights too.
Eigen::VectorXd ExpressionWeightsFromArgs(const ParsedArgs& args,
                                          const std::vector<std::string>& expressions);

/// --blink B: how closed the eyelids are, 0 (open, the default) .. 1; InputError outside.
double BlinkFromArgs(const ParsedArgs& args);
/// --gaze YAW,PITCH: where the eyes look relative to the head, degrees (default 0,0);
/// InputError beyond the range the eyes turn (engine/gaze.h).
Eigen::Vector2d GazeFromArgs(const ParsedArgs& args);

}  // namespace omokage
