// The synthetic head as triangle meshes with baked appearance, its feature points and
// their 2D mesh. Built once (model units; see head_shape.h), shared by every render.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "synthetic/head_expressions.h"

namespace omokage::synthetic {

/// One rigid-topology part of the head.
struct MeshPart {
  Part part = Part::kSkin;
  std::vector<Eigen::Vector3d> neutral;       ///< #V, model units
  std::vector<Eigen::Vector2f> uv;            ///< #V, texture coordinates in [0, 1]^2
  std::vector<Eigen::Vector3f> colour;        ///< #V, baked BGR in [0, 1] (untextured parts)
  std::vector<std::array<int, 3>> triangles;  ///< #T vertex indices
  std::vector<unsigned char> may_hole;        ///< #T: may contain a cut-away (skin only)
  /// [expression][vertex] displacement, model units, stable-point mask applied.
  std::vector<std::vector<Eigen::Vector3d>> displacement;
  int texture = -1;  ///< kSkinTexture, kEyeTexture or -1 (vertex colours)
};

constexpr int kSkinTexture = 0;
constexpr int kEyeTexture = 1;

/// A feature point: a fixed barycentric point of one triangle of the skin or of a rigid
/// part (the points on the eyeballs, the ears, the neck and shoulders).
struct FeaturePoint {
  std::string name;
  int part = 0;          ///< index into HeadModel::parts; 0 is the skin
  int triangle = 0;      ///< index into that part's triangles
  Eigen::Vector3d bary;  ///< weights of its three vertices
  /// Where the mesh is triangulated: design coordinates (head_shape.h) on the face; for
  /// the points around it, the frontal xy pushed outward the farther the surface turns
  /// from the camera (MakeFeatureMesh).
  Eigen::Vector2d design = Eigen::Vector2d::Zero();
  /// A point of the iris, which the eyeball carries round as the eyes look about. The
  /// other eyeball points are where the white shows between the lids: the ball is round,
  /// so its surface there stays where it is while it turns.
  bool turns_with_gaze = false;
};

/// The face's points come first and keep their order (MakeFeaturePoints, then the
/// eyeballs'); the points over the rest of the person follow.
constexpr int kFacePoints = 100;

struct HeadModel {
  std::vector<MeshPart> parts;  ///< parts[0] is the skin
  std::vector<FeaturePoint> features;
  std::vector<int> stable;  ///< indices into features
  /// Over all the features: the whole person and the inside of the mouth. Every
  /// triangle has positive area in its layout (FeaturePoint::design), so those facing
  /// the camera in the frontal view have positive area there.
  TriangleMesh mesh;
  /// Over the face's points alone, without the lip band: the region the face's quality
  /// is measured in (TrueView::face).
  TriangleMesh face_mesh;
  Eigen::Vector3d stable_centroid;  ///< model units
  int skin_columns = 0, skin_rows = 0;
};

/// The head, built on first use (thread-safe).
const HeadModel& Head();

/// Vertex positions of `part` with expression weights (#E, summing to 1), model units.
std::vector<Eigen::Vector3d> DeformedVertices(const MeshPart& part, const Eigen::VectorXd& weights);

/// A point on an eyeball (model units) with the ball turned about its centre to look
/// `gaze` degrees (yaw, pitch) away from straight ahead.
Eigen::Vector3d TurnedWithGaze(const Eigen::Vector3d& point, const Eigen::Vector2d& gaze);

/// Feature points (#P by 3, model units) from the deformed skin vertices; points on
/// other parts use those parts' neutral vertices (such parts never deform; the irises
/// turn with the gaze on top of that, see HeadFeaturePoints).
Eigen::MatrixX3d FeaturePositions(const HeadModel& head,
                                  const std::vector<Eigen::Vector3d>& skin_vertices);

/// The index in head.parts of the part `which`; Failure when there is none.
int PartIndex(const HeadModel& head, Part which);

/// Skin grid helpers: the skin triangle and barycentric weights of parameters (s, t).
FeaturePoint SkinPointAt(int columns, int rows, double s, double t);

/// The feature points on the skin and the stable ones (defined in feature_points.cpp).
std::vector<FeaturePoint> MakeFeaturePoints(int columns, int rows, std::vector<int>* stable);
/// Appends points across the front of each eyeball (iris centre and edges, the white
/// toward the corners) to `features`.
///   eyeballs      the eyeball part, both balls
///   part_index    its index in HeadModel::parts
void AddEyeballPoints(const MeshPart& eyeballs, int part_index,
                      std::vector<FeaturePoint>* features);
/// Appends the points over the rest of the person to `features`: the hair and crown,
/// the temples, the sides and back of the head out past the silhouettes of views up to
/// 40 degrees from the front, the ears, the neck and the shoulders' top. Points that
/// would lie inside another part (the skin under the chin within the neck) are left out.
void AddPersonPoints(const HeadModel& head, std::vector<FeaturePoint>* features);
/// The 2D mesh over the features: Delaunay of their design coordinates, the lip band
/// triangulated across the inner-lip contour (it has no area while the lips are shut),
/// without sliver triangles on the border or triangles spanning the gaps of the
/// person's outline (beside the neck).
///   neutral  #P by 3, the features' neutral positions (model units)
TriangleMesh MakeFeatureMesh(const std::vector<FeaturePoint>& features,
                             const Eigen::MatrixX3d& neutral);
/// The face region: Delaunay of the first kFacePoints points' design coordinates
/// without the lip band or border slivers (the whole mesh before it covered the person).
TriangleMesh MakeFaceMesh(const std::vector<FeaturePoint>& features);

}  // namespace omokage::synthetic
