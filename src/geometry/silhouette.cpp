#include "geometry/silhouette.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/convex_hull.h"
#include "util/check.h"

namespace omokage {
namespace {

using Point = Eigen::Vector2d;

Point NearestOnSegment(const Point& a, const Point& b, const Point& q) {
  const Point ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0) return a;
  return a + std::clamp((q - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

bool InsideConvex(const std::vector<Point>& points, const std::vector<int>& hull, const Point& q) {
  if (hull.size() < 3) return false;
  for (size_t i = 0; i < hull.size(); ++i) {
    if (Turn(points[hull[i]], points[hull[(i + 1) % hull.size()]], q) < 0) return false;
  }
  return true;
}

// 0 inside the convex polygon `hull` of `points`, else the distance to its edges.
double DistanceToPolygon(const std::vector<Point>& points, const std::vector<int>& hull,
                         const Point& q) {
  if (InsideConvex(points, hull, q)) return 0;
  double nearest = 1e300;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point on = NearestOnSegment(points[hull[i]], points[hull[(i + 1) % hull.size()]], q);
    nearest = std::min(nearest, (on - q).norm());
  }
  return nearest;
}

bool IsSilhouette(const SilhouettePoints& s, int i) {
  return std::find(s.head.begin(), s.head.end(), i) != s.head.end() ||
         std::find(s.body.begin(), s.body.end(), i) != s.body.end();
}

Point Apply(const Eigen::Matrix<double, 2, 3>& affine, const Point& p) {
  return affine.leftCols<2>() * p + affine.col(2);
}

double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

}  // namespace

Pose NearestCoveredPose(const std::vector<Pose>& photos, const Pose& pose) {
  OMOKAGE_CHECK(!photos.empty(), "a covered direction needs photos");
  std::vector<Point> points;
  for (const Pose& p : photos) points.emplace_back(p.yaw, p.pitch);
  const Point q(pose.yaw, pose.pitch);
  const std::vector<int> hull = ConvexHull(points);
  if (InsideConvex(points, hull, q)) return pose;
  Point nearest = points[hull[0]];
  const size_t edges = hull.size() < 3 ? hull.size() - 1 : hull.size();  // a segment's one
  for (size_t i = 0; i < edges; ++i) {
    const Point on = NearestOnSegment(points[hull[i]], points[hull[(i + 1) % hull.size()]], q);
    if ((on - q).squaredNorm() < (nearest - q).squaredNorm()) nearest = on;
  }
  return Pose{nearest.x(), nearest.y(), pose.roll};
}

Eigen::Matrix<double, 2, 3> FitAffine2D(const Eigen::MatrixX2d& from, const Eigen::MatrixX2d& to) {
  OMOKAGE_CHECK(from.rows() == to.rows() && from.rows() >= 3, "an affine fit needs 3 points");
  Eigen::MatrixX3d design(from.rows(), 3);
  design << from, Eigen::VectorXd::Ones(from.rows());
  const Eigen::Matrix<double, 3, 2> solution = design.colPivHouseholderQr().solve(to);
  return solution.transpose();
}

Eigen::MatrixX2d CarrySilhouettes(const SilhouettePoints& silhouettes,
                                  const Eigen::MatrixX2d& covered, const Eigen::MatrixX2d& wanted) {
  std::vector<int> face;
  std::vector<Point> face_points;
  for (int i = 0; i < covered.rows(); ++i) {
    if (IsSilhouette(silhouettes, i)) continue;
    face.push_back(i);
    face_points.emplace_back(covered.row(i).transpose());
  }
  std::vector<int> border = ConvexHull(face_points);
  if (border.size() < 3) return wanted;  // no face to follow
  Eigen::MatrixX2d from(border.size(), 2), to(border.size(), 2);
  double area2 = 0;
  for (size_t k = 0; k < border.size(); ++k) {
    from.row(k) = covered.row(face[border[k]]);
    to.row(k) = wanted.row(face[border[k]]);
    area2 +=
        Turn(Point::Zero(), face_points[border[k]], face_points[border[(k + 1) % border.size()]]);
  }
  const Eigen::Matrix<double, 2, 3> motion = FitAffine2D(from, to);
  const double face_size = std::sqrt(std::abs(area2) / 2);

  Eigen::MatrixX2d out = wanted;
  for (int i : silhouettes.head) out.row(i) = Apply(motion, covered.row(i).transpose());
  for (int i : silhouettes.body) {
    const Point p = covered.row(i).transpose();
    const double distance = DistanceToPolygon(face_points, border, p);
    const double follow = Smoothstep(1 - distance / face_size);
    out.row(i) = p + follow * (Apply(motion, p) - p);
  }
  return out;
}

}  // namespace omokage
