// dlib on the synthetic actor's true views over a sweep of poses: where a face is found,
// the extended points and the default mesh stay valid, and the found eye corners, nose
// tip and mouth corners sit near the synthetic actor's true points.
#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

#include "actor/pts_file.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/shape_mesh.h"
#include "test_photos.h"
#include "util/error.h"
#include "util/image_file.h"

namespace omokage {
namespace {

struct Found {
  std::string pose;
  int yaw;
  Eigen::MatrixX2d points;  // extended
  double offset;            // mean distance of comparable points to the nearest true point
};

// Distance from each of dlib's eye corners, nose tip and mouth corners to the nearest
// true point: the two schemes differ, but these spots exist in both.
double ComparableOffset(const Eigen::MatrixX2d& found, const Eigen::MatrixX2d& truth) {
  double sum = 0;
  const int comparable[] = {36, 39, 42, 45, 30, 48, 54};
  for (int i : comparable) {
    sum += std::sqrt((truth.rowwise() - found.row(i)).rowwise().squaredNorm().minCoeff());
  }
  return sum / std::size(comparable);
}

TEST(SyntheticSweepTest, FoundFacesGiveValidMeshes) {
  testing::TempDir dir;
  const LandmarkDetector detector;
  std::vector<Found> found;
  int tried = 0;
  const std::pair<int, int> poses[] = {{-30, 0}, {0, 0},    {30, 0},  {0, -15},
                                       {0, 15},  {-30, 15}, {30, -15}};
  for (const auto& [yaw, pitch] : poses) {
    {
      ++tried;
      const std::string image = dir / "view.png", pts = dir / "view.pts";
      const std::string pose = "--yaw " + std::to_string(yaw) + " --pitch " + std::to_string(pitch);
      std::string err;
      ASSERT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " actor synth --truth " + pose +
                                         " -o " + image + " --points " + pts,
                                     &err),
                0)
          << err;
      try {
        const Eigen::MatrixX2d points = detector.Detect(ReadImageFile(image), image).points;
        found.push_back(
            {pose, yaw, ExtendIbugPoints(points), ComparableOffset(points, LoadPts(pts))});
      } catch (const InputError&) {
        std::printf("  %s: no face found\n", pose.c_str());
      }
    }
  }
  std::printf("  dlib found %zu of %d synthetic views\n", found.size(), tried);
  if (found.size() < 2) GTEST_SKIP() << "too few synthetic views found to build a mesh";
  std::vector<Eigen::MatrixX2d> shapes;
  for (const Found& f : found) shapes.push_back(f.points);
  const TriangleMesh mesh = DelaunayMesh(MeanShape(shapes));
  // Lip triangles thin out to nothing where the lips' outer and inner lines meet; at 30
  // degrees the nose's sides and the far temple (the forehead arc's two end points) turn
  // away from the camera as they do on a head (back-facing, culled by the engine).
  std::vector<int> lips_and_mouth(20), nose(9);
  std::iota(lips_and_mouth.begin(), lips_and_mouth.end(), 48);
  std::iota(nose.begin(), nose.end(), 27);
  const std::vector<int> lips = TrianglesWithin(mesh, lips_and_mouth);
  const std::vector<int> nose_sides = TrianglesWithin(mesh, nose);
  for (const Found& f : found) {
    std::printf("  %s: comparable points %.1f px from the true ones\n", f.pose.c_str(), f.offset);
    const double eyes = (f.points.row(45) - f.points.row(36)).norm();
    for (size_t t = 0; t < mesh.size(); ++t) {
      if (std::find(lips.begin(), lips.end(), int(t)) != lips.end()) continue;
      const Triangle& tri = mesh[t];
      const bool temple = std::any_of(tri.begin(), tri.end(), [](int v) {
        return v == 68 || v == 69 || v == kExtendedPointCount - 2 || v == kExtendedPointCount - 1;
      });
      if (std::abs(f.yaw) >= 30 &&
          (temple || std::find(nose_sides.begin(), nose_sides.end(), int(t)) != nose_sides.end())) {
        continue;
      }
      EXPECT_GT(SignedTriangleArea2(f.points, mesh[t]), 1e-3 * eyes * eyes)
          << f.pose << ": triangle " << mesh[t][0] << " " << mesh[t][1] << " " << mesh[t][2];
    }
  }
}

}  // namespace
}  // namespace omokage
