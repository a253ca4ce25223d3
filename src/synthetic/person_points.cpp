// The feature points beyond the face: the hair and crown, the sides and back of the head,
// the ears, the neck and the shoulders' top. They make the mesh cover the whole person
// as the truth renderer draws it, out past the silhouettes of views turned up to 40
// degrees; the ones a view turns away are culled there with their triangles.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "synthetic/head_model.h"
#include "synthetic/head_shape.h"
#include "util/error.h"

namespace omokage::synthetic {
namespace {

constexpr double kDegree = kPi / 180;

// Beyond this turn from the camera a surface folds behind the silhouette of the frontal
// view; the layout keeps spreading it outward instead (HeadLayout).
constexpr double kFoldTurn = 70 * kDegree;

// Along a radius of the layout: sin(turn) up to kFoldTurn, then on with that slope, so
// that a surface turned away lies farther out the more it turns.
double LayoutRadius(double turn) {
  return turn <= kFoldTurn ? std::sin(turn)
                           : std::sin(kFoldTurn) + std::cos(kFoldTurn) * (turn - kFoldTurn);
}

// The layout of the head's surface at angles (theta, phi): the design coordinates
// where the frontal view shows it, pushed outward from the face's middle the farther
// its direction turns from the camera past kFoldTurn.
Eigen::Vector2d HeadLayout(double theta, double phi) {
  const Eigen::Vector2d design = DesignOf(theta, phi);
  const double turn = std::acos(std::clamp(std::cos(theta) * std::cos(phi), -1.0, 1.0));
  if (turn <= kFoldTurn) return design;
  return design * (LayoutRadius(turn) / std::sin(std::min(turn, 179 * kDegree)));
}

// Angles (theta, phi) of the direction of model point p from the head's middle.
Eigen::Vector2d AnglesOf(const Eigen::Vector3d& p) {
  return {std::atan2(p.x(), -p.z()), std::asin(std::clamp(p.y() / p.norm(), -1.0, 1.0))};
}

// The skin point at angles (theta, phi), named.
FeaturePoint SkinPoint(const HeadModel& head, double theta, double phi, const std::string& name) {
  FeaturePoint f = SkinPointAt(head.skin_columns, head.skin_rows, SOfTheta(theta), TOfPhi(phi));
  f.name = name;
  f.design = HeadLayout(theta, phi);
  return f;
}

// The skin point whose direction from the head's middle is `alpha` from the front,
// at `beta` around it on the screen (0 to the right, 90 degrees down).
FeaturePoint SkinPointToward(const HeadModel& head, double alpha, double beta,
                             const std::string& name) {
  const Eigen::Vector3d d(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta),
                          -std::cos(alpha));
  return SkinPoint(head, std::atan2(d.x(), -d.z()), std::asin(std::clamp(d.y(), -1.0, 1.0)), name);
}

struct Hit {
  int triangle = -1;
  Eigen::Vector3d bary;
  double distance = std::numeric_limits<double>::infinity();
};

// The first triangle of `part` along the ray (Moeller-Trumbore), at its neutral shape.
Hit FirstHit(const MeshPart& part, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  Hit best;
  for (size_t t = 0; t < part.triangles.size(); ++t) {
    const std::array<int, 3>& tri = part.triangles[t];
    const Eigen::Vector3d &a = part.neutral[tri[0]], &b = part.neutral[tri[1]],
                          &c = part.neutral[tri[2]];
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double distance = e2.dot(q) / det;
    if (distance <= 0 || distance >= best.distance) continue;
    best.triangle = static_cast<int>(t);
    best.bary = {1 - u - v, u, v};
    best.distance = distance;
  }
  return best;
}

// The skin's distance from the head's middle along the direction of p.
double SkinRadiusToward(const Eigen::Vector3d& p) {
  const Eigen::Vector2d angles = AnglesOf(p);
  return SkinPosition(SOfTheta(angles.x()), TOfPhi(angles.y())).norm();
}

// How a point hit on a part is laid out, from the point (its triangle and weights) and
// its model position.
using Layout = std::function<Eigen::Vector2d(const FeaturePoint& f, const Eigen::Vector3d& p)>;

// On the skin: as the skin is laid out at the point's parameters.
Eigen::Vector2d OnTheSkin(const HeadModel& head, const FeaturePoint& f) {
  const MeshPart& skin = head.parts[0];
  const std::array<int, 3>& tri = skin.triangles[f.triangle];
  const Eigen::Vector2f st = static_cast<float>(f.bary[0]) * skin.uv[tri[0]] +
                             static_cast<float>(f.bary[1]) * skin.uv[tri[1]] +
                             static_cast<float>(f.bary[2]) * skin.uv[tri[2]];
  return HeadLayout(ThetaOfS(st.x()), PhiOfT(st.y()));
}

// On an ear: its frontal xy, pushed outward as far as the head's surface in the same
// direction is (HeadLayout), so that it keeps its place among the head's points.
Eigen::Vector2d OnTheEar(const FeaturePoint&, const Eigen::Vector3d& p) {
  const Eigen::Vector2d angles = AnglesOf(p);
  return p.head<2>() + HeadLayout(angles.x(), angles.y()) - DesignOf(angles.x(), angles.y());
}

// The shoulders as a view from above shows them (along kShoulderView), a little lower:
// the neck's layout runs out below the head's, past the frontal xy of its bottom. A view
// from above sees their top and front without folds, out to their silhouette.
const Eigen::Vector3d kShoulderView(0, std::sin(30 * kDegree), std::cos(30 * kDegree));
Eigen::Vector2d OnTheShoulders(const FeaturePoint&, const Eigen::Vector3d& p) {
  constexpr double kShoulderDrop = 0.25;
  const double along = (p.z() - kShouldersZ) / kShoulderView.z();
  return {p.x(), p.y() - along * kShoulderView.y() + kShoulderDrop};
}

// The point of `part` first hit by the ray, when there is one outside the head, laid
// out by `layout`.
bool AddPointOf(const HeadModel& head, int part_index, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& dir, const Layout& layout, const std::string& name,
                std::vector<FeaturePoint>* features) {
  const MeshPart& part = head.parts[part_index];
  const Hit hit = FirstHit(part, origin, dir.normalized());
  if (hit.triangle < 0) return false;
  const std::array<int, 3>& tri = part.triangles[hit.triangle];
  const Eigen::Vector3d p = hit.bary[0] * part.neutral[tri[0]] +
                            hit.bary[1] * part.neutral[tri[1]] + hit.bary[2] * part.neutral[tri[2]];
  if (part_index != 0 && p.norm() < SkinRadiusToward(p) + 0.005) return false;  // inside the head
  FeaturePoint f;
  f.name = name;
  f.part = part_index;
  f.triangle = hit.triangle;
  f.bary = hit.bary;
  f.design = layout(f, p);
  features->push_back(f);
  return true;
}

std::string Sided(int side, const std::string& name) {
  return std::string(side < 0 ? "left_" : "right_") + name;
}

// Whether a skin point stands clear of the ears and the neck, whose own points cover
// what lies there.
bool ClearOfOtherParts(const HeadModel& head, const FeaturePoint& f) {
  const MeshPart& skin = head.parts[0];
  const std::array<int, 3>& tri = skin.triangles[f.triangle];
  const Eigen::Vector3d p = f.bary[0] * skin.neutral[tri[0]] + f.bary[1] * skin.neutral[tri[1]] +
                            f.bary[2] * skin.neutral[tri[2]];
  // Within the neck, or a little outside it (its points are near).
  const double neck = std::pow(p.x() / (kNeckRadiusX + 0.03), 2) +
                      std::pow((p.z() - kNeckZ) / (kNeckRadiusZ + 0.03), 2);
  if (p.y() > kNeckTop && neck < 1) return false;
  // Under an ear or next to it.
  const double ear = std::pow((std::abs(p.x()) - kEarX) / 0.12, 2) +
                     std::pow((p.y() - kEarY) / (kEarRadiusY + 0.02), 2) +
                     std::pow((p.z() - kEarZ) / (kEarRadiusZ + 0.02), 2);
  return ear >= 1;
}

void AddHeadPoints(const HeadModel& head, std::vector<FeaturePoint>* features) {
  // Over the forehead into the hair: two arcs across the top of the face, which the
  // face's outline does not reach (it runs from the temples down round the chin).
  for (int k = 0; k < 7; ++k) {
    features->push_back(SkinPointToward(head, 45 * kDegree, (-150 + 20 * k) * kDegree, "hair"));
  }
  for (int k = 1; k <= 5; ++k) {
    features->push_back(
        SkinPointToward(head, 65 * kDegree, (-25 - 130.0 * k / 6) * kDegree, "hairline"));
  }
  // Rings round the whole head, out to 130 degrees from the front: past the silhouette of
  // a view turned 40 degrees. The ear roots' ring leaves the ears to their own points.
  const double rings[] = {80, 90, 100, 110, 120, 130};
  for (double alpha : rings) {
    for (int k = 0; k < 36; ++k) {
      const double beta = -90 + 10.0 * k;
      // The nape, behind the neck low on the back of the head, would unroll into the
      // neck's place; the neck's own points round its back cover what views show there.
      if (alpha >= 110 && beta > 45 && beta < 135) continue;
      const FeaturePoint f = SkinPointToward(head, alpha * kDegree, beta * kDegree,
                                             alpha < 120 ? "head_side" : "head_back");
      if (ClearOfOtherParts(head, f)) features->push_back(f);
    }
  }
  // Under the chin, seen when the head tips back.
  for (double theta : {-0.5, 0.0, 0.5}) {
    features->push_back(SkinPoint(head, theta, 1.17, "under_chin"));
  }
}

void AddEarPoints(const HeadModel& head, std::vector<FeaturePoint>* features) {
  const int ears = PartIndex(head, Part::kEar);
  // Rays from beside the head onto each ear's outer face: its middle and a ring near its
  // rim, as the ear spans y and z.
  const double reach_z = kEarRadiusZ * std::cos(kEarTurn) + kEarRadiusX * std::sin(kEarTurn);
  for (int side : {-1, 1}) {
    const Eigen::Vector3d dir(-side, 0, 0);
    AddPointOf(head, ears, {side * 2.0, kEarY, kEarZ}, dir, OnTheEar, Sided(side, "ear"), features);
    for (int k = 0; k < 8; ++k) {
      const double g = k * 45 * kDegree;
      const Eigen::Vector3d at(side * 2.0, kEarY - 0.85 * kEarRadiusY * std::cos(g),
                               kEarZ + 0.8 * reach_z * std::sin(g));
      AddPointOf(head, ears, at, dir, OnTheEar, Sided(side, "ear_rim"), features);
    }
  }
}

// The neck point at angle a round it (0 in front, positive toward +x) and height y.
Eigen::Vector3d NeckAt(double a, double y) {
  return {kNeckRadiusX * std::sin(a), y, kNeckZ - kNeckRadiusZ * std::cos(a)};
}

void AddNeckPoints(const HeadModel& head, std::vector<FeaturePoint>* features) {
  const int neck = PartIndex(head, Part::kNeck);
  // Round the neck from the front to 120 degrees each side: a pair across the seam where
  // it leaves the head (the skin just above, the neck just below), then rows down into
  // the shirt. The neck is laid out as the head's surface at the seam continues: on
  // outward from the face's middle, turned down as the neck runs, as far as it runs.
  // Every 15 degrees: the neck's silhouette, at 90 degrees from the view's direction,
  // then lies within 1.3 degrees' chord of a column of points for any yaw.
  for (int column = -8; column <= 8; ++column) {
    const double a = 15 * column * kDegree;
    double seam = kNeckTop;  // the height where the neck comes out of the head
    while (seam < 1.2 && NeckAt(a, seam).norm() < SkinRadiusToward(NeckAt(a, seam))) {
      seam += 0.005;
    }
    const Eigen::Vector3d toward(std::sin(a), 0, -std::cos(a));
    const auto ray_from = [&](double y) -> Eigen::Vector3d {
      return Eigen::Vector3d(0, y, kNeckZ) + 2.0 * toward;
    };
    Eigen::Vector2d seam_layout = Eigen::Vector2d::Zero();
    const Layout on_the_skin = [&](const FeaturePoint& f, const Eigen::Vector3d&) {
      seam_layout = OnTheSkin(head, f);
      return seam_layout;
    };
    // Up from just outside the neck at the seam: the head's underside.
    const Eigen::Vector3d below_seam = NeckAt(a, seam + 0.01) + 0.03 * toward;
    if (!AddPointOf(head, 0, below_seam, {0, -1, 0}, on_the_skin, "neck_seam", features)) {
      continue;
    }
    // Outward from the face's middle, turned toward straight down (as the neck runs).
    const Eigen::Vector2d down_from_seam =
        (seam_layout.normalized() + Eigen::Vector2d(0, 1)).normalized();
    const Layout down_the_neck = [&](const FeaturePoint&,
                                     const Eigen::Vector3d& p) -> Eigen::Vector2d {
      return seam_layout + (p.y() - seam) * down_from_seam;
    };
    AddPointOf(head, neck, ray_from(seam + 0.02), -toward, down_the_neck, "neck", features);
    for (double y : {1.1, 1.3, 1.5, 1.7}) {
      if (y < seam + 0.12) continue;  // too near the row at the seam
      AddPointOf(head, neck, ray_from(y), -toward, down_the_neck, "neck", features);
    }
  }
  // The shoulders and the chest below the neck, seen from 30 degrees above, as a view
  // tipped forward shows them (they lie below the frame otherwise): rings round their
  // outline as that view shows it, inside it. That outline is the shoulders' ellipsoid
  // projected along kShoulderView onto z = 0: an ellipse with half-axes kAcross, kUpDown.
  const double kAcross = kShouldersRadiusX;
  const double kUpDown =
      std::hypot(kShouldersRadiusY * kShoulderView.z(), kShouldersRadiusZ * kShoulderView.y()) /
      kShoulderView.z();
  const double kMiddleY = kShouldersY - kShouldersZ * kShoulderView.y() / kShoulderView.z();
  for (double ring : {0.8, 0.6}) {
    for (int k = 0; k <= 16; ++k) {
      const double g = (-210 + 15 * k) * kDegree;  // from low on the left, over the top
      const double x = ring * kAcross * std::cos(g), y = kMiddleY + ring * kUpDown * std::sin(g);
      if (std::abs(x) < 0.5) continue;  // the neck
      AddPointOf(head, neck, Eigen::Vector3d(x, y, 0) - 2 * kShoulderView, kShoulderView,
                 OnTheShoulders, "shoulder", features);
    }
  }
  // Their silhouettes in views from 20 and 10 degrees above, where the surface turns
  // edge-on to the view: the mesh's outline there, which no fixed ring could follow. On the
  // ellipsoid c + R u (|u| = 1) those are the u at right angles to R^-1 v, a great circle.
  const Eigen::Vector3d radii(kShouldersRadiusX, kShouldersRadiusY, kShouldersRadiusZ);
  for (double above : {20.0, 10.0}) {
    const Eigen::Vector3d view(0, std::sin(above * kDegree), std::cos(above * kDegree));
    const Eigen::Vector3d w = view.cwiseQuotient(radii).normalized();
    const Eigen::Vector3d across = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d over = across.cross(w).normalized();  // toward the top and back
    for (int k = 1; k < 24; ++k) {
      const double g = 7.5 * k * kDegree;
      const Eigen::Vector3d u = std::cos(g) * across + std::sin(g) * over;
      const Eigen::Vector3d p =
          Eigen::Vector3d(0, kShouldersY, kShouldersZ) + radii.cwiseProduct(u);
      if (std::abs(p.x()) < 0.45) continue;  // the neck
      AddPointOf(head, neck, p - 2 * kShoulderView, kShoulderView, OnTheShoulders,
                 "shoulder_outline", features);
    }
  }
  for (double x : {-0.2, 0.2}) {
    AddPointOf(head, neck, Eigen::Vector3d(x, 2.0, 0) - 2 * kShoulderView, kShoulderView,
               OnTheShoulders, "chest", features);
  }
}

}  // namespace

int PartIndex(const HeadModel& head, Part which) {
  for (size_t p = 0; p < head.parts.size(); ++p) {
    if (head.parts[p].part == which) return static_cast<int>(p);
  }
  throw Failure("the head has no such part");
}

void AddPersonPoints(const HeadModel& head, std::vector<FeaturePoint>* features) {
  AddHeadPoints(head, features);
  AddEarPoints(head, features);
  AddNeckPoints(head, features);
}

}  // namespace omokage::synthetic
