// AudioStream written for real into an audio-only MP4, then demuxed and decoded back.
#include "video/audio_stream.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "mp4_probe.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;

class AudioStreamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omokage-audio-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Silence with a 1 kHz tone burst of `burst` seconds starting at `at` seconds.
Sound ToneBurst(int rate, double seconds, double at, double burst) {
  std::vector<float> samples(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < samples.size(); ++i) {
    const double t = double(i) / rate;
    if (t >= at && t < at + burst) {
      samples[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 1000 * t));
    }
  }
  Sound track;
  track.sample_rate = rate;
  track.Append(0, std::move(samples));
  return track;
}

// Writes `track` as the only stream of an MP4, in steps of `step` seconds of video time
// as a video writer would, finishing at `end`.
void WriteMp4(const std::string& path, const Sound& track, double step, double end) {
  AVFormatContext* format = nullptr;
  ASSERT_GE(avformat_alloc_output_context2(&format, nullptr, "mp4", path.c_str()), 0);
  {
    AudioStream audio(format, track);
    ASSERT_GE(avio_open(&format->pb, path.c_str(), AVIO_FLAG_WRITE), 0);
    ASSERT_GE(avformat_write_header(format, nullptr), 0);
    audio.Open();
    for (double t = step; t < end; t += step) audio.WriteUntil(t);
    audio.Finish(end);
    ASSERT_GE(av_write_trailer(format), 0);
  }
  avio_closep(&format->pb);
  avformat_free_context(format);
}

// Time (seconds) of the first decoded sample louder than `level`.
double Onset(const testing::ProbedAudio& d, float level) {
  for (size_t i = 0; i < d.samples.size(); ++i) {
    if (std::abs(d.samples[i]) > level) return double(i) / d.sample_rate;
  }
  return -1;
}

TEST_F(AudioStreamTest, RoundTripKeepsDurationAndTiming) {
  const std::string path = (dir_ / "tone.mp4").string();
  const Sound track = ToneBurst(22050, 2.0, 0.5, 0.3);
  WriteMp4(path, track, 1.0 / 30, 2.0);
  const testing::ProbedAudio d = testing::ProbeAudio(path);
  EXPECT_EQ(d.streams.audio, 1);
  EXPECT_EQ(d.streams.video + d.streams.other, 0);
  EXPECT_EQ(d.codec, "aac");
  ASSERT_GT(d.sample_rate, 0);
  // Within one AAC frame (1024 samples) of the track's 2 s.
  EXPECT_NEAR(d.DecodedSeconds(), 2.0, 1024.0 / d.sample_rate);
  EXPECT_NEAR(d.container_seconds, 2.0, 1024.0 / d.sample_rate);
  // The burst starts at 0.5 s in the file too (sync): within 5 ms.
  EXPECT_NEAR(Onset(d, 0.1f), 0.5, 0.005);
}

TEST_F(AudioStreamTest, ResamplesRatesTheEncoderDoesNotTake) {
  const std::string path = (dir_ / "odd-rate.mp4").string();
  const Sound track = ToneBurst(30000, 1.5, 1.0, 0.2);
  WriteMp4(path, track, 0.04, 1.5);
  const testing::ProbedAudio d = testing::ProbeAudio(path);
  ASSERT_EQ(d.streams.audio, 1);
  EXPECT_TRUE(d.sample_rate == 48000 || d.sample_rate == 44100) << d.sample_rate;
  EXPECT_NEAR(d.DecodedSeconds(), 1.5, 1024.0 / d.sample_rate);
  EXPECT_NEAR(Onset(d, 0.1f), 1.0, 0.005);
}

TEST_F(AudioStreamTest, FinishCutsTheTrackAtTheEnd) {
  const std::string path = (dir_ / "cut.mp4").string();
  // A tone all along: the cut must remove what lies after 0.8 s.
  const Sound track = ToneBurst(22050, 3.0, 0.0, 3.0);
  WriteMp4(path, track, 0.1, 0.8);
  const testing::ProbedAudio d = testing::ProbeAudio(path);
  ASSERT_EQ(d.streams.audio, 1);
  EXPECT_NEAR(d.DecodedSeconds(), 0.8, 1024.0 / d.sample_rate);
}

TEST_F(AudioStreamTest, TrackShorterThanVideoEndsWithTheTrack) {
  const std::string path = (dir_ / "short.mp4").string();
  const Sound track = ToneBurst(44100, 0.5, 0.1, 0.2);
  WriteMp4(path, track, 1.0 / 25, 2.0);
  const testing::ProbedAudio d = testing::ProbeAudio(path);
  ASSERT_EQ(d.streams.audio, 1);
  EXPECT_EQ(d.sample_rate, 44100);
  EXPECT_NEAR(d.DecodedSeconds(), 0.5, 1024.0 / d.sample_rate);
  // Decoded audio is finite and in range: no NaN reaches the file.
  for (float s : d.samples) ASSERT_TRUE(std::isfinite(s) && std::abs(s) <= 1.5f);
}

}  // namespace
}  // namespace omokage
