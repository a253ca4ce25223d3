#include "landmarks/person_outline.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "util/error.h"

namespace omokage {
namespace {

// GrabCut works on a copy whose longer side is at most this: the matte's edge needs no
// more detail than that, and the time grows with the pixels.
constexpr int kMatteWorkSize = 360;
constexpr int kGrabCutRounds = 5;
// GrabCut's colour models start from k-means with random centres: a fixed seed makes
// the matte the same on every run.
constexpr uint64_t kGrabCutSeed = 0x6f6d6f6b616765;

Eigen::RowVector2d Mean(const Eigen::MatrixX2d& p, std::initializer_list<int> rows) {
  Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
  for (int r : rows) sum += p.row(r);
  return sum / static_cast<double>(rows.size());
}

std::vector<cv::Point2f> FaceHull(const Eigen::MatrixX2d& extended) {
  std::vector<cv::Point2f> points, hull;
  for (int i = 0; i < kExtendedPointCount; ++i) {
    points.emplace_back(static_cast<float>(extended(i, 0)), static_cast<float>(extended(i, 1)));
  }
  cv::convexHull(points, hull);
  return hull;
}

// Points given in the face frame (u along `right`, v along `up`, pixels) in the image.
struct FramePlacer {
  const FaceFrame& frame;
  double scale;  // image pixels per frame pixel (the work copy is smaller)
  cv::Point operator()(double u, double v) const {
    const Eigen::RowVector2d p = frame.centre + u * frame.right + v * frame.up;
    return {static_cast<int>(std::lround((p[0] + 0.5) * scale - 0.5)),
            static_cast<int>(std::lround((p[1] + 0.5) * scale - 0.5))};
  }
};

// Where the face lies in its own frame.
struct FaceExtent {
  double left, right, top, chin;  // u of the sides, v of the highest point and of the chin
};

FaceExtent ExtentOf(const FaceFrame& frame, const Eigen::MatrixX2d& extended) {
  FaceExtent e{1e300, -1e300, -1e300, 0};
  for (int i = 0; i < kExtendedPointCount; ++i) {
    const Eigen::RowVector2d d = extended.row(i) - frame.centre;
    e.left = std::min(e.left, d.dot(frame.right));
    e.right = std::max(e.right, d.dot(frame.right));
    e.top = std::max(e.top, d.dot(frame.up));
  }
  e.chin = (extended.row(8) - frame.centre).dot(frame.up);
  return e;
}

using Polygon = std::vector<cv::Point>;
using Polygons = std::vector<Polygon>;

// The regions that seed and bound the matte, in the pixels of the picture GrabCut sees.
struct Regions {
  Polygons probable;  // probably the person: an ellipse about the head, a band below the chin
  Polygons possible;  // the same, larger: the person is nowhere else
  Polygons sure;      // surely the person: the face (a little shrunk) and the neck below it
  Polygons core;      // the face, the neck and the middle of the band: a piece of the
                      // person's matte touches one of them
  Polygon face;       // the face's hull
};

// An ellipse about the head (hair) and a band from below the chin widening to the
// shoulders and on down, each `grow` times its usual size about the face.
Polygons HeadAndBody(const FramePlacer& at, const FaceExtent& e, double grow) {
  const double w = 0.5 * (e.right - e.left), middle = 0.5 * (e.right + e.left);
  const double height = e.top - e.chin;
  Polygon head;
  for (int k = 0; k < 72; ++k) {
    const double a = 2 * M_PI * k / 72;
    head.push_back(at(middle + grow * 1.45 * w * std::cos(a),
                      0.5 * (e.top + e.chin) + grow * 0.68 * height * std::sin(a)));
  }
  const double neck = grow * 0.55 * w, collar = grow * 0.6 * w, shoulders = grow * 2.6 * w;
  const Polygon body = {at(middle - neck, e.chin + 0.15 * height),
                        at(middle + neck, e.chin + 0.15 * height),
                        at(middle + collar, e.chin - 0.35 * height),
                        at(middle + shoulders, e.chin - 0.75 * height),
                        at(middle + shoulders, e.chin - 12 * height),
                        at(middle - shoulders, e.chin - 12 * height),
                        at(middle - shoulders, e.chin - 0.75 * height),
                        at(middle - collar, e.chin - 0.35 * height)};
  return {head, body};
}

Polygon Rectangle(const FramePlacer& at, double u0, double u1, double v0, double v1) {
  return {at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)};
}

Regions RegionsOf(const FaceFrame& frame, const Eigen::MatrixX2d& extended, double scale) {
  const FramePlacer at{frame, scale};
  const FaceExtent e = ExtentOf(frame, extended);
  const double w = 0.5 * (e.right - e.left), middle = 0.5 * (e.right + e.left);
  const double height = e.top - e.chin;
  Regions r;
  r.probable = HeadAndBody(at, e, 1.0);
  r.possible = HeadAndBody(at, e, 1.4);
  auto pixel = [&](const Eigen::RowVector2d& p) {
    return cv::Point(static_cast<int>(std::lround((p[0] + 0.5) * scale - 0.5)),
                     static_cast<int>(std::lround((p[1] + 0.5) * scale - 0.5)));
  };
  Polygon shrunk;
  const Eigen::RowVector2d centroid = extended.topRows(kExtendedPointCount).colwise().mean();
  for (const cv::Point2f& q : FaceHull(extended)) {
    const Eigen::RowVector2d p(q.x, q.y);
    r.face.push_back(pixel(p));
    shrunk.push_back(pixel(centroid + 0.9 * (p - centroid)));
  }
  // Right below the chin is the neck in any portrait, whatever covers it: a dark collar
  // looks like the background to the colour models, and would cut the face off the body.
  const Polygon neck = Rectangle(at, middle - 0.3 * w, middle + 0.3 * w, e.chin + 0.05 * height,
                                 e.chin - 0.3 * height);
  r.sure = {shrunk, neck};
  r.core = {r.face, neck,
            Rectangle(at, middle - w, middle + w, e.chin - 0.6 * height, e.chin - 12 * height)};
  return r;
}

void Fill(cv::Mat* mask, const Polygons& polygons, int value) {
  for (const Polygon& p : polygons) cv::fillPoly(*mask, Polygons{p}, value);
}

// The seeds: probably the person in `probable`; surely not the image's top and its sides
// above the chin (a portrait's shoulders may reach the sides); surely the person in
// `sure`; elsewhere, probably not.
cv::Mat SeedMask(cv::Size size, const FaceFrame& frame, const FaceExtent& e, const Regions& r,
                 double scale) {
  cv::Mat mask(size, CV_8U, cv::Scalar(cv::GC_PR_BGD));
  Fill(&mask, r.probable, cv::GC_PR_FGD);
  const int border =
      std::max(2, static_cast<int>(std::lround(0.015 * std::max(size.width, size.height))));
  mask(cv::Rect(0, 0, size.width, border)).setTo(cv::GC_BGD);
  for (int y = 0; y < size.height; ++y) {
    for (int x : {0, size.width - 1}) {
      const Eigen::RowVector2d p((x + 0.5) / scale - 0.5, (y + 0.5) / scale - 0.5);
      if ((p - frame.centre).dot(frame.up) < e.chin) continue;
      const int from = x == 0 ? 0 : size.width - border;
      mask(cv::Rect(from, y, border, 1)).setTo(cv::GC_BGD);
    }
  }
  Fill(&mask, r.sure, cv::GC_FGD);
  return mask;
}

cv::Mat GrabCutPerson(const cv::Mat& image, cv::Mat mask) {
  cv::Mat background_model, foreground_model;
  cv::RNG& rng = cv::theRNG();
  const uint64 saved = rng.state;
  rng.state = kGrabCutSeed;
  cv::grabCut(image, mask, cv::Rect(), background_model, foreground_model, kGrabCutRounds,
              cv::GC_INIT_WITH_MASK);
  rng.state = saved;
  cv::Mat person = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
  return person;
}

// GrabCut's answer made into a person: only within `possible` (something far from the
// head and the body's band, a flag behind or a helmet held, joins the person in one
// photo and not in another, which would make the outline points disagree); specks and
// threads gone; the face and the neck in; the pieces that touch the core (a collar the
// colour models took for background may part the face from the shoulders); no holes (a
// hole would only hide part of the person from the outline's rays).
cv::Mat CleanedPerson(const cv::Mat& grabcut, const Regions& r, int radius) {
  cv::Mat possible(grabcut.size(), CV_8U, cv::Scalar(0));
  Fill(&possible, r.possible, 255);
  cv::Mat person = grabcut & possible;
  const cv::Mat round =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
  cv::morphologyEx(person, person, cv::MORPH_OPEN, round);
  Fill(&person, r.sure, 255);
  Fill(&person, {r.face}, 255);
  cv::Mat labels;
  const int count = cv::connectedComponents(person, labels, 8, CV_32S);
  cv::Mat core(grabcut.size(), CV_8U, cv::Scalar(0));
  Fill(&core, r.core, 255);
  std::vector<bool> keep(count, false);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      if (core.at<uchar>(y, x)) keep[labels.at<int>(y, x)] = true;
    }
  }
  keep[0] = false;
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x)
      person.at<uchar>(y, x) = keep[labels.at<int>(y, x)] ? 255 : 0;
  }
  cv::Mat outside;
  cv::copyMakeBorder(person, outside, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::floodFill(outside, cv::Point(0, 0), 128);
  person.setTo(255, outside(cv::Rect(1, 1, person.cols, person.rows)) == 0);
  return person;
}

// The ray's largest t that stays inside the image [0, w-1] by [0, h-1].
double RayToImageEdge(const Eigen::RowVector2d& from, const Eigen::RowVector2d& d, cv::Size size) {
  double t = 1e300;
  const double hi[2] = {size.width - 1.0, size.height - 1.0};
  for (int a = 0; a < 2; ++a) {
    if (d[a] > 1e-12) t = std::min(t, (hi[a] - from[a]) / d[a]);
    if (d[a] < -1e-12) t = std::min(t, -from[a] / d[a]);
  }
  return std::max(t, 0.0);
}

bool OnMatte(const cv::Mat& matte, const Eigen::RowVector2d& p) {
  const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1]));
  return x >= 0 && y >= 0 && x < matte.cols && y < matte.rows && matte.at<uchar>(y, x) != 0;
}

}  // namespace

FaceFrame FaceFrameOf(const Eigen::MatrixX2d& p) {
  if (p.rows() < kExtendedPointCount) throw Failure("FaceFrameOf wants the extended points");
  FaceFrame frame;
  const Eigen::RowVector2d right_eye = Mean(p, {36, 39}), left_eye = Mean(p, {42, 45});
  frame.centre = Mean(p, {36, 39, 42, 45, 30});
  Eigen::RowVector2d right = left_eye - right_eye;
  if (!(right.norm() > 1e-6)) throw Failure("the eyes coincide; cannot place the face frame");
  frame.right = right / right.norm();
  frame.up = Eigen::RowVector2d(frame.right[1], -frame.right[0]);
  if ((p.row(8) - frame.centre).dot(frame.up) > 0) frame.up = -frame.up;
  frame.scale = std::sqrt(std::max(cv::contourArea(FaceHull(p)), 1.0));
  return frame;
}

Eigen::RowVector2d OutlineDirection(const FaceFrame& frame, int k) {
  const double a = 2 * M_PI * k / kOutlinePointCount;
  return std::sin(a) * frame.right + std::cos(a) * frame.up;
}

SilhouettePoints PersonSilhouettes() {
  constexpr double kBodyFromDegrees = 100;
  SilhouettePoints silhouettes;
  for (int k = 0; k < kOutlinePointCount; ++k) {
    const double degrees = k * 360.0 / kOutlinePointCount;
    const bool body = degrees > kBodyFromDegrees && degrees < 360 - kBodyFromDegrees;
    (body ? silhouettes.body : silhouettes.head).push_back(kExtendedPointCount + k);
  }
  return silhouettes;
}

cv::Mat PersonMatte(const cv::Mat& image, const Eigen::MatrixX2d& extended) {
  if (image.empty() || image.type() != CV_8UC3) throw Failure("PersonMatte wants a BGR photo");
  const FaceFrame frame = FaceFrameOf(extended);
  const double fit = std::min(1.0, double(kMatteWorkSize) / std::max(image.cols, image.rows));
  cv::Mat small = image;
  if (fit < 1) {
    cv::resize(image, small,
               cv::Size(std::max(1, int(std::lround(image.cols * fit))),
                        std::max(1, int(std::lround(image.rows * fit)))),
               0, 0, cv::INTER_AREA);
  }
  const double scale = double(small.cols) / image.cols;
  const Regions regions = RegionsOf(frame, extended, scale);
  const cv::Mat grabcut = GrabCutPerson(
      small, SeedMask(small.size(), frame, ExtentOf(frame, extended), regions, scale));
  const int radius = std::max(1, static_cast<int>(std::lround(0.02 * frame.scale * scale)));
  const cv::Mat person = CleanedPerson(grabcut, regions, radius);
  if (small.size() == image.size()) return person;
  cv::Mat matte;
  cv::resize(person, matte, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::threshold(matte, matte, 127, 255, cv::THRESH_BINARY);
  Fill(&matte, {RegionsOf(frame, extended, 1.0).face}, 255);
  return matte;
}

Eigen::MatrixX2d OutlinePoints(const cv::Mat& matte, const Eigen::MatrixX2d& extended) {
  if (matte.empty() || matte.type() != CV_8U) throw Failure("OutlinePoints wants a CV_8U matte");
  const FaceFrame frame = FaceFrameOf(extended);
  constexpr double kStep = 0.25;  // pixels along the ray
  // Outline points stay this far beyond their anchors (a fraction of the face's size),
  // so that the strip between the two has area even where the person's edge is the
  // face's.
  const double margin = 0.03 * frame.scale;
  Eigen::MatrixX2d out(kOutlinePointCount, 2);
  for (int k = 0; k < kOutlinePointCount; ++k) {
    const Eigen::RowVector2d d = OutlineDirection(frame, k);
    const Eigen::RowVector2d from = extended.row(kOutlineAnchors[k]);
    const double edge = RayToImageEdge(from, d, matte.size());
    // The outer edge: past the last sample on the person, whatever gaps come before it
    // (a collar the matte left out between the chin and the shoulders).
    double last = 0;
    for (double t = kStep; t <= edge; t += kStep) {
      if (OnMatte(matte, from + t * d)) last = t;
    }
    double t = last + kStep <= edge ? last + 0.5 * kStep : edge;
    t = std::min(std::max(t, margin), edge);
    // (A face point outside the picture, on a face the picture cuts, has its outline
    // point on the picture's edge.)
    out(k, 0) = std::clamp(from[0] + t * d[0], 0.0, matte.cols - 1.0);
    out(k, 1) = std::clamp(from[1] + t * d[1], 0.0, matte.rows - 1.0);
  }
  return out;
}

Eigen::MatrixX2d AddPersonOutline(const cv::Mat& image, const Eigen::MatrixX2d& extended,
                                  cv::Mat* matte) {
  if (extended.rows() != kExtendedPointCount) {
    throw Failure("AddPersonOutline wants the extended points");
  }
  const cv::Mat person = PersonMatte(image, extended);
  Eigen::MatrixX2d out(kPersonPointCount, 2);
  out.topRows(kExtendedPointCount) = extended;
  out.bottomRows(kOutlinePointCount) = OutlinePoints(person, extended);
  if (matte) *matte = person;
  return out;
}

}  // namespace omokage
