#include "video/mp4_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mp4_probe.h"
#include "util/error.h"
#include "util/output_file.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

class Mp4WriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omokage-video-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Frame k is a flat grey of level 20 + 15 k with a white square moving right.
std::vector<std::uint8_t> Pattern(int w, int h, int k) {
  std::vector<std::uint8_t> bgr(size_t(w) * h * 3, static_cast<std::uint8_t>(20 + 15 * k));
  for (int y = 4; y < 12; ++y) {
    for (int x = 2 * k; x < 2 * k + 8 && x < w; ++x) {
      for (int c = 0; c < 3; ++c) bgr[(size_t(y) * w + x) * 3 + c] = 255;
    }
  }
  return bgr;
}

VideoSettings Settings(int w, int h, double fps, const std::string& preset) {
  VideoSettings s;
  s.width = w;
  s.height = h;
  s.fps = fps;
  s.preset = preset;
  return s;
}

// Writes `frames` pattern frames (Pattern) and finishes the file.
void WritePatterns(Mp4Writer& w, const VideoSettings& s, int frames) {
  for (int k = 0; k < frames; ++k) {
    const auto frame = Pattern(s.width, s.height, k);
    w.WriteBgr(frame.data(), s.width * 3);
  }
  EXPECT_EQ(w.frames_written(), frames);
  w.Finish();
}

double MeanBorder(const std::vector<std::uint8_t>& bgr, int w, int h) {
  double sum = 0;
  int n = 0;
  for (int y = h - 8; y < h; ++y) {
    for (int x = 0; x < w; ++x, ++n) sum += bgr[(size_t(y) * w + x) * 3 + 1];
  }
  return sum / n;
}

TEST_F(Mp4WriterTest, WritesH264Yuv420pWithTheFramesAtTheirTimes) {
  const std::string path = (dir_ / "a.mp4").string();
  // Medium has B-frames: pts and dts differ, and timestamps must still be right.
  const VideoSettings s = Settings(64, 48, 10, "medium");
  {
    Mp4Writer w(path, s);
    WritePatterns(w, s, 12);
  }
  const testing::ProbedVideo v = testing::ProbeVideo(path);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixel_format, "yuv420p");
  EXPECT_EQ(v.width, 64);
  EXPECT_EQ(v.height, 48);
  EXPECT_NEAR(v.frame_rate, 10, 1e-6);
  EXPECT_NEAR(v.duration, 1.2, 0.01);
  EXPECT_EQ(v.streams.video, 1);
  EXPECT_EQ(v.streams.audio, 0);
  ASSERT_EQ(v.frames.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(v.frames[k].time, k / 10.0, 1e-6) << k;
    // The right frame at the right time: its grey level identifies it.
    EXPECT_NEAR(MeanBorder(v.frames[k].bgr, 64, 48), 20 + 15 * k, 3) << k;
    const auto expected = Pattern(64, 48, k);
    EXPECT_GT(testing::Psnr(expected.data(), v.frames[k].bgr.data(), expected.size()), 30) << k;
  }
}

TEST_F(Mp4WriterTest, MoovComesBeforeMdat) {
  const std::string path = (dir_ / "b.mp4").string();
  const VideoSettings s = Settings(32, 32, 25, "ultrafast");
  Mp4Writer w(path, s);
  WritePatterns(w, s, 5);
  const auto boxes = testing::TopLevelBoxes(path);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
  EXPECT_EQ(boxes.front(), "ftyp");
}

TEST_F(Mp4WriterTest, FractionalFrameRateKeepsTimestamps) {
  const std::string path = (dir_ / "c.mp4").string();
  const VideoSettings s = Settings(32, 32, 29.97, "veryfast");
  Mp4Writer w(path, s);
  WritePatterns(w, s, 6);
  const testing::ProbedVideo v = testing::ProbeVideo(path);
  ASSERT_EQ(v.frames.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(v.frames[k].time, k / 29.97, 1e-4) << k;
}

TEST_F(Mp4WriterTest, AudioTrackIsTheOneAudioStreamAndEndsWithTheVideo) {
  const std::string path = (dir_ / "talk.mp4").string();
  const VideoSettings s = Settings(32, 32, 10, "ultrafast");
  Sound voice;  // 3 s of tone, three times longer than the video
  voice.sample_rate = 22050;
  std::vector<float> tone(3 * 22050);
  for (size_t i = 0; i < tone.size(); ++i)
    tone[i] = 0.4f * static_cast<float>(std::sin(0.1 * double(i)));
  voice.Append(0, std::move(tone));
  {
    Mp4Writer w(path, s, &voice);
    WritePatterns(w, s, 10);
  }
  const testing::ProbedVideo v = testing::ProbeVideo(path);
  EXPECT_EQ(v.streams, testing::kVideoAndVoice);
  EXPECT_EQ(v.frames.size(), 10u);
  const testing::ProbedAudio a = testing::ProbeAudio(path);
  EXPECT_EQ(a.codec, "aac");
  ASSERT_GT(a.sample_rate, 0);
  EXPECT_NEAR(a.DecodedSeconds(), 1.0, 1024.0 / a.sample_rate);
}

TEST_F(Mp4WriterTest, CrfChangesTheSize) {
  // Noise is expensive to code: lower CRF must give a bigger file.
  std::vector<std::uintmax_t> sizes;
  for (int crf : {10, 40}) {
    const std::string path = (dir_ / ("crf" + std::to_string(crf) + ".mp4")).string();
    VideoSettings s = Settings(64, 64, 25, "ultrafast");
    s.crf = crf;
    Mp4Writer w(path, s);
    std::uint32_t seed = 1;
    std::vector<std::uint8_t> frame(64 * 64 * 3);
    for (int k = 0; k < 4; ++k) {
      for (auto& b : frame)
        b = static_cast<std::uint8_t>((seed = seed * 1664525u + 1013904223u) >> 24);
      w.WriteBgr(frame.data(), 64 * 3);
    }
    w.Finish();
    sizes.push_back(fs::file_size(path));
  }
  EXPECT_GT(sizes[0], 2 * sizes[1]);
}

TEST_F(Mp4WriterTest, OutputFileAppearsOnlyOnCommit) {
  const std::string dest = (dir_ / "out.mp4").string();
  {
    OutputFile out(dest);
    EXPECT_EQ(fs::path(out.temp_path()).parent_path(), dir_);
    EXPECT_EQ(fs::path(out.temp_path()).extension(), ".mp4");
    const VideoSettings s = Settings(32, 32, 25, "ultrafast");
    Mp4Writer w(out.temp_path(), s);
    const auto frame = Pattern(32, 32, 0);
    w.WriteBgr(frame.data(), 32 * 3);
    EXPECT_TRUE(fs::exists(out.temp_path()));
    // Destroyed without Finish/Commit, as when an error or a signal stops a render.
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  {
    OutputFile out(dest);
    const VideoSettings s = Settings(32, 32, 25, "ultrafast");
    Mp4Writer w(out.temp_path(), s);
    WritePatterns(w, s, 1);
    out.Commit();
  }
  EXPECT_TRUE(fs::exists(dest));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(Mp4WriterTest, CheckOutputPathRejectsMissingFoldersAndFolders) {
  EXPECT_THROW(CheckOutputPath((dir_ / "no" / "such" / "x.mp4").string()), InputError);
  EXPECT_THROW(CheckOutputPath(dir_.string()), InputError);
  EXPECT_THROW(CheckOutputPath(""), InputError);
  EXPECT_NO_THROW(CheckOutputPath((dir_ / "x.mp4").string()));
}

}  // namespace
}  // namespace omokage
