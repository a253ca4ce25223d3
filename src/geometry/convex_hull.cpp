#include "geometry/convex_hull.h"

#include <algorithm>
#include <numeric>

namespace omokage {

std::vector<int> ConvexHull(const std::vector<Eigen::Vector2d>& points) {
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return points[a].x() < points[b].x() ||
           (points[a].x() == points[b].x() && points[a].y() < points[b].y());
  });
  if (order.size() < 2) return order;
  std::vector<int> hull(2 * order.size());
  size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const size_t floor = k + 2;  // the chain so far (its first point included) stays
    for (int i : order) {
      while (k >= floor && Turn(points[hull[k - 2]], points[hull[k - 1]], points[i]) <= 0) --k;
      hull[k++] = i;
    }
    --k;  // the chain's last point starts the other one
    std::reverse(order.begin(), order.end());
  }
  hull.resize(std::max<size_t>(k, 1));
  if (hull.size() == 2 && points[hull[0]] == points[hull[1]]) hull.resize(1);
  return hull;
}

std::vector<int> ConvexHull(const Eigen::MatrixX2d& points) {
  std::vector<Eigen::Vector2d> list(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) list[i] = points.row(i).transpose();
  return ConvexHull(list);
}

}  // namespace omokage
