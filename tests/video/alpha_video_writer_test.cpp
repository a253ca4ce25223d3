#include "video/alpha_video_writer.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "alpha_probe.h"
#include "video/output_folder.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

class AlphaVideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omokage-alpha-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

constexpr int kWidth = 64, kHeight = 48, kFrames = 8;

VideoSettings Settings() {
  VideoSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.fps = 10;
  s.crf = 18;
  return s;
}

// Frame k: colour gradients, and a disc moving right whose edge ramps through every
// level from opaque to transparent (a feathered matte), empty in the corners.
struct Picture {
  cv::Mat bgr, alpha;
};
Picture Pattern(int k) {
  Picture p{cv::Mat(kHeight, kWidth, CV_8UC3), cv::Mat(kHeight, kWidth, CV_8U)};
  const double cx = 20 + 3 * k, cy = 24;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      p.bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(4 * x), static_cast<uchar>(5 * y),
                                            static_cast<uchar>(120 + 10 * k));
      const double r = std::hypot(x - cx, y - cy);
      p.alpha.at<uchar>(y, x) = cv::saturate_cast<uchar>(255 * (18 - r) / 8);  // 10..18 px ramp
    }
  }
  return p;
}

Sound Tone(double seconds) {
  Sound voice;
  voice.sample_rate = 22050;
  std::vector<float> tone(static_cast<size_t>(seconds * 22050));
  for (size_t i = 0; i < tone.size(); ++i) tone[i] = 0.4f * float(std::sin(0.1 * double(i)));
  voice.Append(0, std::move(tone));
  return voice;
}

void WriteClip(const std::string& path, AlphaCodec codec, const Sound* audio = nullptr) {
  AlphaVideoWriter writer(path, codec, Settings(), audio);
  for (int k = 0; k < kFrames; ++k) {
    const Picture p = Pattern(k);
    writer.Write(p.bgr.data, int(p.bgr.step), p.alpha.data, int(p.alpha.step));
  }
  EXPECT_EQ(writer.frames_written(), kFrames);
  writer.Finish();
}

double MaxAbsDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }
double MeanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / double(a.total() * a.channels());
}

// Debian 12's libavcodec59 has them all; another FFmpeg may lack one.
TEST(AlphaCodecs, TheEncodersAndTheDecoderAreThere) {
  for (const char* name : {"prores_ks", "libvpx-vp9", "libopus", "aac"}) {
    EXPECT_NE(avcodec_find_encoder_by_name(name), nullptr) << name;
  }
  EXPECT_NE(avcodec_find_decoder_by_name("libvpx-vp9"), nullptr);
}

TEST_F(AlphaVideoWriterTest, ProResKeepsTheAlphaExactly) {
  const std::string path = (dir_ / "clip.mov").string();
  WriteClip(path, AlphaCodec::kProRes4444);
  const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(path);
  EXPECT_EQ(v.codec, "prores");
  // Written at 10 bits; FFmpeg's ProRes decoder gives 4:4:4 with alpha at 12.
  EXPECT_EQ(v.pixel_format.rfind("yuva444p1", 0), 0u) << v.pixel_format;
  EXPECT_EQ(v.streams, (testing::StreamCounts{1, 0, 0}));
  ASSERT_EQ(v.frames.size(), size_t(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const Picture p = Pattern(k);
    ASSERT_FALSE(v.frames[k].alpha.empty());
    EXPECT_EQ(MaxAbsDiff(v.frames[k].alpha, p.alpha), 0) << "frame " << k;
    EXPECT_NEAR(v.frames[k].time, k / 10.0, 1e-3);
    // 4:4:4 at 10 bits: the colour comes back within a few levels.
    EXPECT_LT(MeanAbsDiff(v.frames[k].bgr, p.bgr), 1.5) << "frame " << k;
  }
}

TEST_F(AlphaVideoWriterTest, Vp9CarriesTheAlphaInWebm) {
  const std::string path = (dir_ / "clip.webm").string();
  WriteClip(path, AlphaCodec::kVp9);
  const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(path);
  EXPECT_EQ(v.codec, "vp9");
  EXPECT_EQ(v.decoder, "libvpx-vp9");
  EXPECT_EQ(v.pixel_format, "yuva420p");
  ASSERT_EQ(v.frames.size(), size_t(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const Picture p = Pattern(k);
    ASSERT_FALSE(v.frames[k].alpha.empty()) << "frame " << k;
    // Lossy: close on average, and never far off.
    EXPECT_LT(MeanAbsDiff(v.frames[k].alpha, p.alpha), 2.0) << "frame " << k;
    EXPECT_LT(MaxAbsDiff(v.frames[k].alpha, p.alpha), 48) << "frame " << k;
    EXPECT_NEAR(v.frames[k].time, k / 10.0, 2e-3);
  }
}

TEST_F(AlphaVideoWriterTest, TheVoiceIsAacInMovAndOpusInWebm) {
  const Sound voice = Tone(2.0);
  for (const auto& [name, codec, audio] : {std::tuple{"talk.mov", AlphaCodec::kProRes4444, "aac"},
                                           std::tuple{"talk.webm", AlphaCodec::kVp9, "opus"}}) {
    const std::string path = (dir_ / name).string();
    WriteClip(path, codec, &voice);
    const testing::ProbedAlphaVideo v = testing::ProbeAlphaVideo(path);
    EXPECT_EQ(v.streams, testing::kVideoAndVoice) << name;
    EXPECT_EQ(v.audio_codec, audio) << name;
    EXPECT_EQ(v.frames.size(), size_t(kFrames)) << name;
    const testing::ProbedAudio a = testing::ProbeAudio(path);
    ASSERT_GT(a.sample_rate, 0) << name;
    // The voice is cut with the video (0.8 s), to within one encoder frame.
    EXPECT_NEAR(a.DecodedSeconds(), 0.8, 1024.0 / a.sample_rate) << name;
  }
}

TEST_F(AlphaVideoWriterTest, AFolderOfFramesAppearsOnlyOnCommit) {
  const fs::path dest = dir_ / "frames";
  {
    OutputFolder folder(dest.string());
    std::ofstream(folder.TempPath("00001.png")) << "x";
    EXPECT_FALSE(fs::exists(dest));
    // Destroyed without Commit, as when an error or a signal stops a render.
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  {
    OutputFolder folder(dest.string());
    std::ofstream(folder.TempPath("00001.png")) << "x";
    folder.Commit({"00001.png"});
  }
  EXPECT_TRUE(fs::is_regular_file(dest / "00001.png"));
  // Into an existing folder: its other files stay, nothing hidden is left.
  std::ofstream(dest / "notes.txt") << "keep";
  {
    OutputFolder folder(dest.string());
    std::ofstream(folder.TempPath("00002.png")) << "y";
    EXPECT_FALSE(fs::exists(dest / "00002.png"));
    folder.Commit({"00002.png"});
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dest)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"00001.png", "00002.png", "notes.txt"}));
}

// What a render killed by SIGKILL left is removed by the next one that writes there;
// a living run's folder and other hidden folders are not.
TEST_F(AlphaVideoWriterTest, TemporaryFoldersOfDeadRunsAreRemoved) {
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string stale = ".omokage-frames.partial-" + std::to_string(dead) + "-a1B2c3";
  const std::string alive = ".omokage-frames.partial-" + std::to_string(getppid()) + "-a1B2c3";
  const std::string other = ".omokage-frames.partial-" + std::to_string(dead) + "-a1B2c3x";
  for (const std::string& name : {stale, alive, other}) {
    fs::create_directories(dir_ / name);
    std::ofstream(dir_ / name / "00001.png") << "x";
  }
  { OutputFolder folder((dir_ / "frames").string()); }
  EXPECT_FALSE(fs::exists(dir_ / stale));
  EXPECT_TRUE(fs::exists(dir_ / alive / "00001.png"));
  EXPECT_TRUE(fs::exists(dir_ / other / "00001.png"));
}

}  // namespace
}  // namespace omokage
