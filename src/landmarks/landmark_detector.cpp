#include "landmarks/landmark_detector.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "util/error.h"

namespace omokage {

struct LandmarkDetector::Impl {
  // dlib's detector keeps scratch state inside; Detect is const for callers, so the
  // objects are mutable here (one detector is not shared between threads).
  mutable dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  mutable dlib::shape_predictor predictor;
};

namespace {

// dlib's serialization errors span several lines (the error, then its context); the
// first says what went wrong, and the contract's errors are one line.
std::string FirstLine(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos) return "no reason given";
  const size_t end = text.find_first_of("\r\n", start);
  std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  return line;
}

}  // namespace

LandmarkDetector::LandmarkDetector(const std::string& model_path) : impl_(new Impl) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(model_path, ec)) {
    throw InputError(FileLoc{model_path},
                     "the 68-point face model is missing; install it with "
                     "'apt-get install libdlib-data' or give another with --model FILE");
  }
  try {
    dlib::deserialize(model_path) >> impl_->predictor;
  } catch (const std::exception& e) {
    throw InputError(FileLoc{model_path},
                     "not a dlib shape predictor (" + FirstLine(e.what()) +
                         "); reinstall it with 'apt-get install --reinstall libdlib-data'");
  }
  if (impl_->predictor.num_parts() != kIbugPointCount) {
    throw InputError(FileLoc{model_path},
                     "the model places " + std::to_string(impl_->predictor.num_parts()) +
                         " points, not the 68 of the iBUG scheme; use "
                         "shape_predictor_68_face_landmarks.dat from libdlib-data");
  }
}

LandmarkDetector::~LandmarkDetector() = default;

namespace {

cv::Mat ToBgr(const cv::Mat& image) {
  cv::Mat bgr;
  if (image.type() == CV_8UC3) return image;
  if (image.type() == CV_8UC1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    throw Failure("face detection wants an 8-bit image");
  }
  return bgr;
}

}  // namespace

FaceDetection LandmarkDetector::Detect(const cv::Mat& image, const std::string& photo_name) const {
  if (image.empty()) throw InputError(FileLoc{photo_name}, "the photo is empty");
  const cv::Mat bgr = ToBgr(image);
  // dlib's detector finds faces down to about 80 pixels wide; a photo without a face at
  // its own size is searched again at twice the size.
  double upscale = 1.0;
  cv::Mat scaled = bgr;
  std::vector<dlib::rect_detection> faces;
  for (;;) {
    const dlib::cv_image<dlib::bgr_pixel> dimage(scaled);
    impl_->detector(dimage, faces, 0.0);
    if (!faces.empty() || upscale > 1.0 || std::max(bgr.cols, bgr.rows) > 2000) break;
    upscale = 2.0;
    cv::resize(bgr, scaled, cv::Size(), upscale, upscale, cv::INTER_LINEAR);
  }
  if (faces.empty()) {
    throw InputError(FileLoc{photo_name},
                     "no face found; use a photo where the face is at least 80 pixels wide "
                     "and turned less than about 45 degrees, or give its points in a .pts "
                     "file of the same name beside it");
  }
  // Faces scoring far below the best are the detector's doubts (a badge, a pattern):
  // they neither count as faces nor compete with the real one on size.
  double best = 0;
  for (const auto& f : faces) best = std::max(best, f.detection_confidence);
  std::erase_if(faces, [&](const auto& f) { return f.detection_confidence < 0.5 * best; });
  const auto largest = std::max_element(
      faces.begin(), faces.end(), [](auto& a, auto& b) { return a.rect.area() < b.rect.area(); });
  const dlib::cv_image<dlib::bgr_pixel> dimage(scaled);
  const dlib::full_object_detection shape = impl_->predictor(dimage, largest->rect);
  FaceDetection found;
  found.faces_found = static_cast<int>(faces.size());
  found.box = cv::Rect(cv::Point(static_cast<int>(largest->rect.left() / upscale),
                                 static_cast<int>(largest->rect.top() / upscale)),
                       cv::Point(static_cast<int>((largest->rect.right() + 1) / upscale),
                                 static_cast<int>((largest->rect.bottom() + 1) / upscale)));
  found.points.resize(kIbugPointCount, 2);
  for (int i = 0; i < kIbugPointCount; ++i) {
    // dlib's pixel centres are integers, as are ours: only the scale changes.
    found.points(i, 0) = (shape.part(i).x() + 0.5) / upscale - 0.5;
    found.points(i, 1) = (shape.part(i).y() + 0.5) / upscale - 0.5;
  }
  return found;
}

}  // namespace omokage
