// An actor: photos of one person with their feature points, the shared mesh, the
// representative points (docs/contract.md, "Actor manifest").
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/mesh.h"
#include "util/error.h"

namespace omokage {

struct ActorView {
  std::string image_file;   ///< as written in the manifest (relative to it), for messages
  std::string points_file;  ///< likewise
  std::string matte_file;   ///< likewise; empty without a matte
  cv::Mat image;            ///< CV_8UC3, BGR
  /// CV_8U, image-sized: where the photo shows the person (255) and where its
  /// background (0); empty: the person everywhere inside the mesh.
  cv::Mat matte;
  Eigen::MatrixX2d points;  ///< #P by 2, pixels
  int expression = 0;       ///< index into Actor::expressions
};

struct Actor {
  std::string name;
  std::string manifest_file;  ///< empty for actors made in memory
  int point_count = 0;
  TriangleMesh triangles;
  std::vector<int> stable;                    ///< #S point indices
  std::optional<Eigen::MatrixX3d> reference;  ///< #S by 3, pixels, frontal frame
  std::vector<std::string> expressions;       ///< in order of first appearance
  std::vector<ActorView> views;
  /// Outline points traced on each photo's matte (manifest `outline`): empty for an
  /// actor whose points are all points of the person.
  SilhouettePoints silhouettes;
  /// The face's own points (eyes, brows, nose, mouth, jaw, forehead) as against those of
  /// the rest of the person (hair, ears, neck, shoulders): empty for every point not in
  /// `silhouettes` (FacePointsOf).
  std::vector<int> face_points;
  /// Where the manifest sets `stable` and `views`, for errors found after loading (the
  /// geometry engine's); empty for actors made in memory.
  FileLoc stable_loc;
  FileLoc views_loc;

  /// Index of an expression by name, or -1.
  int ExpressionIndex(const std::string& expression) const;
};

/// The face's own points, by index: actor.face_points, or when it is empty every point
/// that is not an outline point.
std::vector<int> FacePointsOf(const Actor& actor);

/// The geometry engine's view of an actor (points only).
GeometryInput GeometryInputOf(const Actor& actor);

}  // namespace omokage
