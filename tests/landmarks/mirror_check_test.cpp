// Mirrored photos found by their picture: dlib labels a flipped face like any other,
// but its shading matches the other photos only when flipped back.
#include "landmarks/mirror_check.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/plausibility.h"
#include "test_photos.h"
#include "util/image_file.h"

namespace omokage {
namespace {

struct Photos {
  std::vector<cv::Mat> images;
  std::vector<Eigen::MatrixX2d> points;
};

Photos Detected(const std::vector<cv::Mat>& images) {
  const LandmarkDetector detector;
  Photos photos;
  for (const cv::Mat& image : images) {
    photos.images.push_back(image);
    photos.points.push_back(ExtendIbugPoints(detector.Detect(image, "photo").points));
  }
  return photos;
}

// The synthetic actor's true view (lit from the upper left, as its photos are).
cv::Mat SyntheticView(const testing::TempDir& dir, int yaw, int pitch) {
  const std::string image = dir / ("view" + std::to_string(yaw) + ".png");
  std::string err;
  EXPECT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " actor synth --truth --yaw " +
                                     std::to_string(yaw) + " --pitch " + std::to_string(pitch) +
                                     " -o " + image,
                                 &err),
            0)
      << err;
  return ReadImageFile(image);
}

void Print(const char* what, const Eigen::MatrixXd& evidence) {
  std::printf("  %s: mirror evidence (row: photo, column: compared with)\n", what);
  for (Eigen::Index i = 0; i < evidence.rows(); ++i) {
    std::printf("   ");
    for (Eigen::Index j = 0; j < evidence.cols(); ++j) std::printf(" %+.3f", evidence(i, j));
    std::printf("\n");
  }
}

TEST(MirrorCheckTest, PartnerIsAnInvolutionThatSwapsSides) {
  const std::vector<int>& p = ExtendedMirrorPartner();
  ASSERT_EQ(p.size(), static_cast<size_t>(kExtendedPointCount));
  for (int i = 0; i < kExtendedPointCount; ++i) EXPECT_EQ(p[p[i]], i) << i;
  EXPECT_EQ(p[36], 45);
  EXPECT_EQ(p[39], 42);
  EXPECT_EQ(p[48], 54);
  EXPECT_EQ(p[30], 30);
  EXPECT_EQ(p[8], 8);
  EXPECT_EQ(p[68], 68 + kForeheadPointCount - 1);
  // On a real frontal face each point and its partner sit on opposite sides of the nose.
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Eigen::MatrixX2d points = Detected({photo}).points[0];
  const double middle = points(27, 0);
  int opposite = 0, off_centre = 0;
  for (int i = 0; i < kExtendedPointCount; ++i) {
    if (p[i] == i) continue;
    ++off_centre;
    opposite += (points(i, 0) - middle) * (points(p[i], 0) - middle) < 0;
  }
  EXPECT_GE(opposite, off_centre - 2);
}

std::vector<Finding> FlippedFindings(const Photos& photos) {
  std::vector<PhotoShape> shapes;
  for (size_t i = 0; i < photos.images.size(); ++i) {
    shapes.push_back({"p" + std::to_string(i), photos.points[i], {}, true, photos.images[i]});
  }
  std::vector<Finding> flipped;
  for (const Finding& f : CheckPlausible(shapes)) {
    if (f.message.find("looks mirrored") != std::string::npos) flipped.push_back(f);
  }
  return flipped;
}

TEST(MirrorCheckTest, FlippedRealPhotoIsFlagged) {
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Photos photos = Detected({photo, testing::Rotated(photo, 12), testing::Rotated(photo, -9),
                                  testing::Mirrored(testing::Rotated(photo, 5))});
  const Eigen::MatrixXd evidence = MirrorEvidence(photos.images, photos.points);
  Print("astronaut, last flipped", evidence);
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(evidence(3, j), kMirrorEvidence) << j;
    for (int k = 0; k < 3; ++k) {
      if (k != j) {
        EXPECT_LT(evidence(j, k), 0) << j << " " << k;
      }
    }
  }
  const std::vector<Finding> flipped = FlippedFindings(photos);
  ASSERT_EQ(flipped.size(), 1u);
  EXPECT_EQ(flipped[0].photo, 3);
  EXPECT_FALSE(flipped[0].error);
  Photos genuine = photos;
  genuine.images.pop_back();
  genuine.points.pop_back();
  EXPECT_TRUE(FlippedFindings(genuine).empty());
}

// The synthetic head's shading is nearly symmetric, so the picture gives no verdict on a
// flipped view; what must hold is that no genuine view is accused.
TEST(MirrorCheckTest, GenuineSyntheticViewsAreNotAccused) {
  testing::TempDir dir;
  std::vector<cv::Mat> images = {SyntheticView(dir, -25, 5), SyntheticView(dir, -10, 0),
                                 SyntheticView(dir, 10, 0), SyntheticView(dir, 25, -5)};
  const Photos genuine = Detected(images);
  Print("synthetic", MirrorEvidence(genuine.images, genuine.points));
  EXPECT_TRUE(FlippedFindings(genuine).empty());
  images.push_back(testing::Mirrored(SyntheticView(dir, 20, 0)));
  const Photos with_flipped = Detected(images);
  Print("synthetic, last flipped", MirrorEvidence(with_flipped.images, with_flipped.points));
  for (const Finding& f : FlippedFindings(with_flipped)) EXPECT_EQ(f.photo, 4);
}

}  // namespace
}  // namespace omokage
