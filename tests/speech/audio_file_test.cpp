// Recordings in any audio file: real files written by libavcodec's encoders, read back
// by speech/audio_file.h and compared with what was encoded.
#include "speech/audio_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "audio_encode.h"
#include "speech/espeak_voice.h"
#include "speech/speech_track.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"
#include "util/input_file.h"

namespace omokage {
namespace {

using testing::BestCorrelation;
using testing::EncodeAudio;
using testing::EncodeMono;
using testing::HasEncoder;
using testing::LinearResampled;

using AudioFileTest = SpeechTest;

constexpr int kSpeechRate = 22050;

// An utterance at kSpeechRate with its peak at 0.5 (lossy codecs have room above it).
const std::vector<float>& Speech() {
  static const std::vector<float> samples = [] {
    std::vector<float> s =
        EspeakSpeak("Hello, I am a virtual actor reading a recording.", "en", {}, {}).samples;
    float peak = 0;
    for (float v : s) peak = std::max(peak, std::abs(v));
    for (float& v : s) v *= 0.5f / peak;
    return s;
  }();
  return samples;
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadAudioInfo(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

struct Case {
  const char* file;
  const char* encoder;
  int rate;
  const char* codec;  // as AudioInfo names it
  bool lossless;
};

// Each file is the utterance at the file's rate; read back at 22050 Hz (resampled unless
// the file is at 22050 Hz) it must match the utterance, allowing for the codec's delay.
TEST_F(AudioFileTest, EveryFormatReadsBackAsItsSource) {
  const Case cases[] = {
      {"take.flac", "flac", 44100, "flac", true},
      {"take.mp3", "libmp3lame", 44100, "mp3", false},
      {"take.ogg", "libvorbis", 48000, "vorbis", false},
      {"take.opus", "libopus", 48000, "opus", false},
      {"take.m4a", "aac", 44100, "aac", false},
      {"s16.wav", "pcm_s16le", 22050, "pcm_s16le", true},
      {"s24.wav", "pcm_s24le", 48000, "pcm_s24le", true},
      {"f32.wav", "pcm_f32le", 32000, "pcm_f32le", true},
      {"u8.wav", "pcm_u8", 16000, "pcm_u8", false},
      {"alaw.wav", "pcm_alaw", 8000, "pcm_alaw", false},
      {"adpcm.wav", "adpcm_ima_wav", 22050, "adpcm_ima_wav", false},
      {"mulaw.wav", "pcm_mulaw", 8000, "pcm_mulaw", false},
      {"take.aiff", "pcm_s16be", 44100, "pcm_s16be", true},
      {"take.caf", "pcm_s16le", 24000, "pcm_s16le", true},
      {"take.mka", "flac", 48000, "flac", true},
      {"take.wv", "wavpack", 44100, "wavpack", true},
  };
  const std::vector<float>& speech = Speech();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    if (!HasEncoder(c.encoder)) {
      ADD_FAILURE() << "this libavcodec has no " << c.encoder << " encoder";
      continue;
    }
    const std::vector<float> source = LinearResampled(speech, kSpeechRate, c.rate);
    const std::string path = (dir_ / c.file).string();
    EncodeMono(path, c.encoder, source, c.rate);
    const AudioInfo info = ReadAudioInfo(path);
    EXPECT_EQ(info.sample_rate, c.rate);
    EXPECT_EQ(info.channels, 1);
    EXPECT_EQ(info.codec, c.codec);
    const double seconds = double(source.size()) / c.rate;
    if (c.lossless) {
      EXPECT_EQ(info.frames, static_cast<long long>(source.size()));
    } else {
      // Lossy codecs end on a whole frame unless the container says where to cut.
      EXPECT_NEAR(info.Duration(), seconds, 0.05);
    }
    AudioInfo read_info;
    const std::vector<float> read = ReadAudioMono(path, kSpeechRate, &read_info);
    EXPECT_EQ(read_info.frames, info.frames);
    EXPECT_EQ(read.size(),
              size_t(std::llround(double(info.frames) * kSpeechRate / info.sample_rate)));
    const auto best = BestCorrelation(speech, read, kSpeechRate / 20);
    EXPECT_GT(best.correlation, 0.95);
    EXPECT_LE(std::abs(best.lag), kSpeechRate / 100) << "more than 10 ms of codec delay";
    std::printf("%-10s %6d Hz  %.4f s (source %.4f s)  correlation %.4f at lag %d\n", c.file,
                info.sample_rate, info.Duration(), seconds, best.correlation, best.lag);
  }
}

TEST_F(AudioFileTest, LosslessFilesReadExactlyAtTheirOwnRate) {
  const std::vector<float> source = LinearResampled(Speech(), kSpeechRate, 8000);
  const std::string path = (dir_ / "take.flac").string();
  EncodeMono(path, "flac", source, 8000);
  const std::vector<float> read = ReadAudioMono(path, 8000);
  ASSERT_EQ(read.size(), source.size());
  for (size_t i = 0; i < read.size(); ++i) ASSERT_NEAR(read[i], source[i], 1e-4) << i;
}

// 8 kHz up to 44.1 and 48 kHz, and 48 kHz down to 8 kHz: the length scales exactly and the
// sound stays the same.
TEST_F(AudioFileTest, ResamplesUpAndDown) {
  const std::vector<float> low = LinearResampled(Speech(), kSpeechRate, 8000);
  const std::string low_path = (dir_ / "low.flac").string();
  EncodeMono(low_path, "flac", low, 8000);
  for (const int rate : {44100, 48000}) {
    SCOPED_TRACE(rate);
    const std::vector<float> read = ReadAudioMono(low_path, rate);
    EXPECT_EQ(read.size(), size_t(std::llround(double(low.size()) * rate / 8000)));
    const auto best = BestCorrelation(LinearResampled(low, 8000, rate), read, rate / 100);
    EXPECT_GT(best.correlation, 0.95);
    EXPECT_LE(std::abs(best.lag), 2);
  }
  const std::vector<float> high = LinearResampled(Speech(), kSpeechRate, 48000);
  const std::string high_path = (dir_ / "high.mp3").string();
  EncodeMono(high_path, "libmp3lame", high, 48000);
  const std::vector<float> read = ReadAudioMono(high_path, 8000);
  // The source's sound below 4 kHz: what an 8 kHz track can hold.
  const auto best = BestCorrelation(low, read, 80);
  EXPECT_GT(best.correlation, 0.95);
}

TEST_F(AudioFileTest, ChannelsAreAveraged) {
  const std::vector<float>& left = Speech();
  std::vector<float> right(left.size());
  for (size_t i = 0; i < right.size(); ++i) right[i] = 0.4f * std::sin(0.02f * float(i));
  const std::string stereo = (dir_ / "stereo.flac").string();
  EncodeAudio(stereo, "flac", {left, right}, kSpeechRate);
  AudioInfo info;
  const std::vector<float> read = ReadAudioMono(stereo, kSpeechRate, &info);
  EXPECT_EQ(info.channels, 2);
  ASSERT_EQ(read.size(), left.size());
  for (size_t i = 0; i < read.size(); ++i) {
    ASSERT_NEAR(read[i], 0.5f * (left[i] + right[i]), 1e-4) << i;
  }
  // Six channels (5.1) in a WAV: the plain mean, the LFE counted like any other.
  std::vector<std::vector<float>> six(6, std::vector<float>(4000));
  for (int c = 0; c < 6; ++c) {
    for (size_t i = 0; i < 4000; ++i) six[c][i] = 0.1f * float(c) * std::sin(0.01f * float(i));
  }
  const std::string surround = (dir_ / "surround.wav").string();
  EncodeAudio(surround, "pcm_s16le", six, 16000);
  const std::vector<float> mean = ReadAudioMono(surround, 16000, &info);
  EXPECT_EQ(info.channels, 6);
  ASSERT_EQ(mean.size(), 4000u);
  for (size_t i = 0; i < mean.size(); ++i) {
    ASSERT_NEAR(mean[i], 0.25f * std::sin(0.01f * float(i)), 2e-4) << i;
  }
}

TEST_F(AudioFileTest, HeaderGivesTheRateWithoutDecoding) {
  const std::string path = (dir_ / "take.ogg").string();
  EncodeMono(path, "libvorbis", LinearResampled(Speech(), kSpeechRate, 44100), 44100);
  const AudioInfo header = ReadAudioHeader(path);
  EXPECT_EQ(header.format, "ogg");
  EXPECT_EQ(header.sample_rate, 44100);
  EXPECT_NEAR(double(header.frames) / 44100, ReadAudioInfo(path).Duration(), 0.05);
}

TEST_F(AudioFileTest, FloatSamplesPastFullScaleAreClipped) {
  std::vector<float> loud = {0.5f, 2.0f, -3.0f, NAN, INFINITY, -0.25f};
  loud.resize(1000, 0.1f);
  const std::string path = (dir_ / "loud.wav").string();
  EncodeMono(path, "pcm_f32le", loud, 8000);
  const std::vector<float> read = ReadAudioMono(path, 8000);
  ASSERT_EQ(read.size(), loud.size());
  EXPECT_FLOAT_EQ(read[0], 0.5f);
  EXPECT_FLOAT_EQ(read[1], 1.0f);
  EXPECT_FLOAT_EQ(read[2], -1.0f);
  EXPECT_FLOAT_EQ(read[3], 0.0f);
  EXPECT_FLOAT_EQ(read[5], -0.25f);
}

// A WAV whose data chunk claims almost 4 GiB: the samples that are there are read, no more
// (memory follows the file, not its header).
TEST_F(AudioFileTest, AHugeDeclaredSizeReadsWhatIsThere) {
  const std::string path = (dir_ / "claims.wav").string();
  WriteWavMono(path, std::vector<float>(16000, 0.25f), 16000);
  std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
  file.seekp(40);  // the data chunk's size
  file.write("\xF0\xFF\xFF\xFF", 4);
  file.close();
  const AudioInfo info = ReadAudioInfo(path);
  EXPECT_EQ(info.frames, 16000);
  EXPECT_EQ(ReadAudioMono(path, 16000).size(), 16000u);
}

TEST_F(AudioFileTest, BadFilesAreNamedWithTheFix) {
  Write("text.mp3", "This is a shopping list, not a song.\nmilk\neggs\n");
  EXPECT_NE(ErrorOf((dir_ / "text.mp3").string())
                .find("text.mp3: not an audio file libav can read (WAV, FLAC, MP3, Ogg, Opus, "
                      "M4A); convert it"),
            std::string::npos);
  Write("empty.flac", "");
  EXPECT_NE(ErrorOf((dir_ / "empty.flac").string()).find("empty.flac: is empty (0 bytes)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("/dev/zero").find("/dev/zero: is a device"), std::string::npos);
  EXPECT_NE(ErrorOf(dir_.string()).find("is a folder"), std::string::npos);
  std::filesystem::create_symlink(dir_ / "loop_b", dir_ / "loop_a");
  std::filesystem::create_symlink(dir_ / "loop_a", dir_ / "loop_b");
  EXPECT_NE(ErrorOf((dir_ / "loop_a").string()).find("loop of symbolic links"), std::string::npos);
  EXPECT_NE(ErrorOf((dir_ / "gone.ogg").string()).find("gone.ogg: no such file"),
            std::string::npos);
  // A pipe could be read only once: a recording is read when checked and when rendered.
  ASSERT_EQ(mkfifo((dir_ / "pipe.wav").c_str(), 0600), 0);
  EXPECT_NE(ErrorOf((dir_ / "pipe.wav").string()).find("pipe.wav: is a pipe, not a file"),
            std::string::npos);
  // Terminal controls in the name are shown escaped.
  Write("bad\x1b]0;x\a.mp3", "not audio");
  const std::string shown = ErrorOf((dir_ / "bad\x1b]0;x\a.mp3").string());
  EXPECT_EQ(shown.find('\x1b'), std::string::npos) << shown;
  EXPECT_NE(shown.find("\\x1B"), std::string::npos) << shown;
}

TEST_F(AudioFileTest, ATruncatedOrDamagedFileIsAnError) {
  const std::vector<float> source = LinearResampled(Speech(), kSpeechRate, 44100);
  const std::string path = (dir_ / "take.flac").string();
  EncodeMono(path, "flac", source, 44100);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::copy_file(path, dir_ / "cut.flac");
  std::filesystem::resize_file(dir_ / "cut.flac", size / 2);
  const std::string cut = ErrorOf((dir_ / "cut.flac").string());
  EXPECT_NE(cut.find("cut.flac: "), std::string::npos) << cut;
  EXPECT_NE(cut.find("damaged"), std::string::npos) << cut;
  // Noise over the middle of the file.
  std::filesystem::copy_file(path, dir_ / "noisy.flac");
  std::fstream noisy(dir_ / "noisy.flac", std::ios::binary | std::ios::in | std::ios::out);
  noisy.seekp(static_cast<std::streamoff>(size / 2));
  for (int i = 0; i < 4000; ++i) noisy.put(static_cast<char>((i * 7919) & 0xFF));
  noisy.close();
  const std::string damaged = ErrorOf((dir_ / "noisy.flac").string());
  EXPECT_NE(damaged.find("noisy.flac: is damaged at 1."), std::string::npos) << damaged;
  EXPECT_EQ(damaged.find('\n'), std::string::npos) << damaged;
}

TEST_F(AudioFileTest, LimitsOfSizeAndLength) {
  const std::string big = (dir_ / "big.wav").string();
  std::ofstream(big) << "RIFF";
  std::filesystem::resize_file(big, kMaxSoundFileBytes + 1);  // sparse: no disk used
  EXPECT_NE(ErrorOf(big).find("big.wav: is larger than 2 GiB"), std::string::npos);
  // Two hours and a second at 1000 Hz: 14 MB of WAV.
  const std::string longest = (dir_ / "long.wav").string();
  WriteWavMono(longest, std::vector<float>(size_t(kMaxRecordingSeconds + 1) * 1000, 0.0f), 1000);
  EXPECT_NE(ErrorOf(longest).find("long.wav: lasts more than 7200 s"), std::string::npos);
  const std::string slow = (dir_ / "slow.wav").string();
  WriteWavMono(slow, std::vector<float>(100, 0.0f), 500);
  EXPECT_NE(ErrorOf(slow).find("slow.wav: is at 500 Hz; give a recording at 1000 to 384000 Hz"),
            std::string::npos);
}

// The track's rate (speech_track.h): the recordings' own when they share one of at most
// 48 kHz, else 48 kHz; every line lands at its time, resampled.
TEST_F(AudioFileTest, TheTrackTakesOneRateForRecordingsAtAnyRates) {
  const std::vector<float>& speech = Speech();
  EncodeMono((dir_ / "low.flac").string(), "flac", LinearResampled(speech, kSpeechRate, 16000),
             16000);
  EncodeMono((dir_ / "high.mp3").string(), "libmp3lame",
             LinearResampled(speech, kSpeechRate, 44100), 44100);
  Write("t.txt", "0 rest\n0.2 mouth_a\n0.6 mouth_m\n1.0 rest\n");
  const SpeechTrack alone =
      SynthesizeSpeech(Parse("speech:\n  - {time: 0.5, audio: high.mp3, timing: t.txt}\n"
                             "  - {time: 4, text: \"And me.\"}\n"));
  EXPECT_EQ(alone.sound.sample_rate, 44100);

  const SpeechTrack both =
      SynthesizeSpeech(Parse("speech:\n  - {time: 0.5, audio: low.flac, timing: t.txt}\n"
                             "  - {time: 4, audio: high.mp3, timing: t.txt}\n"));
  ASSERT_EQ(both.sound.sample_rate, 48000);
  const std::vector<float> source = LinearResampled(speech, kSpeechRate, 48000);
  for (const double start : {0.5, 4.0}) {
    SCOPED_TRACE(start);
    const auto first = static_cast<int64_t>(start * 48000);
    const std::vector<float> line =
        both.sound.Dense(first, first + static_cast<int64_t>(source.size()));
    const auto best = BestCorrelation(source, line, 480);
    EXPECT_GT(best.correlation, 0.95);
    EXPECT_LE(std::abs(best.lag), 48);
  }
  EXPECT_NEAR(both.end_time, 4.0 + double(speech.size()) / kSpeechRate, 0.03);

  WriteWavMono((dir_ / "studio.wav").string(), LinearResampled(speech, kSpeechRate, 96000), 96000);
  EXPECT_EQ(SynthesizeSpeech(Parse("speech:\n  - {time: 0, audio: studio.wav, timing: t.txt}\n"))
                .sound.sample_rate,
            48000);
}

// A timeline's recordings are held in memory: together they last at most
// kMaxRecordingSeconds.
TEST_F(AudioFileTest, RecordingsTogetherHaveALimit) {
  const auto half = static_cast<size_t>(kMaxRecordingSeconds / 2 + 10) * 1000;
  WriteWavMono((dir_ / "long.wav").string(), std::vector<float>(half, 0.0f), 1000);
  Write("t.txt", "0 rest\n");
  EXPECT_EQ(Parse("speech:\n  - {time: 0, audio: long.wav, timing: t.txt}\n").size(), 1u);
  const InputError e = ParseError(
      "speech:\n  - {time: 0, audio: long.wav, timing: t.txt}\n"
      "  - {time: 4000, audio: long.wav, timing: t.txt}\n");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 25);
  EXPECT_NE(e.detail().find("the recordings last more than 7200 s together"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace omokage
