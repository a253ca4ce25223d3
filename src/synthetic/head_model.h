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
/// part (the points on the eyeballs).
struct FeaturePoint {
  std::string name;
  int part = 0;          ///< index into HeadModel::parts; 0 is the skin
  int triangle = 0;      ///< index into that part's triangles
  Eigen::Vector3d bary;  ///< weights of its three vertices
  Eigen::Vector2d design = Eigen::Vector2d::Zero();  ///< design coordinates (head_shape.h)
};

struct HeadModel {
  std::vector<MeshPart> parts;  ///< parts[0] is the skin
  std::vector<FeaturePoint> features;
  std::vector<int> stable;          ///< indices into features
  TriangleMesh mesh;                ///< over the features, positive area in the frontal view
  Eigen::Vector3d stable_centroid;  ///< model units
  int skin_columns = 0, skin_rows = 0;
};

/// The head, built on first use (thread-safe).
const HeadModel& Head();

/// Vertex positions of `part` with expression weights (#E, summing to 1), model units.
std::vector<Eigen::Vector3d> DeformedVertices(const MeshPart& part,
                                              const Eigen::VectorXd& weights);

/// Feature points (#P by 3, model units) from the deformed skin vertices; points on
/// other parts use those parts' neutral vertices (such parts never deform).
Eigen::MatrixX3d FeaturePositions(const HeadModel& head,
                                  const std::vector<Eigen::Vector3d>& skin_vertices);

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
/// The 2D mesh over the features: Delaunay of their design coordinates, without the
/// triangles across the mouth or sliver triangles on the border.
TriangleMesh MakeFeatureMesh(const std::vector<FeaturePoint>& features);

}  // namespace omokage::synthetic
