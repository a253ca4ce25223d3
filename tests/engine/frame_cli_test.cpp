// `omokage frame` run for real on the synthetic actor written by `omokage actor synth`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>

#include "../common/run_omokage.h"
#include "actor/actor_file.h"
#include "engine/face_engine.h"
#include "geometry/pose.h"
#include "util/image_file.h"

namespace {

namespace fs = std::filesystem;
using omokage::ReadImageFile;

using omokage::testing::CommandResult;
using omokage::testing::RunOmokage;
using omokage::testing::RunShell;

class FrameCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("omokage_frame_test_" + std::to_string(std::random_device{}())));
    fs::create_directories(*dir_);
    ASSERT_EQ(RunOmokage("actor synth --out " + (*dir_ / "actor").string()).status, 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string Actor() { return (*dir_ / "actor" / "actor.yaml").string(); }
  static std::string Out(const std::string& name) { return (*dir_ / name).string(); }
  static fs::path* dir_;
};
fs::path* FrameCli::dir_ = nullptr;

TEST_F(FrameCli, WritesAnImageOfThePhotosSizeOrTheGivenSize) {
  ASSERT_EQ(RunOmokage("frame " + Actor() + " --yaw 10 --pitch -5 -o " + Out("a.png")).status, 0);
  const cv::Mat a = ReadImageFile(Out("a.png"));
  const cv::Mat photo = ReadImageFile((*dir_ / "actor" / "neutral-0.png").string());
  ASSERT_FALSE(a.empty());
  if (!photo.empty()) {
    EXPECT_EQ(a.size(), photo.size());
  }
  EXPECT_GT(cv::norm(a, cv::NORM_L1), 0.0);  // a face, not only the black background
  ASSERT_EQ(RunOmokage("frame " + Actor() +
                       " --yaw 10 --size 320x240 --background white "
                       "--texture nearest --threads 2 -o " +
                       Out("b.png"))
                .status,
            0);
  const cv::Mat b = ReadImageFile(Out("b.png"));
  EXPECT_EQ(b.size(), cv::Size(320, 240));
  EXPECT_EQ(b.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
}

// OMOKAGE_SIMD caps the vector code (AVX-512, AVX2, none): every path it can take on
// this CPU must draw the same pixels, through warping and compositing.
TEST_F(FrameCli, EveryVectorPathDrawsTheSameFrame) {
  const std::string args = "frame " + Actor() +
                           " --yaw 17 --pitch -8 --roll 4 "
                           "--expression neutral=0.3,smiling=0.7 --size 300x280 -o ";
  ASSERT_EQ(RunOmokage(args + Out("fastest.png")).status, 0);
  const cv::Mat fastest = ReadImageFile(Out("fastest.png"));
  for (const std::string path : {"avx2", "portable"}) {
    ASSERT_EQ(RunShell("OMOKAGE_SIMD=" + path + " OMOKAGE " + args + Out(path + ".png")).status, 0);
    const cv::Mat other = ReadImageFile(Out(path + ".png"));
    ASSERT_EQ(other.size(), fastest.size());
    EXPECT_EQ(cv::norm(other, fastest, cv::NORM_INF), 0) << path;
  }
  EXPECT_GT(cv::norm(fastest, cv::NORM_L1), 0.0);
}

// The face keeps its place in the photo's pixels, so a small canvas can miss it.
TEST_F(FrameCli, ACanvasThatMissesTheFaceIsTheBackground) {
  const CommandResult r =
      RunOmokage("frame " + Actor() + " --size 64x48 --background white -o " + Out("missed.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat missed = ReadImageFile(Out("missed.png"));
  ASSERT_EQ(missed.size(), cv::Size(64, 48));
  EXPECT_EQ(cv::countNonZero(missed.reshape(1) != 255), 0);
}

// Turned away from the camera, the face shows its edge at most: drawn as asked, but said.
TEST_F(FrameCli, AFaceTurnedAwayIsAWarning) {
  const auto drawn = [this](const std::string& name) {
    return cv::countNonZero(ReadImageFile(Out(name)).reshape(1) != 255);
  };
  const CommandResult r =
      RunOmokage("frame " + Actor() + " --yaw 160 --background white -o " + Out("away.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the head is turned 160 degrees from the camera"),
            std::string::npos)
      << r.err;
  const CommandResult facing =
      RunOmokage("frame " + Actor() + " --yaw 60 --background white -o " + Out("side.png"));
  ASSERT_EQ(facing.status, 0) << facing.err;
  EXPECT_EQ(facing.err, "");
  // The face does not show; of the head, only what the mesh covers of its back (its
  // sides out to 130 degrees from the front): measured 0.19 of the side view.
  EXPECT_LT(drawn("away.png") * 4, drawn("side.png"));
}

TEST_F(FrameCli, AnUnknownVectorPathIsNamedAndIgnored) {
  const CommandResult r = RunShell("OMOKAGE_SIMD=avx3 OMOKAGE frame " + Actor() +
                                   " --size 300x280 -o " + Out("ignored.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("OMOKAGE_SIMD=avx3 is ignored"), std::string::npos) << r.err;
  EXPECT_FALSE(ReadImageFile(Out("ignored.png")).empty());
}

TEST_F(FrameCli, ExpressionTextureAndImageBackground) {
  const std::string bg = (*dir_ / "actor" / "neutral-0.png").string();
  const CommandResult r = RunOmokage("frame " + Actor() +
                                     " --yaw -10 --expression neutral=0.5,smiling=0.5 "
                                     "--texture smiling --background " +
                                     bg + " -o " + Out("c.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(ReadImageFile(Out("c.png")).empty());
}

TEST_F(FrameCli, BadInputIsExitTwoWithOneLineAndNoFile) {
  const std::vector<std::string> bad = {
      "--yaw 10 --texture blurry -o " + Out("x.png"),
      "--yaw 10 --size 0x10 -o " + Out("x.png"),
      "--yaw 10 --size 99999x10 -o " + Out("x.png"),
      "--yaw 10 --background nosuchcolour -o " + Out("x.png"),
      "--yaw 10 --expression grumpy=1 -o " + Out("x.png"),
      "--yaw 10 --threads 0 -o " + Out("x.png"),
      "--yaw 10 -o " + Out("x.gif"),
      "--yaw 10 --background none -o " + Out("x.jpg"),  // JPEG has no alpha
      "--yaw 10",
  };
  for (const std::string& args : bad) {
    const CommandResult r = RunOmokage("frame " + Actor() + " " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("omokage: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(Out("x.png"))) << args;
    EXPECT_FALSE(fs::exists(Out("x.jpg"))) << args;
  }
  EXPECT_NE(RunOmokage("frame " + Actor() + " --yaw 10 --texture smilng -o " + Out("x.png"))
                .err.find("did you mean 'smiling'"),
            std::string::npos);
  const CommandResult missing =
      RunOmokage("frame " + Out("none.yaml") + " --yaw 1 -o " + Out("x.png"));
  EXPECT_EQ(missing.status, 2) << missing.err;
}

// An RGBA PNG: the engine's matte as alpha, the face's own colours where it is opaque.
TEST_F(FrameCli, BackgroundNoneIsAnRgbaPngOfThePersonsMatte) {
  const CommandResult r = RunOmokage("frame " + Actor() +
                                     " --yaw 12 --pitch 4 --expression neutral=0.5,smiling=0.5 "
                                     "--background none -o " +
                                     Out("none.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat png = cv::imread(Out("none.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_8UC4);
  const omokage::Actor actor = omokage::LoadActor(Actor());
  const omokage::FaceEngine engine(actor);
  omokage::FaceRequest request;
  request.target = engine.geometry().TargetFromPose(omokage::Pose{12, 4, 0});
  request.expression_weights = Eigen::VectorXd::Zero(Eigen::Index(actor.expressions.size()));
  request.expression_weights[actor.ExpressionIndex("neutral")] = 0.5;
  request.expression_weights[actor.ExpressionIndex("smiling")] = 0.5;
  const omokage::MattedFace face = engine.RenderMatted(request);
  cv::Mat planes[4];
  cv::split(png, planes);
  EXPECT_EQ(cv::norm(planes[3], face.matte, cv::NORM_INF), 0);
  EXPECT_GT(cv::countNonZero(face.matte == 255), 1000);
  cv::Mat bgr;
  cv::merge(planes, 3, bgr);
  EXPECT_EQ(cv::norm(bgr, face.colour, cv::NORM_INF), 0);
  // Over black, the default background, it is the ordinary frame where opaque.
  ASSERT_EQ(
      RunOmokage("frame " + Actor() +
                 " --yaw 12 --pitch 4 --expression neutral=0.5,smiling=0.5 -o " + Out("black.png"))
          .status,
      0);
  cv::Mat diff;
  cv::absdiff(ReadImageFile(Out("black.png")), bgr, diff);
  diff.setTo(0, face.matte < 255);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST_F(FrameCli, Help) { EXPECT_EQ(RunOmokage("frame --help >/dev/null").status, 0); }

}  // namespace
