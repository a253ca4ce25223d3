#include "landmarks/shape_mesh.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "util/error.h"

namespace omokage {

Eigen::MatrixX2d AlignSimilar(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target) {
  const Eigen::RowVector2d cs = shape.colwise().mean(), ct = target.colwise().mean();
  const Eigen::MatrixX2d a = shape.rowwise() - cs, b = target.rowwise() - ct;
  const double norm_a = a.squaredNorm();
  if (!(norm_a > 1e-12)) return ct.replicate(shape.rows(), 1);  // a point: all at the centre
  // Umeyama: rotation from the SVD of the cross-covariance, no reflection.
  const Eigen::Matrix2d cov = a.transpose() * b;
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(1, 1) = -1;
  const Eigen::Matrix2d rot = svd.matrixU() * d * svd.matrixV().transpose();  // row-vector form
  const double scale = (svd.singularValues().asDiagonal() * d).trace() / norm_a;
  return ((a * rot) * scale).rowwise() + ct;
}

Eigen::MatrixX2d MeanShape(const std::vector<Eigen::MatrixX2d>& shapes) {
  if (shapes.empty()) throw Failure("MeanShape of no shapes");
  Eigen::MatrixX2d mean = shapes.front();
  for (int round = 0; round < 4; ++round) {
    Eigen::MatrixX2d sum = Eigen::MatrixX2d::Zero(mean.rows(), 2);
    for (const Eigen::MatrixX2d& s : shapes) sum += AlignSimilar(s, mean);
    // Keep the first shape's frame so the mean does not drift or shrink.
    mean = AlignSimilar(sum / static_cast<double>(shapes.size()), shapes.front());
  }
  return mean;
}

double ShapeDistance(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target) {
  const Eigen::MatrixX2d aligned = AlignSimilar(shape, target);
  const double radius =
      std::sqrt((target.rowwise() - target.colwise().mean()).squaredNorm() / target.rows());
  if (!(radius > 1e-12)) return 0.0;
  return std::sqrt((aligned - target).squaredNorm() / target.rows()) / radius;
}

double AffineShapeDistance(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target) {
  Eigen::MatrixX3d from(shape.rows(), 3);
  from << shape, Eigen::VectorXd::Ones(shape.rows());
  const Eigen::Matrix<double, 3, 2> map = from.colPivHouseholderQr().solve(target);
  const double radius =
      std::sqrt((target.rowwise() - target.colwise().mean()).squaredNorm() / target.rows());
  if (!(radius > 1e-12)) return 0.0;
  return std::sqrt((from * map - target).squaredNorm() / target.rows()) / radius;
}

namespace {

double SmallestAngleDegrees(const Eigen::MatrixX2d& p, const Triangle& t) {
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::RowVector2d u = p.row(t[(k + 1) % 3]) - p.row(t[k]);
    const Eigen::RowVector2d v = p.row(t[(k + 2) % 3]) - p.row(t[k]);
    const double c = u.dot(v) / std::max(u.norm() * v.norm(), 1e-300);
    smallest = std::min(smallest, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
  }
  return smallest;
}

// Triangles of cv::Subdiv2D as point indices (its outer helper vertices dropped).
TriangleMesh SubdivTriangles(const Eigen::MatrixX2d& shape) {
  const Eigen::RowVector2d lo = shape.colwise().minCoeff(), hi = shape.colwise().maxCoeff();
  const double pad = 1.0 + (hi - lo).maxCoeff();
  cv::Subdiv2D subdiv(cv::Rect(static_cast<int>(std::floor(lo[0] - pad)),
                               static_cast<int>(std::floor(lo[1] - pad)),
                               static_cast<int>(std::ceil(hi[0] - lo[0] + 2 * pad)),
                               static_cast<int>(std::ceil(hi[1] - lo[1] + 2 * pad))));
  std::map<int, int> index_of_vertex;  // Subdiv2D vertex id -> point index
  for (Eigen::Index i = 0; i < shape.rows(); ++i) {
    const int vertex = subdiv.insert(
        cv::Point2f(static_cast<float>(shape(i, 0)), static_cast<float>(shape(i, 1))));
    index_of_vertex.emplace(vertex, static_cast<int>(i));  // a duplicate keeps the first
  }
  TriangleMesh mesh;
  std::vector<int> leading_edges;
  subdiv.getLeadingEdgeList(leading_edges);
  std::set<Triangle> seen;
  for (int edge : leading_edges) {
    Triangle t{};
    bool inside = true;
    int e = edge;
    for (int k = 0; k < 3 && inside; ++k) {
      const auto it = index_of_vertex.find(subdiv.edgeOrg(e));
      inside = it != index_of_vertex.end();
      if (inside) t[k] = it->second;
      e = subdiv.getEdge(e, cv::Subdiv2D::NEXT_AROUND_LEFT);
    }
    if (!inside) continue;
    Triangle key = t;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second) mesh.push_back(t);
  }
  return mesh;
}

// Removes, round after round, triangles on the outline (an edge no other triangle
// shares) whose smallest angle is under 4 degrees: Delaunay fills the convex hull, and
// the hull bridges the face's outline with such slivers. Slivers inside stay (the inner
// lips of a closed mouth), since removing them would leave holes.
void DropOutlineSlivers(const Eigen::MatrixX2d& shape, TriangleMesh* mesh) {
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::pair<int, int>, int> uses;
    for (const Triangle& t : *mesh) {
      for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    }
    TriangleMesh kept;
    for (const Triangle& t : *mesh) {
      bool outline = false;
      for (int k = 0; k < 3; ++k) outline |= uses[std::minmax(t[k], t[(k + 1) % 3])] == 1;
      if (outline && SmallestAngleDegrees(shape, t) < 4.0) {
        changed = true;
      } else {
        kept.push_back(t);
      }
    }
    *mesh = std::move(kept);
  }
}

}  // namespace

TriangleMesh DelaunayMesh(const Eigen::MatrixX2d& shape) {
  if (shape.rows() < 3) throw InputError("a mesh needs at least 3 points");
  TriangleMesh mesh;
  for (Triangle t : SubdivTriangles(shape)) {
    const double area = SignedTriangleArea2(shape, t);
    if (area == 0.0) continue;
    if (area < 0) std::swap(t[1], t[2]);
    // Start at the smallest index so that the order is canonical.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    mesh.push_back(t);
  }
  DropOutlineSlivers(shape, &mesh);
  std::sort(mesh.begin(), mesh.end());
  if (mesh.empty()) throw InputError("the points lie on a line; no mesh can be made of them");
  return mesh;
}

namespace {

// The closed loops of `mesh`'s border edges (those no other triangle shares), each in the
// direction its triangle lists it; a vertex where the border touches itself starts no
// loop of its own (its loops are left out).
std::vector<std::vector<int>> BorderLoops(const TriangleMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const Triangle& t : mesh) {
    for (int k = 0; k < 3; ++k) edges.emplace(t[k], t[(k + 1) % 3]);
  }
  std::map<int, int> next;
  std::set<int> pinched;
  for (const auto& [a, b] : edges) {
    if (edges.count({b, a})) continue;
    if (!next.emplace(a, b).second) pinched.insert(a);
  }
  std::vector<std::vector<int>> loops;
  std::set<int> used;
  for (const auto& [start, unused] : next) {
    if (used.count(start)) continue;
    std::vector<int> loop;
    bool closed = false;
    for (int v = start; !closed && !used.count(v) && !pinched.count(v) && next.count(v);) {
      used.insert(v);
      loop.push_back(v);
      v = next.at(v);
      closed = v == start;
    }
    if (closed) loops.push_back(std::move(loop));
  }
  return loops;
}

double LoopArea2(const std::vector<int>& loop, const Eigen::MatrixX2d& p) {
  double sum = 0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Eigen::RowVector2d a = p.row(loop[k]), b = p.row(loop[(k + 1) % loop.size()]);
    sum += a[0] * b[1] - a[1] * b[0];
  }
  return sum;
}

// What a triangle costs in one shape: nothing when equilateral, growing as it thins,
// and more than any thin one when flat or reversed.
double ShapeCost(const Eigen::MatrixX2d& p, const Triangle& t) {
  const double edges = (p.row(t[1]) - p.row(t[0])).squaredNorm() +
                       (p.row(t[2]) - p.row(t[1])).squaredNorm() +
                       (p.row(t[0]) - p.row(t[2])).squaredNorm();
  const double quality = SignedTriangleArea2(p, t) / std::max(edges, 1e-300) / 0.2887;
  constexpr double kThin = 1e-3;
  return quality > kThin ? -std::log(quality)
                         : 100.0 - std::log(kThin) + 1000.0 * (kThin - quality);
}

}  // namespace

TriangleMesh RingStrip(const TriangleMesh& inner, const std::vector<int>& ring,
                       const std::vector<Eigen::MatrixX2d>& shapes) {
  if (shapes.empty() || ring.size() < 3) return {};
  const Eigen::MatrixX2d mean = MeanShape(shapes);
  std::vector<std::vector<int>> loops = BorderLoops(inner);
  if (loops.empty()) return {};
  // The outer border is the loop around the most area (a hole's loop turns the other way).
  const std::vector<int> border = *std::max_element(
      loops.begin(), loops.end(),
      [&](const auto& a, const auto& b) { return LoopArea2(a, mean) < LoopArea2(b, mean); });
  const int n = static_cast<int>(border.size()), m = static_cast<int>(ring.size());
  auto cost = [&](const Triangle& t) {
    double sum = 0;
    for (const Eigen::MatrixX2d& p : shapes) sum += ShapeCost(p, t);
    return sum;
  };
  // From the border's `start` and the ring's first point, a path that steps along either
  // loop at each triangle, chosen by dynamic programming; the best start wins.
  double best_total = 1e300;
  TriangleMesh best;
  for (int start = 0; start < n; ++start) {
    auto b = [&](int i) { return border[(start + i) % n]; };
    auto o = [&](int j) { return ring[j % m]; };
    std::vector<double> total((n + 1) * (m + 1), 1e300);
    std::vector<char> came_along_border((n + 1) * (m + 1), 0);
    auto at = [&](int i, int j) { return i * (m + 1) + j; };
    total[at(0, 0)] = 0;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= m; ++j) {
        if (i > 0) {
          const double c = total[at(i - 1, j)] + cost({b(i - 1), o(j), b(i)});
          if (c < total[at(i, j)]) total[at(i, j)] = c, came_along_border[at(i, j)] = 1;
        }
        if (j > 0) {
          const double c = total[at(i, j - 1)] + cost({b(i), o(j - 1), o(j)});
          if (c < total[at(i, j)]) total[at(i, j)] = c, came_along_border[at(i, j)] = 0;
        }
      }
    }
    if (!(total[at(n, m)] < best_total)) continue;
    best_total = total[at(n, m)];
    best.clear();
    for (int i = n, j = m; i > 0 || j > 0;) {
      if (came_along_border[at(i, j)]) {
        best.push_back({b(i - 1), o(j), b(i)});
        --i;
      } else {
        best.push_back({b(i), o(j - 1), o(j)});
        --j;
      }
    }
  }
  for (Triangle& t : best) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(best.begin(), best.end());
  return best;
}

std::vector<int> TrianglesWithin(const TriangleMesh& mesh, const std::vector<int>& points) {
  const std::set<int> in(points.begin(), points.end());
  std::vector<int> found;
  for (size_t i = 0; i < mesh.size(); ++i) {
    if (in.count(mesh[i][0]) && in.count(mesh[i][1]) && in.count(mesh[i][2])) {
      found.push_back(static_cast<int>(i));
    }
  }
  return found;
}

}  // namespace omokage
