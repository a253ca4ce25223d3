// The feature-point scheme of the synthetic head's face (100 points, in the spirit of the
// paper's: eye, brow, nose and mouth outlines, where expressions move the skin, the face
// outline, ear roots and chin; and points across the eyeballs, which bulge out of the lid
// outlines so that the lid points alone cannot place them) and the 2D mesh over all the
// points (those beyond the face are in person_points.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "synthetic/head_model.h"
#include "synthetic/head_shape.h"
#include "util/error.h"

namespace omokage::synthetic {
namespace {

struct Spot {
  std::string name;
  Eigen::Vector2d design;
};

std::string Sided(int side, const std::string& name) {
  return std::string(side < 0 ? "left_" : "right_") + name;
}

void AddEyesAndBrows(std::vector<Spot>* spots) {
  for (int side : {-1, 1}) {
    const double ex = side * kEyeX, w = kEyeHalfWidth;
    auto at = [&](double u) { return ex + side * u * w; };
    spots->push_back({Sided(side, "eye_outer"), {at(1), UpperLidY(at(1), side)}});
    for (double u : {0.5, 0.0, -0.5}) {
      spots->push_back({Sided(side, "eye_upper"), {at(u), UpperLidY(at(u), side)}});
    }
    spots->push_back({Sided(side, "eye_inner"), {at(-1), UpperLidY(at(-1), side)}});
    for (double u : {-0.5, 0.0, 0.5}) {
      spots->push_back({Sided(side, "eye_lower"), {at(u), LowerLidY(at(u), side)}});
    }
    for (double x : {0.12, 0.2, 0.28, 0.36, 0.44}) {
      spots->push_back({Sided(side, "brow"), {side * x, BrowY(x)}});
    }
  }
}

void AddNoseAndMouth(std::vector<Spot>* spots) {
  spots->push_back({"nasion", {0, -0.125}});
  spots->push_back({"nose_bridge", {0, 0.05}});
  spots->push_back({"nose_tip", {0, 0.212}});
  spots->push_back({"subnasale", {0, 0.278}});
  for (int side : {-1, 1}) {
    spots->push_back({Sided(side, "nose_wing"), {side * 0.105, 0.225}});
    spots->push_back({Sided(side, "nostril"), {side * 0.045, 0.262}});
  }
  for (int side : {-1, 1}) {
    spots->push_back(
        {Sided(side, "mouth_corner"), {side * kMouthHalfWidth, MouthLineY(kMouthHalfWidth)}});
  }
  for (double x : {-0.11, -0.05, 0.0, 0.05, 0.11}) {
    spots->push_back({"upper_lip_outer", {x, UpperLipBorderY(x)}});
    spots->push_back({"lower_lip_outer", {x, LowerLipBorderY(x)}});
  }
  for (double x : {-0.08, 0.0, 0.08}) {
    spots->push_back({"upper_lip_inner", {x, MouthLineY(x) - MouthGapAt(x)}});
    spots->push_back({"lower_lip_inner", {x, MouthLineY(x) + MouthGapAt(x)}});
  }
}

void AddCheeksAndChin(std::vector<Spot>* spots) {
  for (int side : {-1, 1}) {
    spots->push_back({Sided(side, "cheekbone"), {side * 0.31, 0.13}});
    spots->push_back({Sided(side, "under_eye"), {side * 0.22, 0.03}});
    spots->push_back({Sided(side, "nasolabial"), {side * 0.22, 0.36}});
    spots->push_back({Sided(side, "cheek"), {side * 0.36, 0.45}});
    spots->push_back({Sided(side, "jaw"), {side * 0.32, 0.6}});
    spots->push_back({Sided(side, "chin_side"), {side * 0.15, 0.66}});
    spots->push_back({Sided(side, "brow_top"), {side * 0.12, -0.36}});
    spots->push_back({Sided(side, "forehead"), {side * 0.25, -0.46}});
  }
  spots->push_back({"forehead", {0, -0.46}});
  spots->push_back({"chin_top", {0, 0.655}});
  spots->push_back({"chin", {0, 0.79}});
}

// Outline and ear roots are given by angles (theta, phi), on the sides of the head.
void AddOutline(std::vector<Spot>* spots) {
  const double kOutline[][2] = {{1.1, -0.4},  {1.2, -0.14}, {1.2, 0.14}, {1.1, 0.43},
                                {0.95, 0.72}, {0.62, 0.96}, {0.3, 1.06}};
  for (int side : {-1, 1}) {
    for (const auto& a : kOutline) {
      spots->push_back({Sided(side, "outline"), DesignOf(side * a[0], a[1])});
    }
    spots->push_back({Sided(side, "ear_root"), DesignOf(side * 1.5, -0.03)});
    spots->push_back({Sided(side, "ear_lobe_root"), DesignOf(side * 1.47, 0.17)});
  }
  spots->push_back({"outline_chin", DesignOf(0, 1.09)});
}

}  // namespace

std::vector<FeaturePoint> MakeFeaturePoints(int columns, int rows, std::vector<int>* stable) {
  std::vector<Spot> spots;
  AddEyesAndBrows(&spots);
  AddNoseAndMouth(&spots);
  AddCheeksAndChin(&spots);
  AddOutline(&spots);
  std::vector<FeaturePoint> features;
  for (const Spot& spot : spots) {
    const Eigen::Vector2d st = ParamsOfDesign(spot.design);
    FeaturePoint f = SkinPointAt(columns, rows, st.x(), st.y());
    f.name = spot.name;
    f.design = DesignOf(ThetaOfS(st.x()), PhiOfT(st.y()));
    features.push_back(f);
  }
  stable->clear();
  for (const char* name : {"left_eye_outer", "right_eye_outer", "nose_tip", "left_ear_root",
                           "right_ear_root", "nasion"}) {
    for (size_t i = 0; i < features.size(); ++i) {
      if (features[i].name == name) stable->push_back(static_cast<int>(i));
    }
  }
  return features;
}

namespace {

// The frontmost point of `part` over model xy `at`, as barycentric weights of a triangle.
FeaturePoint FrontPointAt(const MeshPart& part, const Eigen::Vector2d& at) {
  FeaturePoint best;
  double best_z = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < part.triangles.size(); ++t) {
    const std::array<int, 3>& tri = part.triangles[t];
    const Eigen::Vector3d &a = part.neutral[tri[0]], &b = part.neutral[tri[1]],
                          &c = part.neutral[tri[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-12) continue;
    const double w1 = ((at.x() - a.x()) * (c - a).y() - (at.y() - a.y()) * (c - a).x()) / area;
    const double w2 = ((b - a).x() * (at.y() - a.y()) - (b - a).y() * (at.x() - a.x())) / area;
    const Eigen::Vector3d bary(1 - w1 - w2, w1, w2);
    if (bary.minCoeff() < -1e-9) continue;
    const double z = bary[0] * a.z() + bary[1] * b.z() + bary[2] * c.z();
    if (z >= best_z) continue;
    best_z = z;
    best.triangle = static_cast<int>(t);
    best.bary = bary.cwiseMax(0.0) / bary.cwiseMax(0.0).sum();
  }
  if (!std::isfinite(best_z)) throw Failure("no surface of the part lies over the point");
  return best;
}

}  // namespace

void AddEyeballPoints(const MeshPart& eyeballs, int part_index,
                      std::vector<FeaturePoint>* features) {
  // Offsets across each ball in ball radii, toward the outer corner. The iris centre and
  // edges (0.36 radii out) lie on the ball's horizontal diameter and turn with it as the
  // eyes look about; the points on the white lie midway between the lids, where the
  // opening shows most of it, and stay there (the ball is round: its surface there does
  // not move as it turns).
  struct Across {
    const char* name;
    double offset;
    bool between_lids;
  };
  const Across kAcross[] = {{"sclera_inner", -0.6, true},
                            {"iris_inner", -0.36, false},
                            {"iris_centre", 0.0, false},
                            {"iris_outer", 0.36, false},
                            {"sclera_outer", 0.6, true}};
  for (int side : {-1, 1}) {
    for (const Across& across : kAcross) {
      Eigen::Vector2d at =
          EyeballCentre(side).head<2>() + Eigen::Vector2d(side * across.offset * kEyeballRadius, 0);
      if (across.between_lids) at.y() = 0.5 * (UpperLidY(at.x(), side) + LowerLidY(at.x(), side));
      FeaturePoint f = FrontPointAt(eyeballs, at);
      f.name = Sided(side, across.name);
      f.part = part_index;
      f.design = at;
      f.turns_with_gaze = !across.between_lids;
      features->push_back(f);
    }
  }
}

namespace {

double MinAngleDegrees(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c) {
  auto angle = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const Eigen::Vector2d u = q - p, v = r - p;
    return std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0)) * 180 / kPi;
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// True for a triangle across the lip band: its centroid lies in the band, or it joins
// an upper-lip point to a lower-lip point.
bool CrossesMouth(const std::vector<FeaturePoint>& f, const Triangle& t) {
  const Eigen::Vector2d centroid = (f[t[0]].design + f[t[1]].design + f[t[2]].design) / 3;
  if (std::abs(centroid.x()) < kMouthHalfWidth &&
      std::abs(centroid.y() - MouthLineY(centroid.x())) < MouthGapAt(centroid.x())) {
    return true;
  }
  bool upper = false, lower = false;
  for (int i : t) {
    upper |= f[i].name == "upper_lip_inner";
    lower |= f[i].name == "lower_lip_inner";
  }
  return upper && lower;
}

}  // namespace

namespace {

using EdgeCounts = std::map<std::pair<int, int>, int>;

std::pair<int, int> EdgeOf(const Triangle& t, int k) { return std::minmax(t[k], t[(k + 1) % 3]); }

EdgeCounts CountEdges(const TriangleMesh& mesh) {
  EdgeCounts count;
  for (const Triangle& t : mesh) {
    for (int k = 0; k < 3; ++k) ++count[EdgeOf(t, k)];
  }
  return count;
}

// Delaunay of the first `count` features' design coordinates, each triangle with
// positive area there.
TriangleMesh Delaunay(const std::vector<FeaturePoint>& features, size_t count) {
  cv::Subdiv2D subdiv(cv::Rect(-4, -4, 8, 8));
  std::map<std::pair<float, float>, int> index;
  for (size_t i = 0; i < count; ++i) {
    const cv::Point2f p(static_cast<float>(features[i].design.x()),
                        static_cast<float>(features[i].design.y()));
    if (!index.emplace(std::make_pair(p.x, p.y), static_cast<int>(i)).second) {
      throw Failure("two feature points share their design coordinates: " + features[i].name);
    }
    subdiv.insert(p);
  }
  std::vector<cv::Vec6f> list;
  subdiv.getTriangleList(list);
  TriangleMesh mesh;
  for (const cv::Vec6f& v : list) {
    Triangle t;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      auto it = index.find({v[2 * k], v[2 * k + 1]});
      if (it == index.end())
        inside = false;
      else
        t[k] = it->second;
    }
    if (!inside) continue;
    const Eigen::Vector2d a = features[t[0]].design, b = features[t[1]].design,
                          c = features[t[2]].design;
    const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (cross < 0) std::swap(t[1], t[2]);
    mesh.push_back(t);
  }
  return mesh;
}

// Peels triangles off the border while `unwanted` says so of one: those with an edge no
// other triangle shares.
void PeelBorder(TriangleMesh* mesh, const std::function<bool(const Triangle&)>& unwanted) {
  for (bool changed = true; changed;) {
    changed = false;
    const EdgeCounts count = CountEdges(*mesh);
    for (size_t i = 0; i < mesh->size(); ++i) {
      const Triangle& t = (*mesh)[i];
      bool border = false;
      for (int k = 0; k < 3; ++k) border |= count.at(EdgeOf(t, k)) == 1;
      if (border && unwanted(t)) {
        mesh->erase(mesh->begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
}

bool IsSliver(const std::vector<FeaturePoint>& f, const Triangle& t) {
  return MinAngleDegrees(f[t[0]].design, f[t[1]].design, f[t[2]].design) < 8;
}

int IndexOf(const std::vector<FeaturePoint>& features, const std::string& name, int nth = 0) {
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].name == name && nth-- == 0) return static_cast<int>(i);
  }
  throw Failure("no feature point " + name);
}

// Fills the hole the lip band left: the inner-lip contour from corner to corner, a strip
// between the upper and the lower inner-lip points that has no area while the lips are
// shut, and at each corner the lips between the contour and the outer lip points beside
// the corner.
void AddMouthInside(const std::vector<FeaturePoint>& features, TriangleMesh* mesh) {
  const int left = IndexOf(features, "left_mouth_corner");
  const int right = IndexOf(features, "right_mouth_corner");
  int upper[3], lower[3];
  for (int k = 0; k < 3; ++k) {
    upper[k] = IndexOf(features, "upper_lip_inner", k);
    lower[k] = IndexOf(features, "lower_lip_inner", k);
  }
  // The outer lip points nearest the corners (the first and last of five).
  const int upper_left = IndexOf(features, "upper_lip_outer", 0);
  const int upper_right = IndexOf(features, "upper_lip_outer", 4);
  const int lower_left = IndexOf(features, "lower_lip_outer", 0);
  const int lower_right = IndexOf(features, "lower_lip_outer", 4);
  const TriangleMesh band = {{left, upper[0], lower[0]},     {upper[0], upper[1], lower[1]},
                             {upper[0], lower[1], lower[0]}, {upper[1], upper[2], lower[2]},
                             {upper[1], lower[2], lower[1]}, {upper[2], right, lower[2]},
                             {upper_left, upper[0], left},   {left, lower[0], lower_left},
                             {upper_right, right, upper[2]}, {right, lower_right, lower[2]}};
  // The band must fill the hole exactly: each of its edges then has two triangles.
  const size_t before = mesh->size();
  for (Triangle t : band) {
    const Eigen::Vector2d a = features[t[0]].design, b = features[t[1]].design,
                          c = features[t[2]].design;
    if ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() < 0) std::swap(t[1], t[2]);
    mesh->push_back(t);
  }
  const EdgeCounts count = CountEdges(*mesh);
  for (size_t i = before; i < mesh->size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (count.at(EdgeOf((*mesh)[i], k)) != 2) {
        throw Failure("the lip band's triangles do not fit the mesh around the mouth");
      }
    }
  }
}

TriangleMesh WithoutLipBand(const std::vector<FeaturePoint>& features, TriangleMesh mesh) {
  mesh.erase(std::remove_if(mesh.begin(), mesh.end(),
                            [&](const Triangle& t) { return CrossesMouth(features, t); }),
             mesh.end());
  return mesh;
}

}  // namespace

TriangleMesh MakeFeatureMesh(const std::vector<FeaturePoint>& features,
                             const Eigen::MatrixX3d& neutral) {
  TriangleMesh mesh = WithoutLipBand(features, Delaunay(features, features.size()));
  AddMouthInside(features, &mesh);
  // Beside the neck the layout's convex hull spans gaps (between the neck, the head's
  // lower edge and the shoulders) that no surface fills: long edges from the neck's part
  // to another, or within it. The ears' long joins to the head stay: they close the
  // head's silhouette behind the ear, which views turned 30 degrees show.
  constexpr double kLongestJoin = 0.35;     // model units, from the neck to another part
  constexpr double kLongestNeckEdge = 0.5;  // on the neck and shoulders
  const int neck = features.back().part;    // the shoulders' points come last
  PeelBorder(&mesh, [&](const Triangle& t) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double length = (neutral.row(a) - neutral.row(b)).norm();
      const bool on_the_neck = features[a].part == neck || features[b].part == neck;
      if (on_the_neck && features[a].part != features[b].part && length > kLongestJoin) return true;
      if (on_the_neck && length > kLongestNeckEdge) return true;
    }
    // Slivers on the outline of one part; where parts join, thin triangles are what
    // closes the seam.
    return features[t[0]].part == features[t[1]].part &&
           features[t[1]].part == features[t[2]].part && IsSliver(features, t);
  });
  std::sort(mesh.begin(), mesh.end());
  return mesh;
}

TriangleMesh MakeFaceMesh(const std::vector<FeaturePoint>& features) {
  TriangleMesh mesh = WithoutLipBand(features, Delaunay(features, kFacePoints));
  PeelBorder(&mesh, [&](const Triangle& t) { return IsSliver(features, t); });
  std::sort(mesh.begin(), mesh.end());
  return mesh;
}

}  // namespace omokage::synthetic
