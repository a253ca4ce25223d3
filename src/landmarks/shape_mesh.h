// Shapes (one photo's feature points) compared and averaged after similarity alignment,
// and the default mesh: Delaunay on the mean shape, every triangle oriented alike.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.h"

namespace omokage {

/// `shape` moved by the similarity (scale, rotation, translation; no reflection) that
/// brings it nearest to `target` in least squares.
///   shape, target  #P by 2, pixels
Eigen::MatrixX2d AlignSimilar(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target);

/// The mean of `shapes` after aligning each to the running mean (generalised Procrustes,
/// a few rounds), in the frame and scale of the first shape.
///   shapes   each #P by 2, pixels; at least one
Eigen::MatrixX2d MeanShape(const std::vector<Eigen::MatrixX2d>& shapes);

/// How far `shape` is from `target` after AlignSimilar: RMS point distance divided by
/// the target's RMS radius about its centroid (0 = same shape; scale-free).
double ShapeDistance(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target);

/// The same after the affine map that best lays `shape` on `target` (least squares): a
/// head turned in depth is nearly an affine map of itself, so a turn of 30 degrees or
/// more adds little, while misplaced points still count in full.
double AffineShapeDistance(const Eigen::MatrixX2d& shape, const Eigen::MatrixX2d& target);

/// Delaunay triangulation of `shape` (#P by 2, pixels), every triangle with positive
/// SignedTriangleArea2 on `shape`, slivers on the outline (smallest angle under 4 degrees) left
/// out. Sorted, so that the same shape gives the same mesh.
TriangleMesh DelaunayMesh(const Eigen::MatrixX2d& shape);

/// Triangles that join `inner`'s outer border to `ring`, a loop of points around it
/// (indices, clockwise on screen like the border): each border edge and each ring edge
/// in one triangle, every triangle oriented like `inner`'s. Of all such strips, the one
/// whose triangles are best shaped in all `shapes` together: a triangle flat or
/// reversed in any shape costs more than any shape of a good one, so the strip has
/// positive area in every shape where one can. Empty when `inner` has no border loop.
///   inner   a mesh of positive triangles (DelaunayMesh), over points not in `ring`
///   shapes  each #P by 2, pixels: every photo's points
TriangleMesh RingStrip(const TriangleMesh& inner, const std::vector<int>& ring,
                       const std::vector<Eigen::MatrixX2d>& shapes);

/// Triangles of `mesh` whose three corners all lie in `points` (e.g. the inner lips,
/// whose triangles close to nothing when the mouth closes).
std::vector<int> TrianglesWithin(const TriangleMesh& mesh, const std::vector<int>& points);

}  // namespace omokage
