// PLACEHOLDER: replaced by the real POSE/EXPR parsing.
#include "app/pose_args.h"

#include "util/error.h"

namespace omokage {
std::optional<Pose> PoseFromArgs(const ParsedArgs&) { throw Failure("POSE parsing is not built yet"); }
StableTarget TargetFromArgs(const ParsedArgs&, const FaceGeometry&) {
  throw Failure("POSE parsing is not built yet");
}
Eigen::VectorXd ExpressionWeightsFromArgs(const ParsedArgs&, const std::vector<std::string>&) {
  throw Failure("EXPR parsing is not built yet");
}
}  // namespace omokage
