// The one convex hull: corners only, counter-clockwise, and sane on degenerate input.
#include "geometry/convex_hull.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace omokage {
namespace {

using P = Eigen::Vector2d;

TEST(ConvexHull, KeepsTheCornersCounterClockwiseAndDropsInnerAndEdgePoints) {
  const std::vector<P> points = {P(1, 1), P(0, 0), P(2, 0), P(1, 0), P(2, 2), P(0, 2), P(0.5, 1.5)};
  const std::vector<int> hull = ConvexHull(points);
  ASSERT_EQ(hull.size(), 4u);
  std::vector<int> sorted = hull;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{1, 2, 4, 5}));
  for (size_t i = 0; i < hull.size(); ++i) {
    const P& o = points[hull[i]];
    const P& a = points[hull[(i + 1) % hull.size()]];
    const P& b = points[hull[(i + 2) % hull.size()]];
    EXPECT_GT(Turn(o, a, b), 0) << "corner " << i;
  }
}

TEST(ConvexHull, MatrixRowsGiveTheSameHullAsAList) {
  Eigen::MatrixX2d rows(5, 2);
  rows << 0, 0, 3, 1, 1, 1, 0, 3, 3, 3;
  std::vector<P> list;
  for (int i = 0; i < rows.rows(); ++i) list.push_back(rows.row(i).transpose());
  EXPECT_EQ(ConvexHull(rows), ConvexHull(list));
  EXPECT_EQ(ConvexHull(rows).size(), 4u);
}

TEST(ConvexHull, DegenerateSetsGiveWhatTheyHave) {
  EXPECT_TRUE(ConvexHull(std::vector<P>{}).empty());
  EXPECT_EQ(ConvexHull(std::vector<P>{P(1, 1)}).size(), 1u);
  EXPECT_EQ(ConvexHull(std::vector<P>{P(1, 1), P(1, 1), P(1, 1)}).size(), 1u);
  EXPECT_EQ(ConvexHull(std::vector<P>{P(0, 0), P(1, 1), P(2, 2), P(3, 3)}).size(), 2u);
}

}  // namespace
}  // namespace omokage
