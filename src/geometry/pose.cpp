// The contract's angle convention (docs/contract.md, "Angles").
#include "geometry/pose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace omokage {

std::ostream& operator<<(std::ostream& os, const Pose& pose) {
  return os << "{yaw " << pose.yaw << ", pitch " << pose.pitch << ", roll " << pose.roll << "}";
}

Eigen::Matrix3d CameraFromHead(const Pose& pose) {
  constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
  const double cy = std::cos(pose.yaw * kRadiansPerDegree);
  const double sy = std::sin(pose.yaw * kRadiansPerDegree);
  const double cp = std::cos(pose.pitch * kRadiansPerDegree);
  const double sp = std::sin(pose.pitch * kRadiansPerDegree);
  const double cr = std::cos(pose.roll * kRadiansPerDegree);
  const double sr = std::sin(pose.roll * kRadiansPerDegree);
  Eigen::Matrix3d yaw, pitch, roll;
  yaw << cy, 0, -sy, 0, 1, 0, sy, 0, cy;
  pitch << 1, 0, 0, 0, cp, sp, 0, -sp, cp;
  roll << cr, -sr, 0, sr, cr, 0, 0, 0, 1;
  return roll * pitch * yaw;
}

Eigen::Vector2d GazeAtCamera(const Pose& pose) {
  // The eyes' front (0, 0, -1) turned by the gaze is (sin ψ, -sin θ cos ψ, -cos θ cos ψ);
  // it must be the camera's front carried back into the head.
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  const Eigen::Vector3d front = CameraFromHead(pose).transpose() * Eigen::Vector3d(0, 0, -1);
  return Eigen::Vector2d(std::asin(std::clamp(front.x(), -1.0, 1.0)),
                         std::atan2(-front.y(), -front.z())) *
         kDegrees;
}

Pose PoseFromRotation(const Eigen::Matrix3d& r) {
  // The third row of R_roll R_pitch R_yaw is (cos θ sin ψ, -sin θ, cos θ cos ψ); roll
  // shows in the second column: R01 = -sin φ cos θ, R11 = cos φ cos θ.
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  Pose pose;
  pose.pitch = std::asin(std::clamp(-r(2, 1), -1.0, 1.0)) * kDegrees;
  const double cos_pitch = std::hypot(r(2, 0), r(2, 2));
  if (cos_pitch < 1e-12) {
    pose.yaw = std::atan2(-r(0, 2), r(0, 0)) * kDegrees;  // roll taken as 0
    return pose;
  }
  pose.yaw = std::atan2(r(2, 0), r(2, 2)) * kDegrees;
  pose.roll = std::atan2(-r(0, 1), r(1, 1)) * kDegrees;
  return pose;
}

Eigen::MatrixX2d ProjectAboutCentroid(const Eigen::MatrixX3d& reference, const Pose& pose) {
  const Eigen::RowVector3d centroid = reference.colwise().mean();
  const Eigen::Matrix3d camera_from_head = CameraFromHead(pose);
  // Rows are points: (R (Q - c) + c)^T = (Q - c) R^T + c.
  const Eigen::MatrixX3d moved =
      ((reference.rowwise() - centroid) * camera_from_head.transpose()).rowwise() + centroid;
  return moved.leftCols<2>();
}

double ViewingAngleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Vector3d da = a.row(2).transpose().normalized();
  const Eigen::Vector3d db = b.row(2).transpose().normalized();
  // atan2 of |cross| and dot stays accurate for tiny angles, where acos does not.
  const double angle = std::atan2(da.cross(db).norm(), da.dot(db));
  return angle * 180.0 / std::numbers::pi;
}

double PoseWeight(double angle_degrees) {
  const double angle = std::max(std::abs(angle_degrees), kSameDirectionDegrees);
  return 1.0 / (angle * angle);
}

double TurnFromCamera(const Pose& pose) {
  return ViewingAngleDegrees(CameraFromHead(pose), Eigen::Matrix3d::Identity());
}

}  // namespace omokage
