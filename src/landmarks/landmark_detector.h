// Faces and their 68 feature points found in photos, with dlib's frontal face detector
// and its 68-point shape predictor (the iBUG 300-W scheme; Debian's libdlib-data).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace omokage {

/// Where Debian's libdlib-data installs the 68-point model.
inline constexpr const char* kDefaultShapeModel =
    "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
/// Points of the iBUG 300-W scheme that dlib's model places.
inline constexpr int kIbugPointCount = 68;

/// One face found in a photo.
struct FaceDetection {
  cv::Rect box;             ///< the detector's face box, pixels
  Eigen::MatrixX2d points;  ///< 68 by 2, pixels (iBUG 300-W order)
  int faces_found = 0;      ///< faces the detector saw; the largest is the one kept
};

class LandmarkDetector {
 public:
  /// Loads the shape model once. InputError naming the file, with the install hint
  /// (`apt-get install libdlib-data`), when it is missing or unreadable.
  explicit LandmarkDetector(const std::string& model_path = kDefaultShapeModel);
  ~LandmarkDetector();
  LandmarkDetector(const LandmarkDetector&) = delete;
  LandmarkDetector& operator=(const LandmarkDetector&) = delete;

  /// The largest face in `image` (CV_8UC3 BGR or CV_8UC1) and its 68 points. A photo
  /// whose face is small is searched again at twice the size. InputError naming
  /// `photo_name` when no face is found.
  FaceDetection Detect(const cv::Mat& image, const std::string& photo_name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omokage
