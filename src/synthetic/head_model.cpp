#include "synthetic/head_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "synthetic/head_shape.h"
#include "synthetic/head_texture.h"
#include "util/error.h"

namespace omokage::synthetic {
namespace {

constexpr int kSkinColumns = 150;  // around the head
constexpr int kSkinRows = 140;     // crown to throat

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

MeshPart MakeSkin() {
  MeshPart skin;
  skin.part = Part::kSkin;
  skin.texture = kSkinTexture;
  for (int j = 0; j < kSkinRows; ++j) {
    for (int i = 0; i < kSkinColumns; ++i) {
      const double s = i / double(kSkinColumns - 1), t = j / double(kSkinRows - 1);
      skin.neutral.push_back(SkinPosition(s, t));
      skin.uv.emplace_back(static_cast<float>(s), static_cast<float>(t));
    }
  }
  skin.colour.assign(skin.neutral.size(), Eigen::Vector3f::Ones());
  auto design = [&](int v) { return DesignOf(ThetaOfS(skin.uv[v].x()), PhiOfT(skin.uv[v].y())); };
  for (int j = 0; j + 1 < kSkinRows; ++j) {
    for (int i = 0; i + 1 < kSkinColumns; ++i) {
      const int a = j * kSkinColumns + i, b = a + 1, c = b + kSkinColumns, d = a + kSkinColumns;
      for (const std::array<int, 3>& tri : {std::array<int, 3>{a, b, c}, {a, c, d}}) {
        skin.triangles.push_back(tri);
        bool near_hole = false;
        for (int v : tri) {
          const Eigen::Vector2d p = design(v);
          const bool front = skin.neutral[v].z() < -0.3;
          near_hole |=
              front &&
              ((std::abs(std::abs(p.x()) - kEyeX) < kEyeHalfWidth + 0.03 &&
                std::abs(p.y() - kEyeY) < 0.09) ||
               (std::abs(p.x()) < kMouthHalfWidth + 0.02 && std::abs(p.y() - kMouthY) < 0.06));
        }
        skin.may_hole.push_back(near_hole);
      }
    }
  }
  return skin;
}

struct Ellipsoid {
  Eigen::Vector3d centre;
  Eigen::Vector3d radii;
  double yaw = 0;  // rotation about Y, radians
  int columns = 32, rows = 20;
};

// Appends an ellipsoid; `albedo(direction)` gives each vertex's RGB colour from its unit
// direction in the ellipsoid's own frame (front is -Z).
void AddEllipsoid(const Ellipsoid& e, MeshPart* part,
                  const std::function<Eigen::Vector3f(const Eigen::Vector3d&)>& albedo) {
  const int base = static_cast<int>(part->neutral.size());
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int j = 0; j <= e.rows; ++j) {
    const double lat = -kPi / 2 + kPi * j / e.rows;
    for (int i = 0; i <= e.columns; ++i) {
      const double lon = 2 * kPi * i / e.columns;
      const Eigen::Vector3d d(std::cos(lat) * std::sin(lon), std::sin(lat),
                              -std::cos(lat) * std::cos(lon));
      part->neutral.push_back(e.centre + rot * d.cwiseProduct(e.radii));
      part->uv.emplace_back(static_cast<float>(0.5 + 0.5 * d.x()),
                            static_cast<float>(0.5 + 0.5 * d.y()));
      const Eigen::Vector3d normal = (rot * d.cwiseQuotient(e.radii)).normalized();
      part->colour.push_back(ShadeToBgr(normal, albedo(d)));
    }
  }
  for (int j = 0; j < e.rows; ++j) {
    for (int i = 0; i < e.columns; ++i) {
      const int a = base + j * (e.columns + 1) + i, b = a + 1, c = b + e.columns + 1,
                d = a + e.columns + 1;
      part->triangles.push_back({a, b, c});
      part->triangles.push_back({a, c, d});
    }
  }
}

// A curved strip of teeth across x in [-half_width, half_width], rows y0..y1.
MeshPart MakeTeeth(Part which, double half_width, double y0, double y1, double z0) {
  MeshPart teeth;
  teeth.part = which;
  constexpr int kColumns = 96, kRows = 4;
  constexpr int kTeeth = 10;
  for (int j = 0; j <= kRows; ++j) {
    const double y = y0 + (y1 - y0) * j / kRows;
    for (int i = 0; i <= kColumns; ++i) {
      const double x = -half_width + 2 * half_width * i / kColumns;
      const double z = z0 + 1.7 * x * x;
      teeth.neutral.emplace_back(x, y, z);
      const double f = (x / (2 * half_width) + 0.5) * kTeeth;
      const double gap = std::exp(-std::pow((f - std::round(f)) / 0.09, 2));
      const double edge = which == Part::kUpperTeeth ? double(j) / kRows : 1 - double(j) / kRows;
      const double side_shadow = 1 - 0.45 * std::pow(std::abs(x) / half_width, 2);
      const float v = static_cast<float>((0.9 - 0.35 * gap) * side_shadow * (0.8 + 0.2 * edge));
      teeth.colour.emplace_back(0.86f * v, 0.93f * v, 0.95f * v);
      teeth.uv.emplace_back(0.f, 0.f);
    }
  }
  for (int j = 0; j < kRows; ++j) {
    for (int i = 0; i < kColumns; ++i) {
      const int a = j * (kColumns + 1) + i, b = a + 1, c = b + kColumns + 1, d = a + kColumns + 1;
      teeth.triangles.push_back({a, b, c});
      teeth.triangles.push_back({a, c, d});
    }
  }
  return teeth;
}

std::vector<MeshPart> MakeInnerParts() {
  const Eigen::Vector2d mouth_st = ParamsOfDesign({0, kMouthY});
  const double lips_z = SkinPosition(mouth_st.x(), mouth_st.y()).z();
  std::vector<MeshPart> parts;
  MeshPart eyes;
  eyes.part = Part::kEyeball;
  eyes.texture = kEyeTexture;
  for (int side : {-1, 1}) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(kEyeballRadius);
    AddEllipsoid({EyeballCentre(side), r, 0, 40, 28}, &eyes,
                 [](const Eigen::Vector3d&) { return Eigen::Vector3f::Ones(); });
  }
  // Behind each eyeball, the dark flesh of the socket, seen past the ball at steep angles.
  MeshPart sockets;
  sockets.part = Part::kSocket;
  for (int side : {-1, 1}) {
    AddEllipsoid({EyeballCentre(side) + Eigen::Vector3d(0, 0, 0.04), {0.2, 0.12, 0.13}, 0, 24, 12},
                 &sockets,
                 [](const Eigen::Vector3d&) { return Eigen::Vector3f(0.45f, 0.25f, 0.24f); });
  }
  parts.push_back(std::move(eyes));
  parts.push_back(std::move(sockets));
  MeshPart mouth;
  mouth.part = Part::kMouth;
  AddEllipsoid({{0, kMouthY + 0.025, lips_z + 0.15}, {0.18, 0.13, 0.12}, 0, 32, 20}, &mouth,
               [](const Eigen::Vector3d& d) {
                 const float f = static_cast<float>(0.55 + 0.45 * std::max(0.0, -d.z()));
                 return Eigen::Vector3f(0.32f * f, 0.09f * f, 0.1f * f);
               });
  parts.push_back(std::move(mouth));
  parts.push_back(
      MakeTeeth(Part::kUpperTeeth, 0.12, kMouthY - 0.03, kMouthY + 0.004, lips_z + 0.03));
  parts.push_back(
      MakeTeeth(Part::kLowerTeeth, 0.105, kMouthY + 0.006, kMouthY + 0.03, lips_z + 0.04));
  MeshPart tongue;
  tongue.part = Part::kTongue;
  AddEllipsoid({{0, kMouthY + 0.05, lips_z + 0.11}, {0.095, 0.028, 0.075}, 0, 24, 12}, &tongue,
               [](const Eigen::Vector3d&) { return Eigen::Vector3f(0.62f, 0.3f, 0.32f); });
  parts.push_back(std::move(tongue));
  return parts;
}

std::vector<MeshPart> MakeOuterParts() {
  std::vector<MeshPart> parts;
  MeshPart ears;
  ears.part = Part::kEar;
  for (int side : {-1, 1}) {
    AddEllipsoid({{side * kEarX, kEarY, kEarZ},
                  {kEarRadiusX, kEarRadiusY, kEarRadiusZ},
                  side * kEarTurn,
                  24,
                  24},
                 &ears, [side](const Eigen::Vector3d& d) {
                   // The hollow of the ear, on its outer face, is darker.
                   const double hollow =
                       side * d.x() > 0.3 ? std::exp(-(d.y() * d.y() + d.z() * d.z()) / 0.35) : 0;
                   const float f = static_cast<float>(1 - 0.45 * hollow);
                   return Eigen::Vector3f(0.86f * f, 0.64f * f, 0.55f * f);
                 });
  }
  parts.push_back(std::move(ears));
  MeshPart neck;
  neck.part = Part::kNeck;
  const int base = 0;
  constexpr int kAround = 48, kAlong = 14;
  for (int j = 0; j <= kAlong; ++j) {
    const double y = kNeckTop + 1.7 * j / kAlong;
    for (int i = 0; i <= kAround; ++i) {
      const double a = 2 * kPi * i / kAround;
      const Eigen::Vector3d n(std::sin(a), 0, -std::cos(a));
      neck.neutral.emplace_back(kNeckRadiusX * n.x(), y, kNeckZ + kNeckRadiusZ * n.z());
      neck.uv.emplace_back(0.f, 0.f);
      const double shadow = 1 - 0.45 * (1 - SmoothStep(0.85, 1.25, y)) * std::max(0.0, -n.z());
      const Eigen::Vector3f albedo =
          Eigen::Vector3f(0.84f, 0.63f, 0.54f) * static_cast<float>(shadow);
      neck.colour.push_back(ShadeToBgr(n, albedo));
    }
  }
  for (int j = 0; j < kAlong; ++j) {
    for (int i = 0; i < kAround; ++i) {
      const int a = base + j * (kAround + 1) + i, b = a + 1, c = b + kAround + 1,
                d = a + kAround + 1;
      neck.triangles.push_back({a, b, c});
      neck.triangles.push_back({a, c, d});
    }
  }
  // Shoulders in a dark shirt.
  AddEllipsoid({{0, kShouldersY, kShouldersZ},
                {kShouldersRadiusX, kShouldersRadiusY, kShouldersRadiusZ},
                0,
                40,
                16},
               &neck, [](const Eigen::Vector3d&) { return Eigen::Vector3f(0.17f, 0.22f, 0.3f); });
  parts.push_back(std::move(neck));
  return parts;
}

void AddDisplacements(HeadModel* head) {
  const int expressions = static_cast<int>(ExpressionNames().size());
  const Eigen::MatrixX3d features = FeaturePositions(*head, head->parts[0].neutral);
  // Each stable point's field vanishes over a ball holding its whole skin triangle, so
  // the barycentric point cannot move at all.
  std::vector<double> still_radius;
  for (int k : head->stable) {
    double r = 0;
    for (int v : head->parts[0].triangles[head->features[k].triangle]) {
      r = std::max(r, (head->parts[0].neutral[v] - features.row(k).transpose()).norm());
    }
    still_radius.push_back(1.05 * r + 0.005);
  }
  for (MeshPart& part : head->parts) {
    part.displacement.assign(expressions, {});
    for (int e = 0; e < expressions; ++e) {
      part.displacement[e].resize(part.neutral.size());
      for (size_t v = 0; v < part.neutral.size(); ++v) {
        const Eigen::Vector3d& p = part.neutral[v];
        const Eigen::Vector2d design =
            part.part == Part::kSkin ? DesignOf(ThetaOfS(part.uv[v].x()), PhiOfT(part.uv[v].y()))
                                     : Eigen::Vector2d(p.x(), p.y());
        Eigen::Vector3d d = ExpressionDisplacement(e, part.part, p, design);
        if (part.part == Part::kSkin && !d.isZero()) {
          // Stable points do not move: the field vanishes near each of them.
          for (size_t k = 0; k < head->stable.size(); ++k) {
            const double r = still_radius[k];
            d *= SmoothStep(r, r + StillFalloff(e),
                            (p - features.row(head->stable[k]).transpose()).norm());
          }
        }
        part.displacement[e][v] = d;
      }
    }
  }
}

// Feature points on a part other than the skin take its neutral vertices as they are.
void CheckRigid(const MeshPart& part) {
  for (const std::vector<Eigen::Vector3d>& field : part.displacement) {
    for (const Eigen::Vector3d& d : field) {
      if (!d.isZero()) throw Failure("a part holding feature points must not deform");
    }
  }
}

}  // namespace

Eigen::Vector3d TurnedWithGaze(const Eigen::Vector3d& point, const Eigen::Vector2d& gaze) {
  const Eigen::Vector3d centre = EyeballCentre(point.x() < 0 ? -1 : 1);
  return centre + EyeRotation(gaze) * (point - centre);
}

FeaturePoint SkinPointAt(int columns, int rows, double s, double t) {
  const double fs_all = std::clamp(s, 0.0, 1.0) * (columns - 1);
  const double ft_all = std::clamp(t, 0.0, 1.0) * (rows - 1);
  const int i = std::min(static_cast<int>(fs_all), columns - 2);
  const int j = std::min(static_cast<int>(ft_all), rows - 2);
  const double fs = fs_all - i, ft = ft_all - j;
  FeaturePoint p;
  const int cell = j * (columns - 1) + i;
  if (fs >= ft) {  // triangle (a, b, c)
    p.triangle = 2 * cell;
    p.bary = {1 - fs, fs - ft, ft};
  } else {  // triangle (a, c, d)
    p.triangle = 2 * cell + 1;
    p.bary = {1 - ft, fs, ft - fs};
  }
  return p;
}

std::vector<Eigen::Vector3d> DeformedVertices(const MeshPart& part,
                                              const Eigen::VectorXd& weights) {
  std::vector<Eigen::Vector3d> out = part.neutral;
  for (int e = 0; e < weights.size(); ++e) {
    if (weights[e] == 0 || part.displacement.empty()) continue;
    for (size_t v = 0; v < out.size(); ++v) out[v] += weights[e] * part.displacement[e][v];
  }
  if (part.part == Part::kEyeball) {
    const Eigen::Vector2d gaze = GazeDegrees(weights);
    if (!gaze.isZero()) {
      for (Eigen::Vector3d& v : out) v = TurnedWithGaze(v, gaze);
    }
  }
  return out;
}

Eigen::MatrixX3d FeaturePositions(const HeadModel& head,
                                  const std::vector<Eigen::Vector3d>& skin_vertices) {
  Eigen::MatrixX3d out(head.features.size(), 3);
  for (size_t i = 0; i < head.features.size(); ++i) {
    const FeaturePoint& f = head.features[i];
    const std::vector<Eigen::Vector3d>& vertices =
        f.part == 0 ? skin_vertices : head.parts[f.part].neutral;
    const std::array<int, 3>& tri = head.parts[f.part].triangles[f.triangle];
    const Eigen::Vector3d p =
        f.bary[0] * vertices[tri[0]] + f.bary[1] * vertices[tri[1]] + f.bary[2] * vertices[tri[2]];
    out.row(static_cast<Eigen::Index>(i)) = p.transpose();
  }
  return out;
}

const HeadModel& Head() {
  static const HeadModel head = [] {
    HeadModel h;
    h.skin_columns = kSkinColumns;
    h.skin_rows = kSkinRows;
    h.parts.push_back(MakeSkin());
    for (MeshPart& p : MakeInnerParts()) h.parts.push_back(std::move(p));
    for (MeshPart& p : MakeOuterParts()) h.parts.push_back(std::move(p));
    h.features = MakeFeaturePoints(kSkinColumns, kSkinRows, &h.stable);
    const int eyeballs = PartIndex(h, Part::kEyeball);
    AddEyeballPoints(h.parts[eyeballs], eyeballs, &h.features);
    if (h.features.size() != kFacePoints) throw Failure("the face must have kFacePoints points");
    AddPersonPoints(h, &h.features);
    h.mesh = MakeFeatureMesh(h.features, FeaturePositions(h, h.parts[0].neutral));
    // Points the mesh left out (where it spans no surface) are dropped, and the mesh made
    // again over the rest: the face's points are all in it, so their indices stay.
    std::vector<char> used(h.features.size(), 0);
    for (const Triangle& t : h.mesh) {
      for (int i : t) used[i] = 1;
    }
    std::vector<FeaturePoint> kept;
    for (size_t i = 0; i < h.features.size(); ++i) {
      if (used[i] || i < static_cast<size_t>(kFacePoints)) kept.push_back(h.features[i]);
    }
    if (kept.size() != h.features.size()) {
      h.features = std::move(kept);
      h.mesh = MakeFeatureMesh(h.features, FeaturePositions(h, h.parts[0].neutral));
    }
    h.face_mesh = MakeFaceMesh(h.features);
    AddDisplacements(&h);
    std::set<int> rigid;
    for (const FeaturePoint& f : h.features) {
      if (f.part != 0) rigid.insert(f.part);
    }
    for (int p : rigid) CheckRigid(h.parts[p]);
    const Eigen::MatrixX3d f = FeaturePositions(h, h.parts[0].neutral);
    h.stable_centroid = Eigen::Vector3d::Zero();
    for (int k : h.stable) h.stable_centroid += f.row(k).transpose();
    h.stable_centroid /= static_cast<double>(h.stable.size());
    return h;
  }();
  return head;
}

}  // namespace omokage::synthetic
