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
AudioTrack ToneBurst(int rate, double seconds, double at, double burst) {
  AudioTrack track;
  track.sample_rate = rate;
  track.samples.resize(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < track.samples.size(); ++i) {
    const double t = double(i) / rate;
    if (t >= at && t < at + burst) {
      track.samples[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * 1000 * t));
    }
  }
  return track;
}

// Writes `track` as the only stream of an MP4, in steps of `step` seconds of video time
// as a video writer would, finishing at `end`.
void WriteMp4(const std::string& path, const AudioTrack& track, double step, double end) {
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

struct Decoded {
  int audio_streams = 0;
  int other_streams = 0;
  std::string codec;
  int sample_rate = 0;
  double container_seconds = 0;
  std::vector<float> samples;  // first channel
};

Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(format, nullptr);
  int index = -1;
  for (unsigned i = 0; i < format->nb_streams; ++i) {
    if (format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
      ++d.audio_streams;
      index = static_cast<int>(i);
    } else {
      ++d.other_streams;
    }
  }
  d.container_seconds = format->duration / double(AV_TIME_BASE);
  if (index >= 0) {
    const AVCodecParameters* par = format->streams[index]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    d.codec = codec->name;
    d.sample_rate = par->sample_rate;
    AVCodecContext* c = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(c, par);
    avcodec_open2(c, codec, nullptr);
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&] {
      while (avcodec_receive_frame(c, frame) >= 0) {
        const auto* plane = reinterpret_cast<const float*>(frame->extended_data[0]);
        d.samples.insert(d.samples.end(), plane, plane + frame->nb_samples);
      }
    };
    while (av_read_frame(format, packet) >= 0) {
      if (packet->stream_index == index && avcodec_send_packet(c, packet) >= 0) drain();
      av_packet_unref(packet);
    }
    avcodec_send_packet(c, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&c);
  }
  avformat_close_input(&format);
  return d;
}

// Time (seconds) of the first decoded sample louder than `level`.
double Onset(const Decoded& d, float level) {
  for (size_t i = 0; i < d.samples.size(); ++i) {
    if (std::abs(d.samples[i]) > level) return double(i) / d.sample_rate;
  }
  return -1;
}

TEST_F(AudioStreamTest, RoundTripKeepsDurationAndTiming) {
  const std::string path = (dir_ / "tone.mp4").string();
  const AudioTrack track = ToneBurst(22050, 2.0, 0.5, 0.3);
  WriteMp4(path, track, 1.0 / 30, 2.0);
  const Decoded d = Decode(path);
  EXPECT_EQ(d.audio_streams, 1);
  EXPECT_EQ(d.other_streams, 0);
  EXPECT_EQ(d.codec, "aac");
  ASSERT_GT(d.sample_rate, 0);
  // Within one AAC frame (1024 samples) of the track's 2 s.
  EXPECT_NEAR(double(d.samples.size()) / d.sample_rate, 2.0, 1024.0 / d.sample_rate);
  EXPECT_NEAR(d.container_seconds, 2.0, 1024.0 / d.sample_rate);
  // The burst starts at 0.5 s in the file too (sync): within 5 ms.
  EXPECT_NEAR(Onset(d, 0.1f), 0.5, 0.005);
}

TEST_F(AudioStreamTest, ResamplesRatesTheEncoderDoesNotTake) {
  const std::string path = (dir_ / "odd-rate.mp4").string();
  const AudioTrack track = ToneBurst(30000, 1.5, 1.0, 0.2);
  WriteMp4(path, track, 0.04, 1.5);
  const Decoded d = Decode(path);
  ASSERT_EQ(d.audio_streams, 1);
  EXPECT_TRUE(d.sample_rate == 48000 || d.sample_rate == 44100) << d.sample_rate;
  EXPECT_NEAR(double(d.samples.size()) / d.sample_rate, 1.5, 1024.0 / d.sample_rate);
  EXPECT_NEAR(Onset(d, 0.1f), 1.0, 0.005);
}

TEST_F(AudioStreamTest, FinishCutsTheTrackAtTheEnd) {
  const std::string path = (dir_ / "cut.mp4").string();
  // A tone all along: the cut must remove what lies after 0.8 s.
  const AudioTrack track = ToneBurst(22050, 3.0, 0.0, 3.0);
  WriteMp4(path, track, 0.1, 0.8);
  const Decoded d = Decode(path);
  ASSERT_EQ(d.audio_streams, 1);
  EXPECT_NEAR(double(d.samples.size()) / d.sample_rate, 0.8, 1024.0 / d.sample_rate);
}

TEST_F(AudioStreamTest, TrackShorterThanVideoEndsWithTheTrack) {
  const std::string path = (dir_ / "short.mp4").string();
  const AudioTrack track = ToneBurst(44100, 0.5, 0.1, 0.2);
  WriteMp4(path, track, 1.0 / 25, 2.0);
  const Decoded d = Decode(path);
  ASSERT_EQ(d.audio_streams, 1);
  EXPECT_EQ(d.sample_rate, 44100);
  EXPECT_NEAR(double(d.samples.size()) / d.sample_rate, 0.5, 1024.0 / d.sample_rate);
  // Decoded audio is finite and in range: no NaN reaches the file.
  for (float s : d.samples) ASSERT_TRUE(std::isfinite(s) && std::abs(s) <= 1.5f);
}

}  // namespace
}  // namespace omokage
