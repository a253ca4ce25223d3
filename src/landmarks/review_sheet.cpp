#include "landmarks/review_sheet.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>

#include "landmarks/person_outline.h"
#include "landmarks/shape_mesh.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr int kHeader = 26;  // pixels above each photo for its caption
const cv::Scalar kMesh(90, 200, 60), kBackFacing(40, 40, 230), kPoint(0, 230, 255);
const cv::Scalar kStable(40, 40, 255), kWhite(255, 255, 255), kDark(20, 20, 20);
const cv::Scalar kOutline(255, 80, 255), kMatteEdge(255, 220, 0);

void Outlined(cv::Mat* image, const std::string& text, cv::Point at, double scale,
              const cv::Scalar& color) {
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kDark, 3, cv::LINE_AA);
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

cv::Point2d At(const Eigen::MatrixX2d& p, int i, double scale) {
  return {(p(i, 0) + 0.5) * scale - 0.5, (p(i, 1) + 0.5) * scale - 0.5};
}

// Most triangles face the camera in a photo; those with the other sign are shown apart.
int FrontSign(const Eigen::MatrixX2d& p, const TriangleMesh& mesh) {
  int positive = 0;
  for (const Triangle& t : mesh) positive += SignedTriangleArea2(p, t) > 0;
  return 2 * positive >= static_cast<int>(mesh.size()) ? 1 : -1;
}

void DrawMesh(cv::Mat* tile, const Eigen::MatrixX2d& p, const TriangleMesh& mesh, double scale) {
  const int front = FrontSign(p, mesh);
  constexpr int kShift = 4;  // sub-pixel line ends
  auto fixed = [&](int i) {
    const cv::Point2d q = At(p, i, scale) * (1 << kShift);
    return cv::Point(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  };
  for (const Triangle& t : mesh) {
    const bool back = SignedTriangleArea2(p, t) * front <= 0;
    for (int k = 0; k < 3; ++k) {
      cv::line(*tile, fixed(t[k]), fixed(t[(k + 1) % 3]), back ? kBackFacing : kMesh, 1,
               cv::LINE_AA, kShift);
    }
  }
}

// An actor built from photos with the person's outline (person_outline.h).
bool PersonOutlineScheme(const Actor& actor) { return actor.point_count == kPersonPointCount; }

// The edge of the person's matte, found again from the photo and its face points as the
// builder found it: the outline points should lie on it.
void DrawMatteEdge(cv::Mat* tile, const ActorView& view, const cv::Rect& region, double scale) {
  const cv::Mat matte = PersonMatte(view.image, view.points.topRows(kExtendedPointCount));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(matte, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  constexpr int kShift = 4;
  for (std::vector<cv::Point>& contour : contours) {
    for (cv::Point& p : contour) {
      p = cv::Point(
          static_cast<int>(std::lround(((p.x - region.x + 0.5) * scale - 0.5) * (1 << kShift))),
          static_cast<int>(std::lround(((p.y - region.y + 0.5) * scale - 0.5) * (1 << kShift))));
    }
  }
  cv::polylines(*tile, contours, true, kMatteEdge, 2, cv::LINE_AA, kShift);
}

void DrawPoints(cv::Mat* tile, const Actor& actor, const Eigen::MatrixX2d& p, double scale) {
  const std::set<int> stable(actor.stable.begin(), actor.stable.end());
  // Small text for dense schemes, larger when there is room.
  const double font = std::clamp(
      0.0009 * std::min(tile->cols, tile->rows) * 30.0 / std::sqrt(std::max<double>(p.rows(), 1.0)),
      0.28, 0.45);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    if (!std::isfinite(p(i, 0)) || !std::isfinite(p(i, 1))) continue;
    const cv::Point2d q = At(p, static_cast<int>(i), scale);
    const cv::Point c(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
    const bool outline = PersonOutlineScheme(actor) && i >= kExtendedPointCount;
    if (stable.count(static_cast<int>(i))) cv::circle(*tile, c, 5, kStable, 2, cv::LINE_AA);
    cv::circle(*tile, c, outline ? 3 : 2, kDark, -1, cv::LINE_AA);
    cv::circle(*tile, c, outline ? 2 : 1, outline ? kOutline : kPoint, -1, cv::LINE_AA);
    Outlined(tile, std::to_string(i), c + cv::Point(3, -3), font, kWhite);
  }
}

// The part of the photo worth looking at: the points' bounding box with a margin of a
// quarter of its size (the whole photo when there are no finite points).
cv::Rect RegionOfPoints(const ActorView& view) {
  const cv::Rect whole(0, 0, view.image.cols, view.image.rows);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (Eigen::Index i = 0; i < view.points.rows(); ++i) {
    const double x = view.points(i, 0), y = view.points(i, 1);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (x0 > x1) return whole;
  const double margin = 0.25 * std::max(x1 - x0, y1 - y0) + 8.0;
  const cv::Rect region(cv::Point(int(std::floor(x0 - margin)), int(std::floor(y0 - margin))),
                        cv::Point(int(std::ceil(x1 + margin)), int(std::ceil(y1 + margin))));
  const cv::Rect inside = region & whole;
  return inside.area() > 0 ? inside : whole;
}

cv::Mat DrawTile(const Actor& actor, const ActorView& view, int tile_size) {
  cv::Mat tile(tile_size + kHeader, tile_size, CV_8UC3, cv::Scalar(48, 48, 48));
  if (view.image.empty()) throw Failure("view " + view.image_file + " has no image loaded");
  const cv::Rect region = RegionOfPoints(view);
  const double scale =
      std::min(double(tile_size) / region.width, double(tile_size) / region.height);
  cv::Mat photo;
  cv::resize(view.image(region), photo,
             cv::Size(std::max(1, int(std::lround(region.width * scale))),
                      std::max(1, int(std::lround(region.height * scale)))),
             0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  // Points are drawn over a slightly dimmed photo so that they stand out on bright skin.
  photo.convertTo(photo, -1, 0.8, 0);
  const Eigen::MatrixX2d points = view.points.rowwise() - Eigen::RowVector2d(region.x, region.y);
  DrawMesh(&photo, points, actor.triangles, scale);
  if (PersonOutlineScheme(actor)) DrawMatteEdge(&photo, view, region, scale);
  DrawPoints(&photo, actor, points, scale);
  photo.copyTo(tile(cv::Rect(0, kHeader, photo.cols, photo.rows)));
  const std::string expression =
      view.expression >= 0 && view.expression < int(actor.expressions.size())
          ? actor.expressions[view.expression]
          : "?";
  Outlined(
      &tile,
      view.image_file + "  [" + expression + "]  " + std::to_string(view.points.rows()) + " points",
      cv::Point(6, 18), 0.5, kWhite);
  return tile;
}

}  // namespace

cv::Mat DrawReviewSheet(const Actor& actor, const SheetOptions& options) {
  if (actor.views.empty()) throw InputError("the actor has no views to draw");
  const int tile = std::clamp(options.tile, 64, 4096);
  const int n = static_cast<int>(actor.views.size());
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  constexpr int kGap = 4;
  cv::Mat sheet((tile + kHeader + kGap) * rows + kGap, (tile + kGap) * columns + kGap, CV_8UC3,
                cv::Scalar(20, 20, 20));
  for (int i = 0; i < n; ++i) {
    const cv::Mat drawn = DrawTile(actor, actor.views[i], tile);
    const int x = kGap + (i % columns) * (tile + kGap);
    const int y = kGap + (i / columns) * (tile + kHeader + kGap);
    drawn.copyTo(sheet(cv::Rect(x, y, drawn.cols, drawn.rows)));
  }
  return sheet;
}

}  // namespace omokage
