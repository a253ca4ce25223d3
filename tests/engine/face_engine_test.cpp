#include "engine/face_engine.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "../texture/texture_test_util.h"
#include "geometry/pose.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr int kCols = 9, kRows = 9;
const cv::Size kPhoto(400, 400);

// A rigid bulging surface (#P by 3, pixels, frontal frame); `smile` lifts the lower rows.
Eigen::MatrixX3d Surface(double smile) {
  Eigen::MatrixX3d q(kCols * kRows, 3);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const double u = 2.0 * c / (kCols - 1) - 1, v = 2.0 * r / (kRows - 1) - 1;
      const double lift = v > 0.3 ? smile * (v - 0.3) * (1 - u * u) * 25 : 0;
      q.row(r * kCols + c) << 200 + 90 * u, 200 + 110 * v - lift, -50 * (1 - 0.5 * (u * u + v * v));
    }
  }
  return q;
}

const std::vector<int> kStable = {0, 8, 72, 80, 40, 20};

// The points of `q` at a pose: the contract's projection about the stable centroid.
Eigen::MatrixX2d Project(const Eigen::MatrixX3d& q, const Pose& pose) {
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  for (int s : kStable) c += q.row(s);
  c /= kStable.size();
  const Eigen::Matrix3d r = CameraFromHead(pose);
  Eigen::MatrixX2d p(q.rows(), 2);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const Eigen::Vector3d x = r * (q.row(i) - c).transpose() + c.transpose();
    p.row(i) << x.x(), x.y();
  }
  return p;
}

Actor MakeActor() {
  Actor a;
  a.name = "grid";
  a.point_count = kCols * kRows;
  a.expressions = {"neutral", "smiling"};
  a.stable = kStable;
  const testing::Grid g = testing::MakeGrid(kCols, kRows, {0, 0, 1, 1});
  a.triangles = g.mesh;
  const std::vector<std::pair<int, Pose>> views = {
      {0, {-20, 5, 0}}, {0, {20, -5, 0}}, {1, {-15, -3, 0}}, {1, {25, 4, 0}}};
  uint64_t seed = 1;
  for (const auto& [e, pose] : views) {
    ActorView v;
    v.image = testing::MakePhoto(kPhoto, seed++);
    v.points = Project(Surface(e), pose);
    v.expression = e;
    a.views.push_back(v);
  }
  return a;
}

const FaceEngine& Engine() {
  static const FaceEngine engine(MakeActor());
  return engine;
}

FaceRequest OwnView(int view) {
  const ActorView& v = Engine().actor().views[view];
  FaceRequest r;
  r.target = Engine().geometry().TargetFromSample(v.points);
  r.expression_weights = Eigen::VectorXd::Unit(2, v.expression);
  return r;
}

TEST(FaceEngine, AnInputsOwnPoseAndExpressionGiveThatPhotoBack) {
  for (int view = 0; view < 4; ++view) {
    FaceRequest r = OwnView(view);
    const Eigen::VectorXd w = Engine().TextureWeights(r);
    EXPECT_EQ(w, Eigen::VectorXd::Unit(4, view)) << "view " << view;
    const cv::Mat& photo = Engine().actor().views[view].image;
    const cv::Mat out = Engine().Render(r);
    ASSERT_EQ(out.size(), kPhoto);
    // Inside the face (away from the seam, where the black background shows through).
    r.background.colour = cv::Scalar(255, 0, 255);
    r.feather = 0;
    cv::Mat face;
    cv::inRange(Engine().Render(r), r.background.colour, r.background.colour, face);
    face = face == 0;
    cv::erode(face, face, cv::Mat(), cv::Point(-1, -1), 4);
    ASSERT_GT(cv::countNonZero(face), 20000);
    EXPECT_GE(testing::Psnr(out, photo, face), 45.0) << "view " << view;
    cv::Mat diff;
    cv::absdiff(out, photo, diff);
    diff.setTo(0, face == 0);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "view " << view << ": not bit-exact";
    // Over the photo itself as background (the paper's Fig. 4), the seam disappears too.
    r.background.image = photo;
    r.feather = 3;
    EXPECT_GE(testing::Psnr(Engine().Render(r), photo, cv::Mat(kPhoto, CV_8U, 255)), 45.0);
  }
}

TEST(FaceEngine, PointsFollowTheFraming) {
  FaceRequest r = OwnView(1);
  const Eigen::MatrixX2d base = Engine().Points(r);
  EXPECT_LT((base - Engine().actor().views[1].points).cwiseAbs().maxCoeff(), 1e-6);
  r.scale = 0.5;
  r.offset = Eigen::Vector2d(10, -20);
  const Eigen::MatrixX2d framed = Engine().Points(r);
  EXPECT_LT((framed.col(0) - (0.5 * base.col(0).array() + 10).matrix()).cwiseAbs().maxCoeff(),
            1e-9);
  EXPECT_LT((framed.col(1) - (0.5 * base.col(1).array() - 20).matrix()).cwiseAbs().maxCoeff(),
            1e-9);
  r.canvas = cv::Size(300, 200);
  EXPECT_EQ(Engine().Render(r).size(), cv::Size(300, 200));
}

TEST(FaceEngine, TextureModes) {
  FaceRequest r;
  r.target = Engine().geometry().TargetFromPose(Pose{5, 0, 0});
  r.expression_weights = Eigen::Vector2d(0.5, 0.5);
  const Eigen::VectorXd blend = Engine().TextureWeights(r);
  EXPECT_NEAR(blend.sum(), 1.0, 1e-12);
  EXPECT_NEAR(blend[0] + blend[1], 0.5, 1e-9);  // each expression's share
  EXPECT_GT(blend.minCoeff(), 0.0);
  r.texture = TextureMode::kNearest;
  const Eigen::VectorXd nearest = Engine().TextureWeights(r);
  EXPECT_EQ(nearest.sum(), 1.0);
  EXPECT_EQ(nearest.maxCoeff(), 1.0);
  Eigen::Index best;
  blend.maxCoeff(&best);
  EXPECT_EQ(nearest[best], 1.0);
  r.texture = TextureMode::kSingleExpression;
  r.texture_expression = 1;
  const Eigen::VectorXd smiling = Engine().TextureWeights(r);
  EXPECT_EQ(smiling[0] + smiling[1], 0.0);
  EXPECT_NEAR(smiling[2] + smiling[3], 1.0, 1e-12);
  // The geometry is still the mix: only the texture changes.
  const cv::Mat single = Engine().Render(r);
  r.texture = TextureMode::kBlend;
  const cv::Mat mixed = Engine().Render(r);
  EXPECT_GT(cv::norm(single, mixed, cv::NORM_L1), 0.0);
  r.texture = TextureMode::kSingleExpression;
  r.texture_expression = 2;
  EXPECT_THROW(Engine().TextureWeights(r), InputError);
}

TEST(FaceEngine, ThreadsDoNotChangeTheImage) {
  FaceRequest r;
  r.target = Engine().geometry().TargetFromPose(Pose{-12, 8, 3});
  r.expression_weights = Eigen::Vector2d(0.3, 0.7);
  const cv::Mat one = Engine().Render(r);
  r.threads = 3;
  EXPECT_EQ(cv::norm(one, Engine().Render(r), cv::NORM_INF), 0.0);
}

TEST(FaceEngine, RejectsRequestsItCannotUse) {
  FaceRequest r = OwnView(0);
  r.expression_weights = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(Engine().Render(r), InputError);
  r = OwnView(0);
  r.canvas = cv::Size(100000, 10);
  EXPECT_THROW(Engine().Render(r), InputError);
  r = OwnView(0);
  r.scale = NAN;
  EXPECT_THROW(Engine().Render(r), InputError);
  r = OwnView(0);
  r.background.image = cv::Mat(10, 10, CV_16UC3);
  EXPECT_THROW(Engine().Render(r), InputError);
}

// The face's colour blended over `background` by `matte` / 255.
cv::Mat BlendByMatte(const cv::Mat& colour, const cv::Mat& matte, const cv::Mat& background) {
  cv::Mat out(colour.size(), CV_8UC3);
  for (int y = 0; y < colour.rows; ++y) {
    for (int x = 0; x < colour.cols; ++x) {
      const float a = matte.at<uchar>(y, x) / 255.0f;
      for (int c = 0; c < 3; ++c) {
        const float f = colour.at<cv::Vec3b>(y, x)[c], b = background.at<cv::Vec3b>(y, x)[c];
        out.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(b + a * (f - b));
      }
    }
  }
  return out;
}

TEST(FaceEngine, TheMatteIsTheOpacityRenderBlendsWith) {
  FaceRequest r;
  r.target = Engine().geometry().TargetFromPose(Pose{8, -4, 3});
  r.expression_weights = Eigen::Vector2d(0.6, 0.4);
  r.threads = 2;
  const cv::Mat photo = Engine().actor().views[2].image;
  for (const bool over_image : {false, true}) {
    r.background.colour = cv::Scalar(40, 200, 90);
    r.background.image = over_image ? photo : cv::Mat();
    const cv::Mat background = over_image ? photo : cv::Mat(kPhoto, CV_8UC3, r.background.colour);
    const MattedFace face = Engine().RenderMatted(r);
    const cv::Mat plain = Engine().Render(r);
    ASSERT_EQ(face.matte.type(), CV_8U);
    ASSERT_EQ(face.matte.size(), kPhoto);
    ASSERT_EQ(face.colour.size(), kPhoto);
    // A feathered seam between an opaque face and a clear background.
    EXPECT_GT(cv::countNonZero(face.matte == 255), 20000);
    EXPECT_GT(cv::countNonZero(face.matte == 0), 20000);
    EXPECT_GT(cv::countNonZero((face.matte > 0) & (face.matte < 255)), 300);
    // Blending by the matte gives Render's picture, to within the matte's 8 bits.
    EXPECT_LE(cv::norm(BlendByMatte(face.colour, face.matte, background), plain, cv::NORM_INF), 1)
        << "over an image: " << over_image;
    // Where the face is opaque, its colour is Render's.
    cv::Mat diff;
    cv::absdiff(face.colour, plain, diff);
    diff.setTo(0, face.matte < 255);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "over an image: " << over_image;
  }
  // The matte is the person's alone, whatever the background.
  r.background.image = cv::Mat();
  r.background.colour = cv::Scalar(0, 0, 0);
  const cv::Mat black = Engine().RenderMatted(r).matte;
  r.background.image = photo;
  EXPECT_EQ(cv::norm(Engine().RenderMatted(r).matte, black, cv::NORM_INF), 0);
}

TEST(FaceEngine, WithoutAFeatherTheMatteIsTheMeshsCoverage) {
  FaceRequest r = OwnView(1);
  r.feather = 0;
  r.background.colour = cv::Scalar(255, 0, 255);
  const MattedFace face = Engine().RenderMatted(r);
  EXPECT_EQ(cv::countNonZero((face.matte > 0) & (face.matte < 255)), 0);
  cv::Mat background;
  cv::inRange(Engine().Render(r), r.background.colour, r.background.colour, background);
  EXPECT_EQ(cv::countNonZero(background != (face.matte == 0)), 0);
  EXPECT_EQ(cv::norm(face.colour, Engine().Render(r), cv::NORM_INF), 0);
}

TEST(FaceEngine, AReusedCanvasGetsTheSameMattedFrame) {
  FaceRequest r;
  r.expression_weights = Eigen::Vector2d(1, 0);
  r.background.colour = cv::Scalar(10, 20, 30);
  cv::Mat canvas, matte;
  cv::Rect face;
  for (const double yaw : {-15.0, 10.0}) {
    r.target = Engine().geometry().TargetFromPose(Pose{yaw, 0, 0});
    face = Engine().RenderMattedInto(r, face, canvas, matte);
    const MattedFace fresh = Engine().RenderMatted(r);
    EXPECT_EQ(cv::norm(canvas, fresh.colour, cv::NORM_INF), 0) << yaw;
    EXPECT_EQ(cv::norm(matte, fresh.matte, cv::NORM_INF), 0) << yaw;
  }
}

}  // namespace
}  // namespace omokage
