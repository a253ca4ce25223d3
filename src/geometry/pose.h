// Head poses and the contract's angle convention (docs/contract.md, "Angles").
#pragma once

#include <Eigen/Core>
#include <ostream>

namespace omokage {

/// A head direction in degrees. Head frame: X right, Y down, Z away from the camera.
struct Pose {
  double yaw = 0;    ///< positive: the nose moves right in the image
  double pitch = 0;  ///< positive: the nose moves up
  double roll = 0;   ///< positive: the face turns clockwise on screen
};
std::ostream& operator<<(std::ostream& os, const Pose& pose);

/// cameraFromHead = R_roll * R_pitch * R_yaw, exactly as the contract writes them.
Eigen::Matrix3d CameraFromHead(const Pose& pose);

/// The pose whose CameraFromHead is `rotation` (a rotation matrix): pitch in [-90, 90],
/// yaw and roll in (-180, 180]. At pitch ±90 yaw and roll are not separable; roll is 0.
Pose PoseFromRotation(const Eigen::Matrix3d& rotation);

/// Where eyes in a head at `pose` must look, relative to the head, to look into the lens:
/// (yaw, pitch) in degrees, with the signs of the head's angles, such that the head's
/// rotation after the eyes' (CameraFromHead of the gaze as a pose) points them straight
/// at the camera. Roll does not change it.
Eigen::Vector2d GazeAtCamera(const Pose& pose);

/// Image positions of 3D reference points at a pose: (R (Q - c) + c).xy, c = centroid of Q.
///   reference  #S by 3, pixels, frontal frame
///   returns    #S by 2, pixels
Eigen::MatrixX2d ProjectAboutCentroid(const Eigen::MatrixX3d& reference, const Pose& pose);

/// Angle in degrees between the viewing directions (third rows) of two cameraFromHead
/// rotations; roll about the viewing axis does not count.
double ViewingAngleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

/// Below this angle (degrees) a photo is taken to show exactly the wanted direction.
inline constexpr double kSameDirectionDegrees = 0.1;

/// How much a photo counts for a wanted direction `angle_degrees` away (method §3.2.1):
/// 1 / angle², angles below kSameDirectionDegrees counting as kSameDirectionDegrees.
/// The texture's blend and the geometry's residuals both use it.
double PoseWeight(double angle_degrees);

/// How far (degrees, 0..180) a head at `pose` is turned from facing the camera.
double TurnFromCamera(const Pose& pose);

/// Whether the face at `pose` looks away from the camera (turned 90 degrees or more):
/// then most or all of its triangles are seen from behind and culled.
inline bool FacesAwayFromCamera(const Pose& pose) { return TurnFromCamera(pose) >= 90; }

}  // namespace omokage
