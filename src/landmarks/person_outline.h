// The whole person in a photo, not only the face: a matte of the person (face, hair,
// neck, shoulders) and outline points on its edge, placed along fixed directions of the
// face's own frame so that point k means the same part of the outline in every photo.
//
// The outline points are silhouette points: where the person's edge lies in this photo,
// not a spot on the person's surface. They are appended after the extended scheme
// (head_outline.h) and never serve as stable points.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/silhouette.h"
#include "landmarks/head_outline.h"

namespace omokage {

/// Outline points after the 83 of the extended scheme, one beyond each point of the
/// face's border (kOutlineAnchors), clockwise on screen from the crown: outline point k
/// (index kExtendedPointCount + k) lies on the ray from face point kOutlineAnchors[k]
/// in direction k * 360 / kOutlinePointCount degrees clockwise from "up" in the face's
/// frame. The rays start on the face, so the strip of mesh between the face and the
/// outline keeps its area as the face turns; their directions are the face frame's, so
/// a far outline point does not swing with the noise of one face point.
inline constexpr int kOutlinePointCount = 32;
inline constexpr int kPersonPointCount = kExtendedPointCount + kOutlinePointCount;
/// The forehead arc's middle (the crown's direction) to its left end, the jaw line from
/// the subject's left ear round the chin to the right one, and the arc's right end back
/// towards the middle.
inline constexpr int kOutlineAnchors[kOutlinePointCount] = {
    75, 76, 77, 78, 79, 80, 81, 82, 16, 15, 14, 13, 12, 11, 10, 9,
    8,  7,  6,  5,  4,  3,  2,  1,  0,  68, 69, 70, 71, 72, 73, 74};

/// The outline points as silhouettes (geometry/silhouette.h): those whose rays run down
/// from the jaw (more than 100 degrees from "up": the neck and the shoulders) are the
/// body's, the rest (crown, hair, ears) the head's.
SilhouettePoints PersonSilhouettes();

/// A photo's face frame, from points that neither an expression nor the outline moves
/// (the eye corners and the nose's top): `right` runs from the subject's right eye to
/// the left one (image right in an ordinary photo), `up` away from the chin.
struct FaceFrame {
  Eigen::RowVector2d centre;
  Eigen::RowVector2d right;
  Eigen::RowVector2d up;
  double scale = 0;  ///< the face's size: square root of the area of its points' hull, pixels
};

///   extended  kExtendedPointCount (or more) by 2, pixels
FaceFrame FaceFrameOf(const Eigen::MatrixX2d& extended);

/// The direction of outline point k's ray (0 <= k < kOutlinePointCount) in the image.
Eigen::RowVector2d OutlineDirection(const FaceFrame& frame, int k);

/// The person's matte: CV_8U, image-sized, 255 on the person, 0 elsewhere. GrabCut
/// seeded by the face (its points' hull) and the neck right below the chin (surely the
/// person), an ellipse about the head and a band below the chin widening to the
/// shoulders (probably the person: hair, neck, shoulders) and the image's top and its
/// sides above the chin (surely not); then kept within those regions grown by 40%, and
/// only the pieces that touch the face, the neck or the band's middle, without holes.
/// The face's hull is always inside. Deterministic.
///   image     CV_8UC3 BGR
///   extended  kExtendedPointCount (or more) by 2, pixels
cv::Mat PersonMatte(const cv::Mat& image, const Eigen::MatrixX2d& extended);

/// The outline points: along each ray, where it leaves the matte for the last time (the
/// person's outer edge), at least a little beyond its face point (3% of the face's
/// size), and inside the image (a ray that reaches the image's edge on the person stops
/// there).
///   matte     CV_8U, 255 on the person
///   returns   kOutlinePointCount by 2, pixels
Eigen::MatrixX2d OutlinePoints(const cv::Mat& matte, const Eigen::MatrixX2d& extended);

/// `extended` followed by the outline points found on the photo's matte
/// (kPersonPointCount by 2); the matte in `*matte` when given.
Eigen::MatrixX2d AddPersonOutline(const cv::Mat& image, const Eigen::MatrixX2d& extended,
                                  cv::Mat* matte = nullptr);

}  // namespace omokage
